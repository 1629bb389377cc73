"""The MPI task farm with partitions (`mpirun -np 4 vesph --threads 1 run STUDY --ranks-per-run 2`,
a build with VESPH_MPI=ON): two partitions of two ranks, each run cut into two slabs along y over
its partition, give the study.json of the TBB path to 1e-12 (every member's steady statistics and
every point's ensemble means; a quantity that vanishes exactly, such as N2, against the largest of
its family, the stresses):
- a pure-fluid sweep of four runs, each run's summary.json saying it was cut into 2 slabs;
- a suspension ensemble of two members sharing one matrix companion (a thinner box, which runs on
  one rank of the partition that takes it first while the other partition's run waits for it),
  stopped by SIGUSR1 to one rank alone (its partition agrees on it and checkpoints, exit 4), one
  checkpoint then damaged, and resumed by the same command: the damaged one is set aside and its
  run restarts.
A run that goes unstable is recorded as failed (exit 3) and a run another process holds is refused
while the others finish.
A full disk under a partition stops it as it stops one process (exit 1, nothing failed), and the
same command finishes the study once there is room. Refused before any run, naming the numbers: a world that is not a multiple of --ranks-per-run, a
run whose box cannot take that many slabs, and --ranks-per-run without an MPI launcher.

Open MPI refuses to run as root unless told; the two variables are set here, for the processes
this test starts, never globally.

Usage: /usr/bin/python3 tests/studies/mpi_farm_partitions_test.py VESPH MPIEXEC
"""
import fcntl
import glob
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from study_compare import small_study, statistics  # noqa: E402

vesph, mpiexec = sys.argv[1], sys.argv[2]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_mpi_yield_when_idle="1")
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def world_ranks(mpirun_pid):
    """The rank processes mpirun started, pid -> world rank (from their environment)."""
    out = {}
    for pid in subprocess.run(["pgrep", "-P", str(mpirun_pid)], capture_output=True, text=True).stdout.split():
        try:
            env_ = open("/proc/%s/environ" % pid, "rb").read().split(b"\0")
        except OSError:
            continue
        for v in env_:
            if v.startswith(b"OMPI_COMM_WORLD_RANK="):
                out[int(pid)] = int(v.split(b"=")[1])
    return out


def farm_command(f, out, ranks=4, per_run=2):
    return [mpiexec, "--oversubscribe", "--bind-to", "none", "-np", str(ranks), vesph, "--threads", "1", "run", f,
            "--out", out, "--ranks-per-run", str(per_run)]


def farm(f, out, ranks=4, per_run=2):
    return subprocess.run(farm_command(f, out, ranks, per_run), capture_output=True, text=True, env=env, timeout=900)


def plain(f, out):
    return subprocess.run([vesph, "--threads", "2", "run", f, "--out", out, "--quiet"], capture_output=True, text=True)


# A decomposed run adds its terms in another order than one process, so results agree to
# round-off of the quantities they are made of: a quantity that vanishes in the exact
# solution (N2, a mirrored-pressure power) is measured against its family's largest member
# of the same run or point (the stresses; the power the walls put in), others against themselves.
FAMILIES = {"stress": ("shear_stress", "polymer_shear_stress", "first_normal_stress_difference",
                       "second_normal_stress_difference"),
            "power": ("power_boundary", "power_mirrored_pressure", "power_mirrored_stress", "rate_compression",
                      "rate_elastic", "rate_kinetic", "dissipation_viscous", "dissipation_elastic")}


def largest_scaled_difference(a, b):
    worst, where = 0.0, None
    for (owner, q), x in a.items():
        if not isinstance(x, float) or not isinstance(b.get((owner, q)), float):
            continue
        scale = abs(x)
        for members in FAMILIES.values():
            if q in members:
                scale = max([scale] + [abs(a[(owner, m)]) for m in members if isinstance(a.get((owner, m)), float)])
        d = abs(x - b[(owner, q)]) / max(scale, 1e-300)
        if d > worst:
            worst, where = d, (owner, q)
    return worst, where


def compare(reference, other, what):
    sa, sb = statistics(os.path.join(reference, "study.json")), statistics(os.path.join(other, "study.json"))
    check(sa.keys() == sb.keys() and len(sa) > 10, "%s: the same statistics (%d)" % (what, len(sa)))
    worst, where = largest_scaled_difference(sa, sb)
    check(worst <= 1e-12, "%s: %d statistics within %.3g of the TBB path (largest: %s)" % (what, len(sa), worst, where))


