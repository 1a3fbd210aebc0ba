// The strobe / film strip (issue 11, item 4; the paper's Figs. 9–10 as a picture): k copies of the
// creature along its path, one per frame of the table it is given, drawn in one SVG with the live
// view's look (render-creature.ts: blue rods or boxes with an outline, orange fragile links, white
// joint dots, the ground band and line). The caller samples the table at the copies' times
// (strobeSpan: fps = 1/interval), so every copy is a simulated state at the frame-time rule of
// frames.ts. Pure TS, no DOM: the CLI writes the same bytes as the app's SVG download, and the
// app's PNG is this SVG drawn by the browser at the chosen size.
import type { CreatureFile } from '../formats/types.ts';
import { MAX_STROBE_COPIES, MAX_STROBE_INTERVAL, MIN_STROBE_INTERVAL } from '../limits.ts';
import { cos, sin } from '../sim/fmath.ts';
import { ExportError, type FrameSpan, type FrameTable } from './frames.ts';
import type { DrawOptions } from './registry.ts';

/** render-creature.ts's colours: links, fragile links, outlines, the ground band and its line. */
export const STROBE_COLOURS = { link: '#3f6fb5', fragile: '#d9822b', outline: '#1d2f4d', joint: '#ffffff', ground: '#ece8df', groundLine: '#6b645a' } as const;
/** The copies fill this share of the picture's width or height, whichever binds (the rest is margin). */
const FILL = 0.9;
/** The ground line sits this share of the height from the bottom (the live view's is 22 %). */
const GROUND_SHARE = 0.12;
/** fitCamera's share of the height for the first pose: the closest the strobe's camera comes. */
const LIVE_FIT = 0.4;

export interface StrobeSettings {
  count: number; // copies, 1 … MAX_STROBE_COPIES
  interval: number; // s between copies, MIN_STROBE_INTERVAL … MAX_STROBE_INTERVAL
}

/** The span whose frames are the copies: from, from + interval, …, from + (count − 1)·interval.
 *  Throws ExportError naming `strobe-count` or `strobe-interval`. */
export function strobeSpan(from: number, s: StrobeSettings): FrameSpan {
  if (!(Number.isInteger(s.count) && s.count >= 1 && s.count <= MAX_STROBE_COPIES)) {
    throw new ExportError(`strobe-count: must be a whole number in [1, ${MAX_STROBE_COPIES}] (got ${s.count})`, 'strobe-count');
  }
  if (!(Number.isFinite(s.interval) && s.interval >= MIN_STROBE_INTERVAL && s.interval <= MAX_STROBE_INTERVAL)) {
    throw new ExportError(`strobe-interval: must be a time in [${MIN_STROBE_INTERVAL}, ${MAX_STROBE_INTERVAL}] s (got ${s.interval})`, 'strobe-interval');
  }
  // frameCount's slack keeps the last copy when (count − 1)·interval·fps comes out a hair short.
  return { fps: 1 / s.interval, from, to: from + (s.count - 1) * s.interval };
}

interface Box { minX: number; maxX: number; maxY: number }

/** The extent of copies k0 … k1 − 1 (world m): x range and the highest point (the ground is y = 0). */
function extent(c: CreatureFile, t: FrameTable, k0 = 0, k1 = t.count): Box {
  const nL = t.linkNames.length;
  const box: Box = { minX: Infinity, maxX: -Infinity, maxY: 0 };
  for (let k = k0; k < k1; k++) {
    for (let i = 0; i < nL; i++) {
      const at = k * nL + i, a = t.angle[at], len = t.linkLength[i], h = (c.links[i].height ?? 0) / 2;
      const ca = cos(a), sa = sin(a);
      for (const [lx, ly] of [[0, -h], [0, h], [len, -h], [len, h]]) {
        const x = t.originX[at] + ca * lx - sa * ly, y = t.originY[at] + sa * lx + ca * ly;
        box.minX = Math.min(box.minX, x);
        box.maxX = Math.max(box.maxX, x);
        box.maxY = Math.max(box.maxY, y);
      }
    }
  }
  return box;
}

const f2 = (v: number) => (Math.round(v * 100) / 100).toString();

