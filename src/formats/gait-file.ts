// Load and save gait files. Structure by the zod schema; then, when a creature is known (passed
// in, or embedded as `creatureFile`), whether every pose fits that creature's actuated joints.
import { creatureIssues } from './creature-file.ts';
import { gaitSchema } from './gait-schema.ts';
import { formatIssue, fromZod, isObject, parseJsonText, prefixed, toResult, type Issue, type Path } from './issues.ts';
import { CREATURE_FORMAT, GAIT_FORMAT, GAIT_FORMAT_EVENTS, GAIT_FORMATS, type CreatureFile, type GaitFile, type Result } from './types.ts';

/** Validates already-parsed JSON. The poses are checked against `creature` if given, else against
 *  the embedded `creatureFile` (itself validated, its errors under `creatureFile.`). On success the
 *  value is a deep clone of the input, so a file round-trips exactly. */
export function parseGait(input: unknown, creature?: CreatureFile): Result<GaitFile> {
  return toResult(gaitIssues(input, creature), () => structuredClone(input) as GaitFile);
}

export function parseGaitText(text: string, creature?: CreatureFile): Result<GaitFile> {
  const json = parseJsonText(text);
  return json.ok ? parseGait(json.value, creature) : json;
}

export function serialiseGait(g: GaitFile): string {
  return JSON.stringify(g, null, 2) + '\n';
}

function gaitIssues(input: unknown, creature: CreatureFile | undefined): Issue[] {
  const known = isObject(input) && (GAIT_FORMATS as readonly unknown[]).includes(input.format);
  const wrongFormat = known ? [] : formatIssue(input, `${GAIT_FORMAT}" or "${GAIT_FORMAT_EVENTS}`, 'gait', { [CREATURE_FORMAT]: 'creature' });
  if (wrongFormat.length > 0) return wrongFormat;
  if (!isObject(input)) return fromZod(gaitSchema.safeParse(input).error!);

  // The embedded creature goes through the creature loader rather than the gait schema, so that
  // it gets the semantic checks too and its errors are not reported twice.
  const { creatureFile, ...rest } = input;
  const parsed = gaitSchema.safeParse(rest);
  const issues = parsed.success ? [] : fromZod(parsed.error);
  let target = creature;
  if ('creatureFile' in input) {
    const embedded = creatureIssues(creatureFile);
    issues.push(...prefixed(['creatureFile'], embedded));
    if (embedded.length === 0) target ??= creatureFile as CreatureFile;
  }

  const poses = Array.isArray(input.poses) ? input.poses : undefined;
  const durations = input.durations;
  if (poses && poses.length > 0 && Array.isArray(durations) && durations.length !== poses.length)
    issues.push({ path: ['durations'], message: `expected ${poses.length} entries (one per pose), got ${durations.length}` });
  issues.push(...eventIssues(input, poses, target));
  if (target) issues.push(...fitIssues(input.creature, poses ?? [], target));
  return issues;
}

/** The version tag follows the field: a /1 reader would silently drop `events` and run another
 *  gait, so /1 with events is refused, and /2 is written only when events are present. Against a
 *  creature, every event must name a link that has contacts and an index it has. */
function eventIssues(input: Record<string, unknown>, poses: unknown[] | undefined, creature: CreatureFile | undefined): Issue[] {
  const out: Issue[] = [];
  const events = input.events;
  if (events === undefined) {
    if (input.format === GAIT_FORMAT_EVENTS) out.push({ path: ['format'], message: `"${GAIT_FORMAT_EVENTS}" is for gaits with events; a timed gait is "${GAIT_FORMAT}"` });
    return out;
  }
  if (input.format === GAIT_FORMAT)
    out.push({ path: ['events'], message: `needs "format": "${GAIT_FORMAT_EVENTS}" (a "${GAIT_FORMAT}" file has timed transitions only)` });
  if (!Array.isArray(events)) return out;
  if (poses && poses.length > 0 && events.length !== poses.length)
    out.push({ path: ['events'], message: `expected ${poses.length} entries (one per pose), got ${events.length}` });
  if (!creature) return out;
  const contactsOf = new Map(creature.links.map((l) => [l.name, (l.contacts ?? []).length]));
  events.forEach((ev, k) => {
    if (!isObject(ev) || typeof ev.link !== 'string') return;
    const n = contactsOf.get(ev.link);
    if (n === undefined) out.push({ path: ['events', k, 'link'], message: `no link named "${ev.link}"` });
    else if (n === 0) out.push({ path: ['events', k, 'link'], message: `link "${ev.link}" has no contacts` });
    else if (typeof ev.contact === 'number' && Number.isInteger(ev.contact) && ev.contact >= n)
      out.push({ path: ['events', k, 'contact'], message: `link "${ev.link}" has ${n} contact${n === 1 ? '' : 's'} (0…${n - 1}), not ${ev.contact}` });
  });
  return out;
}

/** The gait against a creature: its name, and every pose naming exactly the actuated joints,
 *  each within range. Out of range is an error rather than a silent clamp: a file saying -80
 *  where the servo stops at -70 is not the gait it claims to be. */
function fitIssues(name: unknown, poses: unknown[], creature: CreatureFile): Issue[] {
  const out: Issue[] = [];
  const push = (path: Path, message: string) => out.push({ path, message });
  if (typeof name === 'string' && name !== creature.name) push(['creature'], `gait is for "${name}", not "${creature.name}"`);
  const joints = new Map(creature.joints.map((j) => [j.name, j]));
  const actuated = creature.joints.filter((j) => j.actuator);
  poses.forEach((pose, i) => {
    if (!isObject(pose)) return;
    for (const j of actuated) if (!Object.hasOwn(pose, j.name)) push(['poses', i, j.name], 'required (actuated joint)');
    for (const [key, deg] of Object.entries(pose)) {
      const a = joints.get(key)?.actuator;
      if (!joints.has(key)) push(['poses', i, key], `no joint named "${key}"`);
      else if (!a) push(['poses', i, key], `"${key}" is not an actuated joint`);
      else if (typeof deg === 'number' && Number.isFinite(deg) && (deg < a.minDeg || deg > a.maxDeg))
        push(['poses', i, key], `${deg} is outside the joint's range [${a.minDeg}, ${a.maxDeg}]`);
    }
  });
  return out;
}
