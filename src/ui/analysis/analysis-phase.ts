// Phase diagrams and periodicity (paper Fig. 13, §5): a 20-s run or a few hundred control cycles
// take 0.1–1 s, so they run in a small dedicated worker (analysis-phase.worker.ts); the same
// functions run inline where workers are unavailable. Stale answers are dropped.
import { WORKER_TASK_TIMEOUT_MS } from '../../limits.ts';
import type { Files } from '../../analysis/parameter-path.ts';
import { phaseTrace, type PhaseTrace } from '../../analysis/phase.ts';
import { poincareSection } from '../../analysis/poincare.ts';
import { detectPeriod, returnMap } from '../../analysis/periodicity.ts';
import { largestLyapunov, type LyapunovResult } from '../../analysis/lyapunov.ts';
import { sectionTolerance } from '../../analysis/bifurcation.ts';
import { variableReader } from '../../analysis/variables.ts';
import { compile, compileGait } from '../../sim/index.ts';

export type PhaseRequest =
  | { kind: 'phase'; files: Files; x: string; y: string; duration: number; transient: number }
  | { kind: 'period'; files: Files; variable: string; cycles: number; transient: number };

export interface PeriodReport {
  variable: string;
  samples: number[]; // the variable at each cycle (all, transient included)
  transient: number;
  period: number | null;
  mismatch: number[];
  returnMap: { x: number[]; y: number[] };
  lyapunov: LyapunovResult;
  failed: boolean;
  reason: string | null;
}

export type PhaseReply = { kind: 'phase'; trace: PhaseTrace } | { kind: 'period'; report: PeriodReport };

export function periodReport(files: Files, variable: string, cycles: number, transient: number): PeriodReport {
  const m = compile(files.creature);
  const ctrl = compileGait(m, files.gait);
  const reader = variableReader(m, variable);
  if (!reader.ok) throw new Error(reader.errors[0]);
  transient = Math.min(transient, cycles - 1);
  const sec = poincareSection(m, ctrl, cycles, [reader.value]);
  const samples = sec.values.map((v) => v[0]);
  const kept = sec.states.slice(transient);
  const { period, mismatch } = sec.failed ? { period: null, mismatch: [] } : detectPeriod(kept, { maxPeriod: 16, tail: kept.length, absTol: sectionTolerance(m.nDof) });
  const lyapunov = sec.failed ? { perSecond: NaN, perCycle: NaN, cycles: 0 } : largestLyapunov(m, compileGait(m, files.gait), cycles - transient, transient);
  return { variable, samples, transient, period, mismatch, returnMap: returnMap(samples.slice(transient)), lyapunov, failed: sec.failed, reason: sec.reason };
}

export function computePhase(r: PhaseRequest): PhaseReply {
  if (r.kind === 'phase') return { kind: 'phase', trace: phaseTrace(r.files, r.x, r.y, { duration: r.duration, transient: r.transient, every: 20 }) };
  return { kind: 'period', report: periodReport(r.files, r.variable, r.cycles, r.transient) };
}

/** A client of the worker: `ask` resolves with the reply to the latest request of its kind only. */
export function makePhaseClient(): (r: PhaseRequest) => Promise<PhaseReply | null> {
  let worker: Worker | null = null;
  try {
    worker = new Worker(new URL('./analysis-phase.worker.ts', import.meta.url), { type: 'module' });
  } catch {
    worker = null;
  }
  let next = 1;
  const latest: Record<string, number> = {};
  const waiting = new Map<number, { kind: string; resolve: (r: PhaseReply | null) => void; reject: (e: Error) => void; req: PhaseRequest }>();
  worker?.addEventListener('message', (e: MessageEvent<{ id: number; reply?: PhaseReply; error?: string }>) => {
    const w = waiting.get(e.data.id);
    if (!w) return;
    waiting.delete(e.data.id);
    if (latest[w.kind] !== e.data.id) w.resolve(null);
    else if (e.data.error) w.reject(new Error(e.data.error));
    else w.resolve(e.data.reply!);
  });
  worker?.addEventListener('error', (e) => {
    e.preventDefault();
    worker = null;
    for (const [, w] of waiting) {
      try { w.resolve(computePhase(w.req)); } catch (err) { w.reject(err as Error); }
    }
    waiting.clear();
  });
  // Watchdog: a request not answered within WORKER_TASK_TIMEOUT_MS (a hung worker, or one that
  // closed without an event) fails with that reason, the worker is dropped, and later requests run
  // in this thread (bounded by the input limits, as every trial is).
  const timedOut = (id: number) => {
    if (!waiting.has(id)) return;
    worker?.terminate();
    worker = null;
    const reason = new Error(`analysis worker timed out after ${WORKER_TASK_TIMEOUT_MS / 1000} s`);
    for (const [, w] of waiting) w.reject(reason);
    waiting.clear();
  };
  return (req) => new Promise((resolve, reject) => {
    const id = next++;
    latest[req.kind] = id;
    if (!worker) {
      try { resolve(computePhase(req)); } catch (err) { reject(err as Error); }
      return;
    }
    waiting.set(id, { kind: req.kind, resolve, reject, req });
    worker.postMessage({ id, req });
    setTimeout(() => timedOut(id), WORKER_TASK_TIMEOUT_MS);
  });
}
