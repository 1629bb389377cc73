#!/usr/bin/env bash
# The paper studies' members of results/sound_speed/README.md §6 (one per phi at the lowest and
# highest De), rerun alone in the default transport form with its shift rate: each study file
# with its pinned "background_pressure_form": "momentum" taken out, written to
# out/studies/sound_speed/shift_rate_members/<study>.json, and the member run into
# out/studies/sound_speed/shift_rate_members/<study>_<run>/ (finished ones are kept). Then the
# table in results/sound_speed/shift_rate.md. About 25 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
out=out/studies/sound_speed/shift_rate_members
mkdir -p "$out"
for member in $(/usr/bin/python3 studies/sound_speed/paper_members_analysis.py --members); do
  study=${member%%:*}
  run=${member#*:}
  /usr/bin/python3 - "studies/paper/$study.json" "$out/$study.json" <<'PY'
import json, sys
study = json.load(open(sys.argv[1]))
numerics = study["scene"]["numerics"]
assert numerics.pop("background_pressure_form") == "momentum", sys.argv[1]
study["study"] += "_default_form"
json.dump(study, open(sys.argv[2], "w"), indent=1)
PY
  ./build/vesph run "$out/$study.json" --only-run "$run" --out "$out/${study}_$run" --quiet
done
/usr/bin/python3 studies/sound_speed/shift_rate_analysis.py
