// The optimise panel: phase 1 (N random gaits in Web Workers, the best K in a gallery), then
// phase 2 (modify-and-test with any strategy of synth.ts, or CMA-ES, (1+λ), annealing) from the
// best mode or from the editor's gait; start / pause / stop, progress with trials/s and ETA over
// the time not paused, and the live score chart. A search belongs to the creature it started on:
// when the editor's creature changes the search stops, and its results (best, gallery) can be
// applied only while the editor holds that creature again. Stop keeps the best point found so far.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { trustSummary, type TrustReport } from '../../analysis/trust.ts';
import { memberCount, type EvalResult } from '../../search/evaluation.ts';
import { abortError, type Evaluator } from '../../search/evaluator.ts';
import { generateAndTest } from '../../search/generate-and-test.ts';
import { DEFAULT_FINALISTS, finalists, recheckFinalists, trustOptionsFor, type Seen } from '../../search/robustness.ts';
import { fromGaitFile, makeSpace, toGaitFile, type Space } from '../../search/space.ts';
import { defaultSettings, runStrategy, type SynthSettings } from '../../search/synth.ts';
import { createWebPool } from '../../search/web-pool.ts';
import { compile } from '../../sim/index.ts';
import { download } from '../app/dom.ts';
import type { AppContext } from '../app/context.ts';
import { scoreBadge, type ScoreVerdict } from '../score/score-badge.ts';
import { CARD_TRUST, CHECKING, unchecked, verdictBadge } from '../score/verdicts.ts';
import { Gallery } from './gallery.ts';
import { buildOptimiseDom, type OptimiseDom } from './optimise-dom.ts';
import { makeFields, requireRobust, setFields, STRATEGY_LABELS, synthSettings, workerCount } from './optimise-form.ts';
import { PauseGate } from './pause-gate.ts';
import { provenance, withNominal } from './provenance.ts';
import { RunStatus } from './run-status.ts';
import { ScoreChart } from './score-chart.ts';
import { searchEvaluator } from './search-evaluator.ts';

/** The panel's settings as plain values (for share links), and a way to set them back. */
export interface OptimiseSettings {
  get(): Record<string, string>;
  set(values: Record<string, unknown>): void;
  onChange(fn: () => void): void;
}

/** Identifies a creature document: results fit only the very creature they were scored on. */
const creatureKey = (c: CreatureFile) => JSON.stringify(c);

interface Scored { x: Float64Array; score: number }
/** A search's results, tied to its creature. */
interface Results {
  key: string;
  name: string;
  creature: CreatureFile;
  space: Space;
  settings: SynthSettings;
  top: Scored | null; // the best point evaluated so far, any phase, any run
  final: GaitFile | null; // the finished search's best, as synthesise() would pick it
  trials: number;
  verdict: ScoreVerdict | null; // filled in when results are checked (the trust verdict)
  trust: TrustReport | null; // the best's verdict, recorded in its provenance
}

/** The search running now: aborted with a reason (`why`) when its creature goes away. */
interface Search { key: string; name: string; abort: AbortController; why: string | null }

/** What the steps of one run share. */
interface Run {
  s: SynthSettings;
  sp: Space;
  creature: CreatureFile;
  res: Results;
  ev: Evaluator;
  signal: AbortSignal;
  status: RunStatus;
  unit: string;
  seen: Seen[]; // every point scored in full, for the finalists of "require robust"
  bests: Scored[]; // each phase-2 run's best
}

export function initOptimisePanel(root: HTMLElement, ctx: AppContext): OptimiseSettings {
  return new OptimisePanel(root, ctx).settings();
}

class OptimisePanel {
  private readonly f = makeFields(navigator.hardwareConcurrency || 2);
  private readonly el: OptimiseDom;
  private readonly chart: ScoreChart;
  private readonly gallery: Gallery;
  private results: Results | null = null;
  private search: Search | null = null;
  private gate: PauseGate | null = null; // the running search's
  private status: RunStatus | null = null; // the running search's
  private verdictAbort: AbortController | null = null; // the best's verdict: stale at the next run
  private cardsAbort: AbortController | null = null; // the cards' verdicts: stale when new cards are shown

