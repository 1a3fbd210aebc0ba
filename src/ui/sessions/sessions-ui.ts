// What the user sees of the autosave: notices under the error box (an entry kept aside, with
// "download it" and "discard it"; another tab open) and the Sessions list in the Files panel,
// where every kept session can be restored (one undoable step) or downloaded as it is stored.
import { download, h } from '../app/dom.ts';
import type { Doc, Store } from '../app/store.ts';
import type { SessionManager } from './session-manager.ts';
import { LEGACY_KEY, type SavedSession } from './autosave.ts';

/** One-line notices with their own buttons, each dismissable; one per source. */
export class Notices {
  readonly el = h('div', { class: 'notices', 'data-testid': 'session-notice', role: 'status', 'aria-live': 'polite' });
  private readonly lines = new Map<string, HTMLElement>();

  show(source: string, text: string, ...buttons: HTMLButtonElement[]): void {
    const dismiss = button('×', () => this.clear(source), { class: 'dismiss', 'aria-label': 'Dismiss this notice', title: 'Dismiss' });
    const line = h('div', { class: 'notice', 'data-source': source }, dismiss, h('span', { text }), ...buttons);
    this.lines.get(source)?.replaceWith(line);
    if (!this.lines.has(source)) this.el.append(line);
    this.lines.set(source, line);
  }

  clear(source: string): void {
    this.lines.get(source)?.remove();
    this.lines.delete(source);
  }
}

export function button(text: string, fn: () => void, attrs: Record<string, string> = {}): HTMLButtonElement {
  const b = h('button', { type: 'button', text, ...attrs });
  b.addEventListener('click', fn);
  return b;
}

const fileName = (key: string) => `windup-${key.replace(/[^a-zA-Z0-9.-]+/g, '-')}.json`;

/** Offers the stored text of `key` as a file, byte for byte. */
export function downloadEntry(sessions: SessionManager, key: string): void {
  const raw = sessions.raw(key);
  if (raw !== null) download(fileName(key), raw);
}

/** Reports each entry kept aside once, with the offer to download or discard it. */
export function reportKept(notices: Notices, sessions: SessionManager, kept: { key: string; errors: string[]; title?: string; savedAt?: string }[]): void {
  for (const k of kept) {
    const what = k.title ? `“${k.title}”` : 'A saved session';
    const when = k.savedAt && !Number.isNaN(Date.parse(k.savedAt)) ? ` (saved ${new Date(k.savedAt).toLocaleString()})` : '';
    const why = (k.errors[0] ?? '').replace(/^autosave: /, '') + (k.errors.length > 1 ? ` (+${k.errors.length - 1} more)` : '');
    const source = `kept:${k.key}`;
    notices.show(source, `${what}${when} could not be restored: ${why}. It is kept aside and will not be overwritten.`,
      button('Download it', () => downloadEntry(sessions, k.key), { 'data-testid': 'kept-download' }),
      button('Discard it', () => { if (sessions.discard(k.key)) notices.clear(source); }, { 'data-testid': 'kept-discard' }));
  }
}

export interface SessionsList {
  render(): void;
}

/** The Sessions section of the Files panel. `restore` loads a session into the editor (undoable). */
export function initSessionsList(root: HTMLElement, sessions: SessionManager, restore: (s: SavedSession) => void): SessionsList {
  const list = h('ul', { class: 'sessions', 'data-testid': 'sessions-list', 'aria-label': 'Saved sessions' });
  root.append(
    h('h3', { text: 'Sessions' }),
    h('p', { class: 'hint', text: 'Autosaved in this browser, newest first. Each tab saves its own session; restoring one is an undoable step.' }),
    list);
  // Drawn only while it can be seen: a save redraws it, and reading every entry per save is waste.
  let stale = false;
  const render = () => {
    if (!root.isConnected || root.closest('[hidden]')) { stale = true; return; }
    stale = false;
    const items = sessions.list().map((l) => {
      const when = l.ok ? new Date(l.session.savedAt).toLocaleString() : l.savedAt && !Number.isNaN(Date.parse(l.savedAt)) ? new Date(l.savedAt).toLocaleString() : '';
      const title = l.ok ? l.session.title : l.title ?? (l.key === LEGACY_KEY ? 'autosave of an earlier Windup' : '(unreadable)');
      const status = l.ok ? l.holder ?? '' : 'kept aside: ' + (l.errors[0] ?? '').replace(/^autosave: /, '');
      const buttons: HTMLButtonElement[] = [];
      if (l.ok && l.holder !== 'this tab') buttons.push(button('Restore', () => restore(l.session), { 'aria-label': `Restore ${title}` }));
      buttons.push(button('Download', () => downloadEntry(sessions, l.key), { 'aria-label': `Download ${title}` }));
      if (l.holder === null) buttons.push(button('Discard', () => { sessions.discard(l.key); render(); }, { 'aria-label': `Discard ${title}` }));
      return h('li', { class: l.ok ? 'session' : 'session kept', 'data-key': l.key },
        h('span', { class: 'session-title', text: title }),
        h('span', { class: 'session-meta', text: [when, status].filter(Boolean).join(' · ') }),
        h('span', { class: 'row' }, ...buttons));
    });
    list.replaceChildren(...(items.length ? items : [h('li', { class: 'hint', text: 'Nothing saved yet.' })]));
  };
  render();
  // Shown again (its panel's `hidden` goes): draw what changed meanwhile.
  new MutationObserver(() => { if (stale) render(); }).observe(root, { attributes: true, attributeFilter: ['hidden'] });
  return { render };
}

/** The document a saved session holds. */
export const docOf = (s: SavedSession): Doc => ({ creature: s.state.creature, gait: s.state.gait });

/** Restores a saved session into the store as one undoable step. */
export function restoreInto(store: Store, s: SavedSession): void {
  store.replace(docOf(s), `restore session “${s.title}”`);
}
