#!/usr/bin/env bash
# The reliability battery (studies/reliability/bad_inputs.py): every malformed or hostile
# input class through the command line; writes results/RELIABILITY.md (about a minute).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
/usr/bin/python3 studies/reliability/bad_inputs.py build/vesph results/RELIABILITY.md
