"""Shared by the command-line study tests: a small Oldroyd-B study whose runs take about a
second, and the comparison of two study.json files, statistic by statistic."""
import json
import math


def small_study(name, sound_speeds):
    """Pure-fluid Couette runs of an 0.8 x 0.8 x 1 box at dx 0.1, one per sound speed (which sets
    the time step, hence each run's cost). The momentum form: the paths are compared statistic by
    statistic relative to each one's value, and the transport form's compression energy on the
    lattice is a near cancellation of its two terms, so its round-off is not small against itself."""
    return {
        "study": name,
        "scene": {"box": [0.8, 0.8, 1.0], "dx": 0.1,
                  "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": 10,
                            "polymer": {"viscosity": 0.5, "deborah": 0.5}},
                  "shear_rate": 1.0, "initial_velocity": "couette",
                  "numerics": {"background_pressure_form": "momentum"},
                  "run": {"strain": 0.3, "sample_every_strain": 0.01}},
        "sweep": {"fluid.sound_speed": list(sound_speeds)},
    }


def statistics(path):
    """Every member's steady values and every point's ensemble means, by (member or point, quantity)."""
    d = json.load(open(path))
    return {(m["id"], q): v for p in d["points"] for m in p["members"] for q, v in m.get("steady", {}).items()} | {
        (str(i), q): s["mean"] for i, p in enumerate(d["points"]) for q, s in p["statistics"].items()}


def largest_relative_difference(a, b):
    """Over the finite numbers of statistics() a that b has too; infinity when there are none."""
    return max((abs(a[k] - b[k]) / max(abs(a[k]), 1e-300) for k in a
                if isinstance(a[k], float) and isinstance(b.get(k), float) and math.isfinite(a[k])), default=math.inf)
