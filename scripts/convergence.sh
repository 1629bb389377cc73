#!/usr/bin/env bash
# Regenerates results/convergence/: error against run time of the Oldroyd-B
# start-up Couette flow at De = 1 (table, HDF5 and PNG).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/bench/startup_couette_convergence --out results/convergence/startup_couette_de1
/usr/bin/python3 scripts/figures/plot_convergence.py results/convergence/startup_couette_de1.h5 \
  results/convergence/startup_couette_de1.png
