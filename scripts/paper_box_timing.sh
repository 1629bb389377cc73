#!/usr/bin/env bash
# Whole-run cost of a step in the paper's own box (studies/scenes/paper_box_step_timing.json:
# 16a × 8a × 32a, a/dx = 4, 49 spheres, φ = 0.05, De 1), with the log-conformation and the
# direct update, run for TIME time units on 2 threads, rounds interleaved (this VM's speed
# drifts). With a second vesph binary (an older build, say) each run of this build is
# followed by the same run of that one, so that the two are compared on the same minutes.
# Prints seconds per step, steps per strain and seconds per strain; writes nothing under
# results/ (BENCHMARKS.md quotes what it printed). Stop any background study first.
# Usage: bash scripts/paper_box_timing.sh [ROUNDS [TIME [OTHER_VESPH]]]   (defaults 2, 0.3)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-2}
time=${2:-0.3}
other=${3:-}
if [ -n "$other" ] && [ ! -x "$other" ]; then
  echo "paper_box_timing.sh: OTHER_VESPH '$other' is not an executable" >&2
  exit 1
fi
bash scripts/install-deps.sh
bash scripts/build.sh
if [ -n "$(pgrep -x vesph)" ]; then
  echo "paper_box_timing.sh: another vesph is running; stop it first (it resumes): the timings would share cores" >&2
  exit 1
fi
# Debian's interpreter, looked up on the system's default PATH rather than the caller's.
python=$(command -v -p python3) || { echo "paper_box_timing.sh: no python3 on the system's default PATH (apt-get install python3)" >&2; exit 1; }
out=out/paper_box_timing
rm -rf "$out"
mkdir -p "$out"
for scheme in log direct; do
  "$python" - "$scheme" "$time" > "$out/box_$scheme.json" <<'EOF'
import json, sys
scheme, time = sys.argv[1], float(sys.argv[2])
scene = json.load(open("studies/scenes/paper_box_step_timing.json"))
scene["numerics"]["conformation"] = scheme
scene["run"]["time"] = time
scene["run"]["sample_every_time"] = time
print(json.dumps(scene, indent=1))
EOF
done

one_run() {  # binary label scheme round: prints "label scheme seconds_per_step steps_per_strain"
  local dir=$out/run_$2_$3_$4
  "$1" --threads 2 run "$out/box_$3.json" --out "$dir" --quiet > "$dir.log"
  "$python" - "$dir/summary.json" "$2" "$3" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
steps_per_strain = 1.0 / (s["time_step"] * s["shear_rate"])
print(sys.argv[2], sys.argv[3], "%.4f" % (s["wall_seconds"] / s["steps"]), "%.0f" % steps_per_strain)
EOF
  rm -rf "$dir" "$dir.log"
}

printf '%-8s %-7s %-12s %s\n' binary scheme "s per step" "steps per strain"
for ((r = 1; r <= rounds; r++)); do
  for scheme in log direct; do
    one_run build/vesph this "$scheme" "$r"
    [ -z "$other" ] || one_run "$other" other "$scheme" "$r"
  done
done | tee "$out/times.txt" | awk '{ printf "%-8s %-7s %-12s %s\n", $1, $2, $3, $4 }'
# Seconds per strain at each binary's best step, log and direct.
awk '{ k = $1 " " $2; if (!(k in best) || $3 < best[k]) { best[k] = $3; per[k] = $4 } }
     END { for (k in best) printf "best %s: %.4f s per step, %.0f s per strain\n", k, best[k], best[k] * per[k] }' \
  "$out/times.txt" | sort
