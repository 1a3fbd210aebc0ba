// What the analysis views share: their form fields, the parameter and variable menus, default
// ranges, number formats and colours, and the hook the browser tests read.
import type { BifurcationColumn, BifurcationOptions } from '../../analysis/bifurcation.ts';
import { getParam, type Files } from '../../analysis/parameter-path.ts';
import type { PhaseTrace } from '../../analysis/phase.ts';
import type { SweepOptions, SweepResult } from '../../analysis/sweep.ts';
import { variableUnit } from '../../analysis/variables.ts';
import { h } from '../app/dom.ts';
import type { AppContext } from '../app/context.ts';
import { paramUnit, parameterOptions, type GaitTrace } from './analysis-compute.ts';
import type { PeriodReport } from './analysis-phase.ts';

export const DEG = 180 / Math.PI;
export const BLUE = '#3f6fb5', ORANGE = '#d9822b', GREEN = '#2a9d55', RED = '#c0392b', PURPLE = '#7a4fb5', GREY = '#5a6270';
export const PERIOD_COLOURS: Record<number, string> = { 1: BLUE, 2: ORANGE, 4: GREEN, 8: PURPLE };

export interface BifurcationRun { creature: string; path: string; values: number[]; options: BifurcationOptions; columns: (BifurcationColumn | undefined)[]; done: boolean }
export interface SweepRun { path: string; values: number[]; options: SweepOptions; result: SweepResult | null; done: boolean }
/** The last results, on `window.windupAnalysis` for the browser tests. */
export interface AnalysisHook {
  joints: GaitTrace | null;
  sweep: SweepRun | null;
  bifurcation: BifurcationRun | null;
  phase: PhaseTrace | null;
  period: PeriodReport | null;
}
declare global {
  interface Window { windupAnalysis?: AnalysisHook }
}

/** A view of the panel: its part of the page and what it needs from it. */
export interface ViewContext {
  ctx: AppContext;
  hook: AnalysisHook;
  section: HTMLElement;
  visible: () => boolean; // the panel and this view are shown
}

export const files = (ctx: AppContext): Files => structuredClone(ctx.store.doc) as Files;
export const fmt = (v: number, p = 4) => (Number.isFinite(v) ? String(Number(v.toPrecision(p))) : '—');
export const pct = (v: number) => (Number.isFinite(v) ? `${(100 * v).toFixed(1)} %` : '—');

export interface NumField { input: HTMLInputElement; wrap: HTMLLabelElement }
export interface SelectField { input: HTMLSelectElement; wrap: HTMLLabelElement }

export function num(label: string, id: string, value: number, min: number, max: number, step: number | 'any' = 'any', title?: string): NumField {
  const input = h('input', { type: 'number', id, value, min, max, step, title });
  return { input, wrap: h('label', { class: 'field', for: id }, h('span', { text: label }), input) };
}

export function select(label: string, id: string): SelectField {
  const input = h('select', { id });
  return { input, wrap: h('label', { class: 'field', for: id }, h('span', { text: label }), input) };
}

export function fillParams(sel: HTMLSelectElement, f: Files, timingOnly: boolean): void {
  const keep = sel.value;
  sel.replaceChildren(...parameterOptions(f).filter((g) => !timingOnly || g.group === 'gait timing').map((g) =>
    h('optgroup', { label: g.group }, ...g.options.map((o) => h('option', { value: o.path, text: o.label })))));
  if ([...sel.options].some((o) => o.value === keep)) sel.value = keep;
}

export function fillVars(sel: HTMLSelectElement, names: string[], preferred: string): void {
  const keep = sel.value;
  sel.replaceChildren(...names.map((n) => h('option', { value: n, text: n })));
  sel.value = names.includes(keep) ? keep : names.includes(preferred) ? preferred : names[0];
}

/** A sensible range around the nominal value of a path. */
function defaultRange(f: Files, path: string): [number, number] {
  const v = getParam(f, path);
  const x = v.ok ? v.value : 1;
  if (path === 'period' || path.startsWith('durations')) return [x * 0.75, x * 1.25];
  if (path.includes('.mass')) return [x * 0.5, x * 2];
  return [0, x > 0 ? x * 2 : 1];
}

/** Sets a From / To pair to the default range of `path`. */
export function setRange(g: { from: { input: HTMLInputElement }; to: { input: HTMLInputElement } }, f: Files, path: string): void {
  const [a, b] = defaultRange(f, path);
  g.from.input.value = fmt(a);
  g.to.input.value = fmt(b);
}

export const label = (f: Files, path: string) => { const u = paramUnit(f, path); return `${path}${u ? ` (${u})` : ''}`; };
export const varLabel = (name: string) => { const u = variableUnit(name); return `${name}${u ? ` (${u})` : ''}`; };

/** A whole number from a field, clamped into [min, max] (empty: `fallback`); the field is set to the
 *  value used, and a note is added when that differs from what was typed. */
export function wholeIn(input: HTMLInputElement, label: string, min: number, max: number, fallback: number, notes: string[]): number {
  const typed = input.value.trim();
  const x = typed === '' ? fallback : Number(typed);
  const v = Number.isFinite(x) ? Math.max(min, Math.min(max, Math.round(x))) : fallback;
  if (String(v) !== typed) {
    notes.push(`${label} ${typed === '' ? 'empty' : typed} → ${v} (a whole number in ${min}–${max})`);
    input.value = String(v);
  }
  return v;
}

/** Runs `fn` 'delay' ms after the last call, if the view is shown then. */
export function debounced(delay: number, visible: () => boolean, fn: () => void): () => void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  return () => {
    if (timer) clearTimeout(timer);
    timer = setTimeout(() => { timer = null; if (visible()) fn(); }, delay);
  };
}