  constructor(private readonly root: HTMLElement, private readonly ctx: AppContext) {
    this.el = buildOptimiseDom(root, Object.values(this.f));
    this.chart = new ScoreChart(this.el.chartBox);
    this.gallery = new Gallery(this.el.gallery, this.el.caption, (gait, i) => {
      if (this.fits()) ctx.store.edit(`random gait #${i + 1}`, (d) => (d.gait = structuredClone(gait)));
    });
    this.syncDefaults();
    this.followCreature();
    this.bindButtons();
  }

  private fits(): boolean {
    return this.results !== null && this.results.key === creatureKey(this.ctx.store.doc.creature);
  }

  /** Apply and the gallery only for the creature the results belong to. */
  private refresh(): void {
    const ok = this.fits(), r = this.results;
    this.el.apply.disabled = !(ok && (r?.final || r?.top));
    this.el.apply.title = r && !ok ? `The results are ${r.name}'s; load ${r.name} again to apply them` : '';
    this.gallery.setApplicable(ok, this.ctx.store.doc.creature.name);
  }

  /** The space defaults follow the creature (synth.ts: 3 × 120 ms for Luxo, 4 × 80 ms otherwise). */
  private syncDefaults(): void {
    const d = defaultSettings(this.ctx.store.doc.creature);
    this.f.states.input.value = String(d.space.nState);
    this.f.duration.input.value = String(d.space.duration * 1000);
  }

  /** A search stops when its creature is edited or replaced. */
  private followCreature(): void {
    let creatureName = this.ctx.store.doc.creature.name;
    this.ctx.store.subscribe((doc) => {
      const search = this.search;
      if (search && creatureKey(doc.creature) !== search.key) {
        search.why = doc.creature.name === search.name ? `${search.name} was edited` : `the creature changed to ${doc.creature.name}`;
        this.stopSearch();
      }
      if (doc.creature.name !== creatureName) { creatureName = doc.creature.name; this.syncDefaults(); }
      this.refresh();
    });
  }

  private setRunning(on: boolean): void {
    const { start, pause, stop } = this.el;
    start.disabled = on;
    pause.disabled = !on;
    stop.disabled = !on;
    pause.textContent = 'Pause';
    this.root.setAttribute('aria-busy', String(on));
  }

  private stopSearch(): void {
    this.search?.abort.abort();
    this.gate?.resume(); // a paused search must wake up to see the abort
  }

  private bestGait(r: Results): GaitFile | null {
    if (r.final) return r.final;
    if (!r.top) return null;
    // Running or stopped early: the best so far (its nominal score is one trial on this thread).
    return withNominal(r.creature, toGaitFile(r.space, r.name, r.top.x, { provenance: provenance(r.settings, r.top.score, { stoppedAfterTrials: r.trials }) }), r.settings);
  }

  /** The form's settings, or null with the message beside the form's run buttons. */
  private readSettings(creature: CreatureFile, gait: GaitFile): { s: SynthSettings; workers: number } | null {
    try {
      const s = synthSettings(this.f, creature, gait);
      const workers = workerCount(this.f);
      this.ctx.errors.clear('optimise settings');
      return { s, workers };
    } catch (e) {
      const field = this.fieldNamed((e as Error).message);
      field?.closest('details')?.setAttribute('open', ''); // a folded field is shown with its message
      this.ctx.errors.show('optimise settings', (e as Error).message, field ?? this.el.runRow);
      return null;
    }
  }

  /** The form field a message starts with ("Trials / run: …"), if any. */
  private fieldNamed(message: string): Element | undefined {
    return Object.values(this.f).find((x) => message.startsWith(`${x.label}:`))?.wrap;
  }

