// PNG encoding (8-bit RGBA or 8-bit indexed with a palette, no interlace) with fflate's zlib
// stream and the PNG CRC-32: enough for the sprite sheet, the same bytes in Node and the browser.
// Each row is filtered with Sub (the difference from the pixel to its left), which turns the flat
// colours of a drawing into zeros.
import { zlibSync } from 'fflate';

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

function crc32(bytes: Uint8Array, start: number, end: number): number {
  let c = 0xffffffff;
  for (let i = start; i < end; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function chunk(type: string, data: Uint8Array): Uint8Array {
  const out = new Uint8Array(12 + data.length), view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(data, 8);
  view.setUint32(8 + data.length, crc32(out, 4, 8 + data.length));
  return out;
}

/** An indexed PNG's palette: RGB entries, entry 0 transparent when `transparent`. */
export interface PngPalette { colours: [number, number, number][]; transparent: boolean }

/** The PNG file of `pixels`: straight-alpha RGBA (4 bytes a pixel), or palette indices (1 byte a
 *  pixel) when `palette` is given. */
export function encodePng(width: number, height: number, pixels: Uint8Array, palette?: PngPalette): Uint8Array {
  const bpp = palette ? 1 : 4, row = width * bpp, filtered = new Uint8Array(height * (row + 1));
  for (let y = 0; y < height; y++) {
    const o = y * (row + 1), s = y * row;
    filtered[o] = 1; // Sub
    for (let i = 0; i < row; i++) filtered[o + 1 + i] = (pixels[s + i] - (i >= bpp ? pixels[s + i - bpp] : 0)) & 0xff;
  }
  const ihdr = new Uint8Array(13), v = new DataView(ihdr.buffer);
  v.setUint32(0, width);
  v.setUint32(4, height);
  ihdr.set([8, palette ? 3 : 6, 0, 0, 0], 8); // 8 bits, indexed or RGBA, deflate, adaptive filtering, no interlace
  const parts = [new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr)];
  if (palette) {
    parts.push(chunk('PLTE', Uint8Array.from(palette.colours.flat())));
    if (palette.transparent) parts.push(chunk('tRNS', new Uint8Array([0])));
  }
  // Level 1: a sheet is mostly long runs, which level 6 packs only a few per cent smaller, 20 % slower.
  parts.push(chunk('IDAT', zlibSync(filtered, { level: 1 })), chunk('IEND', new Uint8Array(0)));
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}
