// The structural schema of a gait file (DESIGN §4). Whether the poses fit a creature is
// checked in gait-file.ts, which needs the creature.
import { z } from 'zod';
import { MAX_CONTACTS_PER_LINK, MAX_DURATION, MAX_JSON_DEPTH, MAX_LINKS, MAX_POSES, MAX_STRING_LENGTH, MIN_DURATION } from '../limits.ts';
import { bounded, creatureSchema, description, humanError, name, num, obj } from './creature-schema.ts';
import { GAIT_FORMATS, type GaitFile } from './types.ts';

const e = { error: humanError };

/** Free-form JSON (provenance, share-link settings). JSON Schema cannot state a depth, and zod
 *  would check strings only by walking the value recursively; bounds.ts checks both iteratively,
 *  and json-schema.ts publishes the string bound. */
export const freeForm = z.unknown().describe(`any JSON, nested at most ${MAX_JSON_DEPTH} deep, strings at most ${MAX_STRING_LENGTH} characters`);

// Loose: provenance records whatever the search that found the gait wants to keep.
export const provenanceSchema = z.looseObject(
  {
    metric: name().describe('the score being optimised, e.g. "distance"'),
    score: num(),
    seed: num().optional(),
    settings: z.record(name(), freeForm, e).describe('the search settings').optional(),
    appVersion: name().optional(),
  },
  e,
);

/** Actuated joint name → degrees. Validated one pose at a time (gait-file.ts), so that no list of
 *  issues zod builds grows past a pose's. */
export const poseSchema = z.record(name(), num(), e).describe(`actuated joint name → degrees (at most ${MAX_LINKS} entries)`);

/** A state's end on a contact edge; which links and contacts exist is checked in gait-file.ts. */
export const transitionEventSchema = obj({
  on: z.enum(['touchdown', 'liftoff'], e).describe('touchdown: the contact goes from off to on the ground; liftoff: on to off'),
  link: name().describe('the link whose contact is watched'),
  contact: num().int({ error: 'must be a whole number' }).min(0, e).max(MAX_CONTACTS_PER_LINK - 1, e).describe("index into the link's contacts; absent: any of them").optional(),
});

export const gaitSchema = obj({
  format: z.enum(GAIT_FORMATS, e).describe('"windup-gait/2" exactly when `events` is present'),
  creature: name().describe("the creature's name"),
  creatureFile: creatureSchema.describe('the creature embedded, for sharing').optional(),
  description: description().optional(),
  interpolation: z.enum(['hold', 'linear'], e).describe('hold each pose, or go linearly towards the next'),
  poses: z.array(poseSchema, e).min(1, e).max(MAX_POSES, e).describe('actuated joint name → degrees, one per state'),
  // A state shorter than MIN_DURATION (or, against a creature, than its time step) would be
  // skipped, and a ring of them would spin the controller (src/limits.ts).
  durations: z.array(bounded(MIN_DURATION, MAX_DURATION, ['shortest duration', 'longest duration'], 's'), e).max(MAX_POSES, e)
    .describe(`s, one per pose (the timeout of a state that ends on an event), and ≥ the creature's time step`),
  events: z.array(transitionEventSchema.nullable(), e).max(MAX_POSES, e)
    .describe('one per pose: null (timed) or the contact event that ends the state, whichever comes first with its duration')
    .optional(),
  provenance: provenanceSchema.optional(),
});

/** What gait-file.ts runs zod on: the poses are checked one by one with poseSchema instead. */
export const gaitShellSchema = gaitSchema.extend({ poses: z.array(z.unknown(), e).min(1, e).max(MAX_POSES, e) });

type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
type Assert<T extends true> = T;
type _GaitSchemaMatchesType = Assert<Same<z.infer<typeof gaitSchema>, GaitFile>>;
