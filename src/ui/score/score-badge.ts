// The one place where a score's trust verdict is drawn: beside the editor's score, the optimiser's
// best score and on every gallery card. It takes a plain object (src/ui/verdicts.ts makes it from
// a trust report: robust / knife-edge / chaotic / fell, "checking…" while it runs); without one it
// draws nothing, so no number is presented as checked when it is not.
import { h } from '../app/dom.ts';

export interface ScoreVerdict {
  verdict: string; // one word a user understands, e.g. "robust", "chaotic"
  details: string; // the numbers behind it, shown on hover
  summary?: string; // the verdict's numbers as JSON (trustSummary), for tests and copy-paste
}

/** A small badge for `v`, or an empty placeholder when the result has not been checked. */
export function scoreBadge(v: ScoreVerdict | null | undefined): HTMLElement {
  if (!v) return h('span', { class: 'score-badge', 'data-verdict': 'unchecked', 'data-testid': 'verdict', hidden: true });
  const word = v.verdict.replace(/[^a-z-]/gi, '');
  const b = h('span', { class: `score-badge verdict-${word}`, 'data-verdict': word, 'data-testid': 'verdict', title: v.details, text: v.verdict });
  if (v.summary) b.dataset.summary = v.summary;
  // Not robust: a mark that survives a glance and a grey-scale print, not only a colour.
  if (word !== 'robust' && word !== 'checking') b.textContent = `⚠ ${v.verdict}`;
  return b;
}
