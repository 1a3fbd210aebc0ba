// Keeps a gait valid for a creature whose joints or ranges changed (a JSON edit, a slider): every
// actuated joint gets an angle inside its range, unknown joints are dropped. A creature with no
// gait gets a neutral one (every joint mid-range, 3 states).
import { getOwn, setOwn } from '../../formats/own.ts';
import type { CreatureFile, GaitFile } from '../../formats/types.ts';

const clamp = (v: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, v));

export function fitGait(creature: CreatureFile, gait: GaitFile | null): GaitFile {
  const actuated = creature.joints.filter((j) => j.actuator);
  const base: GaitFile = gait ?? {
    format: 'windup-gait/1', creature: creature.name, interpolation: 'hold',
    poses: [{}, {}, {}], durations: [0.12, 0.12, 0.12],
  };
  const poses = base.poses.map((pose) => {
    const out: Record<string, number> = {};
    for (const j of actuated) {
      const a = j.actuator!;
      const v = getOwn(pose, j.name);
      setOwn(out, j.name, typeof v === 'number' && Number.isFinite(v) ? clamp(v, a.minDeg, a.maxDeg) : (a.minDeg + a.maxDeg) / 2);
    }
    return out;
  });
  const { creatureFile: _embedded, events, ...rest } = base;
  // An event on a link that lost its contacts becomes timed; with no events left the gait is /1 again.
  const contacts = new Map(creature.links.map((l) => [l.name, (l.contacts ?? []).length]));
  const kept = events?.map((ev) => (ev && (contacts.get(ev.link) ?? 0) > (ev.contact ?? 0) ? ev : null));
  if (kept?.some((ev) => ev)) return { ...rest, format: 'windup-gait/2', creature: creature.name, poses, events: kept };
  return { ...rest, format: 'windup-gait/1', creature: creature.name, poses };
}

/** A gait with its creature embedded, for files that must stand alone. */
export function withCreature(gait: GaitFile, creature: CreatureFile): GaitFile {
  return { ...gait, creatureFile: creature };
}
