// Trust verdicts in the app (issue 8, item 2): every score shown carries one, computed off the main
// thread by the analysis Web Workers (the 'trust' job of src/analysis/analysis-job.ts), with the
// same code and numbers as Node's assessTrust. Verdicts run one at a time (each uses the pool's
// workers), newest first; a request whose signal aborts — the gait changed — is dropped before or
// during its run. Results are cached by what decides them (creature, poses, durations, options).
import { createWebAnalysisPool } from '../../analysis/analysis-pools.ts';
import { assessTrustWith, trustSummary, type TrustOptions, type TrustPart, type TrustReport } from '../../analysis/trust.ts';
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { abortError } from '../../search/evaluator.ts';
import type { ScoreVerdict } from './score-badge.ts';

/** Scaled-down settings for gallery cards (several at once): about 0.6–1.4 s each (docs/analysis.md). */
export const CARD_TRUST: TrustOptions = { members: 4, cycles: 60 };
const CACHE = 64;

interface Waiting { key: string; creature: CreatureFile; gait: GaitFile; options: TrustOptions; signal?: AbortSignal; resolve: (r: TrustReport) => void; reject: (e: unknown) => void }

/** What decides a verdict: not the gait's name or provenance. */
const keyOf = (c: CreatureFile, g: GaitFile, o: TrustOptions) => JSON.stringify([c, g.poses, g.durations, g.interpolation ?? null, g.events ?? null, o]);

export class Verdicts {
  private queue: Waiting[] = [];
  private busy = false;
  private cache = new Map<string, TrustReport>();

  constructor(private readonly workers?: number) {}

  check(creature: CreatureFile, gait: GaitFile, options: TrustOptions, signal?: AbortSignal): Promise<TrustReport> {
    const key = keyOf(creature, gait, options);
    const hit = this.cache.get(key);
    if (hit) return Promise.resolve(hit);
    if (signal?.aborted) return Promise.reject(abortError());
    return new Promise((resolve, reject) => {
      // Newest first: the editor's latest gait, or the best just found, before older cards.
      this.queue.unshift({ key, creature: structuredClone(creature), gait: structuredClone(gait), options, signal, resolve, reject });
      signal?.addEventListener('abort', () => {
        const i = this.queue.findIndex((w) => w.resolve === resolve);
        if (i >= 0) { this.queue.splice(i, 1); reject(abortError()); }
      }, { once: true });
      void this.pump();
    });
  }

  private async pump(): Promise<void> {
    if (this.busy) return;
    this.busy = true;
    try {
      for (let w = this.queue.shift(); w; w = this.queue.shift()) {
        const hit = this.cache.get(w.key);
        if (hit) { w.resolve(hit); continue; }
        try {
          const r = await this.run(w);
          this.cache.set(w.key, r);
          if (this.cache.size > CACHE) this.cache.delete(this.cache.keys().next().value!);
          w.resolve(r);
        } catch (e) { w.reject(e); }
      }
    } finally { this.busy = false; }
  }

  private async run(w: Waiting): Promise<TrustReport> {
    const pool = createWebAnalysisPool({ kind: 'trust', files: { creature: w.creature, gait: w.gait }, options: w.options }, this.workers);
    try {
      return await assessTrustWith(w.creature, w.gait, w.options, async (tasks) => (await pool.run(tasks, { signal: w.signal })) as TrustPart[]);
    } finally {
      await pool.close();
    }
  }
}

const g3 = (x: number | null) => (x === null ? '—' : String(+x.toPrecision(3)));
const unitOf = (r: TrustReport) => (r.settings.metric === 'distance' ? ' m' : '');

/** The badge of a verdict: one word, and every number and reason on hover. */
export function verdictBadge(r: TrustReport, note = ''): ScoreVerdict {
  const u = unitOf(r);
  const steps = r.steps.map((p) => `${+p.dt.toPrecision(3)} s`).join(', ');
  const lines = [
    `${r.verdict}: period ${r.period ?? 'none'}, λ ${r.lyapunov.perSecond === null ? '—' : `${g3(r.lyapunov.perSecond)} /s`}`,
    `single score at dt, dt/2, dt/4 (${steps}): ${r.steps.map((p) => (p.single.score === null ? 'failed' : g3(p.single.score))).join(', ')}${u}`,
    `ensemble of ${r.settings.members} perturbed starts, mean ± SE: ${r.steps.map((p) => `${g3(p.ensemble.mean)} ± ${g3(p.ensemble.se)}`).join(', ')}${u}`,
    ...r.reasons.map((s) => `• ${s}`),
    `Checked with ${r.settings.members} perturbed starts, ${r.settings.cycles} cycles, ${r.settings.duration}-s trials${note ? ` (${note})` : ''}.`,
  ];
  return { verdict: r.verdict, details: lines.join('\n'), summary: JSON.stringify(trustSummary(r)) };
}

export const CHECKING: ScoreVerdict = { verdict: 'checking…', details: 'The trust verdict is being computed in the background' };
export const unchecked = (why: string): ScoreVerdict => ({ verdict: 'unchecked', details: why });
