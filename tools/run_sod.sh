#!/usr/bin/env bash
# run_sod.sh: the README's main job: install, build, run the seed's four Sod shock-tube scenes on
# 2 MPI ranks, draw figures S.1 to S.4 against the exact solution and print the table of L1 errors.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
RANKS=${RANKS:-2}
bash tools/install_deps.sh --python   # also pip install -e python: python3 -m sph.NAME
bash tools/build.sh
mkdir -p output/figures
for scene in sod_gaussian sod_cubic_spline sod_mixed sod_spiky; do
  echo "== $scene on $RANKS ranks"
  mpirun --oversubscribe -np "$RANKS" build/sph "cases/$scene.yaml" --output "output/$scene"
  last=$(ls output/$scene/snapshot_*.h5 | sort | tail -1)
  python3 -m sph.plot_sod "$last" --out "output/figures/$scene.png" --title "$scene" > /dev/null
done
python3 -m sph.sod_table output/sod_gaussian output/sod_cubic_spline output/sod_mixed output/sod_spiky
echo "figures: output/figures/sod_*.png"
