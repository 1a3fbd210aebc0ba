// `npm run bench`: every benchmark, one JSON document on stdout.
import { simSpeed } from './sim-speed.ts';
import { dtStudy } from './dt-study.ts';
import { searchSpeed } from './search-speed.ts';
import { costByMembers, ensembleCost, fig6Ensemble, gaitStandardErrors } from './ensemble.ts';
import { exportSpeed, loopPhase } from './export-speed.ts';
import { shardSpeed } from './shard-speed.ts';
import { raceReplay } from './race-replay.ts';
import { workerScaling } from './worker-scaling.ts';
import { virtualScaling } from './virtual-scaling.ts';
import { peerMujoco } from './peer-mujoco.ts';
import { wasmKernel } from './wasm-kernel.ts';

const which = process.argv[2] ?? 'all';
const out: Record<string, unknown> = { node: process.version, date: new Date().toISOString() };
if (which === 'all' || which === 'speed') out.simSpeed = simSpeed();
// Against MuJoCo's WebAssembly build on the same creatures, alternated in this process: the ratio is the figure.
if (which === 'all' || which === 'peers') out.peerMujoco = await peerMujoco();
// The step's kinematics and dynamics compiled to WebAssembly against the TypeScript: what a WebAssembly core could gain.
if (which === 'all' || which === 'wasm') out.wasmKernel = await wasmKernel();
if (which === 'all' || which === 'dt') out.dtStudy = dtStudy();
if (which === 'all' || which === 'search' || which === 'search-quick') out.searchSpeed = await searchSpeed(which !== 'search-quick');
if (which === 'all' || which === 'ensemble' || which === 'ensemble-quick') {
  const quick = which === 'ensemble-quick';
  out.ensemble = {
    standardErrorOfShippedGaits: gaitStandardErrors(),
    modifyAndTest: await ensembleCost(quick ? 60 : 200, quick ? 1 : 2),
    ...(quick ? {} : { fig6AtDt1e4: await fig6Ensemble(1) }),
  };
}
if (which === 'race-replay') out.raceReplay = await raceReplay(); // not in 'all': 6 full-evaluation climbs
// Only the standard-error table (docs/synthesis.md "Choosing M"), without the search benchmarks.
if (which === 'ensemble-se') out.ensemble = { standardErrorOfShippedGaits: gaitStandardErrors() };
// What M costs in the search (docs/synthesis.md, Racing): not in 'all', 24 climbs.
if (which === 'ensemble-m') out.ensembleCostByMembers = await costByMembers();
// 1 → 2 workers for modify-and-test, batches before and after the leader rule (docs/benchmarks.md): not in 'all', 15 climbs × 3.
if (which === 'workers') out.workerScaling = await workerScaling();
// The same on a virtual clock: the speed-up the scheduling allows on perfect cores (docs/benchmarks.md): not in 'all'.
if (which === 'virtual') out.virtualScaling = await virtualScaling();
if (which === 'all' || which === 'export') {
  out.exportSpeed = await exportSpeed();
  out.exportLoopPhase = loopPhase();
}
if (which === 'all' || which === 'shard') out.shardSpeed = await shardSpeed();
console.log(JSON.stringify(out, null, 2));
