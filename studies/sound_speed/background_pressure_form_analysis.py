#!/usr/bin/python3
"""Where the background pressure acts: studies/sound_speed/background_pressure_form.json,
transport_form_resolution.json (against background_pressure_resolution.json, the momentum form),
background_pressure_form_polymer.json, transport_form_sound_speed.json, transport_form_stiffness.json,
background_pressure_time_step.json, transport_form_stiff_background.json and transport_form_time_step_fine.json into results/sound_speed/background_pressure_form.md and
background_pressure_form.png. Per case and form
(numerics.background_pressure_form "momentum" or "transport") at P0 = 10, 30, 70 eta_t gamma: eta_r
(against the matrix companion; the pure fluids against eta_s + eta_p), the dissipation's eta_r and the
shift's share and the wall viscosity's means over strain 3-9 and 9-15 (no wall times: the runs shared the
machine with other work); per case
and form the spread of eta_r over P0, (max - min)/mean.

Usage: /usr/bin/python3 studies/sound_speed/background_pressure_form_analysis.py (after
vesph run studies/sound_speed/STUDY.json --out out/studies/sound_speed/STUDY for each, as
scripts/sound_speed.sh does)."""
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(ROOT, "out", "studies", "sound_speed")
STUDY = os.path.join(OUT, "background_pressure_form")
RESULTS = os.path.join(ROOT, "results", "sound_speed")
ETA_GAMMA = 8.46 * 1.692  # eta_t gamma of every case


def case_name(par):
    sphere = par.get("spheres") is not None
    polymer = par.get("fluid.polymer") is not None
    disorder = par.get("initial_disorder")
    if sphere:
        held = par.get("spheres.motion") == "fixed"
        adx = 1.0 / par["dx"]
        return "%s sphere%s, a/dx %.3g" % ("held" if held else "free", ", Oldroyd-B De 1" if polymer else "", adx)
    return "pure %s, %s" % ("Oldroyd-B De 1" if polymer else "fluid", "disordered start" if disorder else "lattice")


def wall_halves(run_dir):
    """The wall viscosity's means over strain 3-9 and 9-15 (relative to eta_t), from run.h5."""
    try:
        import h5py
        import numpy as np
    except ImportError:
        return None
    with h5py.File(os.path.join(run_dir, "run.h5"), "r") as f:
        ts = f["time_series"]
        strain = np.asarray(ts["strain"])
        eta = np.asarray(ts["relative_viscosity"])
    first = eta[(strain >= 3) & (strain < 9)].mean()
    second = eta[(strain >= 9) & (strain <= 15)].mean()
    return first, second


def study_runs(name):
    path = os.path.join(OUT, name, "study.json")
    if not os.path.exists(path):
        sys.exit("no %s: run the study first (see this script's docstring)" % path)
    with open(path) as f:
        study = json.load(f)
    return [(p["parameters"], m["summary"]) for p in study["points"] for m in p["members"] if m.get("status") == "done"]


def resolution_table():
    """eta_r against a/dx at each P0, transport against momentum (Oldroyd-B De 0.1, eta_p/eta_t 0.32)."""
    table = {}
    for form, name in (("momentum", "background_pressure_resolution"), ("transport", "transport_form_resolution")):
        for par, s in study_runs(name):
            p0 = round(par["fluid.background_pressure"] / ETA_GAMMA)
            table.setdefault(round(1.0 / par["dx"], 2), {})[(form, p0)] = s["relative_viscosity"]
    p0s = (10, 30, 70)
    lines = ["", "## eta_r against resolution (background_pressure_resolution.json, transport_form_resolution.json)", "",
             "Oldroyd-B De 0.1 (eta_p/eta_t 0.32, log), K 120, window strain 6-18; momentum uncalibrated "
             "(the sphere's eta_r does not depend on the calibration, see README section 10), transport calibrated.", "",
             "| a/dx | momentum P0 = 10 | 30 | 70 | spread | transport P0 = 10 | 30 | 70 | spread |", "|---|---|---|---|---|---|---|---|---|"]
    for adx in sorted(table):
        cells = []
        for form in ("momentum", "transport"):
            values = [table[adx].get((form, p0)) for p0 in p0s]
            cells += ["%.4f ± %.4f" % (v["mean"], v["stderr"]) if v else "-" for v in values]
            means = [v["mean"] for v in values if v]
            cells.append("%.2f %%" % (100.0 * (max(means) - min(means)) / (sum(means) / len(means))) if len(means) == 3 else "-")
        lines.append("| %.3g | %s |" % (adx, " | ".join(cells)))
    return lines


