#!/usr/bin/env bash
# Regenerates the workbench's reference studies under results/studies/<name>/:
# study.json, study.h5 and figures, from studies/<name>.json (all three by default,
# or the ones named). Runs are kept in out/studies/<name>/ so an interrupted
# regeneration resumes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(pure_fluid_de_sweep single_sphere_de_sweep ensemble_phi005)
for name in "${names[@]}"; do
  out=out/studies/$name
  start=$(date +%s)
  rc=0
  ./build/vesph run studies/$name.json --out "$out" --quiet || rc=$?  # 3: some runs failed, recorded in study.json
  ./build/vesph plot "$out"
  dest=results/studies/$name
  mkdir -p "$dest"
  cp "$out/study.json" "$out/study.h5" "$dest/"
  rm -rf "$dest/figures" && cp -r "$out/figures" "$dest/figures"
  echo "$name: $(( $(date +%s) - start )) s wall on $(nproc) cores" | tee "$dest/wall_time.txt"
done