  private async run(): Promise<void> {
    const doc = this.ctx.store.doc;
    const creature = doc.creature;
    const fromEditor = this.f.from.input.value === 'editor';
    const read = this.readSettings(creature, doc.gait);
    if (!read) return;
    const { s } = read;
    const unit = s.trial.metric === 'distance' ? ' m' : '';
    // A periodic search scores distance × repeat weight (synthesis.md, The periodic objective).
    const score = s.trial.metric === 'distance' ? 'distance' : 'distance / effort';
    const label = s.trial.periodic ? `weighted ${score}, ${s.trial.duration}-s trial` : `${score} in a ${s.trial.duration}-s trial`;
    this.chart.setYLabel(s.trial.metric === 'distance' ? `${label} (m)` : label,
      s.trial.periodic ? `${score} × repeat weight (1 for a gait that repeats its last cycles, less the further it is from repeating)` : '');
    this.chart.setFinal(null);
    this.chart.setEmptyText(fromEditor ? 'Scoring the editor’s gait; improving trials next'
      : 'Random gaits first (the gallery); improving trials next');
    const sp = makeSpace(compile(creature), s.space);
    const key = creatureKey(creature);
    const me: Search = { key, name: creature.name, abort: new AbortController(), why: null };
    this.search = me;
    const res: Results = { key, name: creature.name, creature, space: sp, settings: s, top: null, final: null, trials: 0, verdict: null, trust: null };
    this.results = res;
    this.el.badge.replaceChildren(scoreBadge(null));
    this.verdictAbort?.abort(); // the previous run's verdicts are stale now
    const checks = (this.verdictAbort = new AbortController());
    const robustOnly = requireRobust(this.f);
    const pool = createWebPool({ creature, space: s.space, trial: s.trial }, read.workers);
    const seen: Seen[] = [];
    const gate = (this.gate = new PauseGate());
    const scored = (x: Float64Array, r: EvalResult) => {
      if (robustOnly && Number.isFinite(r.score)) seen.push({ x: Float64Array.from(x), score: r.score });
      if (r.score > (res.top?.score ?? -Infinity)) res.top = { x: Float64Array.from(x), score: r.score };
    };
    const members = memberCount(s.trial);
    const status = (this.status = new RunStatus(this.el, (fromEditor ? 1 : s.random) + s.restarts * s.trials, fromEditor ? 'modify-and-test' : 'random gaits',
      unit, members > 1 ? ` (${s.trial.periodic ? 'periodic ' : ''}mean of ${members})` : '', gate, () => res.top?.score ?? null));
    const run: Run = { s, sp, creature, res, ev: searchEvaluator(pool, s.trial, gate, scored), signal: me.abort.signal, status, unit, seen, bests: [] };
    this.setRunning(true);
    this.refresh();
    status.show(); // at once: nothing of the previous run stays on screen
    try {
      const starts = fromEditor ? await this.scoreEditorGait(run, doc.gait) : await this.randomPhase(run);
      await this.improve(run, starts);
      if (robustOnly) await this.pickRobust(run);
      this.showVerdict(res, checks.signal, res.trust);
    } catch (e) {
      // Ended before modify-and-test drew a trial: an empty chart says so rather than "Start …".
      if (status.charted === 0) this.chart.setEmptyText(`${(e as Error).name === 'AbortError' ? 'Stopped' : 'Failed'} ${status.phase === 'random gaits' ? 'during the random gaits' : 'before the first trial'}: no improving trials to draw`);
      this.chart.flush();
      if ((e as Error).name === 'AbortError') {
        status.stopped(me.why, me.name);
        if (!me.why && res.top) this.showVerdict(res, checks.signal, null);
      } else { status.set('Failed.'); this.ctx.errors.show('optimise', (e as Error).message, this.el.runRow); }
    } finally {
      if (this.search === me) this.search = null;
      gate.resume();
      this.gate = null;
      this.status = null;
      await pool.close();
      this.setRunning(false);
      this.refresh();
    }
  }

