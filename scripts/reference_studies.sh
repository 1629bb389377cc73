#!/usr/bin/env bash
# Regenerates the workbench's reference studies under results/studies/<name>/:
# study.json, study.h5 and figures, from studies/<name>.json (all four by default,
# or the ones named). Runs are kept in out/studies/<name>/ so an interrupted
# regeneration resumes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(pure_fluid_de_sweep single_sphere_de_sweep single_sphere_re_p_sweep ensemble_phi005)
bash scripts/study_results.sh results/studies "${names[@]}"
