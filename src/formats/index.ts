// The public API of the file formats: types, loaders, serialisers and the JSON Schemas.
export * from './types.ts';
export { parseCreature, parseCreatureText, serialiseCreature } from './creature-file.ts';
export { parseGait, parseGaitText, serialiseGait } from './gait-file.ts';
export { creatureSchema } from './creature-schema.ts';
export { gaitSchema } from './gait-schema.ts';
export { creatureJsonSchema, gaitJsonSchema } from './json-schema.ts';
export { decodeFileBytes } from './decode.ts';
