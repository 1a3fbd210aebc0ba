// The Build tab (issue 10 items 1 and 3): while it is open the live view is paused and covered by
// the build canvas, showing the creature at its initial pose. Every edit is one undo step through
// the store (the gait is refitted to the new joints with fitGait); an edit the schema refuses
// changes nothing and names, and highlights, the link or joint at fault. After each edit the stand
// test runs (debounced). "New" starts a blank page: it holds no creature until the first link is
// drawn, so the store's document stays the last valid creature meanwhile. "Wind it up" opens the
// Optimise tab and starts a short random phase for the creature.
import { serialiseCreature } from '../../formats/index.ts';
import type { CreatureFile, GaitFile, Vec2 } from '../../formats/types.ts';
import { download, h } from '../app/dom.ts';
import { fitGait } from '../files/fit-gait.ts';
import type { OptimiseSettings } from '../optimise/optimise-panel.ts';
import { entryLabel } from '../files/shipped.ts';
import type { AppContext } from '../app/context.ts';
import { BuildCanvas, type Selection } from './build-canvas.ts';
import { selectionForm, worldForm, type Apply, type DensityMode } from './build-form.ts';
import { addChild, deleteContact, deleteLink, densityOf, jointDeg, moveEnd, moveStart, newCreature, putContact, setJoint, type Edit } from './designer.ts';
import { makeStandTester } from './stand-test.ts';

const STAND_DEBOUNCE_MS = 150;
/** "Wind it up": a short random phase, the gallery its result (the Optimise panel's fields). */
export const WIND_UP_SETTINGS = { random: 24, keep: 6, from: 'random', trials: 0, runs: 1 };
const NEW_NAME = 'my toy';
const slug = (s: string) => s.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'creature';

/** The gait's first pose takes each joint's angle where the drawing changed it (a new joint, a moved
 *  end), so that the stand test holds what is drawn. Other poses are the gait's own. */
function holdDrawn(before: CreatureFile, after: CreatureFile, gait: GaitFile): GaitFile {
  const pose = gait.poses[0];
  if (!pose) return gait;
  for (const j of after.joints) {
    if (!j.actuator) continue;
    const old = before.joints.find((x) => x.name === j.name);
    const deg = jointDeg(after, j);
    if (old && jointDeg(before, old) === deg) continue;
    pose[j.name] = Math.min(j.actuator.maxDeg, Math.max(j.actuator.minDeg, deg));
  }
  return gait;
}

