// The video worker: draws every frame of a sampled table on an OffscreenCanvas and encodes it
// (video.ts), off the page's thread; posts progress, then the file's bytes. Cancel: the page ends it.
import type { FrameTable } from '../../export/frames.ts';
import type { DrawOptions } from '../../export/registry.ts';
import type { CreatureFile } from '../../formats/types.ts';
import { FrameDrawer, type CameraMode } from './frame-draw.ts';
import { VIDEO_CHOICES } from './video-choices.ts';
import { encodeVideo } from './video.ts';

export interface VideoJob { creature: CreatureFile; table: FrameTable; draw: DrawOptions; camera: CameraMode; frames: number; fps: number; choice: string }

addEventListener('message', async (e: MessageEvent<VideoJob>) => {
  const j = e.data;
  try {
    const drawer = new FrameDrawer(j.creature, j.table, j.draw, j.camera);
    const bytes = await encodeVideo(drawer, j.frames, j.fps, VIDEO_CHOICES.find((c) => c.id === j.choice)!, j.draw,
      (p) => postMessage({ progress: p }), new AbortController().signal);
    postMessage({ bytes }, { transfer: [bytes.buffer] });
  } catch (err) {
    postMessage({ error: err instanceof Error ? err.message : String(err) });
  }
});
