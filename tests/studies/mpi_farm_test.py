"""The MPI task farm (`mpirun -np 3 vesph --threads 1 run STUDY`, a build with VESPH_MPI=ON)
gives the study.json of the TBB path to 1e-12 and hands the runs out longest first; a run
whose directory another process holds is refused while the others finish, and the next farm
completes it; a run that goes unstable is recorded as failed and the farm goes on (exit 3);
a rank killed with SIGKILL mid-run ends the job, and the same command then resumes the
study from the checkpoints to the same result; SIGUSR1 to mpirun stops every rank at a
checkpoint (exit 4).

Open MPI refuses to run as root unless told; the two variables are set here, for the
processes this test starts, never globally.

Usage: /usr/bin/python3 tests/studies/mpi_farm_test.py VESPH MPIEXEC
"""
import copy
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
from study_compare import largest_relative_difference, small_study, statistics  # noqa: E402

vesph, mpiexec = sys.argv[1], sys.argv[2]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def farm_command(f, out, ranks=3):
    return [mpiexec, "--oversubscribe", "-np", str(ranks), vesph, "--threads", "1", "run", f, "--out", out]


def farm(f, out, ranks=3):
    return subprocess.run(farm_command(f, out, ranks), capture_output=True, text=True, env=env)


def plain(f, out):
    return subprocess.run([vesph, "--threads", "2", "run", f, "--out", out, "--quiet"], capture_output=True, text=True)


def compare(reference, other, what):
    sa, sb = statistics(os.path.join(reference, "study.json")), statistics(os.path.join(other, "study.json"))
    check(sa.keys() == sb.keys() and len(sa) > 10, "%s: statistics differ in their keys" % what)
    worst = largest_relative_difference(sa, sb)
    check(worst <= 1e-12, "%s differs from the TBB path by %.3g relative" % (what, worst))
    print("%s: %d statistics compared, largest relative difference %.3g" % (what, len(sa), worst))


# The sound speed sets the time step, so the costs differ and longest-first is an order.
study = small_study("mpi_farm_test", [10, 14, 12, 18, 16])

