// What every panel is given: the document store, the live view, the error messages, the shipped
// entries, the pose editor and the trust verdicts. Its own module (types only), so that the panels
// and app/panels.ts, which starts them, do not import each other.
import type { PoseEditor } from '../editor/pose-editor.ts';
import type { Entry } from '../files/shipped.ts';
import type { Verdicts } from '../score/verdicts.ts';
import type { LiveView } from '../view/live-view.ts';
import type { ErrorBox } from './errors.ts';
import type { Store } from './store.ts';

export interface AppContext {
  store: Store;
  live: LiveView;
  errors: ErrorBox;
  entries: Entry[];
  editor: PoseEditor;
  verdicts: Verdicts; // trust verdicts in Web Workers, shared by the editor and the optimiser
}
