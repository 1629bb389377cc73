#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs the default scene —
# an Oldroyd-B Couette flow (the paper's fluid, De = 1) — printing η, N1 and
# ⟨Tr c⟩ against their exact values. Output in out/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/vesph run studies/scenes/couette_oldroyd_b.json --out out/main
