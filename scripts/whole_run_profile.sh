#!/usr/bin/env bash
# Where a whole run's time goes, phase by phase (bench/whole_run_profile.py): the walled
# 64 000-particle Couette run sampled every 0.05 and 0.01 strain, and the paper box with 49
# spheres, on 1 and 2 threads. About 10 minutes on 2 cores; stop any background study first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
for threads in 1 2; do
  /usr/bin/python3 bench/whole_run_profile.py --threads "$threads" "$@"
done
