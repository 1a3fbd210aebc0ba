// The optimise panel's elements, in the order they appear: the form (main fields, then the rest
// folded away), the run buttons, progress, the gallery, and the score chart with its exports. The
// chart comes right after the progress line, so that it stays in view while a search runs.
import { h } from '../app/dom.ts';
import type { Field } from './optimise-form.ts';

export function buildOptimiseDom(root: HTMLElement, fields: Field[]) {
  const el = {
    start: h('button', { type: 'button', class: 'primary', 'data-testid': 'optimise-start', text: 'Start' }),
    pause: h('button', { type: 'button', 'data-testid': 'optimise-pause', text: 'Pause', disabled: true }),
    stop: h('button', { type: 'button', 'data-testid': 'optimise-stop', text: 'Stop', disabled: true }),
    apply: h('button', { type: 'button', 'data-testid': 'optimise-apply', text: 'Apply best to editor', disabled: true }),
    bar: h('progress', { max: 1, value: 0, 'aria-label': 'Optimisation progress' }),
    status: h('output', { class: 'status', 'data-testid': 'optimise-status', text: 'Idle.' }),
    badge: h('span', { class: 'badge-slot', 'data-testid': 'best-verdict' }),
    caption: h('p', { class: 'gallery-caption', 'data-testid': 'gallery-caption' }),
    gallery: h('div', { class: 'gallery', role: 'list', 'aria-label': 'Best random gaits' }),
    chartBox: h('div', { class: 'chart-box' }),
    svg: h('button', { type: 'button', text: 'Chart SVG' }),
    png: h('button', { type: 'button', text: 'Chart PNG' }),
    clear: h('button', { type: 'button', text: 'Clear chart' }),
    runRow: h('div', { class: 'row' }),
  };
  el.runRow.append(el.start, el.pause, el.stop, el.apply);
  const details = h('details', {}, h('summary', { text: 'Search space, trial, optimiser settings and workers' }),
    h('div', { class: 'grid' }, ...fields.filter((x) => !x.main).map((x) => x.wrap)));
  root.append(
    h('h2', { text: 'Optimise' }),
    h('div', { class: 'grid' }, ...fields.filter((x) => x.main).map((x) => x.wrap)),
    details,
    el.runRow,
    h('div', { class: 'progress' }, el.bar, h('div', { class: 'status-line' }, el.status, el.badge)),
    h('div', { class: 'optimise-results' },
      h('div', { class: 'optimise-chart' }, el.chartBox, h('div', { class: 'row' }, el.svg, el.png, el.clear)),
      h('div', { class: 'optimise-gallery' }, el.caption, el.gallery,
        h('p', { class: 'hint', text: 'Click a random gait to load it into the editor; “Improve from: the editor’s gait” refines it.' }))));
  return el;
}

export type OptimiseDom = ReturnType<typeof buildOptimiseDom>;