/** The strobe picture: every frame of `t` as one copy, the earliest first (later copies drawn over
 *  earlier ones, as in the paper's figures). Throws ExportError (strobe-count) past MAX_STROBE_COPIES. */
export function strobeSvg(creature: CreatureFile, t: FrameTable, draw: DrawOptions): string {
  if (t.count > MAX_STROBE_COPIES) throw new ExportError(`strobe-count: ${t.count} copies; at most ${MAX_STROBE_COPIES} in one picture`, 'strobe-count');
  const { width: W, height: H } = draw;
  const box = extent(creature, t);
  const groundY = H * (1 - GROUND_SHARE);
  const spanX = Math.max(box.maxX - box.minX, 1e-3), spanY = Math.max(box.maxY, 1e-3);
  // Never closer than the live view's camera (fitCamera: the first pose in 40 % of the height), so
  // that copies bunched together keep the live view's proportions of rods and dots.
  const first = extent(creature, t, 0, Math.min(1, t.count));
  const live = (LIVE_FIT * H) / Math.max(first.maxY, (first.maxX - first.minX) / 2, 0.02);
  const scale = Math.min((FILL * W) / spanX, (FILL * (groundY - (1 - FILL) * H)) / spanY, live);
  const cx = (box.minX + box.maxX) / 2;
  const X = (x: number) => W / 2 + (x - cx) * scale, Y = (y: number) => groundY - y * scale;
  const rod = Math.max(3, 0.008 * scale), dot = Math.max(3, 0.004 * scale);
  const C = STROBE_COLOURS;
  const out: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}">`,
    `<title>${escapeXml(creature.name)}: ${t.count} copies, ${f4(1 / t.fps)} s apart, from t = ${f4(t.time[0] ?? t.from)} s</title>`,
  ];
  if (draw.background !== null) out.push(`<rect width="${W}" height="${H}" fill="${escapeXml(draw.background)}"/>`);
  out.push(`<rect y="${f2(groundY)}" width="${W}" height="${f2(H - groundY)}" fill="${C.ground}"/>`,
    `<line x1="0" y1="${f2(groundY)}" x2="${W}" y2="${f2(groundY)}" stroke="${C.groundLine}" stroke-width="1.5"/>`);
  const nL = t.linkNames.length, nJ = t.jointNames.length;
  for (let k = 0; k < t.count; k++) {
    out.push(`<g class="copy" data-t="${t.time[k]}">`);
    for (let i = 0; i < nL; i++) {
      const at = k * nL + i, a = t.angle[at], len = t.linkLength[i], h = creature.links[i].height ?? 0;
      const ca = cos(a), sa = sin(a), ox = t.originX[at], oy = t.originY[at];
      const fill = creature.links[i].fragile ? C.fragile : C.link;
      if (h > 0) {
        const pts = [[0, -h / 2], [len, -h / 2], [len, h / 2], [0, h / 2]]
          .map(([lx, ly]) => `${f2(X(ox + ca * lx - sa * ly))},${f2(Y(oy + sa * lx + ca * ly))}`).join(' ');
        out.push(`<polygon points="${pts}" fill="${fill}" stroke="${C.outline}" stroke-width="1"/>`);
      } else {
        out.push(`<line x1="${f2(X(ox))}" y1="${f2(Y(oy))}" x2="${f2(X(ox + ca * len))}" y2="${f2(Y(oy + sa * len))}" stroke="${fill}" stroke-width="${f2(rod)}" stroke-linecap="round"/>`);
      }
    }
    for (let j = 0; j < nJ; j++) {
      const at = k * nJ + j;
      out.push(`<circle cx="${f2(X(t.pivotX[at]))}" cy="${f2(Y(t.pivotY[at]))}" r="${f2(dot)}" fill="${C.joint}" stroke="${C.outline}" stroke-width="1.5"/>`);
    }
    out.push('</g>');
  }
  out.push('</svg>');
  return out.join('\n') + '\n';
}

const f4 = (v: number) => (Math.round(v * 1e4) / 1e4).toString();

function escapeXml(s: string): string {
  return s.replace(/[<>&"']/g, (ch) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;', "'": '&apos;' })[ch]!);
}
