#!/usr/bin/env bash
# Install every Debian 12 package sedrock needs to build, test and benchmark (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake git pkg-config \
  libeigen3-dev libopenvdb-dev libboost-iostreams-dev libcgal-dev libfftw3-dev libgsl-dev libtbb-dev \
  libgtest-dev libgmock-dev libtiff-dev libpng-dev nlohmann-json3-dev libtomlplusplus-dev libcli11-dev \
  libfmt-dev python3 python3-dev python3-numpy python3-pytest python3-matplotlib pybind11-dev \
  libcairo2-dev fonts-dejavu-core \
  clang libfuzzer-14-dev libomp-14-dev lammps openmpi-bin >/dev/null
# The Python package (python/, docs/python.md) needs python3-dev, pybind11-dev and NumPy; its
# examples and the k–φ plot matplotlib. LAMMPS (lmp, with Open MPI's mpirun) runs the jobs that
# sedrock-lammps exports, in the tests too (docs/lammps.md). The apps draw their pictures with cairo in DejaVu Sans.
# The 3D pictures (scripts/render-3d.py, run by scripts/reproduce-paper): `--pictures` adds
# ParaView's pvbatch and the virtual X server it needs on Debian 12 (xvfb). The studies (not CI): `bash scripts/install-deps.sh
# --studies` adds Debian's OpenFOAM for the independent flow check (sedrock-flow
# --export-openfoam, docs/transport.md).
for opt in "$@"; do
  case "$opt" in
    --studies) $SUDO apt-get install -y -qq --no-install-recommends openfoam >/dev/null ;;
    --pictures) $SUDO apt-get install -y -qq --no-install-recommends paraview xvfb xauth >/dev/null ;;
    *) echo "install-deps.sh: unknown option '$opt' (known: --studies, --pictures)" >&2; exit 2 ;;
  esac
done
