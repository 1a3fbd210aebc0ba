// Build mode's small forms: the selected link (mass, rod or box, fragile, delete, duplicate,
// mirror), the selected joint (actuated or passive, gains, range, torque limit, rest angle) and the
// world (gravity, ground, dt). Each field asks for one designer edit when it changes; a field that
// does not hold a number is refused next to it and changes nothing.
import type { CreatureFile } from '../../formats/types.ts';
import { h } from '../app/dom.ts';
import type { Selection } from './build-canvas.ts';
import { copyLimb, deleteContact, deleteLink, jointDeg, setJoint, setLink, setWorld, type Edit } from './designer.ts';

export type Apply = (label: string, edit: (c: CreatureFile) => Edit, after?: Selection) => void;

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

export function selectionForm(c: CreatureFile, sel: Selection, apply: Apply): HTMLElement[] {
  if (sel?.kind === 'joint') return jointForm(c, sel.name, apply);
  const name = sel?.kind === 'link' ? sel.name : sel?.kind === 'contact' ? sel.link : null;
  const link = c.links.find((l) => l.name === name);
  if (!link) return [h('p', { class: 'hint', text: 'Click a link or a joint to edit it. Drag from a link to draw a child link from that point.' })];
  const isRoot = link.name === c.root;
  const shape = h('select', { 'data-testid': 'build-field-shape' }, h('option', { value: 'rod', text: 'rod' }), h('option', { value: 'box', text: 'box' }));
  shape.value = link.height ? 'box' : 'rod';
  shape.addEventListener('change', () => apply(`${link.name} shape`, (x) => setLink(x, link.name, { height: shape.value === 'box' ? Math.max(0.005, Number((link.length / 6).toFixed(3))) : null })));
  const fragile = h('input', { type: 'checkbox', 'data-testid': 'build-field-fragile', checked: !!link.fragile });
  fragile.addEventListener('change', () => apply(`${link.name} fragile`, (x) => setLink(x, link.name, { fragile: fragile.checked })));
  const out: HTMLElement[] = [
    h('h3', { text: `Link “${link.name}”${isRoot ? ' (root)' : ''} · ${(link.length * 100).toFixed(1)} cm` }),
    h('div', { class: 'grid build-grid' },
      field('mass', 'mass (kg)', link.mass, (v) => apply(`${link.name} mass`, (x) => setLink(x, link.name, { mass: v! }))),
      h('label', { class: 'field' }, h('span', { text: 'shape' }), shape),
      ...(link.height ? [field('height', 'height (m)', link.height, (v) => apply(`${link.name} height`, (x) => setLink(x, link.name, { height: v! })))] : []),
      h('label', { class: 'check' }, fragile, ' fragile')),
    h('div', { class: 'row' },
      button('Delete link', () => apply(`delete ${link.name}`, (x) => deleteLink(x, link.name), null), { disabled: isRoot, 'data-testid': 'build-delete' }),
      button('Duplicate limb', () => apply(`duplicate ${link.name}`, (x) => copyLimb(x, link.name, 'duplicate')), { disabled: isRoot }),
      button('Mirror limb', () => apply(`mirror ${link.name}`, (x) => copyLimb(x, link.name, 'mirror')), { disabled: isRoot })),
    h('p', { class: 'hint', text: `${(link.contacts ?? []).length} contact point(s). Click the selected link to add one (it snaps to ends and corners); drag a ringed contact to move it; drag the square handle to move the link's end.` }),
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
