// What the app writes into an optimised gait's provenance, as the CLI writes it.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { memberCount } from '../../search/evaluation.ts';
import type { SynthSettings } from '../../search/synth.ts';
import { APP_VERSION } from '../../version.ts';
import { nominalScore } from '../score/trial-score.ts';

/** `score` is the nominal trial's (what `simulate` reproduces), `objective` the search's score of
 *  the gait (the ensemble mean), absent when the two are the same trial. */
export const provenance = (s: SynthSettings, objective: number, extra: Record<string, unknown> = {}) => ({
  metric: s.trial.metric, score: objective, seed: s.seed, appVersion: APP_VERSION, createdBy: 'windup app',
  ...(memberCount(s.trial) > 1 ? { objective, members: memberCount(s.trial) } : {}),
  settings: JSON.parse(JSON.stringify({ ...s, seed: undefined })), ...extra,
});

/** The gait with its provenance `score` replaced by the nominal score (one trial on this thread). */
export function withNominal(creature: CreatureFile, g: GaitFile, s: SynthSettings): GaitFile {
  if (memberCount(s.trial) <= 1 || !g.provenance) return g;
  const score = nominalScore(creature, g, s.trial);
  return { ...g, provenance: { ...g.provenance, score: Number.isFinite(score) ? score : g.provenance.score, ...(Number.isFinite(score) ? {} : { nominalFailed: true }) } };
}
