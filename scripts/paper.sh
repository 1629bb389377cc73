#!/usr/bin/env bash
# The paper's figures at reduced scale (issue: studies/paper/, results/paper/): runs
# studies/paper/<name>.json (all of them by default, or the ones named, without the
# .json) into out/studies/paper/<name>/, resuming an interrupted study from its
# checkpoints, draws its figures and copies study.json, study.h5 and figures/ to
# results/paper/<name>/. Hours of computing (each study's description states its cost
# and expected error); give the same command again to continue.
# The η_r(De) figures carry the single sphere (results/studies/single_sphere_de_sweep) and a
# band of the error of η_r at the paper studies' resolution (a/dx 2.5) against the converged
# single-sphere value, the largest over De (results/convergence/single_sphere_convergence/
# error_budget.json); the plateau figure gathers the lowest De of every paper study that has finished.
# Usage: bash scripts/paper.sh [fig01_phi005_de_sweep …]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
# Hours of running: from a copy of the binary, which a rebuild of the tree leaves alone.
mkdir -p out/bin
cp build/vesph out/bin/vesph.new && mv out/bin/vesph.new out/bin/vesph
export VESPH=out/bin/vesph
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in studies/paper/*.json; do names+=("$(basename "$f" .json)"); done
fi
bash scripts/study_results.sh results/paper "${names[@]/#/paper/}"

band=$(/usr/bin/python3 -c '
import json
print(json.load(open("results/convergence/single_sphere_convergence/error_budget.json"))["paper_setting_error"])')
for name in "${names[@]}"; do
  out=out/studies/paper/$name
  [ -f "$out/study.json" ] || continue
  others=()
  for f in studies/paper/*.json; do
    n=$(basename "$f" .json)
    [ "$n" != "$name" ] && [ -f "results/paper/$n/study.json" ] && others+=("--with" "out/studies/paper/$n")
  done
  "$VESPH" plot "$out" --with results/studies/single_sphere_de_sweep --discretisation-error "$band" "${others[@]}"
  rm -rf "results/paper/$name/figures" && cp -r "$out/figures" "results/paper/$name/figures"
done
