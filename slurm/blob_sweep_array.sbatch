#!/bin/bash
# blob_sweep_array.sbatch: the sinking-blob viscosity sweep as a Slurm array, one task per viscosity, into OUT/mu_<value>/.
#   sbatch slurm/blob_sweep_array.sbatch [OUT]            (OUT default: output/blob_sweep)
#   then, when all tasks are done:  PYTHONPATH=python python3 -m sph.blob_sweep --collect-only --out OUT
# Task i runs viscosity MUS[i] (all three materials) with the end time and snapshot cadence that
# python3 -m sph.blob_sweep --plan MU prints, so the layout and the runs match the local sweep exactly.
# Cost on 2 ranks: 13k-60k steps per task, 1-6 min on 2 shared cores (mu = 10: 6e4 steps, the cap;
# mu = 5e3: implicit viscosity, 5.9e4 steps).
#SBATCH --job-name=blob-sweep
#SBATCH --array=0-5
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=2
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --mem-per-cpu=2G
#SBATCH --output=slurm-%x-%A_%a.out
set -uo pipefail
MUS=(1e-3 1e-2 1e-1 1 10 5e3)   # Pa s; keep in step with DEFAULT_MUS in python/sph/blob_sweep.py
root=${SPH_ROOT:-$SLURM_SUBMIT_DIR}
export PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}"   # the package python/sph
out=${1:-$root/output/blob_sweep}
task=${SLURM_ARRAY_TASK_ID:?run this script with sbatch (an array task)}
if [ "$task" -ge "${#MUS[@]}" ]; then echo "array index $task beyond the ${#MUS[@]} viscosities"; exit 2; fi
mu=${MUS[$task]}
read -r label t_end every extra < <(python3 -m sph.blob_sweep --plan "$mu") || exit 2
extra_sets=()   # e.g. implicit viscosity and its sound speed for the high viscosities
for kv in $extra; do extra_sets+=(--set "$kv"); done
mu_yaml=$(python3 -c "import sys; print(f'{float(sys.argv[1]):.6e}')" "$mu")
rundir="$out/mu_$label"
mkdir -p "$rundir"
echo "$(date): task $task, mu = $mu Pa s, t_end = $t_end s, snapshots every $every s, $SLURM_NTASKS rank(s) -> $rundir"
start=$(date +%s)
srun --mpi=pmix "$root/build/sph" "$root/cases/blob_sinking.yaml" --output "$rundir" --quiet \
  --set materials.0.viscosity="$mu_yaml" --set materials.1.viscosity="$mu_yaml" \
  --set materials.2.viscosity="$mu_yaml" --set time.end="$t_end" --set output.every_time="$every" \
  "${extra_sets[@]}" > "$rundir/run.log" 2>&1
rc=$?
echo "rc=$rc" > "$rundir/status.txt"   # read by --collect-only; a failed task is recorded, not fatal
echo "$(date): rc = $rc after $(( $(date +%s) - start )) s"; tail -n 2 "$rundir/run.log"
exit "$rc"