with tempfile.TemporaryDirectory() as tmp:
    f = os.path.join(tmp, "study.json")
    json.dump(study, open(f, "w"))
    a, b = os.path.join(tmp, "a"), os.path.join(tmp, "b")
    r = plain(f, a)
    check(r.returncode == 0, "TBB path: exit %d %s" % (r.returncode, r.stderr))

    # One run's directory held by another process (here this test): refused, the rest run.
    os.makedirs(os.path.join(b, "runs", "p002-m00"))
    with open(os.path.join(b, "runs", "p002-m00", ".vesph.lock"), "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        r = farm(f, b)
    check(r.returncode == 3 and "run p002-m00 refused" in r.stderr and "another vesph process" in r.stderr,
          "held run: exit %d %s" % (r.returncode, r.stderr[-600:]))
    done = sorted(os.path.basename(os.path.dirname(p)) for p in glob.glob(os.path.join(b, "runs", "*", "summary.json")))
    check(done == ["p000-m00", "p001-m00", "p003-m00", "p004-m00"], "held run: finished %s" % done)
    record = json.load(open(os.path.join(b, "farm.json")))
    check(record["ranks"] == 3 and len({r["rank"] for r in record["runs"]}) >= 2,
          "farm.json: ranks %s" % [(r["id"], r.get("rank")) for r in record["runs"]])
    order = sorted(record["runs"], key=lambda r: r["handed_out"])
    check(all(x["cost"] >= y["cost"] for x, y in zip(order, order[1:])),
          "not longest first: %s" % [(r["id"], r["cost"]) for r in order])
    check(all(r["waited_seconds"] >= 0 and r["seconds"] > 0 for r in record["runs"]), "farm.json times: %s" % record)

    # Released: the next farm runs only that run, and the study equals the TBB path's.
    r = farm(f, b)
    check(r.returncode == 0 and "1 runs completed, 4 already done" in r.stdout,
          "second farm: exit %d %s %s" % (r.returncode, r.stdout[-600:], r.stderr[-600:]))
    compare(a, b, "farm of 3 ranks")

    # A run that goes unstable is recorded and the farm goes on.
    unstable = copy.deepcopy(study)
    unstable["sweep"] = {"numerics.time_step": [0.002, 0.2]}
    fu = os.path.join(tmp, "unstable.json")
    json.dump(unstable, open(fu, "w"))
    u = os.path.join(tmp, "u")
    r = farm(fu, u, ranks=2)
    check(r.returncode == 3 and os.path.exists(os.path.join(u, "runs", "p000-m00", "summary.json"))
          and json.load(open(os.path.join(u, "runs", "p001-m00", "error.json")))["kind"] == "instability",
          "unstable run: exit %d %s" % (r.returncode, r.stdout[-400:]))
    members = {m["id"]: m["status"] for p in json.load(open(os.path.join(u, "study.json")))["points"] for m in p["members"]}
    check(members == {"p000-m00": "done", "p001-m00": "failed"}, "unstable run: members %s" % members)

    # Runs long enough to be stopped mid-way, with checkpoints every tenth of a run: about 3 s
    # each on one core, so that the runs holding checkpoints are still running when the
    # killed rank's job is torn down (at strain 1.5, 1 s a run, a faster step once let them
    # all finish, removing their checkpoints, before the teardown reached them).
    slow = copy.deepcopy(study)
    slow["scene"]["run"]["strain"] = 4.5
    slow["sweep"]["fluid.sound_speed"] = [10, 12, 14]
    fs_ = os.path.join(tmp, "slow.json")
    json.dump(slow, open(fs_, "w"))
    ref, k, s = (os.path.join(tmp, n) for n in ("ref", "k", "s"))
    r = plain(fs_, ref)
    check(r.returncode == 0, "TBB path (slow): exit %d %s" % (r.returncode, r.stderr))

    def start_farm_and_wait_for_checkpoint(out):
        p = subprocess.Popen(farm_command(fs_, out), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        deadline = time.time() + 120
        while time.time() < deadline and not glob.glob(os.path.join(out, "runs", "*", "checkpoint.bin")):
            time.sleep(0.05)
        return p

    # kill -9 one rank mid-run: the job ends; the same command resumes to the same result.
    p = start_farm_and_wait_for_checkpoint(k)
    ranks = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True).stdout.split()
    check(len(ranks) == 3, "the farm's rank processes: %s" % ranks)
    if ranks:
        os.kill(int(ranks[-1]), signal.SIGKILL)
    p.communicate(timeout=120)
    left = glob.glob(os.path.join(k, "runs", "*", "checkpoint.bin"))
    check(p.returncode != 0 and left, "killed rank: exit %d, checkpoints left %s" % (p.returncode, left))
    r = farm(fs_, k)
    check(r.returncode == 0, "farm after the kill: exit %d %s" % (r.returncode, r.stderr[-600:]))
    compare(ref, k, "farm resumed after kill -9 of a rank")

    # SIGUSR1 to mpirun (what a scheduler sends before its limit): every rank checkpoints, exit 4.
    p = start_farm_and_wait_for_checkpoint(s)
    p.send_signal(signal.SIGUSR1)
    out, err = p.communicate(timeout=120)
    check(p.returncode == 4 and "give the same command to resume" in err, "SIGUSR1: exit %d %s" % (p.returncode, err[-600:]))
    r = farm(fs_, s)
    check(r.returncode == 0, "farm after SIGUSR1: exit %d %s" % (r.returncode, r.stderr[-600:]))
    compare(ref, s, "farm resumed after SIGUSR1")

for x in failures:
    print("FAIL", x)
sys.exit(1 if failures else 0)
