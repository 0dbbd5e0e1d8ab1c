#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds with, skipping those already installed.
# Debian's archive is the only source: no downloads from anywhere else. --pysph adds PySPH.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev            # sph/ (dense/sparse linear algebra)
  libdeal.ii-dev           # reference_fem/ (brings OpenMPI and the OpenMPI build of HDF5)
  libsuitesparse-dev       # reference_fem/sparse_lu (UMFPACK; deal.II brings it too)
  libsundials-dev          # reference_fem/ startup flows (CVODE/ARKode)
  libhdf5-openmpi-dev      # results.h5: the same HDF5 build deal.II links (docs/architecture.md)
  libvtk9-dev              # particle snapshots (.vtp/.pvd)
  libgtest-dev libbenchmark-dev
  nlohmann-json3-dev       # summary.json
  clang libclang-rt-14-dev # tests/fuzz: libFuzzer with AddressSanitizer (clang's runtime)
  python3-h5py python3-matplotlib python3-numpy   # postprocess/ plots
  texlive-latex-base       # tests: pdflatex compiles the LaTeX tables
)

# Optional: PySPH, for the side-by-side comparison of postprocess/pysph_poiseuille.py.
if [ "${1:-}" = "--pysph" ]; then packages+=(python3-pysph); fi

missing=()
for p in "${packages[@]}"; do
  if [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages already installed"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then as_root=(sudo); else
    echo "install-dependencies: missing packages (${missing[*]}) and not root; run as root" >&2
    exit 1
  fi
fi
echo "install-dependencies: installing ${missing[*]}"
"${as_root[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