def packing_table():
    """The transport form's packing at the end of each resolution run: the fluid particles' mean distance to
    their nearest neighbour, in spacings, over those at least 2 dx from the sphere and the walls (periodic in x
    and y; from run.h5's final particles)."""
    try:
        import h5py
        import numpy as np
    except ImportError:
        return ["", "(packing table left out: h5py and numpy are needed, apt install python3-h5py)"]
    base = os.path.join(OUT, "transport_form_resolution")
    with open(os.path.join(base, "study.json")) as f:
        study = json.load(f)
    lines = ["", "## The packing at the end of the transport form's resolution runs (transport_form_resolution.json)", "",
             "| a/dx | P0/(eta_t gamma) | eta_r | nearest neighbour / dx (mean, standard deviation) |", "|---|---|---|---|"]
    rows = []
    for point in study["points"]:
        par = point["parameters"]
        for member in point["members"]:
            if member.get("status") != "done":
                continue
            with h5py.File(os.path.join(base, "runs", member["id"], "run.h5"), "r") as h:
                x = np.asarray(h["particles/position"])[np.asarray(h["particles/kind"]) == 0]
                centre = np.asarray(h["spheres/position"])[-1]
            with open(os.path.join(base, "runs", member["id"], "scene.json")) as f:
                box = np.array(json.load(f)["box"])
            dx = par["dx"]
            def wrapped(d):
                d = d.copy()
                d[..., 0] -= box[0] * np.round(d[..., 0] / box[0])
                d[..., 1] -= box[1] * np.round(d[..., 1] / box[1])
                return d
            r = np.linalg.norm(wrapped(x - centre), axis=1)
            inner = (r > 1.0 + 2 * dx) & (x[:, 2] > 2 * dx) & (x[:, 2] < box[2] - 2 * dx)
            nearest = []
            for i in np.flatnonzero(inner):
                d = np.linalg.norm(wrapped(x - x[i]), axis=1)
                d[i] = np.inf
                nearest.append(d.min() / dx)
            rows.append((1.0 / dx, par["fluid.background_pressure"] / ETA_GAMMA, member["summary"]["relative_viscosity"]["mean"],
                         float(np.mean(nearest)), float(np.std(nearest))))
    for adx, p0, eta, mean, std in sorted(rows):
        lines.append("| %.3g | %.0f | %.4f | %.3f, %.3f |" % (adx, p0, eta, mean, std))
    return lines


def polymer_table():
    """The P0 spread of the free sphere against De at eta_p/eta_t 0.32, in both forms."""
    rows = {}
    for par, s in study_runs("background_pressure_form_polymer"):
        key = (par["fluid.polymer.deborah"], par["numerics.background_pressure_form"])
        rows.setdefault(key, []).append((par["fluid.background_pressure"] / ETA_GAMMA, s["relative_viscosity"]))
    lines = ["", "## The polymer's share (background_pressure_form_polymer.json)", "",
             "Free sphere, a/dx 2.5, K 120, eta_p/eta_t 0.32, window strain 3-15.", "",
             "| De | form | P0 = 10 | 30 | 70 | spread |", "|---|---|---|---|---|---|"]
    for (de, form) in sorted(rows):
        values = [v for _, v in sorted(rows[(de, form)], key=lambda r: r[0])]
        means = [v["mean"] for v in values]
        lines.append("| %g | %s | %s | %.2f %% |" % (de, form, " | ".join("%.4f ± %.4f" % (v["mean"], v["stderr"]) for v in values),
                                                    100.0 * (max(means) - min(means)) / (sum(means) / len(means))))
    return lines


