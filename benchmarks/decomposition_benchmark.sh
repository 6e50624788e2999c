#!/usr/bin/env bash
# decomposition_benchmark.sh: the 2D box at about 1e5 and 1e6 particles and the 3D box at about
# 1e5, on 1 and 2 ranks, with slabs and with METIS; prints particles, steps, wall time,
# particle-steps/s, pairs/s, time in exchange, peak memory per rank and the parallel efficiency
# t1 / (2 t2), and writes them to benchmarks/results/decomposition_benchmark.md.
#   bash benchmarks/decomposition_benchmark.sh [quick]     (quick: the 1e5 cases only)
set -euo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="$PWD/python${PYTHONPATH:+:$PYTHONPATH}"   # the package python/sph, installed or not
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=output/decomposition_benchmark
mkdir -p "$out" benchmarks/results
field() { grep "^$2:" "$1/errors.yaml" | head -1 | sed 's/^[^:]*: *//; s/ *#.*//'; }
# name scene overrides...
cases=("2d_1e5 benchmarks/scenes/box_2d.yaml"
       "3d_1e5 benchmarks/scenes/box_3d.yaml")
if [ "${1:-}" != "quick" ]; then
  cases+=("2d_1e6 benchmarks/scenes/box_2d.yaml --set initial_conditions.lattices.0.spacing=0.001 --set initial_conditions.lattices.1.spacing=0.001 --set smoothing_length.value=0.0013 --set time.max_steps=10")
fi
report=benchmarks/results/decomposition_benchmark.md
{
  echo "# Decomposition benchmark (written by benchmarks/decomposition_benchmark.sh; measured, not edited)"
  echo
  echo "- date: $(date -u '+%Y-%m-%d %H:%M:%S UTC'), host: $(nproc) cores, commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "- wall time excludes set-up; exchange time includes the wait for the slower rank"
  echo
  echo "| case | decomposition | ranks | particles | steps | wall [s] | particle-steps/s | pairs/s | exchange [s] | exchange share | peak memory/rank [MiB] | efficiency t1/(2 t2) |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$report"
for entry in "${cases[@]}"; do
  read -r name scene rest <<< "$entry"
  for method in slab metis; do
    declare -A wall=()
    for ranks in 1 2; do
      dir="$out/${name}_${method}_np$ranks"
      rm -rf "$dir"
      # shellcheck disable=SC2086
      mpirun --oversubscribe -np "$ranks" build/sph "$scene" --output "$dir" --quiet \
        --set "decomposition={type: $method}" $rest > "$dir.log" 2>&1 || { echo "$name $method np$ranks failed: $(tail -1 "$dir.log")"; continue; }
      wall[$ranks]=$(field "$dir" wall_time_s)
      eff="-"
      if [ "$ranks" = 2 ] && [ -n "${wall[1]:-}" ]; then eff=$(python3 -c "print(f'{${wall[1]}/(2*${wall[2]}):.2f}')"); fi
      share=$(python3 -c "print(f'{100*$(field "$dir" exchange_time_s)/$(field "$dir" wall_time_s):.1f} %')")
      line="| $name | $method | $ranks | $(field "$dir" particles) | $(field "$dir" steps) | $(field "$dir" wall_time_s) | $(field "$dir" particle_steps_per_s) | $(field "$dir" pairs_per_s) | $(field "$dir" exchange_time_s) | $share | $(field "$dir" peak_memory_mib) | $eff |"
      echo "$line" | tee -a "$report"
    done
  done
done
echo "written $report"
# The results must not depend on the rank count or the decomposition: compare the final states.
python3 - "$out" >> "$report" <<'PY'
import glob, sys
import numpy as np
from sph.snapshot import read_snapshot
out = sys.argv[1]
print("\n| case | compared with its slab 1-rank run | max relative difference |\n|---|---|---|")
for ref in sorted(glob.glob(out + "/*_slab_np1")):
    base = ref[: -len("_slab_np1")]
    a = read_snapshot(sorted(glob.glob(ref + "/snapshot_*.h5"))[-1])
    for other in ("_slab_np2", "_metis_np1", "_metis_np2"):
        files = sorted(glob.glob(base + other + "/snapshot_*.h5"))
        if not files:
            continue
        b = read_snapshot(files[-1])
        rel = max(np.max(np.abs(a.pos - b.pos) / np.maximum(np.abs(a.pos), 1e-300)) if (a.ids == b.ids).all() else np.inf,
                  np.max(np.abs(a.rho - b.rho) / a.rho), np.max(np.abs(a.u - b.u) / a.u))
        print(f"| {base.split('/')[-1]} | {other[1:]} | {rel:.1e} |")
PY
echo "compared final states: see $report"
