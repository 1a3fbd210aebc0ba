// Video at an exact frame rate (issue 11): every frame of the table drawn (frame-draw.ts) and
// encoded offline with WebCodecs' VideoEncoder through mediabunny's CanvasSource, muxed into WebM or
// MP4 by mediabunny. Frame k gets timestamp k/fps and duration 1/fps, so the file has exactly N
// frames at the chosen rate however fast or slow this machine draws and encodes. mediabunny (one
// well-kept, typed, dependency-free library for muxing and for reading back) replaces the two
// retired webm-muxer / mp4-muxer packages by the same author. Runs in the video worker
// (video-client.ts), or on the page's thread where there is none: each `add` awaits the encoder's
// back-pressure, and the loop yields at least every YIELD_MS so that progress and Cancel stay live.
import { BufferTarget, CanvasSource, canEncodeVideo, Mp4OutputFormat, Output, QUALITY_HIGH, WebMOutputFormat, } from 'mediabunny';
import type { FrameDrawer } from './frame-draw.ts';
import { VIDEO_CHOICES, type VideoChoice } from './video-choices.ts';

const YIELD_MS = 25;
const KEY_FRAME_S = 2; // s between key frames (mediabunny's default)


/** Which choices this browser can encode at this size (false: no WebCodecs, or no such encoder). */
export async function videoSupport(width: number, height: number): Promise<Map<string, boolean>> {
  const out = new Map<string, boolean>();
  for (const c of VIDEO_CHOICES) {
    let ok = false;
    try {
      ok = typeof VideoEncoder !== 'undefined' && await canEncodeVideo(c.codec, { width, height, bitrate: QUALITY_HIGH });
    } catch {
      ok = false;
    }
    out.set(c.id, ok);
  }
  return out;
}

export interface VideoProgress { done: number; total: number }

/** Encodes frames 0 … frames−1 of the drawer's table at `fps`. Rejects with 'cancelled' once
 *  `signal` aborts (the partial output is discarded). */
export async function encodeVideo(drawer: FrameDrawer, frames: number, fps: number, choice: VideoChoice, size: { width: number; height: number },
  onProgress: (p: VideoProgress) => void, signal: AbortSignal): Promise<Uint8Array> {
  const canvas = typeof OffscreenCanvas !== 'undefined' ? new OffscreenCanvas(size.width, size.height) : Object.assign(document.createElement('canvas'), size);
  const ctx = canvas.getContext('2d', { alpha: false }) as CanvasRenderingContext2D;
  const target = new BufferTarget();
  const output = new Output({ format: choice.container === 'webm' ? new WebMOutputFormat() : new Mp4OutputFormat({ fastStart: 'in-memory' }), target });
  const source = new CanvasSource(canvas, { codec: choice.codec, bitrate: QUALITY_HIGH, keyFrameInterval: KEY_FRAME_S, latencyMode: 'realtime' });
  output.addVideoTrack(source, { frameRate: fps });
  await output.start();
  let lastYield = performance.now();
  try {
    for (let k = 0; k < frames; k++) {
      if (signal.aborted) throw new Error('cancelled');
      drawer.drawFrame(ctx, k);
      await source.add(k / fps, 1 / fps);
      onProgress({ done: k + 1, total: frames });
      if (performance.now() - lastYield > YIELD_MS) {
        await new Promise((r) => setTimeout(r, 0));
        lastYield = performance.now();
      }
    }
    if (signal.aborted) throw new Error('cancelled');
    await output.finalize();
  } catch (e) {
    if (output.state !== 'finalized' && output.state !== 'canceled') await output.cancel().catch(() => undefined);
    throw e;
  }
  return new Uint8Array(target.buffer!);
}
