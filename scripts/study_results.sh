#!/usr/bin/env bash
# Runs studies/<name>.json for each name into out/studies/<name>/ (so an
# interrupted regeneration resumes), draws its figures, and copies study.json,
# study.h5, figures/ and wall_time.txt to DEST/<basename of name>/ (a name may
# hold a folder: paper/fig01_…). Called by reference_studies.sh,
# convergence_studies.sh and paper.sh; expects a built tree.
# Usage: scripts/study_results.sh DEST name [name …]
set -euo pipefail
cd "$(dirname "$0")/.."
dest_root=$1
shift
for name in "$@"; do
  out=out/studies/$name
  start=$(date +%s)
  rc=0
  ./build/vesph run studies/$name.json --out "$out" --quiet || rc=$?  # 3: some runs failed, recorded in study.json
  ./build/vesph plot "$out"
  dest=$dest_root/$(basename "$name")
  mkdir -p "$dest"
  cp "$out/study.json" "$out/study.h5" "$dest/"
  rm -rf "$dest/figures" && cp -r "$out/figures" "$dest/figures"
  echo "$name: $(( $(date +%s) - start )) s wall on $(nproc) cores (exit $rc)" | tee "$dest/wall_time.txt"
done
