#!/usr/bin/env bash
# Installs the exact Debian 12 packages Fracas builds and runs with. Idempotent: apt-get skips what is present.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libtrilinos-tpetra-dev libtrilinos-teuchos-dev libtrilinos-kokkos-dev
  libtrilinos-kokkos-kernels-dev libtrilinos-epetra-dev
  libmetis-dev libhdf5-openmpi-dev libopenmpi-dev openmpi-bin
  libgmsh-dev gmsh
  libgtest-dev libbenchmark-dev
  python3-matplotlib python3-h5py python3-numpy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
