#!/bin/bash
# run_scene.sbatch: run one scene on a cluster with Slurm: N nodes x M ranks, one output folder per job.
#   sbatch --nodes=1 --ntasks-per-node=2 slurm/run_scene.sbatch cases/sod_cubic_spline.yaml [--set key=value ...]
# On a laptop the same run is: mpirun -np 2 build/sph cases/sod_cubic_spline.yaml --output output/<name>
# Exit status (README, 'Exit status and signals'): 0 done, 2 bad input, 3 failed, 75 stopped at a
# checkpoint (scancel --signal=USR1 JOBID: srun hands it to every rank): continue with --restart
# on the job's output folder, or use slurm/run_requeue.sbatch, which checkpoints and requeues itself.
#SBATCH --job-name=sph
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=2
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --mem-per-cpu=2G
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
scene=${1:?usage: sbatch slurm/run_scene.sbatch SCENE.yaml [sph options]}
shift
root=${SPH_ROOT:-$SLURM_SUBMIT_DIR}
outdir=${SPH_OUTPUT:-$root/output/$(basename "$scene" .yaml)-job$SLURM_JOB_ID}
mkdir -p "$outdir"
echo "scene $scene on $SLURM_NNODES node(s) x $SLURM_NTASKS_PER_NODE rank(s), output $outdir"
# srun starts one sph process per task; mpirun -np $SLURM_NTASKS works the same where srun lacks PMIx.
srun --mpi=pmix "$root/build/sph" "$scene" --output "$outdir" "$@"
