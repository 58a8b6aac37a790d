#!/usr/bin/env bash
# One-command set-up on Debian 12: install what is missing, build, run the bundled default deck.
# --mpi: also Open MPI, and the MPI build (-DVALSALVA_MPI=ON, README "Studies over many machines") in build-mpi/.
set -euo pipefail
cd "$(dirname "$0")"
PACKAGES=(build-essential cmake pkg-config libeigen3-dev liblua5.4-dev libfmt-dev libcli11-dev libgtest-dev
          libomp-dev python3 python3-numpy python3-vtk9)
[ "${1:-}" != "--mpi" ] || PACKAGES+=(libopenmpi-dev openmpi-bin)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
if [ "${1:-}" = "--mpi" ]; then
  cmake -S . -B build-mpi -DCMAKE_BUILD_TYPE=Release -DVALSALVA_MPI=ON -DVALSALVA_BENCH=OFF
  exec cmake --build build-mpi --target valsalva -j"$(nproc)"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
if [ "${1:-}" != "--no-run" ]; then
  ./build/valsalva run decks/default.k --out build/default_run
fi