  /** "Improve from: the editor's gait": its point, scored once, is the only start. */
  private async scoreEditorGait(run: Run, gait: GaitFile): Promise<Scored[]> {
    const x = fromGaitFile(run.sp, gait);
    const [r] = await run.ev.evaluate([x], { signal: run.signal });
    run.status.done = 1;
    return [{ x, score: r.score }];
  }

  /** Phase 1: N random gaits; the best K distinct ones in the gallery, each checked for trust. */
  private async randomPhase(run: Run): Promise<Scored[]> {
    const { s, sp, creature, status, signal } = run;
    const p1 = await generateAndTest(run.ev, sp, s.random, Math.max(s.keep, s.restarts), s.seed,
      { signal, onProgress: (d) => { status.done = d; status.show(); } });
    if (signal.aborted) throw abortError();
    if (p1.modes.length === 0) throw new Error(`all ${s.random} random gaits failed (${p1.fellTrials} fell); nothing to improve — try more random gaits or the fall guard off`);
    const cards = p1.modes.slice(0, s.keep).map((m) => ({ gait: toGaitFile(sp, creature.name, m.x), score: m.score, verdict: CHECKING }));
    this.gallery.show(creature, cards, run.unit);
    this.cardsAbort?.abort(); // the cards shown before are gone
    this.cardsAbort = new AbortController();
    this.checkCards(creature, cards.map((c) => c.gait), { ...trustOptionsFor(s.trial), ...CARD_TRUST }, this.cardsAbort.signal);
    return p1.modes;
  }

  /** Phase 2: the runs of modify-and-test, each from a start, drawn on the chart as they go. */
  private async improve(run: Run, starts: Scored[]): Promise<void> {
    const { s, sp, creature, res, status, signal } = run;
    status.phase = 'modify-and-test';
    res.trials = status.done;
    this.refresh();
    const runs = await Promise.all(Array.from({ length: s.restarts }, (_, r) => {
      const from = starts[Math.min(r, starts.length - 1)];
      const series = this.chart.addRun(`${STRATEGY_LABELS[s.strategy]}, seed ${s.seed}${s.restarts > 1 ? `, run ${r + 1}` : ''}`);
      return runStrategy(run.ev, sp, from, s, r, (_t, rec) => {
        if (signal.aborted) return;
        status.done++;
        res.trials = status.done;
        status.charted++;
        if (rec.failed) status.failed++;
        this.chart.push(series, rec.score, rec.best);
        status.show();
      }, signal);
    }));
    let top = runs[0];
    for (const r of runs) if (r.best.score > top.best.score) top = r;
    res.top = { x: top.best.x, score: top.best.score };
    res.final = withNominal(creature, toGaitFile(sp, creature.name, top.best.x, { provenance: provenance(s, top.best.score) }), s);
    run.bests = runs.map((r) => r.best);
    this.chart.flush();
    status.finish();
  }

  /** The CLI's --require robust: the best distinct finalists, checked in order until one is robust
   *  (part of the search: Stop or a creature change aborts it). */
  private async pickRobust(run: Run): Promise<void> {
    const { s, sp, creature, res, status, signal } = run;
    const doneText = status.doneText();
    const finals = finalists(sp, run.bests, run.seen, DEFAULT_FINALISTS);
    status.set(`${doneText} · checking up to ${finals.length} finalists for a robust one…`);
    this.el.badge.replaceChildren(scoreBadge(CHECKING));
    const check = await recheckFinalists(creature, finals.map((p) => toGaitFile(sp, creature.name, p.x)), finals.map((p) => p.score), trustOptionsFor(s.trial), true,
      { assess: (c, g, o) => this.ctx.verdicts.check(c, g, o, signal), onProgress: (d, n) => status.set(`${doneText} · checked ${d} of ${n} finalists…`) });
    const chosen = finals[check.chosen];
    res.top = { x: chosen.x, score: chosen.score };
    res.trust = check.report;
    res.final = withNominal(creature, toGaitFile(sp, creature.name, chosen.x, { provenance: provenance(s, chosen.score, { requireRobust: true, finalists: check.assessed, trust: trustSummary(check.report) }) }), s);
    status.finish(doneText, check.robustFound
      ? ` · robust finalist ${check.chosen + 1} of ${check.assessed.length}`
      : ` · no robust gait among the ${check.assessed.length} finalists; the best is ${check.report.verdict}`);
  }

