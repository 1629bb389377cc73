#!/usr/bin/env bash
# Regenerates the committed convergence studies under results/convergence/<name>/:
# study.json, study.h5 and figures/convergence.png, from studies/<name>.json (both
# by default, or the ones named). Runs are kept in out/studies/<name>/ so an
# interrupted regeneration resumes; a convergence study runs its runs one after
# another, so give it the machine to itself for honest wall times.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(startup_couette_convergence single_sphere_convergence)
for name in "${names[@]}"; do
  out=out/studies/$name
  start=$(date +%s)
  rc=0
  ./build/vesph run studies/$name.json --out "$out" || rc=$?
  ./build/vesph plot "$out"
  dest=results/convergence/$name
  mkdir -p "$dest"
  cp "$out/study.json" "$out/study.h5" "$dest/"
  rm -rf "$dest/figures" && cp -r "$out/figures" "$dest/figures"
  echo "$name: $(( $(date +%s) - start )) s wall on $(nproc) cores (exit $rc)" | tee "$dest/wall_time.txt"
done