def sound_speed_table(study, p0_note):
    """eta_r against K in the transport form, with the spreads and the particles' density range in units of the
    flow stress, (max d - min d)/d_L K = (max P - min P)/(eta_t gamma), the mean over the window."""
    rows = {}
    for par, s in study_runs(study):
        case = "held sphere" if par.get("spheres.motion") == "fixed" else "free sphere"
        if par.get("fluid.polymer"):
            case += ", Oldroyd-B De 1"
        k = par["fluid.sound_speed"] ** 2 / ETA_GAMMA
        noise = (s["max_density"]["mean"] - s["min_density"]["mean"]) * k
        rows.setdefault(case, []).append((k, s["relative_viscosity"], noise))
    lines = ["", "## eta_r against K in the transport form (%s.json)" % study, "",
             "a/dx 2.5, %s, window strain 3-15; below each case the density range in units of the flow stress, "
             "(max P - min P)/(eta_t gamma)." % p0_note, "",
             "| case | K = 80 | 320 | 1280 | 5120 | spread 80-320 | spread 80-5120 |", "|---|---|---|---|---|---|---|"]
    spread = lambda m: 100.0 * (max(m) - min(m)) / (sum(m) / len(m))
    for case, r in rows.items():
        r.sort(key=lambda x: x[0])
        means = [v["mean"] for _, v, _ in r]
        lines.append("| %s | %s | %.2f %% | %.2f %% |" % (case, " | ".join("%.4f ± %.4f" % (v["mean"], v["stderr"]) for _, v, _ in r),
                                                         spread(means[:2]), spread(means)))
        lines.append("| (max P - min P)/(eta_t gamma) | %s | | |" % " | ".join("%.1f" % n for _, _, n in r))
    return lines


def runs_table(study, what):
    """Every run of a study, one row each: case, form, K, P0/(eta_t gamma), the time step, eta_r and the
    density range in units of the flow stress."""
    lines = ["", "## %s (%s.json)" % (what, study), "",
             "| case | form | K | P0/(eta_t gamma) | time step | eta_r | (max P - min P)/(eta_t gamma) |",
             "|---|---|---|---|---|---|---|"]
    rows = []
    for par, s in study_runs(study):
        case = "held sphere" if par.get("spheres.motion") == "fixed" else "free sphere"
        form = par.get("numerics.background_pressure_form", "transport")
        k = s["sound_speed"]["stiffness"]
        noise = (s["max_density"]["mean"] - s["min_density"]["mean"]) * k
        rows.append((case, form, k, s["sound_speed"]["background_pressure_over_viscous_stress"], s["time_step"],
                     s["relative_viscosity"], noise))
    for case, form, k, p0, dt, eta, noise in sorted(rows, key=lambda r: (r[0], r[1], r[2], r[3], -r[4])):
        lines.append("| %s | %s | %.0f | %.0f | %.5f | %.4f ± %.4f | %.1f |" % (case, form, k, p0, dt, eta["mean"], eta["stderr"], noise))
    return lines


