// JSON Schemas generated from the zod schemas, published in public/ for editors and other tools.
// They describe structure and the limits of src/limits.ts (minimum/maximum, maxItems, maxLength,
// maxProperties); the cross-references (names, the joint tree, pose ranges, durations ≥ the
// creature's time step) and the nesting depth are beyond JSON Schema and are checked by the loaders.
import { z } from 'zod';
import { MAX_JSON_DEPTH, MAX_LINKS, MAX_NAME_LENGTH, MAX_STRING_LENGTH } from '../limits.ts';
import { creatureSchema, initialSchema } from './creature-schema.ts';
import { freeForm, gaitSchema, poseSchema, provenanceSchema } from './gait-schema.ts';
import { CREATURE_FORMAT, GAIT_FORMAT, GAIT_FORMAT_EVENTS } from './types.ts';

/** Free-form JSON with its string bounds; recursive through $ref (the depth is in the text). */
const FREE_JSON = {
  description: `any JSON, nested at most ${MAX_JSON_DEPTH} deep (checked by the loaders)`,
  anyOf: [
    { type: 'string', maxLength: MAX_STRING_LENGTH },
    { type: ['number', 'boolean', 'null'] },
    { type: 'array', items: { $ref: '#/$defs/freeJson' } },
    { type: 'object', propertyNames: { maxLength: MAX_NAME_LENGTH }, additionalProperties: { $ref: '#/$defs/freeJson' } },
  ],
};

// URNs rather than web addresses: the app has no canonical host, and an $id that looks fetchable
// but is not would mislead.
function withHeader(schema: z.ZodType, id: string, title: string, format: string): Record<string, unknown> {
  let free = false;
  const { $schema, ...rest } = z.toJSONSchema(schema, {
    override: (ctx) => {
      const js = ctx.jsonSchema as Record<string, unknown>;
      if (ctx.zodSchema === freeForm) { free = true; for (const k of Object.keys(js)) delete js[k]; js.$ref = '#/$defs/freeJson'; }
      if (ctx.zodSchema === provenanceSchema) { free = true; js.additionalProperties = { $ref: '#/$defs/freeJson' }; }
      // A pose or the initial angles name each joint at most once.
      if (ctx.zodSchema === poseSchema || ctx.zodSchema === initialSchema.shape.jointDeg.unwrap()) js.maxProperties = MAX_LINKS;
    },
  }) as Record<string, unknown>;
  const out: Record<string, unknown> = { $schema, $id: id, title, description: `A Windup file, "format": "${format}". SI units; angles in degrees.`, ...rest };
  if (free) out.$defs = { ...(out.$defs as object | undefined), freeJson: FREE_JSON };
  return out;
}

export function creatureJsonSchema(): Record<string, unknown> {
  return withHeader(creatureSchema, 'urn:windup:creature:1', 'Windup creature', CREATURE_FORMAT);
}

export function gaitJsonSchema(): Record<string, unknown> {
  return withHeader(gaitSchema, 'urn:windup:gait:1', 'Windup gait', `${GAIT_FORMAT}" or "${GAIT_FORMAT_EVENTS}`);
}
