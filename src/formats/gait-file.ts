// Load and save gait files. Structure by the zod schema; then, when a creature is known (passed
// in, or embedded as `creatureFile`), whether every pose fits that creature's actuated joints.
import { depthError, freeFormIssues, gaitCountIssues } from './bounds.ts';
import { creatureIssues, protoValue } from './creature-file.ts';
import { fmtNum } from './creature-schema.ts';
import { closest } from './suggest.ts';
import { gaitSchema, gaitShellSchema, poseSchema, provenanceSchema, transitionEventSchema } from './gait-schema.ts';
import { append, didYouMean, EAGER_MATCHES, formatIssue, fromZod, isObject, parseJsonText, prefixed, quote, toResult, type Issue, type Path } from './issues.ts';
import { CREATURE_FORMAT, GAIT_FORMAT, GAIT_FORMAT_EVENTS, GAIT_FORMATS, type CreatureFile, type GaitFile, type Result } from './types.ts';

/** Validates already-parsed JSON. The poses are checked against `creature` if given, else against
 *  the embedded `creatureFile` (itself validated, its errors under `creatureFile.`). On success the
 *  value is a deep clone of the input, so a file round-trips exactly. A value nested deeper than
 *  MAX_JSON_DEPTH is refused first, with one line. */
export function parseGait(input: unknown, creature?: CreatureFile): Result<GaitFile> {
  const deep = depthError(input);
  if (deep) return { ok: false, errors: [deep] };
  return toResult(gaitIssues(input, creature), () => structuredClone(input) as GaitFile);
}

export function parseGaitText(text: string, creature?: CreatureFile): Result<GaitFile> {
  const json = parseJsonText(text);
  return json.ok ? parseGait(json.value, creature) : json;
}

export function serialiseGait(g: GaitFile): string {
  return JSON.stringify(g, null, 2) + '\n';
}

const GAIT_KEYS: readonly string[] = [...new Set([gaitSchema, provenanceSchema, transitionEventSchema].flatMap((sc) => Object.keys(sc.shape)))];
const PROVENANCE_KEYS = new Set(['metric', 'score', 'seed', 'appVersion']); // the rest is free-form

/** All problems of a gait, unformatted (share-link.ts re-roots them under `gait`). The caller has
 *  checked the depth (depthError). */
export function gaitIssues(input: unknown, creature: CreatureFile | undefined): Issue[] {
  const known = isObject(input) && (GAIT_FORMATS as readonly unknown[]).includes(input.format);
  const wrongFormat = known ? [] : formatIssue(input, `${GAIT_FORMAT}" or "${GAIT_FORMAT_EVENTS}`, 'gait', { [CREATURE_FORMAT]: 'creature' });
  if (wrongFormat.length > 0) return wrongFormat;
  if (!isObject(input)) return fromZod(gaitSchema.safeParse(input).error!);
  const tooMany = gaitCountIssues(input);
  if (tooMany.length > 0) return tooMany;

  // The embedded creature goes through the creature loader rather than the gait schema, so that
  // it gets the semantic checks too and its errors are not reported twice. The poses are checked
  // one at a time, so no issue list zod builds is longer than one pose's.
  const { creatureFile, ...rest } = input;
  const parsed = gaitShellSchema.safeParse(rest);
  const issues = parsed.success ? [] : fromZod(parsed.error, GAIT_KEYS);
  const push = (path: Path, message: string, more?: Partial<Issue>) => issues.push({ path, message, ...more });
  const poses = Array.isArray(input.poses) ? input.poses : undefined;
  poses?.forEach((pose, k) => {
    const p = poseSchema.safeParse(pose);
    if (!p.success) append(issues, prefixed(['poses', k], fromZod(p.error)));
    if (isObject(pose)) protoValue(pose, ['poses', k], push);
  });
  let target = creature;
  if ('creatureFile' in input) {
    const embedded = creatureIssues(creatureFile);
    append(issues, prefixed(['creatureFile'], embedded));
    if (embedded.length === 0) target ??= creatureFile as CreatureFile;
  }
  if (isObject(input.provenance))
    for (const [key, v] of Object.entries(input.provenance))
      if (!PROVENANCE_KEYS.has(key)) append(issues, freeFormIssues(v, ['provenance', key]));

  const durations = input.durations;
  if (poses && poses.length > 0 && Array.isArray(durations) && durations.length !== poses.length)
    push(['durations'], `expected ${poses.length} entries (one per pose), got ${durations.length}`);
  append(issues, eventIssues(input, poses, target));
  if (target) {
    append(issues, fitIssues(input.creature, poses ?? [], target));
    if (Array.isArray(durations)) return stepIssues(issues, durations, target.simulation.dt);
  }
  return issues;
}

