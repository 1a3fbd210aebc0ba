// Build mode's small forms: the selected link (mass, rod or box, fragile, delete, duplicate,
// mirror), the selected joint (actuated or passive, gains, range, torque limit, rest angle) and the
// world (gravity, ground, dt). Each field asks for one designer edit when it changes; a field that
// does not hold a number is refused next to it and changes nothing.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { h } from '../app/dom.ts';
import type { Selection } from './build-canvas.ts';
import { copyLimb, deleteContact, deleteLink, densityOf, jointDeg, setJoint, setLink, setWorld, type Edit } from './designer.ts';
import { reroot, rerootGait } from './reroot.ts';
import { DEFAULT_LIMIT_DAMPING, DEFAULT_LIMIT_STIFFNESS } from '../../sim/model.ts';

/** One designer edit as one undo step; `gaitFor` replaces the usual refit of the gait (re-rooting). */
export type Apply = (label: string, edit: (c: CreatureFile) => Edit, after?: Selection, gaitFor?: (before: CreatureFile, gait: GaitFile) => GaitFile) => void;
/** Build mode's per-link "mass from density" switch (UI state, not in the file: the file keeps the mass). */
export interface DensityMode { has(link: string): boolean; set(link: string, on: boolean): void }

function field(key: string, label: string, value: number | undefined, apply: (v: number | null) => void, opts: { optional?: boolean; step?: string } = {}): HTMLElement {
  const input = h('input', { type: 'number', step: opts.step ?? 'any', 'data-testid': `build-field-${key}`, value: value ?? '' });
  const note = h('span', { class: 'field-note', role: 'status' });
  input.addEventListener('change', () => {
    const text = input.value.trim();
    if (text === '' && opts.optional) { note.textContent = ''; apply(null); return; }
    const v = Number(text);
    if (text === '' || !Number.isFinite(v)) { note.textContent = 'enter a number'; input.setAttribute('aria-invalid', 'true'); return; }
    note.textContent = '';
    input.removeAttribute('aria-invalid');
    apply(v);
  });
  return h('label', { class: 'field' }, h('span', { text: label }), input, note);
}

function button(text: string, fn: () => void, attrs: Record<string, string | boolean> = {}): HTMLButtonElement {
  const b = h('button', { type: 'button', text, ...attrs });
  b.addEventListener('click', fn);
  return b;
}

export function selectionForm(c: CreatureFile, sel: Selection, apply: Apply, density: DensityMode): HTMLElement[] {
  if (sel?.kind === 'joint') return jointForm(c, sel.name, apply);
  const name = sel?.kind === 'link' ? sel.name : sel?.kind === 'contact' ? sel.link : null;
  const link = c.links.find((l) => l.name === name);
  if (!link) return [h('p', { class: 'hint', text: 'Click a link or a joint to edit it. Drag from a link to draw a child link from that point.' })];
  const isRoot = link.name === c.root;
  const shape = h('select', { 'data-testid': 'build-field-shape' }, h('option', { value: 'rod', text: 'rod' }), h('option', { value: 'box', text: 'box' }));
  shape.value = link.height ? 'box' : 'rod';
  // A new shape keeps the mass (a density in kg/m and one in kg/m² are not the same number).
  shape.addEventListener('change', () => apply(`${link.name} shape`, (x) => setLink(x, link.name, { height: shape.value === 'box' ? Math.max(0.005, Number((link.length / 6).toFixed(3))) : null })));
  const byDensity = density.has(link.name);
  const densityBox = h('input', { type: 'checkbox', 'data-testid': 'build-field-by-density', checked: byDensity });
  densityBox.addEventListener('change', () => density.set(link.name, densityBox.checked));
  const unit = link.height ? 'kg/m²' : 'kg/m';
  const massField = byDensity
    ? field('density', `density (${unit})`, densityOf(link), (v) => apply(`${link.name} density`, (x) => setLink(x, link.name, { density: v! })))
    : field('mass', 'mass (kg)', link.mass, (v) => apply(`${link.name} mass`, (x) => setLink(x, link.name, { mass: v! })));
  const fragile = h('input', { type: 'checkbox', 'data-testid': 'build-field-fragile', checked: !!link.fragile });
  fragile.addEventListener('change', () => apply(`${link.name} fragile`, (x) => setLink(x, link.name, { fragile: fragile.checked })));
  const out: HTMLElement[] = [
    h('h3', { text: `Link “${link.name}”${isRoot ? ' (root)' : ''} · ${(link.length * 100).toFixed(1)} cm` }),
    h('div', { class: 'grid build-grid' },
      massField,
      h('label', { class: 'check', title: `the mass follows the length${link.height ? ' and height' : ''}` }, densityBox, ` mass from density${byDensity ? ` (${(link.mass * 1000).toPrecision(3)} g)` : ''}`),
      h('label', { class: 'field' }, h('span', { text: 'shape' }), shape),
      ...(link.height ? [field('height', 'height (m)', link.height, (v) => apply(`${link.name} height`, (x) => setLink(x, link.name, byDensity ? { height: v!, density: densityOf(link) } : { height: v! })))] : []),
      h('label', { class: 'check' }, fragile, ' fragile')),
    h('div', { class: 'row' },
      button('Delete link', () => apply(`delete ${link.name}`, (x) => deleteLink(x, link.name), null), { disabled: isRoot, 'data-testid': 'build-delete' }),
      button('Duplicate limb', () => apply(`duplicate ${link.name}`, (x) => copyLimb(x, link.name, 'duplicate')), { disabled: isRoot }),
      button('Mirror limb', () => apply(`mirror ${link.name}`, (x) => copyLimb(x, link.name, 'mirror')), { disabled: isRoot }),
      button('Make root', () => apply(`root ${link.name}`, (x) => reroot(x, link.name), undefined, (before, g) => rerootGait(before, link.name, g)),
        { disabled: isRoot, 'data-testid': 'build-make-root', title: 'the tree hangs from this link; the pose stays where it is' })),
    h('p', { class: 'hint', text: `${(link.contacts ?? []).length} contact point(s). Click the selected link to add one (it snaps to ends and corners); drag a ringed contact to move it; drag the square handle to move the link's end, the round one to move its start (along its parent${isRoot ? '; the root\'s moves the whole toy' : ''}).` }),
  ];
  if (sel?.kind === 'contact') {
    const i = sel.index;
    out.push(h('div', { class: 'row' }, button(`Delete contact ${i + 1}`, () => apply(`delete contact of ${link.name}`, (x) => deleteContact(x, link.name, i), { kind: 'link', name: link.name }), { 'data-testid': 'build-delete-contact' })));
  }
  return out;
}

