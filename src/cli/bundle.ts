// `npm run build:cli`: the CLI as plain JavaScript, so a shard process starts without tsx and
// without transpiling TypeScript (≈ 1 CPU-s saved per process, issue 12). Writes OUT/windup.mjs and
// the worker entries under the names the pools look for next to their module
// (`new URL('./eval.worker.node.mjs', import.meta.url)`): in the bundle every module shares
// windup.mjs's URL, so the bundled workers sit beside it. d3, seedrandom, zod and fflate are
// bundled in, and the shipped creatures are copied to OUT/creatures/ (src/cli/shipped.ts): the
// folder runs with node alone.
import { cpSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));

/** Entry (under src/) → output file name next to windup.mjs. */
export const BUNDLE_ENTRIES: Record<string, string> = {
  'cli/windup.ts': 'windup.mjs',
  'search/eval.worker.node.ts': 'eval.worker.node.mjs',
  'analysis/analysis.worker.node.ts': 'analysis.worker.node.mjs',
};

export async function buildCliBundle(outDir: string): Promise<void> {
  mkdirSync(outDir, { recursive: true });
  for (const [entry, file] of Object.entries(BUNDLE_ENTRIES)) {
    await build({
      entryPoints: [join(ROOT, 'src', entry)], outfile: join(outDir, file), bundle: true, platform: 'node', format: 'esm',
      target: 'node20', logLevel: 'warning', legalComments: 'none', define: { __WINDUP_BUNDLE__: 'true' },
      // Bundled CommonJS packages (seedrandom) call require() for Node built-ins.
      banner: { js: "import { createRequire as __windupRequire } from 'node:module'; const require = __windupRequire(import.meta.url);" },
    });
  }
  cpSync(join(ROOT, 'public/creatures'), join(outDir, 'creatures'), { recursive: true });
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const out = process.argv[2] ?? join(ROOT, 'dist-cli');
  await buildCliBundle(out);
  console.log(`windup: bundled CLI in ${out} (run: node ${join(out, 'windup.mjs')} --help)`);
}
