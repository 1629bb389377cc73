#!/usr/bin/env bash
# Regenerates results/lubrication/: the SPH normal force between two approaching spheres
# at a/dx = 2.5, 3.33, 4 against the exact resistance, and the lubrication cut-off that
# completes it (studies/lubrication/two_sphere_approach.py). Finished runs under
# out/lubrication/ are reused.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
/usr/bin/python3 studies/lubrication/two_sphere_approach.py "$@"