def main():
    path = os.path.join(STUDY, "study.json")
    if not os.path.exists(path):
        sys.exit("no %s: run the study first (see this script's docstring)" % path)
    with open(path) as f:
        study = json.load(f)
    rows = {}
    for point in study["points"]:
        par = point["parameters"]
        for member in point["members"]:
            if member.get("status") != "done":
                continue
            s = member["summary"]
            form = par["numerics.background_pressure_form"]
            p0 = par["fluid.background_pressure"] / ETA_GAMMA
            halves = wall_halves(os.path.join(STUDY, "runs", member["id"]))
            rows.setdefault(case_name(par), {}).setdefault(form, []).append({
                "p0": p0, "eta": s["relative_viscosity"], "diss": s["dissipation_relative_viscosity"]["mean"],
                "shift": s.get("shifting_relative_viscosity", {}).get("mean", 0.0),
                "drifting": s.get("stationarity", {}).get("quantities", {}).get("relative_viscosity", {}).get("drifting"),
                "halves": halves})
    lines = ["<!-- written by studies/sound_speed/background_pressure_form_analysis.py -->",
             "# Where P0 acts: the momentum form against the transport form", "",
             "Study: studies/sound_speed/background_pressure_form.json (K = rho0 c_s^2/(eta_t gamma) = 120, window strain 3-15, "
             "viscous calibration on). eta_r against the matrix companion (pure fluids: eta/(eta_s + eta_p)); "
             "diss: the dissipation's eta_r (3.3); shift: the walls' input the shift takes up, -P_shift/(eta_t gamma^2); "
             "3-9 / 9-15: the wall viscosity's means over those strains, relative to eta_t; spread: (max - min)/mean of eta_r "
             "over P0.", ""]
    lines.append("| case | form | P0/(eta_t gamma) | eta_r | diss | shift | 3-9 | 9-15 | drifting |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    spreads = []
    for case, forms in rows.items():
        for form in ("momentum", "transport"):
            rs = sorted(forms.get(form, []), key=lambda r: r["p0"])
            for r in rs:
                h = r["halves"]
                lines.append("| %s | %s | %.0f | %.4f ± %.4f | %.4f | %+.4f | %s | %s | %s |" % (
                    case, form, r["p0"], r["eta"]["mean"], r["eta"]["stderr"], r["diss"], r["shift"],
                    "%.4f" % h[0] if h else "-", "%.4f" % h[1] if h else "-", "yes" if r["drifting"] else "no"))
            if len(rs) > 1:
                values = [r["eta"]["mean"] for r in rs]
                spreads.append((case, form, 100.0 * (max(values) - min(values)) / (sum(values) / len(values))))
    lines += ["", "Spread of eta_r over P0 = 10 ... 70 eta_t gamma:", "", "| case | momentum | transport |", "|---|---|---|"]
    for case in rows:
        s = {f: v for c, f, v in spreads if c == case}
        lines.append("| %s | %s | %s |" % (case, "%.2f %%" % s["momentum"] if "momentum" in s else "-",
                                          "%.2f %%" % s["transport"] if "transport" in s else "-"))
    lines += (resolution_table() + polymer_table() + sound_speed_table("transport_form_sound_speed", "P0 = 30 eta_t gamma held")
              + sound_speed_table("transport_form_stiffness", "P0 = 0.25 rho0 c_s^2 (K/4 eta_t gamma)")
              + runs_table("background_pressure_time_step", "Both forms against the time step, K 120, P0 = 30 eta_t gamma")
              + runs_table("transport_form_stiff_background", "The transport form at K 1280 and 5120, P0 = 60-240 eta_t gamma")
              + runs_table("transport_form_time_step_fine", "The transport form against the time step at a/dx 4.17, Oldroyd-B De 0.1")
              + packing_table())
    with open(os.path.join(RESULTS, "background_pressure_form.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing (apt install python3-matplotlib): no figure", file=sys.stderr)
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, (case, forms) in enumerate(rows.items()):
        for form, style in (("momentum", "--"), ("transport", "-")):
            rs = sorted(forms.get(form, []), key=lambda r: r["p0"])
            if not rs:
                continue
            ax.errorbar([r["p0"] for r in rs], [r["eta"]["mean"] for r in rs], [r["eta"]["stderr"] for r in rs],
                        linestyle=style, marker="o", color="C%d" % k, label="%s, %s" % (case, form), capsize=2)
    ax.set_xlabel("P0 / (eta_t gamma)")
    ax.set_ylabel("eta_r")
    ax.set_title("K = 120: momentum form (dashed) against transport form (solid)")
    ax.legend(fontsize=6, ncol=2, loc="center", bbox_to_anchor=(0.5, 0.36))
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, "background_pressure_form.png"), dpi=130)


if __name__ == "__main__":
    main()
