#!/usr/bin/env bash
# Runs studies/<name>.json for each name into out/studies/<name>/ (so an
# interrupted regeneration resumes), draws its figures, and copies study.json,
# study.h5, figures/ and wall_time.txt to DEST/<basename of name>/ (a name may
# hold a folder: paper/fig01_…). Called by reference_studies.sh,
# convergence_studies.sh and paper.sh; expects a built tree.
# VESPH names the binary (default build/vesph): an hours-long caller runs a copy, so that
# rebuilding the tree meanwhile does not pull the binary from under it.
# Usage: scripts/study_results.sh DEST name [name …]
set -euo pipefail
cd "$(dirname "$0")/.."
vesph=${VESPH:-./build/vesph}
dest_root=$1
shift
for name in "$@"; do
  out=out/studies/$name
  start=$(date +%s)
  rc=0
  "$vesph" run studies/$name.json --out "$out" --quiet || rc=$?  # 3: some runs failed, recorded in study.json
  # Stopped (4: a signal, at the checkpoints) or not written (1): nothing is copied and no
  # later study starts; the same command resumes.
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then
    echo "$name: stopped (exit $rc) before it finished; give the same command to resume" >&2
    exit "$rc"
  fi
  "$vesph" plot "$out"
  dest=$dest_root/$(basename "$name")
  mkdir -p "$dest"
  cp "$out/study.json" "$out/study.h5" "$dest/"
  rm -rf "$dest/figures" && cp -r "$out/figures" "$dest/figures"
  # A resumed study's invocation is not its cost: the runs' own wall times are summed too.
  summed=$(/usr/bin/python3 -c 'import glob, json, sys
print(round(sum(json.load(open(f)).get("wall_seconds", 0) for f in glob.glob(sys.argv[1] + "/*/*/summary.json"))))' "$out")
  echo "$name: $(( $(date +%s) - start )) s wall on $(nproc) cores for this invocation (exit $rc);" \
       "the runs' own wall times sum to $summed s (runs of a study share the cores)" | tee "$dest/wall_time.txt"
done
