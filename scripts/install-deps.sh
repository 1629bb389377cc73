#!/usr/bin/env bash
# Installs every system package vesph needs (Debian). Safe to run repeatedly.
# --mpi: also Open MPI, for the task-farm build (VESPH_MPI=ON bash scripts/build.sh).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libtbb-dev libhdf5-dev zlib1g-dev nlohmann-json3-dev libceres-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  python3 python3-h5py python3-matplotlib python3-numpy python3-jsonschema
)
if [ "${1:-}" = "--mpi" ]; then packages+=(libopenmpi-dev openmpi-bin); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: need root to install: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
