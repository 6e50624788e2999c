#!/bin/bash
# run_requeue.sbatch: run a scene under a wall-time limit, checkpoint before the limit, requeue the
# job and resume from the newest complete snapshot until the scene's end time.
#   sbatch slurm/run_requeue.sbatch cases/cavity_seed_morris.yaml [sph options]
# Slurm sends SIGUSR1 to sph 120 s before the limit (--signal); sph writes a checkpoint and exits
# with status 75; the script then requeues the job, and the next run continues with --restart.
# Exit status of sph (README, 'Exit status and signals'): 0 done, 2 bad input, 3 failed (a blow-up,
# an I/O error such as a full disk: not requeued, it would fail again), 75 checkpoint written
# (requeued). srun delivers the signal to every rank and returns 75 when they do. With mpirun in
# place of srun, --signal=USR1@120 does not reach it (it signals job steps; mpirun runs in the batch
# step): use --signal=B:USR1@120 with `trap 'kill -USR1 $pid' USR1; mpirun ... & pid=$!; wait $pid;
# wait $pid` (mpirun forwards SIGUSR1; SIGTERM or SIGINT it does not forward: it kills the ranks
# and returns 1, so the job would not be requeued).
#SBATCH --job-name=sph-requeue
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=2
#SBATCH --time=00:30:00
#SBATCH --mem-per-cpu=2G
#SBATCH --signal=USR1@120
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=slurm-%x-%j.out
set -uo pipefail
scene=${1:?usage: sbatch slurm/run_requeue.sbatch SCENE.yaml [sph options]}
shift
root=${SPH_ROOT:-$SLURM_SUBMIT_DIR}
outdir=${SPH_OUTPUT:-$root/output/$(basename "$scene" .yaml)-job$SLURM_JOB_ID}
mkdir -p "$outdir"
resume=()
if ls "$outdir"/snapshot_*.h5 > /dev/null 2>&1; then resume=(--restart "$outdir"); fi
echo "$(date): restart count ${SLURM_RESTART_COUNT:-0}, ${resume[*]:-fresh start}"
srun --mpi=pmix "$root/build/sph" "$scene" --output "$outdir" "${resume[@]}" "$@"
status=$?
if [ "$status" -eq 75 ]; then
  echo "$(date): checkpoint written; requeueing job $SLURM_JOB_ID"
  scontrol requeue "$SLURM_JOB_ID"
  exit 0
fi
exit "$status"
