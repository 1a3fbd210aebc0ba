// The optimise panel: phase 1 (N random gaits in Web Workers, the best K in a gallery), then
// phase 2 (modify-and-test with any strategy of synth.ts, or CMA-ES, (1+λ), annealing) from the
// best mode or from the editor's gait; start / pause / stop, progress with trials/s and ETA over
// the time not paused, and the live score chart. A search belongs to the creature it started on:
// when the editor's creature changes the search stops, and its results (best, gallery) can be
// applied only while the editor holds that creature again. Stop keeps the best point found so far.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { trustSummary, type TrustReport } from '../../analysis/trust.ts';
import { combineMembers, memberCount, type EvalJob, type EvalResult } from '../../search/evaluation.ts';
import { abortError, type Evaluator } from '../../search/evaluator.ts';
import { generateAndTest } from '../../search/generate-and-test.ts';
import { DEFAULT_FINALISTS, finalists, recheckFinalists, trustOptionsFor, type Seen } from '../../search/robustness.ts';
import { fromGaitFile, makeSpace, toGaitFile, type Space } from '../../search/space.ts';
import { defaultSettings, runStrategy, type SynthSettings } from '../../search/synth.ts';
import { createWebPool } from '../../search/web-pool.ts';
import { compile } from '../../sim/index.ts';
import { APP_VERSION } from '../../version.ts';
import { download, h } from '../app/dom.ts';
import { Gallery } from './gallery.ts';
import { makeFields, requireRobust, setFields, STRATEGY_LABELS, synthSettings, workerCount } from './optimise-form.ts';
import type { AppContext } from '../app/context.ts';
import { scoreBadge, type ScoreVerdict } from '../score/score-badge.ts';
import { ScoreChart } from './score-chart.ts';
import { nominalScore } from '../score/trial-score.ts';
import { CARD_TRUST, CHECKING, unchecked, verdictBadge } from '../score/verdicts.ts';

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

