#!/usr/bin/env bash
# Whole-run cost of a step in the paper's own box (studies/scenes/paper_box_step_timing.json,
# log-conformation scheme) on one process with 2 threads against `mpirun -np 2` with one
# thread per rank (the box cut into two slabs along y), rounds interleaved (this VM's speed
# drifts). Needs the MPI build (scripts/test.sh makes one, or VESPH_MPI=ON bash
# scripts/build.sh). Prints seconds per step of the suspension's run (its matrix companion
# runs first and is not timed). Writes nothing under results/. Stop any background study first.
# Usage: bash scripts/paper_box_ranks_timing.sh [ROUNDS [TIME]]   (defaults 2, 0.3)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-2}
time=${2:-0.3}
if ! grep -q "VESPH_MPI:BOOL=ON" build/CMakeCache.txt 2>/dev/null; then
  echo "paper_box_ranks_timing.sh: build/ is not an MPI build; run: bash scripts/install-deps.sh --mpi && VESPH_MPI=ON bash scripts/build.sh" >&2
  exit 1
fi
if [ -n "$(pgrep -x vesph)" ]; then
  echo "paper_box_ranks_timing.sh: another vesph is running; stop it first (it resumes): the timings would share cores" >&2
  exit 1
fi
python=$(command -v -p python3) || { echo "paper_box_ranks_timing.sh: no python3 on the system's default PATH" >&2; exit 1; }
out=out/paper_box_ranks_timing
rm -rf "$out"
mkdir -p "$out"
"$python" - "$time" > "$out/box.json" <<'PY'
import json, sys
time = float(sys.argv[1])
scene = json.load(open("studies/scenes/paper_box_step_timing.json"))
scene["numerics"]["conformation"] = "log"
scene["run"]["time"] = time
scene["run"]["sample_every_time"] = time
print(json.dumps(scene, indent=1))
PY
# Open MPI's run-as-root variables for this script's mpirun alone (a root container).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
report() {  # summary label
  "$python" - "$1" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("%-22s %.4f s per step (%d steps, %d fluid particles)" % (sys.argv[2], s["wall_seconds"] / s["steps"], s["steps"], s["fluid_particles"]))
PY
}
for round in $(seq "$rounds"); do
  build/vesph --threads 2 run "$out/box.json" --out "$out/one_$round" --quiet > "$out/one_$round.log"
  report "$out/one_$round/summary.json" "1 process x 2 threads"
  mpirun -np 2 build/vesph --threads 1 run "$out/box.json" --out "$out/two_$round" --quiet > "$out/two_$round.log"
  report "$out/two_$round/summary.json" "2 ranks x 1 thread"
done