  /** The best's verdict beside the status and on the chart's final point (a known report is shown at once). */
  private showVerdict(r: Results, signal: AbortSignal, known: TrustReport | null): void {
    const g = this.bestGait(r);
    if (!g || !r.top) return;
    const score = r.top.score;
    const put = (v: ScoreVerdict) => {
      if (this.results !== r) return;
      r.verdict = v;
      this.el.badge.replaceChildren(scoreBadge(v));
      this.chart.setFinal({ score, verdict: v.verdict });
    };
    put(CHECKING);
    const done = (t: TrustReport) => {
      if (this.results !== r) return;
      r.trust = t;
      if (r.final?.provenance) r.final = { ...r.final, provenance: { ...r.final.provenance, trust: trustSummary(t) } };
      put(verdictBadge(t, 'of the best gait, with the search’s trial settings'));
    };
    if (known) { done(known); return; }
    this.ctx.verdicts.check(r.creature, g, trustOptionsFor(r.settings.trial), signal)
      .then(done, (e: Error) => { if (e.name !== 'AbortError') put(unchecked(`No verdict: ${e.message}`)); });
  }

  /** Each gallery card's verdict, scaled down (several cards); stale when a new run starts. */
  private checkCards(creature: CreatureFile, gaits: GaitFile[], options: Parameters<AppContext['verdicts']['check']>[2], signal: AbortSignal): void {
    const note = `scaled down for gallery cards: ${CARD_TRUST.members} starts, ${CARD_TRUST.cycles} cycles`;
    // In reverse: the queue runs the newest request first, so card 1 is checked first.
    for (let i = gaits.length - 1; i >= 0; i--) {
      this.ctx.verdicts.check(creature, gaits[i], options, signal).then((t) => this.gallery.setVerdict(i, verdictBadge(t, note)),
        (e: Error) => { if (e.name !== 'AbortError') this.gallery.setVerdict(i, unchecked(`No verdict: ${e.message}`)); });
    }
  }

  private bindButtons(): void {
    const { start, stop, pause, apply, svg, png, clear } = this.el;
    start.addEventListener('click', () => { this.ctx.errors.clear('optimise'); void this.run(); });
    stop.addEventListener('click', () => this.stopSearch());
    pause.addEventListener('click', () => {
      const gate = this.gate;
      if (!gate) return;
      if (gate.paused) gate.resume();
      else gate.pause();
      pause.textContent = gate.paused ? 'Resume' : 'Pause';
      this.status?.show();
    });
    apply.addEventListener('click', () => {
      const r = this.results;
      const g = r && this.fits() ? this.bestGait(r) : null;
      const score = r?.top?.score;
      if (g && score !== undefined) this.ctx.store.edit(`optimised gait (score ${score.toFixed(3)})`, (d) => (d.gait = structuredClone(g)));
    });
    svg.addEventListener('click', () => download('windup-scores.svg', this.chart.toSvgText(), 'image/svg+xml'));
    png.addEventListener('click', async () => download('windup-scores.png', await this.chart.toPng()));
    clear.addEventListener('click', () => this.chart.clear());
  }

  settings(): OptimiseSettings {
    const inputs = Object.values(this.f).map((x) => x.input);
    return {
      get: () => Object.fromEntries(inputs.map((i) => [i.id.replace(/^opt-/, ''), i.value])),
      set: (values) => {
        const bad = setFields(this.f, values);
        if (bad.length) this.ctx.errors.show('optimise settings', `settings from the link or session held to the form's limits (others kept): ${bad.join('; ')}`);
      },
      onChange: (fn) => this.root.addEventListener('change', fn),
    };
  }
}
