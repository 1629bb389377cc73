#!/usr/bin/env bash
# Regenerates results/sound_speed/: a sphere's eta_r against the sound speed, with the
# boundary particles' pressure mirrored and at the background pressure, and a pure fluid
# from a disordered start (studies/sound_speed/). Finished runs under out/sound_speed/ are
# reused. About 17 minutes on 2 cores, 45 more for the background-pressure studies, 60 for
# the transport form's and 45 for the shift rate's.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
/usr/bin/python3 studies/sound_speed/sound_speed_analysis.py "$@"
# The background pressure held fixed at every c_s (§8 of results/sound_speed/README.md).
for study in background_pressure_series background_pressure_levels background_pressure_resolution default_series \
             background_pressure_soft \
             pure_fluid_background_pressure; do
  ./build/vesph run studies/sound_speed/$study.json --out out/studies/sound_speed/$study --quiet
done
/usr/bin/python3 studies/sound_speed/background_pressure_analysis.py
# Where P0 acts, and the viscous calibration (§10): about 35 minutes more.
for study in transport_form background_pressure_form background_pressure_form_polymer transport_form_resolution \
             transport_form_sound_speed transport_form_stiffness background_pressure_time_step \
             transport_form_stiff_background transport_form_time_step_fine; do
  ./build/vesph run studies/sound_speed/$study.json --out out/studies/sound_speed/$study --quiet
done
/usr/bin/python3 studies/sound_speed/background_pressure_form_analysis.py
# The shift at a rate of its own, the default (§11): about 45 minutes more.
for study in shift_rate_stiffness shift_rate_resolution shift_rate_time_step shift_rate_strong shift_rate_pure_fluid \
             shift_rate_stiffness_plateau shift_rate_soft; do
  ./build/vesph run studies/sound_speed/$study.json --out out/studies/sound_speed/$study --quiet
done
/usr/bin/python3 studies/sound_speed/shift_rate_analysis.py
