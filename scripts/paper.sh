#!/usr/bin/env bash
# The paper's figures at reduced scale (issue: studies/paper/, results/paper/): runs
# studies/paper/<name>.json (all of them by default, or the ones named, without the
# .json) into out/studies/paper/<name>/, resuming an interrupted study from its
# checkpoints, draws its figures and copies study.json, study.h5 and figures/ to
# results/paper/<name>/. Hours of computing (each study's description states its cost
# and expected error); give the same command again to continue.
# Usage: bash scripts/paper.sh [fig01_phi005_de_sweep …]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in studies/paper/*.json; do names+=("$(basename "$f" .json)"); done
fi
bash scripts/study_results.sh results/paper "${names[@]/#/paper/}"
