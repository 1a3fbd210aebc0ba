// The stand-test worker: a 9-link toy's 2-s trial took 220 ms in Node on the shared machine (a
// 3-link one 1–90 ms), too long for the main thread after every edit, so it runs here. Only
// dispatches; the test is stand-test.ts, the same code the inline fallback runs.
import type { CreatureFile, GaitFile } from '../../formats/types.ts';
import { standTest, type StandResult } from './stand-test.ts';

export interface StandRequest { id: number; creature: CreatureFile; gait: GaitFile }
export interface StandReply { id: number; result: StandResult; ms: number }

addEventListener('message', (e: MessageEvent<StandRequest>) => {
  const { id, creature, gait } = e.data;
  const t0 = performance.now();
  let result: StandResult;
  try {
    result = standTest(creature, gait);
  } catch (err) {
    result = { stands: false, message: `falls: cannot run (${err instanceof Error ? err.message : String(err)})`, rootMove: NaN };
  }
  postMessage({ id, result, ms: performance.now() - t0 } satisfies StandReply);
});
