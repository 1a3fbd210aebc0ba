// The analysis work that runs in workers: one task is one parameter value — a bifurcation column
// or a sweep row — or one piece of a trust verdict (its task index). The job is sent once per worker.
import { bifurcationColumn, type BifurcationColumn, type BifurcationOptions } from './bifurcation.ts';
import type { Files } from './parameter-path.ts';
import { sweepRow, type SweepOptions, type SweepRow } from './sweep.ts';
import { cellValues, sweepCell } from './sweep-grid.ts';
import { failedTrustPart, trustRunner, type TrustOptions, type TrustPart } from './trust.ts';

export type AnalysisJob =
  | { kind: 'bifurcation'; files: Files; path: string; options: BifurcationOptions }
  | { kind: 'sweep'; files: Files; path: string; options: SweepOptions }
  // A two-parameter sweep: a task is a cell index (sweep-grid.ts).
  | { kind: 'sweep2'; files: Files; path: string; path2: string; values: number[]; values2: number[]; options: SweepOptions }
  | { kind: 'trust'; files: Files; options: TrustOptions };

export type AnalysisResult = BifurcationColumn | SweepRow | TrustPart;

export function analysisRunner(job: AnalysisJob): (value: number) => AnalysisResult {
  if (job.kind === 'trust') return trustRunner(job.files.creature, job.files.gait, job.options);
  if (job.kind === 'sweep2') return (k) => sweepCell(job.files, job.path, job.path2, ...cellValues(k, job.values, job.values2), job.options);
  return job.kind === 'bifurcation'
    ? (v) => bifurcationColumn(job.files, job.path, v, job.options)
    : (v) => sweepRow(job.files, job.path, v, job.options);
}

/** What a task that could not be computed (a worker that died twice) reports. */
export function failedAnalysis(job: AnalysisJob): (reason: string, value: number) => AnalysisResult {
  if (job.kind === 'trust') return (reason, task) => failedTrustPart(job.files.creature, job.files.gait, job.options, task, reason);
  if (job.kind === 'sweep2') {
    return (reason, k) => {
      const [value, value2] = cellValues(k, job.values, job.values2);
      return { value, value2, status: 'failed', reason, distance: NaN, speed: NaN, effort: NaN, work: {}, share: NaN, speedN: NaN, effortN: NaN, shareN: NaN };
    };
  }
  return job.kind === 'bifurcation'
    ? (reason, value) => ({ value, samples: [], period: null, status: 'failed', reason })
    : (reason, value) => ({ value, status: 'failed', reason, distance: NaN, speed: NaN, effort: NaN, work: {}, share: NaN, speedN: NaN, effortN: NaN, shareN: NaN });
}
