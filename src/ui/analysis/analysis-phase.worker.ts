// The phase/periodicity worker: only dispatches to analysis-phase.ts.
import { computePhase, type PhaseRequest } from './analysis-phase.ts';

addEventListener('message', (e: MessageEvent<{ id: number; req: PhaseRequest }>) => {
  const { id, req } = e.data;
  try {
    postMessage({ id, reply: computePhase(req) });
  } catch (err) {
    postMessage({ id, error: err instanceof Error ? err.message : String(err) });
  }
});
