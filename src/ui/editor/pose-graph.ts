// The cyclic pose control graph drawn with d3: the states on a ring, an arrow from each state to
// the next labelled with its duration, the selected state highlighted. Click a state to select it.
// An arc that ends on a contact event is dashed in the event colour, labelled with the event
// (↓ touchdown, ↑ lift-off, the link) and its timeout (≤ 120 ms).
import * as d3 from 'd3';
import type { GaitFile } from '../../formats/types.ts';
import { eventKey, eventLabel, eventShort } from './editor-input.ts';

const SIZE = 220, R = 78, NODE = 17;
const EVENT_COLOUR = '#b4532a';
const ms = (s: number) => (s * 1000).toFixed(0);

export function drawPoseGraph(svgEl: SVGSVGElement, gait: GaitFile, selected: number, onSelect: (k: number) => void): void {
  const svg = d3.select(svgEl).attr('viewBox', `0 0 ${SIZE} ${SIZE}`);
  const n = gait.poses.length;
  const cx = SIZE / 2, cy = SIZE / 2;
  // State 0 at the top, clockwise: the order time runs in.
  const at = (k: number) => {
    const a = -Math.PI / 2 + (2 * Math.PI * k) / n;
    return { x: cx + R * Math.cos(a), y: cy + R * Math.sin(a), a };
  };
  let defs = svg.select<SVGDefsElement>('defs');
  if (defs.empty()) {
    defs = svg.append('defs');
    defs.append('marker').attr('id', 'pg-arrow').attr('viewBox', '0 0 10 10').attr('refX', 9).attr('refY', 5)
      .attr('markerWidth', 7).attr('markerHeight', 7).attr('orient', 'auto-start-reverse')
      .append('path').attr('d', 'M0,0L10,5L0,10z').attr('fill', '#6b7382');
    defs.append('marker').attr('id', 'pg-arrow-event').attr('viewBox', '0 0 10 10').attr('refX', 9).attr('refY', 5)
      .attr('markerWidth', 7).attr('markerHeight', 7).attr('orient', 'auto-start-reverse')
      .append('path').attr('d', 'M0,0L10,5L0,10z').attr('fill', EVENT_COLOUR);
  }
  const arcs = d3.range(n).map((k) => ({ k, from: at(k), to: at((k + 1) % n), d: gait.durations[k], ev: gait.events?.[k] ?? null }));
  svg.selectAll<SVGGElement, (typeof arcs)[number]>('g.arc').data(arcs).join((enter) => {
    const g = enter.append('g').attr('class', 'arc').attr('data-testid', 'pose-arc');
    g.append('title');
    g.append('path');
    g.append('text');
    return g;
  }).each(function (d) {
    const g = d3.select(this);
    // An arc along the ring from node edge to node edge (a chord bulging outwards).
    const a0 = d.from.a + NODE / R, a1 = d.from.a + (2 * Math.PI) / n - NODE / R;
    const p0 = [cx + R * Math.cos(a0), cy + R * Math.sin(a0)], p1 = [cx + R * Math.cos(a1), cy + R * Math.sin(a1)];
    const path = n === 1
      ? `M${cx + NODE},${cy - R} a 22 22 0 1 1 ${-2 * NODE} 0`
      : `M${p0[0]},${p0[1]} A ${R} ${R} 0 0 1 ${p1[0]},${p1[1]}`;
    const ev = d.ev;
    g.attr('data-event', ev ? eventKey(ev) : 'timed').classed('event', ev !== null);
    g.select('title').text(`State ${d.k + 1} ends ${ev ? `on ${eventLabel(ev)}, or after ${ms(d.d)} ms` : `after ${ms(d.d)} ms`}`);
    g.select('path').attr('d', path).attr('fill', 'none').attr('stroke', ev ? EVENT_COLOUR : '#6b7382').attr('stroke-width', ev ? 2 : 1.5)
      .attr('stroke-dasharray', ev ? '4 2.5' : null).attr('marker-end', ev ? 'url(#pg-arrow-event)' : 'url(#pg-arrow)');
    const mid = d.from.a + Math.PI / n;
    const lr = n === 1 ? R + 34 : R + 18;
    const x = cx + lr * Math.cos(mid), y = cy + lr * Math.sin(mid) + 4;
    const text = g.select('text').attr('x', x).attr('y', ev ? y - 5 : y).attr('text-anchor', 'middle').attr('class', 'pg-duration');
    text.selectAll('tspan').remove();
    text.text(null);
    if (!ev) text.text(`${ms(d.d)} ms`);
    else {
      text.append('tspan').attr('x', x).attr('class', 'pg-event').text(eventShort(ev));
      text.append('tspan').attr('x', x).attr('dy', 11).text(`≤${ms(d.d)} ms`);
    }
  });
  const nodes = d3.range(n).map((k) => ({ k, ...at(k) }));
  svg.selectAll<SVGGElement, (typeof nodes)[number]>('g.state').data(nodes).join((enter) => {
    const g = enter.append('g').attr('class', 'state').attr('data-testid', 'pose-state').attr('tabindex', 0).attr('role', 'button');
    g.append('circle').attr('r', NODE);
    g.append('text').attr('text-anchor', 'middle').attr('dy', 5);
    return g;
  }).attr('transform', (d) => `translate(${d.x},${d.y})`)
    .attr('aria-label', (d) => `State ${d.k + 1}${d.k === selected ? ' (selected)' : ''}`)
    .attr('aria-pressed', (d) => String(d.k === selected))
    .classed('selected', (d) => d.k === selected)
    .on('click', (_e, d) => onSelect(d.k))
    .on('keydown', function (e: KeyboardEvent, d) {
      const step = e.key === 'ArrowRight' || e.key === 'ArrowDown' ? 1 : e.key === 'ArrowLeft' || e.key === 'ArrowUp' ? -1 : 0;
      if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); e.stopPropagation(); onSelect(d.k); }
      else if (step) {
        // Arrow keys walk round the ring, moving the focus with the selection.
        e.preventDefault();
        const k = (d.k + step + n) % n;
        onSelect(k);
        (svgEl.querySelectorAll('g.state')[k] as SVGGElement | undefined)?.focus();
      }
    })
    .each(function (d) { d3.select(this).select('text').text(String(d.k + 1)); });
  let centre = svg.select<SVGTextElement>('text.pg-centre');
  if (centre.empty()) centre = svg.append('text').attr('class', 'pg-centre').attr('text-anchor', 'middle');
  const period = gait.durations.reduce((a, b) => a + b, 0);
  centre.attr('x', cx).attr('y', cy + 4).text(`T = ${(period * 1000).toFixed(0)} ms`);
}
