// Types for the parts of gifenc (no types of its own) that gif.ts uses.
declare module 'gifenc' {
  export interface GifFrameOptions {
    palette?: number[][];
    delay?: number; // ms, rounded to 1/100 s
    repeat?: number; // 0: for ever
    transparent?: boolean;
    transparentIndex?: number;
    dispose?: number;
    first?: boolean;
  }
  export interface GifStream {
    writeFrame(index: Uint8Array, width: number, height: number, opts?: GifFrameOptions): void;
    finish(): void;
    bytes(): Uint8Array;
  }
  export function GIFEncoder(opts?: { auto?: boolean; initialCapacity?: number }): GifStream;
}
