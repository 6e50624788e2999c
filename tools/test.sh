#!/usr/bin/env bash
# test.sh: the README's test command: install what is missing, build, and run the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
bash tools/install_deps.sh --python  # --python: the Python tests (swiftsimio, yt, h5py) run, not skip
bash tools/build.sh
cd build && ctest --output-on-failure -j 2
