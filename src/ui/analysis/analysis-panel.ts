// The analysis panel (paper §4–5): joint plots and energy accounting of the current gait (in this
// thread: a 2-s trial is ~20 ms), parameter sweeps and bifurcation diagrams (in Web Workers via
// the analysis pools, with progress and cancel), phase diagrams and periodicity (in a small
// dedicated worker). Every chart exports as SVG. The last results are exposed on
// `window.windupAnalysis` for the browser tests. Each view is its own module; this one makes the
// sub-tabs and keeps the views in step with the document.
import { h } from '../app/dom.ts';
import type { AppContext } from '../app/context.ts';
import { bindTabs } from '../app/tabs.ts';
import { files, num, type AnalysisHook } from './analysis-fields.ts';
import { BifurcationView } from './bifurcation-view.ts';
import { JointsView } from './joints-view.ts';
import { PhaseView } from './phase-view.ts';
import { SweepView } from './sweep-view.ts';

export type { AnalysisHook, BifurcationRun, SweepRun } from './analysis-fields.ts';

const VIEWS = [['joints', 'Joints & energy'], ['sweep', 'Sweep'], ['bifurcation', 'Bifurcation'], ['phase', 'Phase & period']] as const;
type ViewId = (typeof VIEWS)[number][0];
const STALE = ' · (the gait has changed since)';

export function initAnalysisPanel(root: HTMLElement, ctx: AppContext): void {
  const hook: AnalysisHook = { joints: null, sweep: null, bifurcation: null, phase: null, period: null };
  window.windupAnalysis = hook;
  const cores = navigator.hardwareConcurrency || 2;
  const tabList = h('div', { class: 'subtabs', role: 'tablist', 'aria-label': 'Analysis views' },
    ...VIEWS.map(([id, text]) => h('button', { role: 'tab', type: 'button', id: `an-tab-${id}`, 'aria-controls': `an-${id}`, text })));
  const sections = Object.fromEntries(VIEWS.map(([id]) => [id, h('div', { id: `an-${id}`, role: 'tabpanel', 'aria-labelledby': `an-tab-${id}`, class: 'an-view' })])) as Record<ViewId, HTMLDivElement>;
  root.append(h('h2', { text: 'Analysis' }), tabList, ...Object.values(sections));
  bindTabs(tabList);
  const view = (id: ViewId) => ({ ctx, hook, section: sections[id], visible: () => !root.hidden && !sections[id].hidden });

  const joints = new JointsView(view('joints'));
  const sweep = new SweepView(view('sweep'), num('Workers', 'sweep-workers', Math.max(1, cores - 1), 1, 32, 1));
  const bifurcation = new BifurcationView(view('bifurcation'), cores);
  const phase = new PhaseView(view('phase'));

  // Follow the document: the menus when the creature's shape changes, the views on every change.
  let shape = '';
  const sync = () => {
    const f = files(ctx);
    const k = `${f.creature.name}|${f.creature.joints.map((j) => j.name)}|${f.creature.links.map((l) => l.name)}|${f.gait.durations.length}`;
    if (k === shape) return;
    const newCreature = shape.split('|')[0] !== f.creature.name;
    shape = k;
    joints.sync(f);
    sweep.sync(f, newCreature);
    bifurcation.sync(f, newCreature);
    phase.sync(f);
  };
  sync();
  ctx.store.subscribe(() => {
    for (const [run, out] of [[hook.sweep, sweep.status], [hook.bifurcation, bifurcation.status]] as const) {
      if (run?.done && !out.value.endsWith(STALE)) out.value += STALE;
    }
    sync();
    joints.schedule();
    phase.schedule();
  });
  // Compute a view when it is shown (the panel or its sub-tab opened).
  const onShow = () => { joints.schedule(); phase.schedule(); };
  tabList.addEventListener('click', onShow);
  document.querySelector('.tabs')!.addEventListener('click', onShow);
  new MutationObserver(onShow).observe(root, { attributes: true, attributeFilter: ['hidden'] });
  onShow(); // the autosave may have reopened this panel before it was built
}
