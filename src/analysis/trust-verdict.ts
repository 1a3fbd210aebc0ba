// The trust verdict's rules and thresholds: numbers in, one word and short sentences out.
// Checked in this order, the first that applies wins (every finding is still listed):
//   fell       the nominal trial at dt fails or falls, the long run blows up, or more than half of
//              the perturbed starts at dt fail or fall;
//   chaotic    no period found, or the largest Lyapunov exponent is not negative;
//   knife-edge the single scores at dt, dt/2, dt/4 (or the ensemble means) differ by more than
//              TRUST_TOLERANCE, or some perturbed start fails or ends far from the others (most
//              falling at dt/2 or dt/4 only is a knife-edge too);
//   robust     none of these.
import type { Spread } from './ensemble-stats.ts';
import type { TrustReport, Verdict } from './trust.ts';

/** Scores "agree" when max − min ≤ max(5 % of the largest |score|, the floor). */
export const TRUST_TOLERANCE = 0.05;
/** Absolute floor of that comparison and of "far off", in score units (1 cm for the distance metric): a creature that stands still does not disagree over millimetres. */
export const TRUST_SCORE_FLOOR = 0.01;
/** A perturbed start is far off when it differs from the ensemble median by more than 10 % of it (or the floor): a second outcome, not scatter. */
export const FAR_OFF_FRACTION = 0.1;
/** λ (1/s) must be below this: nearby starts converge. */
export const LYAPUNOV_LIMIT = 0;
/** More than this fraction of the perturbed starts failing or falling at dt means the gait falls. */
export const FELL_MAJORITY = 0.5;
/** A root that turns further than this from its initial angle has flipped over: a fall, whatever the guards. */
export const FLIP_DEG = 90;

/** Whether values spread this far agree (missing values never do). */
export function agrees(a: Spread): boolean {
  return a.spread !== null && a.big !== null && a.spread <= Math.max(TRUST_TOLERANCE * a.big, TRUST_SCORE_FLOOR);
}

const STEP_NAMES = ['dt', 'dt/2', 'dt/4'];

const g = (x: number) => String(+x.toPrecision(3));
const pct = (x: number) => `${+(100 * x).toPrecision(2)} %`;
const signed = (x: number) => (x > 0 ? '+' : '') + g(x);

export function trustVerdict(r: Omit<TrustReport, 'verdict' | 'reasons'>): { verdict: Verdict; reasons: string[] } {
  const unit = r.settings.metric === 'distance' ? ' m' : '';
  const fell: string[] = [], chaos: string[] = [], edge: string[] = [], fine: string[] = [];
  const nominal = r.steps[0].single;
  if (nominal.failed || nominal.fell) fell.push(`The nominal trial ${nominal.fell ? 'falls' : 'fails'} (${nominal.reason}).`);
  if (r.section.failed) fell.push(`The long run fails (${r.section.reason}).`);
  // At the nominal step a majority of falls is a fall; at a smaller step only, a knife-edge (the
  // outcome hangs on the step's O(dt) error).
  r.steps.forEach((p, i) => {
    if (i > 0 && (p.single.failed || p.single.fell) && !(nominal.failed || nominal.fell)) edge.push(`The nominal trial ${p.single.fell ? 'falls' : 'fails'} at ${STEP_NAMES[i]} (${p.single.reason}).`);
    if (p.down > FELL_MAJORITY * p.ensemble.members) (i === 0 ? fell : edge).push(`${p.down} of ${p.ensemble.members} perturbed starts fall or fail at ${STEP_NAMES[i]}.`);
  });

  if (r.section.kept === 0) chaos.push('The period was not checked: a cycle of the gait is too long for the section budget.');
  else if (r.period === null) chaos.push(`No period found in ${r.section.kept} cycles after ${r.settings.transient} settling ones.`);
  else fine.push(`Period ${r.period}.`);
  const lam = r.lyapunov.perSecond;
  if (lam === null) chaos.push('The Lyapunov exponent could not be estimated.');
  else if (!(lam < LYAPUNOV_LIMIT)) chaos.push(`Lyapunov exponent ${signed(lam)} /s: nearby starts separate.`);
  else fine.push(`Lyapunov exponent ${signed(lam)} /s: nearby starts converge.`);

  // In per cent; where the floor decides (small scores), in score units with the per cent beside.
  const apart = (a: Spread) => (a.relative !== null && a.big !== null && a.big * TRUST_TOLERANCE >= TRUST_SCORE_FLOOR ? pct(a.relative)
    : `${g(a.spread ?? 0)}${unit}${a.relative === null ? '' : ` (${pct(a.relative)})`}`);
  const singles = r.steps.map((p) => (p.single.score === null ? 'failed' : g(p.single.score))).join(', ');
  const a1 = r.agreement.single;
  if (a1.spread === null) edge.push(`A single trial fails at a smaller step (${singles}${unit} at dt, dt/2, dt/4).`);
  else if (!agrees(a1)) edge.push(`Single scores at dt, dt/2, dt/4 differ by ${apart(a1)} (${singles}${unit}).`);
  else fine.push(`Single scores at dt, dt/2, dt/4 agree within ${apart(a1)} (${singles}${unit}).`);
  const means = r.steps.map((p) => (p.ensemble.mean === null ? '—' : `${g(p.ensemble.mean)} ± ${g(p.ensemble.se ?? 0)}`)).join(', ');
  const a2 = r.agreement.ensemble;
  if (!agrees(a2)) edge.push(`Ensemble means at dt, dt/2, dt/4 differ${a2.spread === null ? '' : ` by ${apart(a2)}`} (${means}${unit}).`);
  else fine.push(`Ensemble means at dt, dt/2, dt/4 agree within ${apart(a2)} (${means}${unit}).`);
  const farOff = r.steps.reduce((a, p) => a + p.farOff, 0), total = r.steps.reduce((a, p) => a + p.ensemble.members, 0);
  if (farOff > 0) edge.push(`${farOff} of ${total} perturbed starts fail or end far from the others (over ${pct(FAR_OFF_FRACTION)} from the median).`);

  const verdict: Verdict = fell.length ? 'fell' : chaos.length ? 'chaotic' : edge.length ? 'knife-edge' : 'robust';
  const first = verdict === 'fell' ? fell : verdict === 'chaotic' ? chaos : verdict === 'knife-edge' ? edge : [];
  const rest = [fell, chaos, edge].filter((b) => b !== first).flat();
  return { verdict, reasons: [...first, ...rest, ...fine] };
}
