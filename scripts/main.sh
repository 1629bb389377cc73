#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs studies/quickstart.json —
# one sphere in the paper's Oldroyd-B matrix at a coarse resolution, De = 0.1 and 1,
# two random members each — printing the eta_r table with errors and drawing its
# figures. Output in out/quickstart/ (figures in out/quickstart/figures/). Running it
# again after an interruption resumes the study.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/vesph run studies/quickstart.json --out out/quickstart
./build/vesph plot out/quickstart
