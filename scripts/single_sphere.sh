#!/usr/bin/env bash
# Regenerates results/single_sphere/: the single-sphere reference study (resolution
# trend of eta_r and the spin, a Re_p check, eta_r at De = 0.1 ... 2). Pass --fine to
# add a/dx = 6.7. Finished runs under out/single_sphere/ are reused.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
/usr/bin/python3 studies/reference/single_sphere.py "$@"
/usr/bin/python3 scripts/figures/plot_single_sphere.py results/single_sphere/runs.json results/single_sphere/single_sphere.png
