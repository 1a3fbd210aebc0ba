// The score worker: runs the current gait's 4-s trial off the main thread. Only dispatches; the
// trial itself is trial-score.ts, the same code the inline fallback runs.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { scoreGait } from './trial-score.ts';

export interface ScoreRequest { id: number; creature: CreatureFile; gait: GaitFile }
export interface ScoreReply { id: number; distance: number; failed: boolean; reason: string | null }

addEventListener('message', (e: MessageEvent<ScoreRequest>) => {
  const { id, creature, gait } = e.data;
  try {
    const r = scoreGait(creature, gait);
    postMessage({ id, distance: r.distance, failed: r.failed, reason: r.reason } satisfies ScoreReply);
  } catch (err) {
    postMessage({ id, distance: NaN, failed: true, reason: err instanceof Error ? err.message : String(err) } satisfies ScoreReply);
  }
});
