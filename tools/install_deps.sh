#!/usr/bin/env bash
# install_deps.sh: install (idempotently) the Debian packages the solver builds with, and, with
# --python, the Python packages the figures and the Python tests need (numpy, h5py, matplotlib,
# swiftsimio, yt, scikit-fem) and this checkout's package python/sph (pip install -e, so python3 -m sph.NAME runs
# from any directory). Skips what is already installed.
set -euo pipefail
packages=(build-essential cmake libopenmpi-dev openmpi-bin libhdf5-openmpi-dev libmetis-dev
          libeigen3-dev libgtest-dev libyaml-cpp-dev python3 python3-pip)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
if [ "${1:-}" = "--python" ]; then
  python3 -c "import numpy, h5py, matplotlib, yaml" 2>/dev/null ||
    python3 -m pip install -q numpy h5py matplotlib pyyaml ||
    python3 -m pip install -q --break-system-packages numpy h5py matplotlib pyyaml
  # swiftsimio and yt, with which the suite's python_ecosystem test opens the snapshots (README,
  # 'Snapshot layout'). yt 4.4's SWIFT frontend converts SWIFT's one-element header arrays with
  # int()/float(), which NumPy 2.4 refuses: numpy < 2.4 beside them (tested: swiftsimio 12.4, yt 4.4.3).
  python3 -c 'import sys, numpy, swiftsimio, yt; sys.exit(tuple(int(v) for v in numpy.__version__.split(".")[:2]) >= (2, 4))' \
      2>/dev/null ||
    python3 -m pip install -q swiftsimio yt "numpy<2.4" ||
    python3 -m pip install -q --break-system-packages swiftsimio yt "numpy<2.4"
  # scikit-fem (with scipy): the finite-element Stokes references of the sinking blob and sphere
  # (sph.stokes_reference, sph.stokes_sphere_reference); sympy: their tests' exact solutions.
  python3 -c "import skfem, scipy, sympy" 2>/dev/null ||
    python3 -m pip install -q scikit-fem sympy ||
    python3 -m pip install -q --break-system-packages scikit-fem sympy
  # The package python/sph (python3 -m sph.plot_sod ...), editable: skipped when this checkout's is importable.
  pkg="$(cd "$(dirname "${BASH_SOURCE[0]}")/../python" && pwd)"
  (cd / && python3 -c 'import os, sys, sph; sys.exit(os.path.realpath(os.path.dirname(sph.__file__)) != sys.argv[1])' \
     "$(realpath "$pkg/sph")") 2>/dev/null ||
    python3 -m pip install -q -e "$pkg" ||
    python3 -m pip install -q --break-system-packages -e "$pkg"
fi
