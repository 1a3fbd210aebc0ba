// The structural schema of a gait file (DESIGN §4). Whether the poses fit a creature is
// checked in gait-file.ts, which needs the creature.
import { z } from 'zod';
import { creatureSchema, humanError, num, obj, pos, str } from './creature-schema.ts';
import { GAIT_FORMATS, type GaitFile } from './types.ts';

const e = { error: humanError };

// Loose: provenance records whatever the search that found the gait wants to keep.
export const provenanceSchema = z.looseObject(
  {
    metric: str().describe('the score being optimised, e.g. "distance"'),
    score: num(),
    seed: num().optional(),
    settings: z.record(z.string(), z.unknown(), e).describe('the search settings').optional(),
    appVersion: str().optional(),
  },
  e,
);

/** A state's end on a contact edge; which links and contacts exist is checked in gait-file.ts. */
export const transitionEventSchema = obj({
  on: z.enum(['touchdown', 'liftoff'], e).describe('touchdown: the contact goes from off to on the ground; liftoff: on to off'),
  link: str().describe('the link whose contact is watched'),
  contact: num().int({ error: 'must be a whole number' }).min(0, e).describe("index into the link's contacts; absent: any of them").optional(),
});

export const gaitSchema = obj({
  format: z.enum(GAIT_FORMATS, e).describe('"windup-gait/2" exactly when `events` is present'),
  creature: str().describe("the creature's name"),
  creatureFile: creatureSchema.describe('the creature embedded, for sharing').optional(),
  description: str().optional(),
  interpolation: z.enum(['hold', 'linear'], e).describe('hold each pose, or go linearly towards the next'),
  poses: z.array(z.record(str(), num(), e), e).min(1, e).describe('actuated joint name → degrees, one per state'),
  durations: z.array(pos(), e).describe('s, one per pose (the timeout of a state that ends on an event)'),
  events: z.array(transitionEventSchema.nullable(), e)
    .describe('one per pose: null (timed) or the contact event that ends the state, whichever comes first with its duration')
    .optional(),
  provenance: provenanceSchema.optional(),
});

type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
type Assert<T extends true> = T;
type _GaitSchemaMatchesType = Assert<Same<z.infer<typeof gaitSchema>, GaitFile>>;
