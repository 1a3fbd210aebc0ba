// JSON Schemas generated from the zod schemas, published in public/ for editors and other tools.
// They describe structure only: the cross-references (names, the joint tree, pose ranges) are
// beyond JSON Schema and are checked by the loaders.
import { z } from 'zod';
import { creatureSchema } from './creature-schema.ts';
import { gaitSchema } from './gait-schema.ts';
import { CREATURE_FORMAT, GAIT_FORMAT, GAIT_FORMAT_EVENTS } from './types.ts';

// URNs rather than web addresses: the app has no canonical host, and an $id that looks fetchable
// but is not would mislead.
function withHeader(schema: z.ZodType, id: string, title: string, format: string): Record<string, unknown> {
  const { $schema, ...rest } = z.toJSONSchema(schema) as Record<string, unknown>;
  return { $schema, $id: id, title, description: `A Windup file, "format": "${format}". SI units; angles in degrees.`, ...rest };
}

export function creatureJsonSchema(): Record<string, unknown> {
  return withHeader(creatureSchema, 'urn:windup:creature:1', 'Windup creature', CREATURE_FORMAT);
}

export function gaitJsonSchema(): Record<string, unknown> {
  return withHeader(gaitSchema, 'urn:windup:gait:1', 'Windup gait', `${GAIT_FORMAT}" or "${GAIT_FORMAT_EVENTS}`);
}
