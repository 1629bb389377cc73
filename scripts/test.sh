#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite. The test build has the
# MPI task farm (VESPH_MPI=ON) so that its test (cli.mpi_task_farm) runs too; without an
# MPI launcher in the environment that binary behaves exactly as the MPI-free one.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --mpi
VESPH_MPI=ON bash scripts/build.sh
cd build
ctest --output-on-failure -j "${VESPH_TEST_JOBS:-1}"
