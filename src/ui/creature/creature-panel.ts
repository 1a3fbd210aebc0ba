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
  const file = h('input', { type: 'file', id: 'import-file', 'data-testid': 'import-file', accept: '.json,application/json',
    'aria-label': 'Load a creature or gait file (JSON)' });
  const fileField = h('label', { class: 'field', for: 'import-file' }, h('span', { text: 'Load a creature or gait file' }), file);
  const sliders = h('div', { class: 'sliders' });
  const json = new JsonEditor(ctx);
  root.append(h('h2', { text: 'Creature' }), fileField, h('h3', { text: 'Physical parameters' }), sliders, h('h3', { text: 'Creature JSON' }), ...json.elements);
  bindImport(file, fileField, ctx);
  const buildSliders = sliderBuilder(sliders, ctx);
  ctx.store.subscribe(() => { json.refresh(); buildSliders(); });
  json.refresh();
  buildSliders();
}

/** A file chosen is read and, if valid, replaces the document (one undo step); its errors appear
 *  right under the file field. */
function bindImport(file: HTMLInputElement, anchor: HTMLElement, ctx: AppContext): void {
  const { store, errors } = ctx;
  file.addEventListener('change', async () => {
    const f = file.files?.[0];
    if (!f) return;
    file.value = '';
    // Refused from its size before it is read: a huge file must not fill the tab's memory.
    const big = fileTooLarge(f.size);
    if (big) { errors.show('import', [`${f.name} was not loaded; your work is unchanged:`, `  ${big}`], anchor); return; }
    let r: ReturnType<typeof docFromText>;
    try {
      // Strict UTF-8: a damaged file is refused, never read with U+FFFD standing in for its bytes.
      const text = decodeFileBytes(new Uint8Array(await f.slice(0, MAX_FILE_BYTES + 1).arrayBuffer()));
      r = text.ok ? docFromText(text.value, store.doc) : text;
    } catch (e) {
      r = { ok: false, errors: [`cannot read the file (${e instanceof Error ? e.message : String(e)})`] };
    }
    // One source for all imports: a good file clears the errors of an earlier bad one.
    if (!r.ok) { errors.show('import', [`${f.name} was not loaded; your work is unchanged:`, ...r.errors.map((e) => `  ${e}`)], anchor); return; }
    errors.clear('import');
    store.edit(`import ${f.name}`, (d) => { d.creature = r.value.creature; d.gait = r.value.gait; });
  });
}

/** The JSON editor: validates as the user types (its errors right under it), applies only a valid creature. */
class JsonEditor {
  private readonly text = h('textarea', { id: 'creature-json', 'data-testid': 'creature-json', spellcheck: 'false', rows: 14,
    'aria-label': 'Creature file as JSON', 'aria-describedby': 'creature-json-state' });
  private readonly apply = h('button', { type: 'button', text: 'Apply JSON', disabled: true });
  private readonly revert = h('button', { type: 'button', text: 'Revert', disabled: true });
  private readonly state = h('output', { class: 'status', id: 'creature-json-state', text: '' });
  private readonly row = h('div', { class: 'row' }, this.apply, this.revert, this.state);
  readonly elements = [this.text, this.row];
  private dirty = false;
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly ctx: AppContext) {
    this.text.addEventListener('input', () => {
      this.dirty = true;
      this.revert.disabled = false;
      if (this.timer) clearTimeout(this.timer);
      this.timer = setTimeout(() => this.validate(), 200);
    });
    this.apply.addEventListener('click', () => {
      const r = this.validate();
      if (!r.ok) return;
      this.dirty = false;
      ctx.store.edit('edit creature JSON', (d) => { d.creature = r.value; d.gait = fitGait(r.value, d.gait); });
    });
    this.revert.addEventListener('click', () => { this.dirty = false; this.refresh(); ctx.errors.clear('creature JSON'); });
  }

  private validate(): ReturnType<typeof parseCreatureText> {
    const { errors } = this.ctx;
    const big = textTooLarge(this.text.value);
    const r: ReturnType<typeof parseCreatureText> = big ? { ok: false, errors: [big] } : parseCreatureText(this.text.value);
    if (r.ok) { errors.clear('creature JSON'); this.state.value = this.dirty ? 'valid — not applied yet' : ''; }
    else { errors.show('creature JSON', r.errors, this.row); this.state.value = `${r.errors.length} error${r.errors.length > 1 ? 's' : ''}`; }
    this.apply.disabled = !r.ok || !this.dirty;
    this.text.setAttribute('aria-invalid', String(!r.ok));
    return r;
  }

  /** Shows the document's creature, unless the user is editing the text. */
  refresh(): void {
    if (this.dirty) return;
    this.text.value = serialiseCreature(this.ctx.store.doc.creature);
    this.text.setAttribute('aria-invalid', 'false');
    this.apply.disabled = true;
    this.revert.disabled = true;
    this.state.value = '';
  }
}

/** Sliders on a log scale around the value the creature had when it was loaded: ×1/8 … ×8. */
function sliderBuilder(sliders: HTMLElement, ctx: AppContext): () => void {
  const { store } = ctx;
  let key = '';
  let bases: number[] = [];
  const row = (p: Param, i: number) => {
    const id = `param-${i}`;
    const input = h('input', { type: 'range', id, min: -3, max: 3, step: 0.05, 'aria-label': `${p.label}${p.unit ? ` (${p.unit})` : ''}` });
    const out = h('output', { for: id });
    input.addEventListener('input', () => {
      const v = Number((bases[i] * 2 ** Number(input.value)).toPrecision(4));
      store.edit(p.label, (d) => p.set(d.creature, v), `param:${p.label}`);
    });
    return h('div', { class: 'param' }, h('label', { for: id, text: p.label }), input, out);
  };
  return () => {
    const c = store.doc.creature;
    const list = params(c);
    const k = `${c.name}|${list.map((p) => p.label).join(',')}`;
    if (k !== key) {
      key = k;
      bases = list.map((p) => p.get(c) || 1);
      sliders.replaceChildren(...list.map(row));
    }
    list.forEach((p, i) => {
      const el = sliders.children[i] as HTMLElement;
      const v = p.get(c);
      el.querySelector('input')!.value = String(Math.log2(v / bases[i]));
      el.querySelector('output')!.value = `${fmt(v)} ${p.unit}`;
    });
  };
}
