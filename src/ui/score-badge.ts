// The one place where a score's trust verdict is drawn: beside the optimiser's best score and on
// every gallery card. It takes a plain object so that the verdict module (robust / chaotic /
// knife-edge / fell, with its numbers) can feed it without the panels changing; until a result
// has been checked it draws nothing, so no number is presented as checked when it is not.
import { h } from './dom.ts';

export interface ScoreVerdict {
  verdict: string; // one word a user understands, e.g. "robust", "chaotic"
  details: string; // the numbers behind it, shown on hover
}

/** A small badge for `v`, or an empty placeholder when the result has not been checked. */
export function scoreBadge(v: ScoreVerdict | null | undefined): HTMLElement {
  if (!v) return h('span', { class: 'score-badge', 'data-verdict': 'unchecked', hidden: true });
  return h('span', { class: `score-badge verdict-${v.verdict.replace(/[^a-z-]/gi, '')}`, 'data-verdict': v.verdict, title: v.details, text: v.verdict });
}
