// The editor's score carries its trust verdict ("0.291 m · robust"): the same 4-s trial the score
// is, checked in the analysis workers after edits settle; an edit cancels the check in flight.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { scoreBadge } from './score-badge.ts';
import { TRIAL_SECONDS } from './trial-score.ts';
import { CHECKING, unchecked, verdictBadge, type Verdicts } from './verdicts.ts';

/** Shows `checking…` at once and the verdict of the latest gait when it arrives. */
export function makeEditorVerdict(slot: HTMLElement, verdicts: Verdicts, delayMs = 300): (c: CreatureFile, g: GaitFile) => void {
  let current: AbortController | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;
  return (c, g) => {
    current?.abort();
    if (timer) clearTimeout(timer);
    const me = new AbortController();
    current = me;
    slot.replaceChildren(scoreBadge(CHECKING));
    timer = setTimeout(() => {
      timer = null;
      verdicts.check(c, g, { duration: TRIAL_SECONDS }, me.signal).then(
        (r) => { if (current === me) slot.replaceChildren(scoreBadge(verdictBadge(r, 'of the 4-s score shown'))); },
        (e: Error) => { if (current === me && e.name !== 'AbortError') slot.replaceChildren(scoreBadge(unchecked(`No verdict: ${e.message}`))); });
    }, delayMs);
  };
}