with tempfile.TemporaryDirectory() as tmp:
    # L_y = 1.6 at dx 0.1 (cutoff 0.4, reach 0.44): two slabs of 0.8; at most three.
    fluid = small_study("farm_partitions", [10, 14, 12, 18])
    fluid["scene"]["box"] = [0.8, 1.6, 1.0]
    ff = os.path.join(tmp, "fluid.json")
    json.dump(fluid, open(ff, "w"))
    a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
    r = plain(ff, a)
    check(r.returncode == 0, "TBB path: exit %d %s" % (r.returncode, r.stderr[-400:]))
    r = farm(ff, b)
    check(r.returncode == 0 and "over 2 partitions of 2 ranks" in r.stdout,
          "4 ranks, 2 per run: exit %d %s %s" % (r.returncode, r.stdout[-400:], r.stderr[-600:]))
    if r.returncode == 0:
        compare(a, b, "pure fluid, 2 partitions of 2 ranks")
        record = json.load(open(os.path.join(b, "farm.json")))
        leaders = sorted({x["rank"] for x in record["runs"]})
        check(record["ranks_per_run"] == 2 and leaders == [0, 2] and
              all(x["outcome"] == "done" for x in record["runs"]),
              "farm.json: ranks per run %s, runs led by ranks %s" % (record["ranks_per_run"], leaders))
        cut = [json.load(open(f))["mpi_ranks"] for f in sorted(glob.glob(os.path.join(b, "runs", "*", "summary.json")))]
        check(cut == [2, 2, 2, 2], "every run cut into 2 slabs (summary.json mpi_ranks): %s" % cut)

    # A run that goes unstable is recorded as failed by its partition, and the farm goes on (exit 3).
    unstable = json.loads(json.dumps(fluid))
    unstable["sweep"] = {"numerics.time_step": [0.002, 0.2]}
    fu, u = os.path.join(tmp, "unstable.json"), os.path.join(tmp, "u")
    json.dump(unstable, open(fu, "w"))
    r = farm(fu, u)
    error = os.path.join(u, "runs", "p001-m00", "error.json")
    check(r.returncode == 3 and os.path.exists(os.path.join(u, "runs", "p000-m00", "summary.json"))
          and os.path.exists(error) and json.load(open(error))["kind"] == "instability"
          and "run p001-m00 failed" in r.stderr,
          "unstable run: exit %d %s" % (r.returncode, r.stderr[-400:]))

    # A run whose directory another process holds is refused while the others finish; the next
    # farm completes it.
    held = os.path.join(tmp, "held")
    os.makedirs(os.path.join(held, "runs", "p002-m00"))
    with open(os.path.join(held, "runs", "p002-m00", ".vesph.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        r = farm(ff, held)
    done = sorted(os.path.basename(os.path.dirname(x)) for x in glob.glob(os.path.join(held, "runs", "*", "summary.json")))
    check(r.returncode == 3 and "run p002-m00 refused" in r.stderr and "another vesph process" in r.stderr
          and done == ["p000-m00", "p001-m00", "p003-m00"], "held run: exit %d, finished %s %s" % (r.returncode, done, r.stderr[-300:]))
    r = farm(ff, held)
    check(r.returncode == 0 and "1 runs completed, 3 already done" in r.stdout, "held run, released: exit %d %s" % (r.returncode, r.stdout[-300:]))
    if r.returncode == 0:
        compare(a, held, "held run, then completed")

    # A suspension ensemble: two members, one matrix companion between them.
    suspension = {
        "study": "farm_partitions_suspension",
        "scene": {"box": [4.8, 6.0, 4.8], "dx": 0.4,
                  "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 20.3,
                            "polymer": {"viscosity": 2.71, "deborah": 1.0}},
                  "shear_rate": 1.692, "initial_velocity": "couette",
                  "spheres": {"radius": 1.0, "count": 2, "placement": "random", "wall_clearance": 0.3},
                  "numerics": {"conformation": "log"},
                  "run": {"strain": 2.0, "sample_every_strain": 0.02, "average_from_strain": 0.0,
                          "checkpoint_every_strain": 0.1}},
        "ensemble": {"members": 2, "seed": 3},
    }
    fs_ = os.path.join(tmp, "suspension.json")
    json.dump(suspension, open(fs_, "w"))
    ref, s = os.path.join(tmp, "ref"), os.path.join(tmp, "s")
    r = plain(fs_, ref)
    check(r.returncode == 0, "TBB path (suspension): exit %d %s" % (r.returncode, r.stderr[-400:]))
    # SIGUSR1 to one rank alone (world rank 3, not a leader): its partition agrees on it and stops
    # its run at a checkpoint, the farm hands out no more, exit 4.
    p = subprocess.Popen(farm_command(fs_, s), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    deadline = time.time() + 300
    while time.time() < deadline and len(glob.glob(os.path.join(s, "runs", "*", "checkpoint.bin"))) < 2:
        time.sleep(0.05)
    member = [pid for pid in world_ranks(p.pid) if world_ranks(p.pid)[pid] == 3]
    check(len(member) == 1, "world rank 3's process found: %s" % member)
    for pid in member:
        os.kill(pid, signal.SIGUSR1)
    out, err = p.communicate(timeout=300)
    left = glob.glob(os.path.join(s, "runs", "*", "checkpoint.bin"))
    check(p.returncode == 4 and left and "give the same command to resume" in err,
          "SIGUSR1 to rank 3 alone: exit %d, checkpoints left %d %s" % (p.returncode, len(left), err[-600:]))
    # One of them damaged: rank 0 of its partition sets it aside and the run restarts.
    damaged = sorted(left)[0] if left else None
    if damaged:
        with open(damaged, "r+b") as c:
            c.seek(os.path.getsize(damaged) // 2)
            byte = c.read(1)
            c.seek(-1, 1)
            c.write(bytes([byte[0] ^ 0xFF]))
    r = farm(fs_, s)
    check(r.returncode == 0, "the same command after SIGUSR1: exit %d %s" % (r.returncode, r.stderr[-600:]))
    if damaged:
        summary = json.load(open(os.path.join(os.path.dirname(damaged), "summary.json")))
        check("set aside as" in r.stderr and os.path.exists(damaged + ".damaged") and
              summary.get("restarted_after_damaged_checkpoint") == damaged + ".damaged",
              "the damaged checkpoint set aside and its run restarted: %s" % r.stderr[-400:])
    if r.returncode == 0:
        compare(ref, s, "suspension stopped and resumed (one checkpoint damaged), 2 partitions of 2 ranks")
        companions = glob.glob(os.path.join(s, "matrix", "*", "summary.json"))
        members = [json.load(open(f)) for f in sorted(glob.glob(os.path.join(s, "runs", "*", "summary.json")))]
        check(len(companions) == 1 and json.load(open(companions[0]))["mpi_ranks"] == 1
              and [m["mpi_ranks"] for m in members] == [2, 2] and len({m["matrix"]["run"] for m in members}) == 1,
              "the members cut into 2 slabs, their one matrix companion (L_y = 2 cutoffs) on 1 rank")

    # A full disk (a 1.6 MB tmpfs: two runs' files fit, or checkpoints of the two running; how many
    # finish depends on the partitions' timing; skipped where none can be mounted) under two
    # partitions: the leader of each cannot write, every rank stops as one process stops; what
    # finished is kept, none is failed, exit 1 (study.h5 may not fit either: that is said, not
    # a crash); with room again (a copy on the ordinary disk) the same command finishes the
    # study, as the TBB path's.
    tiny = os.path.join(tmp, "tiny")
    os.makedirs(tiny)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1600k", "tmpfs", tiny], capture_output=True).returncode != 0:
        print("skipped: cannot mount a tmpfs here (needs root): the full disk under partitions is untested")
    else:
        full = os.path.join(tiny, "s")
        try:
            r = farm(ff, full)
            kept = os.path.join(tmp, "kept")
            subprocess.run(["cp", "-a", full, kept], check=True)
        finally:
            subprocess.run(["umount", tiny])
        runs = glob.glob(os.path.join(kept, "runs", "*"))
        finished = [d for d in runs if os.path.exists(os.path.join(d, "summary.json"))]
        failed = [d for d in runs if os.path.exists(os.path.join(d, "error.json"))]
        check(r.returncode == 1 and "No space left on device" in r.stderr and "free space and give the same command" in r.stderr
              and len(finished) < 4 and not failed,
              "full disk: exit %d, %d finished, %d failed %s" % (r.returncode, len(finished), len(failed), r.stderr[-500:]))
        os.remove(os.path.join(kept, ".vesph.lock")) if os.path.exists(os.path.join(kept, ".vesph.lock")) else None
        r = farm(ff, kept)
        check(r.returncode == 0, "full disk, then room: exit %d %s" % (r.returncode, r.stderr[-400:]))
        if r.returncode == 0:
            compare(a, kept, "full disk, then finished with room")

    # Refused before any run.
    r = farm(ff, os.path.join(tmp, "three"), ranks=3)
    check(r.returncode == 2 and "does not divide the 3 ranks" in r.stderr, "3 ranks, 2 per run: exit %d %s" % (r.returncode, r.stderr[-300:]))
    r = farm(ff, os.path.join(tmp, "four"), ranks=4, per_run=4)
    check(r.returncode == 2 and "--ranks-per-run" in r.stderr and "run p000-m00" in r.stderr and "use at most 3 ranks" in r.stderr,
          "4 slabs of a box that allows 3: exit %d %s" % (r.returncode, r.stderr[-400:]))
    r = subprocess.run([vesph, "run", ff, "--out", os.path.join(tmp, "alone"), "--ranks-per-run", "2"],
                       capture_output=True, text=True)
    check(r.returncode == 2 and "needs mpirun" in r.stderr, "without mpirun: exit %d %s" % (r.returncode, r.stderr[-300:]))

for x in failures:
    print("FAIL", x)
sys.exit(1 if failures else 0)
