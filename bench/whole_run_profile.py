"""Where a whole run's time goes: runs scenes through build/vesph and tabulates summary.json
"phase_seconds" (engine/core/phase_clock.hpp) per fluid particle-step, against the run's own
total. Each scene is run `--repeat` times alternately, so the VM's drift spreads over all.

Usage: /usr/bin/python3 bench/whole_run_profile.py [--threads 1] [--repeat 2] [--out FILE.md]
(through scripts/whole_run_profile.sh, which builds first). Give it the machine to itself."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VESPH = os.environ.get("VESPH", os.path.join(ROOT, "build", "vesph"))
PHASES = ["neighbours", "density", "forces", "body_pairs", "spheres", "integration", "checks", "sampling", "output",
          "other"]


def scene_variants():
    """(label, scene) pairs: the issue's walled 64 000-particle run at two sampling intervals,
    and the paper box with 49 spheres for a few steps."""
    walled = json.load(open(os.path.join(ROOT, "studies", "scenes", "walled_couette_64k.json")))
    often = json.loads(json.dumps(walled))
    often["run"]["sample_every_strain"] = 0.01
    paper = json.load(open(os.path.join(ROOT, "studies", "scenes", "paper_box_step_timing.json")))
    return [("walled 64k, sample every 0.05 strain", walled),
            ("walled 64k, sample every 0.01 strain", often),
            ("paper box a/dx 4, 49 spheres, De 1", paper)]


def run(scene, threads, work):
    path = os.path.join(work, "scene.json")
    with open(path, "w") as f:
        json.dump(scene, f)
    out = os.path.join(work, "out")
    subprocess.run([VESPH, "run", path, "--out", out, "--quiet", "--threads", str(threads)], check=True,
                   stdout=subprocess.DEVNULL)
    s = json.load(open(os.path.join(out, "summary.json")))
    subprocess.run(["rm", "-rf", out], check=True)
    return s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    variants = scene_variants()
    measured = {label: [] for label, _ in variants}
    with tempfile.TemporaryDirectory() as work:
        for _ in range(args.repeat):
            for label, scene in variants:
                measured[label].append(run(scene, args.threads, work))
    lines = [f"threads {args.threads}; each row the mean of {args.repeat} runs taken alternately; "
             "ns per fluid particle-step, and the phase's share of the run", "",
             "| scene | steps | samples | steps/sample | run s | ns/particle-step | " +
             " | ".join(PHASES) + " | one sample / one step |",
             "|---|---|---|---|---|---|" + "---|" * len(PHASES) + "---|"]
    for label, runs in measured.items():
        steps, fluid = runs[0]["steps"], runs[0]["fluid_particles"]
        samples = samples_of(dict(variants)[label])
        mean = lambda key: sum(r["phase_seconds"][key] for r in runs) / len(runs)
        total = mean("run")
        per = lambda seconds: 1e9 * seconds / (steps * fluid)
        step_seconds = (total - mean("sampling") - mean("output") - mean("other")) / steps  # checks included
        cells = [f'{per(mean(p)):.0f} ({100 * mean(p) / total:.1f} %)' for p in PHASES]
        lines.append(f"| {label} | {steps} | {samples} | {steps / samples:.0f} | {total:.2f} | {per(total):.0f} | " +
                     " | ".join(cells) + f" | {mean('sampling') / samples / step_seconds:.2f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        with open(args.out, "a") as f:
            f.write(text + "\n")


def samples_of(scene):
    """The samples a scene's run takes (its length over its sampling interval)."""
    r = scene["run"]
    if "strain" in r:
        return round(r["strain"] / r["sample_every_strain"])
    return round(r["time"] / r["sample_every_time"])


if __name__ == "__main__":
    if not os.path.exists(VESPH):
        sys.exit(f"no {VESPH}: build first (bash scripts/build.sh)")
    main()