export function initBuildPanel(root: HTMLElement, ctx: AppContext, settings: OptimiseSettings): void {
  const { store, live } = ctx;
  let blank = false;
  let shownName = store.doc.creature.name; // the creature the build canvas shows (a new one refits)
  let selection: Selection = null;
  const densityLinks = new Set<string>(); // links whose mass follows their density (UI state)
  const density: DensityMode = { has: (l) => densityLinks.has(l), set: (l, on) => { if (on) densityLinks.add(l); else densityLinks.delete(l); refresh(); } };
  const canvas = new BuildCanvas(live.canvas, {
    drawRoot: (a, b) => {
      if (!blank) return;
      // A name of its own, so that it never passes for the creature it replaces (or a shipped one).
      const taken = new Set([store.doc.creature.name.toLowerCase(), ...ctx.entries.map((e) => entryLabel(e))]);
      let name = NEW_NAME;
      for (let i = 2; taken.has(name); i++) name = `${NEW_NAME} ${i}`;
      const r = newCreature(name, a, b);
      if (!r.ok) return showError(r);
      blank = false;
      shownName = r.creature.name; // drawn here: the view stays where it was drawn
      selection = null; // nothing selected: a drag from the new link's tip draws the next one
      store.edit('new creature', (d) => { d.creature = r.creature; d.gait = fitGait(r.creature, null); });
    },
    drawChild: (parent, a, b) => apply('add link', (c) => addChild(c, parent, a, b), 'new-child'),
    // In density mode the mass follows the new length at the link's density.
    moveEnd: (link, b: Vec2) => apply(`move ${link}`, (c) => { const l = c.links.find((x) => x.name === link); return moveEnd(c, link, b, l && densityLinks.has(link) ? densityOf(l) : undefined); }),
    moveStart: (link, w: Vec2) => apply(`move start of ${link}`, (c) => moveStart(c, link, w)),
    moveContact: (link, i, w) => apply(`move contact of ${link}`, (c) => putContact(c, link, i, w)),
    addContact: (link, w) => apply(`add contact to ${link}`, (c) => putContact(c, link, -1, w), { kind: 'link', name: link }),
    setRange: (joint, end, deg) => apply(`${joint} range`, (c) => setJoint(c, joint, { [end]: deg })),
    deleteSelected: () => {
      const s = selection;
      if (s?.kind === 'contact') apply(`delete contact of ${s.link}`, (c) => deleteContact(c, s.link, s.index), { kind: 'link', name: s.link });
      else if (s?.kind === 'link') apply(`delete ${s.name}`, (c) => deleteLink(c, s.name), null);
    },
    select: (s) => { selection = s; refresh(); },
  });
  canvas.el.hidden = true;
  live.canvas.after(canvas.el);

  const newButton = h('button', { type: 'button', 'data-testid': 'build-new', text: 'New' });
  const exportButton = h('button', { type: 'button', 'data-testid': 'export-creature', text: 'Export' });
  const windUp = h('button', { type: 'button', class: 'primary', 'data-testid': 'wind-up', text: 'Wind it up' });
  const stand = h('output', { class: 'status stand-test', 'data-testid': 'stand-test', 'data-status': '' });
  const error = h('p', { class: 'build-error', 'data-testid': 'build-error', role: 'alert' });
  const form = h('div', { class: 'build-form' });
  const world = h('div', {});
  root.append(
    h('h2', { text: 'Build' }),
    h('div', { class: 'row' }, newButton, exportButton, windUp),
    h('p', { class: 'hint', text: 'Drag on empty ground to draw the first link; drag from any point of a link to draw a child (its joint gets a motor). Snaps to 1 cm and 15°; hold Alt to draw freely.' }),
    h('p', { class: 'stand-line' }, 'Stand test: ', stand), error,
    form, h('h3', { text: 'World' }), world);

  function showError(e: Extract<Edit, { ok: false }>): void {
    error.textContent = e.error;
    canvas.fault = e.link ?? null;
    canvas.faultJoint = e.joint ?? null;
    canvas.render();
  }

  /** One undo step, or (refused) the error and nothing changed. `after`: the selection it leaves. */
  function apply(label: string, op: (c: CreatureFile) => Edit, after?: Selection | 'new-child', gaitFor?: (before: CreatureFile, g: GaitFile) => GaitFile): void {
    if (blank) return;
    const r = op(store.doc.creature);
    // Refused: the forms go back to the document's values, so a field never shows a number that
    // is not the creature's; the error line says what was refused.
    if (!r.ok) { refresh(); return showError({ ...r, error: `${r.error} — not applied` }); }
    error.textContent = '';
    canvas.fault = null;
    canvas.faultJoint = null;
    if (after === 'new-child') selection = null; // as after the root: the next drag can start at its tip
    else if (after !== undefined) selection = after;
    const before = store.doc.creature;
    store.edit(label, (d) => { d.creature = r.creature; d.gait = gaitFor ? fitGait(r.creature, gaitFor(before, d.gait)) : holdDrawn(before, r.creature, fitGait(r.creature, d.gait)); });
  }
  const applyForm: Apply = (label, op, after, gaitFor) => apply(label, op, after, gaitFor);

  const runStand = makeStandTester((r, ms) => {
    if (blank) return;
    stand.value = r.message;
    stand.dataset.status = r.stands ? 'stands' : 'falls';
    stand.dataset.ms = ms.toFixed(1);
    stand.title = `2-s trial with the gait's first pose held (${ms.toFixed(0)} ms, in a worker)`;
    if (!error.textContent) { canvas.fault = r.stands ? null : r.link ?? null; canvas.faultJoint = r.stands ? null : r.joint ?? null; canvas.render(); }
  }, STAND_DEBOUNCE_MS);
  function scheduleStand(): void {
    stand.value = 'testing…';
    stand.dataset.status = '';
    runStand(store.doc.creature, store.doc.gait);
  }

  const isOpen = () => !root.hidden;
  function refresh(refit = false): void {
    if (!isOpen()) return;
    const c = store.doc.creature;
    if (blank) {
      canvas.show(null);
      form.replaceChildren(h('p', { class: 'hint', text: 'A blank page: drag on the ground to draw the first link (the root). Until then the previous creature stays the document.' }));
      world.replaceChildren();
      stand.value = '';
      stand.dataset.status = '';
      return;
    }
    // A selection the document no longer has (undo, another creature) is dropped.
    const s = selection;
    if (s && (s.kind === 'joint' ? !c.joints.some((j) => j.name === s.name) : !c.links.some((l) => l.name === (s.kind === 'link' ? s.name : s.link)))) selection = null;
    if (s?.kind === 'contact' && !c.links.find((l) => l.name === s.link)?.contacts?.[s.index]) selection = { kind: 'link', name: s.link };
    for (const l of densityLinks) if (!c.links.some((x) => x.name === l)) densityLinks.delete(l); // a later link of that name starts by mass
    canvas.selection = selection;
    canvas.show(c, refit);
    form.replaceChildren(...selectionForm(c, selection, applyForm, density));
    world.replaceChildren(worldForm(c, applyForm));
  }

  store.subscribe((doc, change) => {
    if (change !== 'edit') { error.textContent = ''; canvas.fault = null; canvas.faultJoint = null; }
    // Another creature (the menu, a file, a link) gets a fresh view, as the live view does.
    const other = doc.creature.name !== shownName;
    shownName = doc.creature.name;
    if (!isOpen()) return;
    blank = false; // any new document (a creature picked, an undo) ends a blank page
    refresh(other || change === 'load');
    scheduleStand();
  });

  // Opening and closing the tab (bindTabs sets `hidden`): pause the live view and cover it.
  let wasOpen = false;
  const sync = () => {
    const open = isOpen();
    if (open === wasOpen) return;
    wasOpen = open;
    canvas.el.hidden = !open;
    if (open) {
      const play = document.getElementById('play');
      if (live.playing) play?.click();
      live.restart(false);
      refresh(true);
      scheduleStand();
    } else blank = false;
  };
  new MutationObserver(sync).observe(root, { attributes: true, attributeFilter: ['hidden'] });
  sync(); // the autosave may have opened the tab before this panel was built

  newButton.addEventListener('click', () => {
    blank = true;
    selection = null;
    error.textContent = '';
    canvas.fault = null;
    canvas.faultJoint = null;
    refresh();
  });
  exportButton.addEventListener('click', () => download(`${slug(store.doc.creature.name)}.json`, serialiseCreature(store.doc.creature)));
  windUp.addEventListener('click', () => void windItUp());

  async function windItUp(): Promise<void> {
    if (blank) { error.textContent = 'draw a creature first'; return; }
    document.getElementById('tab-optimise')?.click();
    const stop = document.querySelector<HTMLButtonElement>('[data-testid="optimise-stop"]');
    const start = document.querySelector<HTMLButtonElement>('[data-testid="optimise-start"]');
    if (stop && !stop.disabled) stop.click();
    // The search ends asynchronously; Start comes back when it has.
    for (let i = 0; i < 100 && start?.disabled; i++) await new Promise((r) => setTimeout(r, 50));
    settings.set(WIND_UP_SETTINGS);
    start?.click();
  }
}
