// The view settings that the autosave keeps besides the document: the open panel and the live
// view's speed, strobe and forces switches. Read from and written to the controls themselves.
import { byId } from './dom.ts';

export function readUi(): Record<string, unknown> {
  return {
    tab: document.querySelector('[role="tab"][aria-selected="true"]')?.id,
    speed: Number(byId<HTMLInputElement>('speed').value),
    strobe: byId<HTMLInputElement>('strobe').checked,
    forces: byId<HTMLInputElement>('forces').checked,
  };
}

/** Sets the controls and fires their events, so that the app reacts as to the user. */
export function applyUi(ui: Record<string, unknown>, showTab: (id: string) => void): void {
  if (typeof ui.tab === 'string' && document.getElementById(ui.tab)?.getAttribute('role') === 'tab') showTab(ui.tab);
  const speed = byId<HTMLInputElement>('speed');
  if (typeof ui.speed === 'number' && ui.speed >= 0.1 && ui.speed <= 2) {
    speed.value = String(ui.speed);
    speed.dispatchEvent(new Event('input'));
  }
  for (const id of ['strobe', 'forces'] as const) {
    const box = byId<HTMLInputElement>(id);
    if (typeof ui[id] === 'boolean' && box.checked !== ui[id]) {
      box.checked = ui[id] as boolean;
      box.dispatchEvent(new Event('change'));
    }
  }
}

/** Calls `fn` whenever one of those settings changes. */
export function onUiChange(fn: () => void): void {
  document.querySelector('.toolbar')!.addEventListener('change', fn);
  document.querySelector('.tabs')!.addEventListener('click', fn);
}