/** A duration shorter than the creature's time step: that message replaces the generic bound. */
function stepIssues(issues: Issue[], durations: unknown[], dt: number): Issue[] {
  const short = new Set<number>();
  durations.forEach((d, k) => { if (typeof d === 'number' && d > 0 && d < dt) short.add(k); });
  if (short.size === 0) return issues;
  const out = issues.filter((i) => !(i.path.length === 2 && i.path[0] === 'durations' && short.has(i.path[1] as number)));
  for (const k of short) out.push({ path: ['durations', k], message: `${fmtNum(durations[k] as number)} is shorter than the creature's time step ${dt} s` });
  return out;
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
  const feet = () => [...contactsOf].filter(([, n]) => n > 0).map(([l]) => l);
  events.forEach((ev, k) => {
    if (!isObject(ev) || typeof ev.link !== 'string') return;
    const link = ev.link;
    const n = contactsOf.get(link);
    if (n === undefined) out.push({ path: ['events', k, 'link'], message: `no link named ${quote(link)}`, hint: () => didYouMean(link, feet()) });
    else if (n === 0) out.push({ path: ['events', k, 'link'], message: `link "${link}" has no contacts` });
    else if (typeof ev.contact === 'number' && Number.isInteger(ev.contact) && ev.contact >= n)
      out.push({ path: ['events', k, 'contact'], message: `link "${link}" has ${n} contact${n === 1 ? '' : 's'} (0…${n - 1}), not ${ev.contact}` });
  });
  return out;
}

/** The gait against a creature: its name, and every pose naming exactly the actuated joints,
 *  each within range. Out of range is an error rather than a silent clamp: a file saying -80
 *  where the servo stops at -70 is not the gait it claims to be. A key naming no joint is the
 *  root cause of a required joint missing beside it (a misspelling): that one is the follow-on. */
function fitIssues(name: unknown, poses: unknown[], creature: CreatureFile): Issue[] {
  const out: Issue[] = [];
  const push = (path: Path, message: string, more?: Partial<Issue>) => out.push({ path, message, ...more });
  if (typeof name === 'string' && name !== creature.name) push(['creature'], `gait is for ${quote(name)}, not "${creature.name}"`);
  const joints = new Map(creature.joints.map((j) => [j.name, j]));
  const actuated = creature.joints.filter((j) => j.actuator);
  let eager = 0;
  poses.forEach((pose, i) => {
    if (!isObject(pose)) return;
    const keys = Object.keys(pose);
    const missing = new Map<string, Issue>();
    for (const j of actuated) {
      if (Object.hasOwn(pose, j.name)) continue;
      const issue: Issue = { path: ['poses', i, j.name], message: 'required (actuated joint)' };
      missing.set(j.name, issue);
      out.push(issue);
    }
    for (const key of keys) {
      const deg = pose[key];
      const a = joints.get(key)?.actuator;
      if (!joints.has(key)) {
        // A misspelling of a missing joint: that joint's `required` follows from it.
        const match = missing.size > 0 && eager++ < EAGER_MATCHES ? closest(key, missing.keys()) : undefined;
        if (match !== undefined) missing.get(match)!.followOn = true;
        push(['poses', i, key], `no joint named ${quote(key)}`, { hint: () => (match !== undefined ? `did you mean ${quote(match)}?` : undefined) });
      }
      else if (!a) push(['poses', i, key], `"${key}" is not an actuated joint`);
      else if (typeof deg === 'number' && Number.isFinite(deg) && (deg < a.minDeg || deg > a.maxDeg))
        push(['poses', i, key], `${deg} is outside the joint's range [${a.minDeg}, ${a.maxDeg}]`);
    }
  });
  return out;
}
