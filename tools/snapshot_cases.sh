#!/usr/bin/env bash
# snapshot_cases.sh: run every scene of cases/ for a few steps with a given solver binary, one
# output folder per case under OUTROOT, for python3 -m sph.compare_snapshots (before/after checks).
# usage: bash tools/snapshot_cases.sh BINARY OUTROOT [STEPS]   (STEPS default 40; 1 rank)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${1:?solver binary}"; ROOT="${2:?output root}"; STEPS="${3:-40}"
if [[ "$(id -u)" == 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
mkdir -p "$ROOT"
for scene in cases/*.yaml; do
  name="$(basename "$scene" .yaml)"
  "$BIN" "$scene" --output "$ROOT/$name" --set time.max_steps="$STEPS" > "$ROOT/$name.log" 2>&1 ||
    { echo "run failed: $ROOT/$name.log"; exit 1; }
done
echo "wrote $(ls -d "$ROOT"/*/ | wc -l) case folders under $ROOT"
