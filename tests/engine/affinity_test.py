"""A run's results depend neither on the CPUs the process may use nor on its thread count: the
same scene (one sphere in the log-conformation Oldroyd-B matrix, where the stress pass is
sensitive to it) run with --threads 1 under `taskset -c 0`, with the whole affinity mask, and
with --threads 2 and 3 gives identical run.h5 data, bit for bit. (The pair passes' loops once
split their items by the task arena's concurrency, which follows the mask, not --threads, and
items grouped differently rounded differently; the fixed splits, the deterministic reductions
and the log update's batches of eight slots make the bits a function of the scene alone.)
Three threads on two CPUs oversubscribe them, which changes nothing but the time.
Skipped (exit 77) where the process may use only one CPU.

Usage: python3 tests/engine/affinity_test.py VESPH   (Debian's python3, with python3-h5py)
"""
import json
import os
import subprocess
import sys
import tempfile

import h5py

vesph = sys.argv[1]
if len(os.sched_getaffinity(0)) < 2:
    print("only one CPU available: nothing to compare")
    sys.exit(77)
first_cpu = str(min(os.sched_getaffinity(0)))

scene = {
    "box": [4.8, 3.6, 4.8], "dx": 0.4,
    "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 20.3,
              "polymer": {"viscosity": 2.71, "deborah": 1.0}},
    "shear_rate": 1.692, "initial_velocity": "couette",
    "spheres": {"radius": 1.0, "count": 1, "placement": "random", "wall_clearance": 0.3, "seed": 3},
    "numerics": {"conformation": "log"},
    "run": {"strain": 0.05, "sample_every_strain": 0.01, "average_from_strain": 0.0},
}


def datasets(path):
    out = {}
    with h5py.File(path) as f:
        f.visititems(lambda name, o: out.__setitem__(name, o[()]) if isinstance(o, h5py.Dataset) else None)
    return out


with tempfile.TemporaryDirectory() as tmp:
    f = os.path.join(tmp, "scene.json")
    json.dump(scene, open(f, "w"))
    runs = {}
    for name, prefix, threads in (("one CPU", ["taskset", "-c", first_cpu], "1"), ("all CPUs", [], "1"),
                                  ("2 threads", [], "2"), ("3 threads", [], "3")):
        out = os.path.join(tmp, name.replace(" ", "_"))
        r = subprocess.run(prefix + [vesph, "--threads", threads, "run", f, "--out", out, "--quiet"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("FAIL %s: exit %d %s" % (name, r.returncode, r.stderr))
        runs[name] = datasets(os.path.join(out, "run.h5"))
    a = runs["one CPU"]
    compared = [n for n in a if n.startswith(("particles/", "time_series/", "spheres/"))]
    failed = len(compared) < 10
    for name in ("all CPUs", "2 threads", "3 threads"):
        # Bit for bit: the raw bytes, so that −0 and +0 differ and a NaN equals itself.
        differ = [n for n in compared if n not in runs[name] or a[n].tobytes() != runs[name][n].tobytes()]
        print("%s: %d datasets compared, %d differ %s" % (name, len(compared), len(differ), differ[:8]))
        failed = failed or bool(differ)
    sys.exit(1 if failed else 0)