export function initOptimisePanel(root: HTMLElement, ctx: AppContext): OptimiseSettings {
  const f = makeFields(navigator.hardwareConcurrency || 2);
  const start = h('button', { type: 'button', class: 'primary', 'data-testid': 'optimise-start', text: 'Start' });
  const pause = h('button', { type: 'button', 'data-testid': 'optimise-pause', text: 'Pause', disabled: true });
  const stop = h('button', { type: 'button', 'data-testid': 'optimise-stop', text: 'Stop', disabled: true });
  const apply = h('button', { type: 'button', 'data-testid': 'optimise-apply', text: 'Apply best to editor', disabled: true });
  const bar = h('progress', { max: 1, value: 0, 'aria-label': 'Optimisation progress' });
  const status = h('output', { class: 'status', 'data-testid': 'optimise-status', text: 'Idle.' });
  const badge = h('span', { class: 'badge-slot', 'data-testid': 'best-verdict' });
  const caption = h('p', { class: 'gallery-caption', 'data-testid': 'gallery-caption' });
  const galleryEl = h('div', { class: 'gallery', role: 'list', 'aria-label': 'Best random gaits' });
  const chartBox = h('div', { class: 'chart-box' });
  const svgButton = h('button', { type: 'button', text: 'Chart SVG' });
  const pngButton = h('button', { type: 'button', text: 'Chart PNG' });
  const clearButton = h('button', { type: 'button', text: 'Clear chart' });
  const fields = Object.values(f);
  const details = h('details', {}, h('summary', { text: 'Search space, trial, optimiser settings and workers' }),
    h('div', { class: 'grid' }, ...fields.filter((x) => !x.main).map((x) => x.wrap)));
  root.append(
    h('h2', { text: 'Optimise' }),
    h('div', { class: 'grid' }, ...fields.filter((x) => x.main).map((x) => x.wrap)),
    details,
    h('div', { class: 'row' }, start, pause, stop, apply),
    h('div', { class: 'progress' }, bar, h('div', { class: 'status-line' }, status, badge)),
    caption, galleryEl, h('p', { class: 'hint', text: 'Click a random gait to load it into the editor; “Improve from: the editor’s gait” refines it.' }),
    chartBox, h('div', { class: 'row' }, svgButton, pngButton, clearButton));

  const chart = new ScoreChart(chartBox);
  let results: Results | null = null;
  const fits = () => results !== null && results.key === creatureKey(ctx.store.doc.creature);
  const gallery = new Gallery(galleryEl, caption, (gait, i) => {
    if (fits()) ctx.store.edit(`random gait #${i + 1}`, (d) => (d.gait = structuredClone(gait)));
  });
  let search: { key: string; name: string; abort: AbortController; why: string | null } | null = null;
  let paused: { promise: Promise<void>; resume: () => void; since: number } | null = null;

  /** Apply and the gallery only for the creature the results belong to. */
  const refresh = () => {
    const ok = fits();
    apply.disabled = !(ok && (results?.final || results?.top));
    apply.title = results && !ok ? `The results are ${results.name}'s; load ${results.name} again to apply them` : '';
    gallery.setApplicable(ok, ctx.store.doc.creature.name);
  };

  // The space defaults follow the creature (synth.ts: 3 × 120 ms for Luxo, 4 × 80 ms otherwise).
  const syncDefaults = () => {
    const d = defaultSettings(ctx.store.doc.creature);
    f.states.input.value = String(d.space.nState);
    f.duration.input.value = String(d.space.duration * 1000);
  };
  syncDefaults();
  let creatureName = ctx.store.doc.creature.name;
  ctx.store.subscribe((doc) => {
    if (search && creatureKey(doc.creature) !== search.key) {
      search.why = doc.creature.name === search.name ? `${search.name} was edited` : `the creature changed to ${doc.creature.name}`;
      stopSearch();
    }
    if (doc.creature.name !== creatureName) { creatureName = doc.creature.name; syncDefaults(); }
    refresh();
  });

  const setRunning = (on: boolean) => {
    start.disabled = on;
    pause.disabled = !on;
    stop.disabled = !on;
    pause.textContent = 'Pause';
    root.setAttribute('aria-busy', String(on));
  };

  function stopSearch(): void {
    search?.abort.abort();
    paused?.resume(); // a paused search must wake up to see the abort
    paused = null;
  }

  const bestGait = (r: Results): GaitFile | null => {
    if (r.final) return r.final;
    if (!r.top) return null;
    // Running or stopped early: the best so far (its nominal score is one trial on this thread).
    return withNominal(r.creature, toGaitFile(r.space, r.name, r.top.x, { provenance: provenance(r.settings, r.top.score, { stoppedAfterTrials: r.trials }) }), r.settings);
  };

  async function run(): Promise<void> {
    const doc = ctx.store.doc;
    const creature = doc.creature;
    const fromEditor = f.from.input.value === 'editor';
    let s: SynthSettings, workers: number;
    try {
      s = synthSettings(f, creature, doc.gait);
      workers = workerCount(f);
    } catch (e) {
      ctx.errors.show('optimise settings', (e as Error).message);
      return;
    }
    ctx.errors.clear('optimise settings');
    chart.setYLabel(s.trial.metric === 'distance' ? `distance in a ${s.trial.duration}-s trial (m)` : `distance / effort in a ${s.trial.duration}-s trial`);
    const unit = s.trial.metric === 'distance' ? ' m' : '';
    const job: EvalJob = { creature, space: s.space, trial: s.trial };
    const sp = makeSpace(compile(creature), s.space);
    const key = creatureKey(creature);
    const abort = new AbortController();
    const signal = abort.signal;
    const me = { key, name: creature.name, abort, why: null as string | null };
    search = me;
    const res: Results = { key, name: creature.name, creature, space: sp, settings: s, top: null, final: null, trials: 0, verdict: null, trust: null };
    results = res;
    badge.replaceChildren(scoreBadge(null));
    chart.setFinal(null);
    verdictAbort?.abort(); // the previous run's verdicts are stale now
    const checks = new AbortController();
    verdictAbort = checks;
    const robustOnly = requireRobust(f);
    const trustOptions = trustOptionsFor(s.trial);
    const pool = createWebPool(job, workers);
    // Every point scored passes here: the best one is kept whichever phase, run or strategy found
    // it, so that Stop can offer it (the strategies report only scores while they run). A large
    // batch (phase 1) goes in chunks, so that Pause holds it too; points are independent, so the
    // results are the same.
    // Under the ensemble objective raced candidates are scored as (point, member) tasks: a member's
    // score is not the point's objective, so members are gathered per point and a point counts
    // once all of them are in (combined in member order, as every evaluator does: the same number).
    const members = memberCount(s.trial);
    const chunk = Math.max(1, Math.ceil((pool.workers * 4) / members)); // points: about 4 trials per worker

    const partial = new Map<string, EvalResult[]>();
    const seen: Seen[] = []; // every point scored in full, for the finalists of "require robust"
    const scored = (x: Float64Array, r: EvalResult) => {
      if (robustOnly && Number.isFinite(r.score)) seen.push({ x: Float64Array.from(x), score: r.score });
      if (r.score > (res.top?.score ?? -Infinity)) res.top = { x: Float64Array.from(x), score: r.score };
    };
    const ev: Evaluator = {
      workers: pool.workers,
      async evaluate(xs, o = {}) {
        const out: EvalResult[] = [];
        for (let i = 0; i < xs.length; i += chunk) {
          while (paused) await paused.promise;
          if (o.signal?.aborted) throw abortError();
          const part = xs.slice(i, i + chunk);
          const rs = await pool.evaluate(part, { ...o, onProgress: o.onProgress && ((d) => o.onProgress!(i + d, xs.length)) });
          rs.forEach((r, k) => {
            const t = part[k];
            if (t instanceof Float64Array) { scored(t, r); return; }
            const id = t.x.join(',');
            let got = partial.get(id);
            if (!got) {
              partial.set(id, (got = []));
              if (partial.size > 4096) partial.delete(partial.keys().next().value!); // raced-out points never complete
            }
            got[t.member] = r;
            if (got.filter((m) => m !== undefined).length === members) { partial.delete(id); scored(t.x, combineMembers(got, members)); }
          });
          out.push(...rs);
        }
        return out;
      },
      close: () => pool.close(),
    };
    const total = (fromEditor ? 1 : s.random) + s.restarts * s.trials;
    let done = 0, failed = 0, charted = 0;
    let phase = fromEditor ? 'modify-and-test' : 'random gaits';
    const t0 = performance.now();
    let pausedMs = 0; // time spent paused: not part of the rate or the ETA
    const activeSecs = () => (performance.now() - t0 - pausedMs - (paused ? performance.now() - paused.since : 0)) / 1000;
    const failures = () => (failed ? ` · ${failed} of ${charted} trials failed (× on the chart)` : '');
    const objective = members > 1 ? ` (mean of ${members})` : '';
    const best = () => (res.top ? ` · best ${res.top.score.toFixed(3)}${unit}${objective}` : '');
    const progress = (phase: string) => {
      bar.value = total ? done / total : 1;
      const secs = activeSecs();
      const rate = secs > 0.05 ? done / secs : 0;
      const eta = rate > 0 ? (total - done) / rate : Infinity;
      status.dataset.activeS = secs.toFixed(3);
      status.dataset.wallS = ((performance.now() - t0) / 1000).toFixed(3);
      status.value = `${phase}${paused ? ' (paused)' : ''}: ${done} / ${total} trials · ${rate > 0 ? rate.toFixed(0) : '—'} trials/s · ETA ${Number.isFinite(eta) ? `${eta.toFixed(0)} s` : '—'}`
        + best() + failures();
    };
    onPause = (on) => {
      if (on) paused = { ...makeGate(), since: performance.now() };
      else if (paused) { pausedMs += performance.now() - paused.since; paused.resume(); paused = null; }
      progress(phase);
    };
    setRunning(true);
    refresh();
    progress(phase); // at once: nothing of the previous run stays on screen
    try {
      let starts: Scored[];
      if (fromEditor) {
        const x = fromGaitFile(sp, doc.gait);
        const [r] = await ev.evaluate([x], { signal });
        starts = [{ x, score: r.score }];
        done = 1;
      } else {
        const p1 = await generateAndTest(ev, sp, s.random, Math.max(s.keep, s.restarts), s.seed,
          { signal, onProgress: (d) => { done = d; progress(phase); } });
        if (signal.aborted) throw abortError();
        if (p1.modes.length === 0) throw new Error(`all ${s.random} random gaits failed (${p1.fellTrials} fell); nothing to improve — try more random gaits or the fall guard off`);
        const cards = p1.modes.slice(0, s.keep).map((m) => ({ gait: toGaitFile(sp, creature.name, m.x), score: m.score, verdict: CHECKING }));
        gallery.show(creature, cards, unit);
        cardsAbort?.abort(); // the cards shown before are gone
        cardsAbort = new AbortController();
        checkCards(creature, cards.map((c) => c.gait), { ...trustOptions, ...CARD_TRUST }, cardsAbort.signal);
        starts = p1.modes;
      }
      phase = 'modify-and-test';
      res.trials = done;
      refresh();
      const runs = await Promise.all(Array.from({ length: s.restarts }, (_, r) => {
        const from = starts[Math.min(r, starts.length - 1)];
        const series = chart.addRun(`${STRATEGY_LABELS[s.strategy]}, seed ${s.seed}${s.restarts > 1 ? `, run ${r + 1}` : ''}`);
        return runStrategy(ev, sp, from, s, r, (_t, rec) => {
          if (signal.aborted) return;
          done++;
          res.trials = done;
          charted++;
          if (rec.failed) failed++;
          chart.push(series, rec.score, rec.best);
          progress(phase);
        }, signal);
      }));
      let top = runs[0];
      for (const r of runs) if (r.best.score > top.best.score) top = r;
      res.top = { x: top.best.x, score: top.best.score };
      res.final = withNominal(creature, toGaitFile(sp, creature.name, top.best.x, { provenance: provenance(s, top.best.score) }), s);
      chart.flush();
      const doneText = `done: ${done} / ${total} trials in ${activeSecs().toFixed(1)} s`;
      status.value = doneText + best() + failures();
      if (robustOnly) {
        // The CLI's --require robust: the best distinct finalists, checked in order until one is robust
        // (part of the search: Stop or a creature change aborts it).
        const finals = finalists(sp, runs.map((r) => r.best), seen, DEFAULT_FINALISTS);
        status.value = `${doneText} · checking up to ${finals.length} finalists for a robust one…`;
        badge.replaceChildren(scoreBadge(CHECKING));
        const check = await recheckFinalists(creature, finals.map((p) => toGaitFile(sp, creature.name, p.x)), finals.map((p) => p.score), trustOptions, true,
          { assess: (c, g, o) => ctx.verdicts.check(c, g, o, signal), onProgress: (d, n) => { status.value = `${doneText} · checked ${d} of ${n} finalists…`; } });
        const chosen = finals[check.chosen];
        res.top = { x: chosen.x, score: chosen.score };
        res.trust = check.report;
        res.final = withNominal(creature, toGaitFile(sp, creature.name, chosen.x, { provenance: provenance(s, chosen.score, { requireRobust: true, finalists: check.assessed, trust: trustSummary(check.report) }) }), s);
        status.value = doneText + best() + failures() + (check.robustFound
          ? ` · robust finalist ${check.chosen + 1} of ${check.assessed.length}`
          : ` · no robust gait among the ${check.assessed.length} finalists; the best is ${check.report.verdict}`);
      }
      showVerdict(res, checks.signal, res.trust);
    } catch (e) {
      chart.flush();
      if ((e as Error).name === 'AbortError') {
        status.value = me.why
          ? `Stopped after ${done} trials: ${me.why}. Its results are for the ${me.name} it started on and are not applied to another creature.`
          : `Stopped after ${done} trials` + (res.top ? `; best so far ${res.top.score.toFixed(3)}${unit}${objective} — “Apply best” gives it.` : '.');
        if (!me.why && res.top) showVerdict(res, checks.signal, null);
      } else { status.value = 'Failed.'; ctx.errors.show('optimise', (e as Error).message); }
    } finally {
      if (search === me) search = null;
      onPause = () => {};
      paused?.resume();
      paused = null;
      await pool.close();
      setRunning(false);
      refresh();
    }
  }

  /** As the CLI writes it: `score` is the nominal trial's (what `simulate` reproduces), `objective`
   *  the search's score of the gait (the ensemble mean), absent when the two are the same trial. */
  const provenance = (s: SynthSettings, objective: number, extra: Record<string, unknown> = {}) => ({
    metric: s.trial.metric, score: objective, seed: s.seed, appVersion: APP_VERSION, createdBy: 'windup app',
    ...(memberCount(s.trial) > 1 ? { objective, members: memberCount(s.trial) } : {}),
    settings: JSON.parse(JSON.stringify({ ...s, seed: undefined })), ...extra,
  });
  /** The gait with its provenance `score` replaced by the nominal score (one trial on this thread). */
  const withNominal = (creature: CreatureFile, g: GaitFile, s: SynthSettings): GaitFile => {
    if (memberCount(s.trial) <= 1 || !g.provenance) return g;
    const score = nominalScore(creature, g, s.trial);
    return { ...g, provenance: { ...g.provenance, score: Number.isFinite(score) ? score : g.provenance.score, ...(Number.isFinite(score) ? {} : { nominalFailed: true }) } };
  };
  let onPause: (on: boolean) => void = () => {};
  let verdictAbort: AbortController | null = null; // the best's verdict: stale at the next run
  let cardsAbort: AbortController | null = null; // the cards' verdicts: stale when new cards are shown

  /** The best's verdict beside the status and on the chart's final point (a known report is shown at once). */
  function showVerdict(r: Results, signal: AbortSignal, known: TrustReport | null): void {
    const g = bestGait(r);
    if (!g || !r.top) return;
    const score = r.top.score;
    const put = (v: ScoreVerdict) => {
      if (results !== r) return;
      r.verdict = v;
      badge.replaceChildren(scoreBadge(v));
      chart.setFinal({ score, verdict: v.verdict });
    };
    put(CHECKING);
    const done = (t: TrustReport) => {
      if (results !== r) return;
      r.trust = t;
      if (r.final?.provenance) r.final = { ...r.final, provenance: { ...r.final.provenance, trust: trustSummary(t) } };
      put(verdictBadge(t, 'of the best gait, with the search’s trial settings'));
    };
    if (known) { done(known); return; }
    ctx.verdicts.check(r.creature, g, trustOptionsFor(r.settings.trial), signal)
      .then(done, (e: Error) => { if (e.name !== 'AbortError') put(unchecked(`No verdict: ${e.message}`)); });
  }

  /** Each gallery card's verdict, scaled down (several cards); stale when a new run starts. */
  function checkCards(creature: CreatureFile, gaits: GaitFile[], options: Parameters<typeof ctx.verdicts.check>[2], signal: AbortSignal): void {
    const note = `scaled down for gallery cards: ${CARD_TRUST.members} starts, ${CARD_TRUST.cycles} cycles`;
    // In reverse: the queue runs the newest request first, so card 1 is checked first.
    for (let i = gaits.length - 1; i >= 0; i--) {
      ctx.verdicts.check(creature, gaits[i], options, signal).then((t) => gallery.setVerdict(i, verdictBadge(t, note)),
        (e: Error) => { if (e.name !== 'AbortError') gallery.setVerdict(i, unchecked(`No verdict: ${e.message}`)); });
    }
  }

  start.addEventListener('click', () => { ctx.errors.clear('optimise'); void run(); });
  stop.addEventListener('click', () => stopSearch());
  pause.addEventListener('click', () => {
    const on = !paused;
    onPause(on);
    pause.textContent = on ? 'Resume' : 'Pause';
  });
  apply.addEventListener('click', () => {
    const g = results && fits() ? bestGait(results) : null;
    const score = results?.top?.score;
    if (g && score !== undefined) ctx.store.edit(`optimised gait (score ${score.toFixed(3)})`, (d) => (d.gait = structuredClone(g)));
  });
  svgButton.addEventListener('click', () => download('windup-scores.svg', chart.toSvgText(), 'image/svg+xml'));
  pngButton.addEventListener('click', async () => download('windup-scores.png', await chart.toPng()));
  clearButton.addEventListener('click', () => chart.clear());

  const inputs = fields.map((x) => x.input);
  return {
    get: () => Object.fromEntries(inputs.map((i) => [i.id.replace(/^opt-/, ''), i.value])),
    set(values) {
      const bad = setFields(f, values);
      if (bad.length) ctx.errors.show('optimise settings', `settings from the link or session held to the form's limits (others kept): ${bad.join('; ')}`);
    },
    onChange: (fn) => root.addEventListener('change', fn),
  };
}

function makeGate(): { promise: Promise<void>; resume: () => void } {
  let resume = () => {};
  const promise = new Promise<void>((r) => (resume = r));
  return { promise, resume };
}
