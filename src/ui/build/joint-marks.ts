// Build mode's joint marks, drawn on the build canvas in pixels: a selected joint's range arc with
// its two handles, and its hard limits as a thin red arc outside it.
export const SELECT = '#7a4fb5', FAULT = '#d0021b';
export const ARC_PX = 28; // radius of a selected joint's range arc

/** A selected joint at canvas point (x, y): its range drawn as an arc about it, from the parent's
 *  direction (rad), with its two handles (min hollow, max filled) and their degrees. */
export function drawRangeArc(ctx: CanvasRenderingContext2D, x: number, y: number, parentAngle: number, range: [number, number] | null): void {
  const r = ARC_PX;
  ctx.save();
  ctx.strokeStyle = SELECT;
  ctx.lineWidth = 3;
  ctx.beginPath();
  if (range) {
    const a0 = parentAngle + (range[0] * Math.PI) / 180, a1 = parentAngle + (range[1] * Math.PI) / 180;
    ctx.arc(x, y, r, -a1, -a0); // canvas y points down: angles flip
    ctx.stroke();
    // The two handles (min hollow, max filled) and the range in degrees.
    ctx.fillStyle = SELECT;
    ctx.font = '12px system-ui, sans-serif';
    for (const [a, filled, deg] of [[a0, false, range[0]], [a1, true, range[1]]] as const) {
      const hx = x + r * Math.cos(a), hy = y - r * Math.sin(a);
      ctx.beginPath();
      ctx.arc(hx, hy, 5, 0, 2 * Math.PI);
      if (filled) ctx.fill();
      else { ctx.fillStyle = '#fff'; ctx.fill(); ctx.fillStyle = SELECT; }
      ctx.stroke();
      ctx.fillText(`${deg}°`, x + (r + 12) * Math.cos(a) - 10, y - (r + 12) * Math.sin(a) + 4);
    }
  }
  ctx.beginPath();
  ctx.arc(x, y, 8, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.restore();
}

/** Hard limits: a thin red arc outside the range arc, with a stop mark at each end. */
export function drawLimitArc(ctx: CanvasRenderingContext2D, x: number, y: number, parentAngle: number, min: number, max: number): void {
  const r = ARC_PX + 9;
  const a0 = parentAngle + (min * Math.PI) / 180, a1 = parentAngle + (max * Math.PI) / 180;
  ctx.save();
  ctx.strokeStyle = FAULT;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.arc(x, y, r, -a1, -a0);
  for (const a of [a0, a1]) { ctx.moveTo(x + (r - 4) * Math.cos(a), y - (r - 4) * Math.sin(a)); ctx.lineTo(x + (r + 4) * Math.cos(a), y - (r + 4) * Math.sin(a)); }
  ctx.stroke();
  ctx.restore();
}
