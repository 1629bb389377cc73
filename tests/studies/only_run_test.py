"""A study run one run at a time, as Slurm array tasks would (`vesph run STUDY --only-run`),
then `vesph aggregate`, gives the study.json of the plain `vesph run STUDY` to 1e-12; a
duplicate task refuses its run (the run directory's lock), a whole-study process refuses a
directory that single runs hold, an unknown run is exit 2, and aggregating an unfinished
study lists what is missing (exit 3).

Usage: /usr/bin/python3 tests/studies/only_run_test.py VESPH
"""
import fcntl
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from study_compare import largest_relative_difference, small_study, statistics  # noqa: E402

vesph = sys.argv[1]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def run(*args, threads="1"):
    return subprocess.run([vesph, "--threads", threads, *args], capture_output=True, text=True)


study = small_study("only_run_test", [10, 12, 14])

with tempfile.TemporaryDirectory() as tmp:
    f = os.path.join(tmp, "study.json")
    json.dump(study, open(f, "w"))
    a, b, c = (os.path.join(tmp, n) for n in "abc")

    r = run("run", f, "--out", a, "--quiet", threads="2")
    check(r.returncode == 0, "plain study: exit %d %s" % (r.returncode, r.stderr))

    r = run("run", f, "--out", b, "--only-run", "7")
    check(r.returncode == 2 and "index from 0 to 2" in r.stderr, "unknown run: exit %d %s" % (r.returncode, r.stderr))

    # A duplicate task: the run directory's lock is held (here by this test), so it refuses.
    os.makedirs(os.path.join(b, "runs", "p000-m00"))
    with open(os.path.join(b, "runs", "p000-m00", ".vesph.lock"), "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        r = run("run", f, "--out", b, "--only-run", "0")
        check(r.returncode == 1 and "another vesph process" in r.stderr, "duplicate task: exit %d %s" % (r.returncode, r.stderr))
    # Single runs hold the study directory shared: a whole-study process is refused meanwhile.
    with open(os.path.join(b, ".vesph.lock"), "w") as held:
        fcntl.flock(held, fcntl.LOCK_SH)
        r = run("run", f, "--out", b)
        check(r.returncode == 1 and "another vesph process" in r.stderr, "whole study beside tasks: exit %d %s" % (r.returncode, r.stderr))

    # Two tasks side by side (by index and by id), then the third, then the third again.
    procs = [subprocess.Popen([vesph, "--threads", "1", "run", f, "--out", b, "--only-run", w, "--quiet"],
                              stderr=subprocess.PIPE, text=True) for w in ("0", "p001-m00")]
    for p in procs:
        p.wait()
        check(p.returncode == 0, "concurrent task: exit %d %s" % (p.returncode, p.stderr.read()))
    r = run("run", f, "--out", b, "--only-run", "2")
    check(r.returncode == 0 and "done" in r.stdout, "third task: exit %d %s" % (r.returncode, r.stderr))
    r = run("run", f, "--out", b, "--only-run", "2")
    check(r.returncode == 0 and "already done" in r.stdout, "repeated task: %s" % r.stdout)
    check(not os.path.exists(os.path.join(b, "study.json")), "a single run aggregated")

    r = run("aggregate", f, "--out", b)
    check(r.returncode == 0 and "3 of 3 runs finished" in r.stdout, "aggregate: exit %d %s %s" % (r.returncode, r.stdout[-300:], r.stderr[-300:]))
    if not os.path.exists(os.path.join(b, "study.json")):
        sys.exit("FAIL aggregate wrote no study.json: %s %s; earlier: %s" % (r.stdout[-500:], r.stderr[-500:], failures))
    sa, sb = statistics(os.path.join(a, "study.json")), statistics(os.path.join(b, "study.json"))
    check(sa.keys() == sb.keys() and len(sa) > 10, "statistics differ in their keys")
    worst = largest_relative_difference(sa, sb)
    check(worst <= 1e-12, "task-by-task study differs from the plain one by %.3g relative" % worst)
    print("%d statistics compared, largest relative difference %.3g" % (len(sa), worst))

    # The study file is recorded with its CRC-32; an edited one (a sweep value added) is said.
    record = json.load(open(os.path.join(b, "study_file.json")))
    check(len(record["crc32"]) == 8 and record["earlier_crc32"] == [], "study_file.json: %s" % record)
    study["sweep"]["fluid.sound_speed"].append(16)
    json.dump(study, open(f, "w"))
    r = run("run", f, "--out", b, "--only-run", "3")
    edited = json.load(open(os.path.join(b, "study_file.json")))
    check(r.returncode == 0 and "was started from a study file with CRC-32 " + record["crc32"] in r.stderr
          and edited["earlier_crc32"] == [record["crc32"]], "edited study: exit %d %s %s" % (r.returncode, r.stderr, edited))
    study["sweep"]["fluid.sound_speed"].pop()
    json.dump(study, open(f, "w"))

    r = run("run", f, "--out", c, "--only-run", "1")
    r = run("aggregate", f, "--out", c)
    check(r.returncode == 3 and "1 of 3 runs finished" in r.stdout and "pending p000-m00" in r.stdout,
          "aggregate of an unfinished study: exit %d %s" % (r.returncode, r.stdout[-400:]))

for x in failures:
    print("FAIL", x)
sys.exit(1 if failures else 0)