function jointForm(c: CreatureFile, name: string, apply: Apply): HTMLElement[] {
  const j = c.joints.find((x) => x.name === name);
  if (!j) return [];
  const kind = h('select', { 'data-testid': 'build-field-kind' }, h('option', { value: 'actuated', text: 'actuated (a motor)' }), h('option', { value: 'passive', text: 'passive (a spring)' }));
  kind.value = j.actuator ? 'actuated' : 'passive';
  kind.addEventListener('change', () => apply(`${name} ${kind.value}`, (x) => setJoint(x, name, { actuated: kind.value === 'actuated' })));
  const g = j.actuator ?? j.passive!;
  const set = (key: string, props: (v: number | null) => Parameters<typeof setJoint>[2]) => (v: number | null) => apply(`${name} ${key}`, (x) => setJoint(x, name, props(v)));
  const fields = [
    h('label', { class: 'field wide' }, h('span', { text: 'kind' }), kind),
    field('kp', 'kp (N·m/rad)', g.kp, set('kp', (v) => ({ kp: v! }))),
    field('kd', 'kd (N·m·s/rad)', g.kd, set('kd', (v) => ({ kd: v! }))),
  ];
  if (j.actuator) fields.push(
    field('min', 'range min (°)', j.actuator.minDeg, set('range', (v) => ({ minDeg: v! }))),
    field('max', 'range max (°)', j.actuator.maxDeg, set('range', (v) => ({ maxDeg: v! }))),
    field('torque', 'max torque (N·m, blank: none)', j.actuator.maxTorque, set('max torque', (v) => ({ maxTorque: v })), { optional: true }));
  else fields.push(field('rest', 'rest angle (°)', j.passive!.restDeg, set('rest angle', (v) => ({ restDeg: v! }))));
  // Hard limits (the file's `limits`): a stiff spring-damper beyond them, whatever the motor does.
  const limited = h('input', { type: 'checkbox', 'data-testid': 'build-field-limits', checked: !!j.limits });
  limited.addEventListener('change', () => apply(`${name} hard limits`, (x) => setJoint(x, name, { limits: limited.checked ? {} : null })));
  fields.push(h('label', { class: 'check wide' }, limited, ' hard limits'));
  if (j.limits) fields.push(
    field('limit-min', 'hard limit min (°)', j.limits.minDeg, set('hard limits', (v) => ({ limits: { minDeg: v! } }))),
    field('limit-max', 'hard limit max (°)', j.limits.maxDeg, set('hard limits', (v) => ({ limits: { maxDeg: v! } }))),
    field('limit-k', `limit stiffness (N·m/rad, blank: ${DEFAULT_LIMIT_STIFFNESS})`, j.limits.stiffness, set('hard limits', (v) => ({ limits: { stiffness: v } })), { optional: true }),
    field('limit-d', `limit damping (N·m·s/rad, blank: ${DEFAULT_LIMIT_DAMPING})`, j.limits.damping, set('hard limits', (v) => ({ limits: { damping: v } })), { optional: true }));
  return [
    h('h3', { text: `Joint “${name}” · ${j.parent} → ${j.child} · drawn at ${jointDeg(c, j)}°` }),
    h('div', { class: 'grid build-grid' }, ...fields),
  ];
}

export function worldForm(c: CreatureFile, apply: Apply): HTMLElement {
  const set = (key: string, props: (v: number) => Parameters<typeof setWorld>[1]) => (v: number | null) => apply(key, (x) => setWorld(x, props(v!)));
  return h('div', { class: 'grid build-grid' },
    field('gravity', 'gravity (m/s²)', c.gravity, set('gravity', (v) => ({ gravity: v }))),
    field('stiffness', 'ground stiffness (N/m)', c.ground.stiffness, set('ground stiffness', (v) => ({ stiffness: v }))),
    field('damping', 'ground damping (N·s/m)', c.ground.damping, set('ground damping', (v) => ({ damping: v }))),
    field('friction', 'friction μ', c.ground.friction, set('ground friction', (v) => ({ friction: v }))),
    field('dt', 'time step dt (s)', c.simulation.dt, set('time step', (v) => ({ dt: v }))));
}
