// The creature panel: load a creature or gait file, edit the creature as JSON with live
// validation (errors name the field), and sliders for physical parameters (passive joints' kp and
// kd, link masses, ground friction and stiffness). A bad file or bad JSON never replaces the work.
import { decodeFileBytes, parseCreatureText, serialiseCreature } from '../../formats/index.ts';
import { MAX_FILE_BYTES } from '../../limits.ts';
import type { CreatureFile } from '../../formats/types.ts';
import { h } from '../app/dom.ts';
import { fitGait } from '../files/fit-gait.ts';
import { docFromText, fileTooLarge, textTooLarge } from '../files/import-file.ts';
import type { AppContext } from '../app/context.ts';

interface Param { label: string; unit: string; get(c: CreatureFile): number; set(c: CreatureFile, v: number): void }

function params(c: CreatureFile): Param[] {
  const out: Param[] = [
    { label: 'ground friction μ', unit: '', get: (x) => x.ground.friction, set: (x, v) => (x.ground.friction = v) },
    { label: 'ground stiffness', unit: 'N/m', get: (x) => x.ground.stiffness, set: (x, v) => (x.ground.stiffness = v) },
  ];
  c.joints.forEach((j, i) => {
    if (!j.passive) return;
    out.push({ label: `${j.name} kp`, unit: 'N·m/rad', get: (x) => x.joints[i].passive!.kp, set: (x, v) => (x.joints[i].passive!.kp = v) });
    out.push({ label: `${j.name} kd`, unit: 'N·m·s/rad', get: (x) => x.joints[i].passive!.kd, set: (x, v) => (x.joints[i].passive!.kd = v) });
  });
  c.links.forEach((l, i) => out.push({ label: `${l.name} mass`, unit: 'kg', get: (x) => x.links[i].mass, set: (x, v) => (x.links[i].mass = v) }));
  return out;
}

const fmt = (v: number) => (Math.abs(v) >= 100 ? v.toFixed(0) : Number(v.toPrecision(3)).toString());

export function initCreaturePanel(root: HTMLElement, ctx: AppContext): void {
  const { store, errors } = ctx;
  const file = h('input', { type: 'file', id: 'import-file', 'data-testid': 'import-file', accept: '.json,application/json',
    'aria-label': 'Load a creature or gait file (JSON)' });
  const text = h('textarea', { id: 'creature-json', 'data-testid': 'creature-json', spellcheck: 'false', rows: 14,
    'aria-label': 'Creature file as JSON', 'aria-describedby': 'errors' });
  const applyJson = h('button', { type: 'button', text: 'Apply JSON', disabled: true });
  const revert = h('button', { type: 'button', text: 'Revert', disabled: true });
  const jsonState = h('output', { class: 'status', text: '' });
  const sliders = h('div', { class: 'sliders' });
  root.append(
    h('h2', { text: 'Creature' }),
    h('label', { class: 'field', for: 'import-file' }, h('span', { text: 'Load a creature or gait file' }), file),
    h('h3', { text: 'Physical parameters' }), sliders,
    h('h3', { text: 'Creature JSON' }), text, h('div', { class: 'row' }, applyJson, revert, jsonState));

  file.addEventListener('change', async () => {
    const f = file.files?.[0];
    if (!f) return;
    file.value = '';
    // Refused from its size before it is read: a huge file must not fill the tab's memory.
    const big = fileTooLarge(f.size);
    if (big) { errors.show('import', [`${f.name} was not loaded; your work is unchanged:`, `  ${big}`]); return; }
    let r: ReturnType<typeof docFromText>;
    try {
      // Strict UTF-8: a damaged file is refused, never read with U+FFFD standing in for its bytes.
      const text = decodeFileBytes(new Uint8Array(await f.slice(0, MAX_FILE_BYTES + 1).arrayBuffer()));
      r = text.ok ? docFromText(text.value, store.doc) : text;
    } catch (e) {
      r = { ok: false, errors: [`cannot read the file (${e instanceof Error ? e.message : String(e)})`] };
    }
    // One source for all imports: a good file clears the errors of an earlier bad one.
    if (!r.ok) { errors.show('import', [`${f.name} was not loaded; your work is unchanged:`, ...r.errors.map((e) => `  ${e}`)]); return; }
    errors.clear('import');
    store.edit(`import ${f.name}`, (d) => { d.creature = r.value.creature; d.gait = r.value.gait; });
  });

  // JSON editor: validate as the user types; apply only a valid creature.
  let dirty = false;
  let timer: ReturnType<typeof setTimeout> | null = null;
  const validate = () => {
    const big = textTooLarge(text.value);
    const r: ReturnType<typeof parseCreatureText> = big ? { ok: false, errors: [big] } : parseCreatureText(text.value);
    if (r.ok) { errors.clear('creature JSON'); jsonState.value = dirty ? 'valid — not applied yet' : ''; }
    else { errors.show('creature JSON', r.errors); jsonState.value = `${r.errors.length} error${r.errors.length > 1 ? 's' : ''}`; }
    applyJson.disabled = !r.ok || !dirty;
    text.setAttribute('aria-invalid', String(!r.ok));
    return r;
  };
  text.addEventListener('input', () => {
    dirty = true;
    revert.disabled = false;
    if (timer) clearTimeout(timer);
    timer = setTimeout(validate, 200);
  });
  applyJson.addEventListener('click', () => {
    const r = validate();
    if (!r.ok) return;
    dirty = false;
    store.edit('edit creature JSON', (d) => { d.creature = r.value; d.gait = fitGait(r.value, d.gait); });
  });
  revert.addEventListener('click', () => { dirty = false; refreshText(); errors.clear('creature JSON'); });
  const refreshText = () => {
    if (dirty) return;
    text.value = serialiseCreature(store.doc.creature);
    text.setAttribute('aria-invalid', 'false');
    applyJson.disabled = true;
    revert.disabled = true;
    jsonState.value = '';
  };

  // Sliders on a log scale around the value the creature had when it was loaded: ×1/8 … ×8.
  let key = '';
  let bases: number[] = [];
  const buildSliders = () => {
    const c = store.doc.creature;
    const list = params(c);
    const k = `${c.name}|${list.map((p) => p.label).join(',')}`;
    if (k !== key) {
      key = k;
      bases = list.map((p) => p.get(c) || 1);
      sliders.replaceChildren(...list.map((p, i) => {
        const id = `param-${i}`;
        const input = h('input', { type: 'range', id, min: -3, max: 3, step: 0.05, 'aria-label': `${p.label}${p.unit ? ` (${p.unit})` : ''}` });
        const out = h('output', { for: id });
        input.addEventListener('input', () => {
          const v = Number((bases[i] * 2 ** Number(input.value)).toPrecision(4));
          store.edit(p.label, (d) => p.set(d.creature, v), `param:${p.label}`);
        });
        return h('div', { class: 'param' }, h('label', { for: id, text: p.label }), input, out);
      }));
    }
    list.forEach((p, i) => {
      const row = sliders.children[i] as HTMLElement;
      const v = p.get(c);
      row.querySelector('input')!.value = String(Math.log2(v / bases[i]));
      row.querySelector('output')!.value = `${fmt(v)} ${p.unit}`;
    });
  };
  store.subscribe(() => { refreshText(); buildSliders(); });
  refreshText();
  buildSliders();
}
