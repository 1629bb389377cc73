"""One scene over MPI ranks from the command line (`mpirun -np P vesph run SCENE`, a build with
VESPH_MPI=ON): the scene cut into slabs along y, rank 0 writing. Against the same scene run in one
process:
- 3 ranks: summary.json's statistics within 1e-12 relative (a block-averaging error of a column
  that is constant to round-off, such as the fluid volume fraction, is itself round-off: those are
  compared to 1e-12 of their mean), every floating-point dataset of run.h5 within 1e-12 of its
  largest magnitude, and as many snapshots;
- 2 ranks stopped by SIGUSR1 to mpirun (every rank checkpoints, exit 4), then the same command on
  3 ranks resumes the checkpoint and ends as the one-process run does (1e-12);
- 4 ranks on a box that allows 3 are refused, naming the numbers.
The suspension's matrix companion (a thinner box) runs on the ranks it fits.

Usage: python3 tests/parallel/mpi_scene_test.py VESPH MPIEXEC   (Debian's python3, with python3-h5py)
"""
import glob
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

vesph, mpiexec = sys.argv[1], sys.argv[2]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_mpi_yield_when_idle="1")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def scene(strain):
    # L_y = 6 at dx 0.4 (cutoff 1.6, reach 1.76): slabs of 2 at three ranks.
    return {"box": [4.8, 6.0, 4.8], "dx": 0.4,
            "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 20.3,
                      "polymer": {"viscosity": 2.71, "deborah": 1.0}},
            "shear_rate": 1.692, "initial_velocity": "couette",
            "spheres": {"radius": 1.0, "count": 2, "placement": "random", "wall_clearance": 0.3, "seed": 3},
            "numerics": {"conformation": "log"},
            "run": {"strain": strain, "sample_every_strain": 0.02, "average_from_strain": 0.0,
                    "snapshot_every_strain": strain / 2}}


def command(ranks, scene_file, out):
    run = [vesph, "--threads", "1", "run", scene_file, "--out", out]
    return run if ranks == 0 else [mpiexec, "--oversubscribe", "-np", str(ranks)] + run


def numbers(tree, path=""):
    """Every number of a summary.json, by its path (timings and per-rank counts left out)."""
    if isinstance(tree, dict):
        out = {}
        for k, v in tree.items():
            if k not in ("wall_seconds", "phase_seconds", "neighbour_list_builds", "particle_bytes_per_fluid_particle",
                         "mpi_ranks"):
                out |= numbers(v, path + "/" + k)
        return out
    return {path: tree} if isinstance(tree, (int, float)) and not isinstance(tree, bool) else {}


def compare(reference, out, what):
    a = numbers(json.load(open(os.path.join(reference, "summary.json"))))
    b = numbers(json.load(open(os.path.join(out, "summary.json"))))
    check(a.keys() == b.keys(), what + ": the same summary entries")
    worst, where = 0.0, ""
    for k in a.keys() & b.keys():
        scale = abs(a[k])
        if k.endswith("/stderr"):
            scale = max(scale, abs(a.get(k[: -len("stderr")] + "mean", 0.0)))
        d = abs(a[k] - b[k]) / max(scale, 1e-300)
        if d > worst:
            worst, where = d, k
    check(worst <= 1e-12, "%s: summary within %.2g of one process (worst %s)" % (what, worst, where))
    with h5py.File(os.path.join(reference, "run.h5")) as fa, h5py.File(os.path.join(out, "run.h5")) as fb:
        worst, where = 0.0, ""
        names = []
        fa.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        for n in names:
            x, y = fa[n][()], fb[n][()]
            if not isinstance(x, np.ndarray) or x.dtype.kind != "f" or x.size == 0:
                continue
            if x.shape != y.shape:
                check(False, "%s: run.h5 %s has shape %s, not %s" % (what, n, y.shape, x.shape))
                continue
            scale = np.nanmax(np.abs(x))
            d = float(np.nanmax(np.abs(x - y)) / scale) if scale > 0 else float(np.nanmax(np.abs(y)))
            if d > worst:
                worst, where = d, n
        check(worst <= 1e-12, "%s: %d run.h5 datasets within %.2g (worst %s)" % (what, len(names), worst, where))


with tempfile.TemporaryDirectory() as d:
    short, long_ = os.path.join(d, "short.json"), os.path.join(d, "long.json")
    json.dump(scene(0.1), open(short, "w"))
    json.dump(scene(3.0), open(long_, "w"))
    one, three = os.path.join(d, "one"), os.path.join(d, "three")
    r = subprocess.run(command(0, short, one), capture_output=True, text=True, env=env)
    check(r.returncode == 0, "one process: exit %d %s" % (r.returncode, r.stderr[-400:]))
    r = subprocess.run(command(3, short, three), capture_output=True, text=True, env=env, timeout=600)
    check(r.returncode == 0 and "over 3 MPI ranks" in r.stdout, "3 ranks: exit %d %s" % (r.returncode, r.stderr[-600:]))
    if r.returncode == 0:
        compare(one, three, "3 ranks")
        check(len(glob.glob(os.path.join(three, "snapshots", "*.h5"))) == len(glob.glob(os.path.join(one, "snapshots", "*.h5"))) > 0,
              "3 ranks: as many snapshots")

    # Stopped on 2 ranks, resumed on 3.
    whole, stopped = os.path.join(d, "whole"), os.path.join(d, "stopped")
    r = subprocess.run(command(0, long_, whole), capture_output=True, text=True, env=env)
    check(r.returncode == 0, "one process, long: exit %d" % r.returncode)
    p = subprocess.Popen(command(2, long_, stopped), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    deadline = time.time() + 120
    while time.time() < deadline and not glob.glob(os.path.join(stopped, "matrix", "*", "summary.json")):
        time.sleep(0.05)
    time.sleep(1.0)  # inside the suspension's run
    p.send_signal(signal.SIGUSR1)
    out, err = p.communicate(timeout=300)
    check(p.returncode == 4 and os.path.exists(os.path.join(stopped, "checkpoint.bin")),
          "SIGUSR1 on 2 ranks: exit %d, checkpoint left %s %s" % (p.returncode, os.path.exists(os.path.join(stopped, "checkpoint.bin")), err[-400:]))
    r = subprocess.run(command(3, long_, stopped), capture_output=True, text=True, env=env, timeout=600)
    check(r.returncode == 0 and "resumed from the checkpoint" in r.stdout,
          "resumed on 3 ranks: exit %d %s" % (r.returncode, r.stderr[-400:]))
    if r.returncode == 0:
        compare(whole, stopped, "stopped on 2 ranks, resumed on 3")

    # More ranks than slabs the box allows.
    r = subprocess.run(command(4, short, os.path.join(d, "four")), capture_output=True, text=True, env=env, timeout=300)
    check(r.returncode != 0 and "use at most 3 ranks" in r.stderr, "4 ranks refused: exit %d %s" % (r.returncode, r.stderr[-300:]))

for x in failures:
    print("FAIL", x)
sys.exit(1 if failures else 0)
