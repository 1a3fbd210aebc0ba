// Animated SVG (issue 11 item 3): one file that plays by itself, looping, when opened in a
// browser. Each link is a group whose CSS animation steps through every frame's transform
// (translate to the link frame's origin, then rotate), linear between frames, over (count − 1)/fps
// seconds, repeated for ever: for a seamless loop the last frame is the first again, so the wrap
// shows no jump. A joint's dot is a group of its own, drawn above every link as the app does, that
// runs its child link's animation with the dot at the joint point (no keyframes of its own). The
// groups' `transform` attributes hold frame 0, what a viewer without CSS animations shows.
import type { CreatureFile } from '../formats/types.ts';
import { BOX_OUTLINE_PX, drawScene, GROUND_FILL, GROUND_LINE, GROUND_LINE_PX, JOINT_FILL, JOINT_OUTLINE_PX, OUTLINE_COLOUR, type DrawOptions, type DrawScene } from './draw-style.ts';
import type { FrameTable } from './frames.ts';

const r2 = (v: number) => String(Math.round(v * 100) / 100 || 0);
/** Keyframe offsets to 1e-4 %: at most a 1-s frame error of 0.1 µs per second of animation. */
const pct = (v: number) => String(Math.round(v * 1e4) / 1e4);
const esc = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

function linkShape(sc: DrawScene, i: number): string {
  const l = sc.links[i];
  if (l.heightPx > 0) {
    return `<rect x="0" y="${r2(-l.heightPx / 2)}" width="${r2(l.lengthPx)}" height="${r2(l.heightPx)}" fill="${l.colour}" stroke="${OUTLINE_COLOUR}" stroke-width="${BOX_OUTLINE_PX}"/>`;
  }
  return `<line x1="0" y1="0" x2="${r2(l.lengthPx)}" y2="0" stroke="${l.colour}" stroke-width="${r2(sc.rodWidthPx)}" stroke-linecap="round"/>`;
}

const transformAt = (sc: DrawScene, at: number, css: boolean) =>
  css ? `translate(${r2(sc.x[at])}px,${r2(sc.y[at])}px) rotate(${r2(sc.rotDeg[at])}deg)` : `translate(${r2(sc.x[at])} ${r2(sc.y[at])}) rotate(${r2(sc.rotDeg[at])})`;

/** The animated SVG of the table drawn at `draw`. */
export function framesSvg(t: FrameTable, creature: CreatureFile, draw: DrawOptions): string {
  const sc = drawScene(t, creature, draw);
  const nL = sc.links.length, w = sc.width, h = sc.height, n = sc.count;
  const css: string[] = [];
  if (n > 1) {
    const seconds = (n - 1) / sc.fps;
    for (let i = 0; i < nL; i++) {
      const steps: string[] = [];
      for (let k = 0; k < n; k++) steps.push(`${pct((100 * k) / (n - 1))}%{transform:${transformAt(sc, k * nL + i, true)}}`);
      css.push(`@keyframes w${i}{${steps.join('')}}`, `.w${i}{animation:w${i} ${seconds}s linear infinite}`);
    }
  }
  const out: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">`,
    `<title>${esc(creature.name)} (Windup, ${sc.fps} fps, ${n} frames)</title>`,
  ];
  if (css.length) out.push(`<style>${css.join('\n')}</style>`);
  if (sc.background) out.push(`<rect width="${w}" height="${h}" fill="${sc.background}"/>`);
  const gy = r2(sc.groundYPx);
  out.push(`<rect x="0" y="${gy}" width="${w}" height="${r2(h - sc.groundYPx)}" fill="${GROUND_FILL}"/>`,
    `<line x1="0" y1="${gy}" x2="${w}" y2="${gy}" stroke="${GROUND_LINE}" stroke-width="${GROUND_LINE_PX}"/>`);
  for (let i = 0; i < nL; i++) out.push(`<g id="link-${i}" class="w${i}" transform="${transformAt(sc, i, false)}">${linkShape(sc, i)}</g>`);
  sc.joints.forEach((jt, j) => {
    out.push(`<g id="joint-${j}" class="w${jt.child}" transform="${transformAt(sc, jt.child, false)}"><circle cx="${r2(jt.anchorPx[0])}" cy="${r2(jt.anchorPx[1])}" r="${r2(sc.jointRadiusPx)}" fill="${JOINT_FILL}" stroke="${OUTLINE_COLOUR}" stroke-width="${JOINT_OUTLINE_PX}"/></g>`);
  });
  out.push('</svg>');
  return out.join('\n') + '\n';
}
