#!/usr/bin/env bash
# Configures and builds vesph (Release) into build/. VESPH_MPI=ON: with the MPI task farm
# (`mpirun -np P vesph run STUDY`; needs scripts/install-deps.sh --mpi). Switching it
# recompiles only the command line's files.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DVESPH_MPI="${VESPH_MPI:-OFF}" > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j "${VESPH_JOBS:-2}" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
rm -f build.log
