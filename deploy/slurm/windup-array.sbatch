#!/bin/bash
# One Windup shard per Slurm array task: the shard is SLURM_ARRAY_TASK_ID − SLURM_ARRAY_TASK_MIN of
# SLURM_ARRAY_TASK_COUNT (docs/cluster.md). Submit from the repository root (npm ci done there),
# after building the bundled CLI (dist-cli/windup.mjs: a shard then starts in ≈ 0.15 CPU-s instead
# of ≈ 1.0 under tsx; rebuild after every change to the sources), or set WINDUP_CLI to a bundle:
#   npm run build:cli
#   sbatch deploy/slurm/windup-array.sbatch experiment fig6 --runs 100 --workers 1 --out shards/fig6
# then, when every task has finished:
#   npm run windup -- merge shards/fig6 --list-missing    # empty: all there
#   npm run windup -- merge shards/fig6 --out result/     # fig6.csv, fig6.svg, fig6.json
# Resource request: one core and 1 GB per shard (a shard runs one worker thread; measured peak
# resident memory below 300 MB, docs/cluster.md). --time covers 100 runs / 64 shards of Fig. 6.
#SBATCH --job-name=windup
#SBATCH --array=0-63
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=02:00:00
#SBATCH --output=windup-%A_%a.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
if [ "$#" -eq 0 ]; then echo "usage: sbatch deploy/slurm/windup-array.sbatch <windup command and flags, with --out DIR>" >&2; exit 2; fi
# The bundle when there is one (node alone), else the TypeScript sources under tsx.
WINDUP_CLI=${WINDUP_CLI:-dist-cli/windup.mjs}
if [ -f "$WINDUP_CLI" ]; then exec node "$WINDUP_CLI" "$@"; fi
exec node_modules/.bin/tsx src/cli/windup.ts "$@"
