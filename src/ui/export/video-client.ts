// The page's side of video encoding: the video worker (video.worker.ts) draws and encodes, so that
// the page's thread only shows progress; where workers or OffscreenCanvas are unavailable, video.ts
// runs here in small steps instead. Loaded with video.ts only when a video is first asked for.
import type { FrameDrawer } from './frame-draw.ts';
import { VIDEO_CHOICES } from './video-choices.ts';
import { encodeVideo, type VideoProgress } from './video.ts';
import type { VideoJob } from './video.worker.ts';

/** Encodes in the video worker (the page's thread stays free); in this thread where workers or
 *  OffscreenCanvas are unavailable. Aborting ends the worker at once. */
export function encodeVideoOffThread(job: VideoJob, drawer: () => FrameDrawer, onProgress: (p: VideoProgress) => void, signal: AbortSignal): Promise<Uint8Array> {
  const choice = VIDEO_CHOICES.find((c) => c.id === job.choice)!;
  let worker: Worker | null = null;
  try {
    if (typeof OffscreenCanvas !== 'undefined') worker = new Worker(new URL('./video.worker.ts', import.meta.url), { type: 'module' });
  } catch {
    worker = null;
  }
  if (!worker) return encodeVideo(drawer(), job.frames, job.fps, choice, job.draw, onProgress, signal);
  const w = worker;
  return new Promise((resolve, reject) => {
    const stop = () => { w.terminate(); reject(new Error('cancelled')); };
    signal.addEventListener('abort', stop);
    w.addEventListener('message', (e: MessageEvent<{ progress?: VideoProgress; bytes?: Uint8Array; error?: string }>) => {
      if (e.data.progress) { onProgress(e.data.progress); return; }
      signal.removeEventListener('abort', stop);
      w.terminate();
      if (e.data.bytes) resolve(e.data.bytes);
      else reject(new Error(e.data.error ?? 'the video worker failed'));
    });
    w.addEventListener('error', (e) => {
      e.preventDefault();
      signal.removeEventListener('abort', stop);
      w.terminate();
      reject(new Error(`the video worker stopped: ${e.message || 'unknown error'}`));
    });
    w.postMessage(job);
  });
}
