#!/usr/bin/python3
"""The transport form with the shift at a rate of its own (numerics.shift_rate, lambda_s = beta gamma, no
background pressure): studies/sound_speed/shift_rate_resolution.json (eta_r against beta and a/dx),
shift_rate_strong.json (beta 80 and 160), shift_rate_time_step.json (against the time step at a/dx 4.17),
shift_rate_pure_fluid.json (a disordered pure fluid) and shift_rate_stiffness.json, shift_rate_stiffness_plateau.json,
shift_rate_soft.json (against the sound speed at beta 10 and 40, the first target), beside the shift by P0 (transport_form_resolution.json,
transport_form_time_step_fine.json, transport_form_sound_speed.json, transport_form_stiffness.json), into
results/sound_speed/shift_rate.md and shift_rate.png.

Usage: /usr/bin/python3 studies/sound_speed/shift_rate_analysis.py (after
vesph run studies/sound_speed/STUDY.json --out out/studies/sound_speed/STUDY for each, as
scripts/sound_speed.sh does)."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from background_pressure_form_analysis import ETA_GAMMA, OUT, RESULTS, sound_speed_table, study_runs, wall_halves  # noqa: E402


def spread(means):
    return 100.0 * (max(means) - min(means)) / (sum(means) / len(means))


def cell(v):
    return "%.4f ± %.4f" % (v["mean"], v["stderr"])


def resolution_rows():
    """{a/dx: {beta: eta_r}} of the rate, {a/dx: {P0/(eta_t gamma): (eta_r, lambda/gamma)}} of the P0 shift."""
    rate, pressure = {}, {}
    for study in ("shift_rate_resolution", "shift_rate_strong"):
        for par, s in study_runs(study):
            rate.setdefault(round(1.0 / par["dx"], 2), {})[par["numerics.shift_rate"]] = s["relative_viscosity"]
    for par, s in study_runs("transport_form_resolution"):
        # The P0 shift's relaxation rate, lambda = dt P0/(rho0 dx^2), in units of gamma (rho0 = 1).
        rate_of_p0 = s["time_step"] * par["fluid.background_pressure"] / par["dx"] ** 2 / 1.692
        pressure.setdefault(round(1.0 / par["dx"], 2), {})[round(par["fluid.background_pressure"] / ETA_GAMMA)] = (
            s["relative_viscosity"], rate_of_p0)
    return rate, pressure


def resolution_table(rate, pressure):
    betas = sorted({b for row in rate.values() for b in row})
    lines = ["", "## eta_r against the shift rate and the resolution (shift_rate_resolution.json, shift_rate_strong.json)", "",
             "Oldroyd-B De 0.1 (eta_p/eta_t 0.32, log), K 120, window strain 6-18, beside the shift by P0 "
             "(transport_form_resolution.json: P0 = 10, 30, 70 eta_t gamma, whose rate lambda = dt P0/(rho0 dx^2) is given "
             "in units of gamma). Spread: (max - min)/mean.", "",
             "| a/dx | " + " | ".join("beta = %g" % b for b in betas) + " | spread | P0 = 10, 30, 70 (lambda/gamma) | spread |",
             "|---|" + "---|" * (len(betas) + 3)]
    for adx in sorted(rate):
        values = [rate[adx].get(b) for b in betas]
        means = [v["mean"] for v in values if v]
        p = pressure.get(adx, {})
        p_cells = ", ".join("%.4f (%.1f)" % (p[k][0]["mean"], p[k][1]) for k in sorted(p))
        lines.append("| %.3g | %s | %s | %s | %s |" % (
            adx, " | ".join(cell(v) if v else "-" for v in values), "%.2f %%" % spread(means) if len(means) > 1 else "-",
            p_cells or "-", "%.2f %%" % spread([p[k][0]["mean"] for k in p]) if len(p) > 1 else "-"))
    return lines


def pure_fluid_table():
    lines = ["", "## A pure fluid from a disordered start (shift_rate_pure_fluid.json)", "",
             "The same scene without the sphere, started 0.3 dx off the lattice; eta/(eta_s + eta_p) over strain 6-18.", "",
             "| dx | beta | eta / eta_t |", "|---|---|---|"]
    for par, s in sorted(study_runs("shift_rate_pure_fluid"), key=lambda r: (-r[0]["dx"], r[0]["numerics.shift_rate"])):
        v = s["viscosity"]
        lines.append("| %g | %g | %.4f ± %.4f |" % (par["dx"], par["numerics.shift_rate"], v["mean"] / 8.46, v["stderr"] / 8.46))
    return lines


def plateau_stiffness_table():
    """eta_r against K at the default rate (40 gamma) from K 20 to 5 120: shift_rate_soft.json and
    shift_rate_stiffness_plateau.json together, and the change per factor 2 in K, fitted on ln K."""
    import math
    rows = {}
    for study in ("shift_rate_soft", "shift_rate_stiffness_plateau"):
        for par, s in study_runs(study):
            case = "held sphere" if par.get("spheres.motion") == "fixed" else "free sphere"
            if par.get("fluid.polymer"):
                case += ", Oldroyd-B De 1"
            rows.setdefault(case, []).append((par["fluid.sound_speed"] ** 2 / ETA_GAMMA, s["relative_viscosity"]))
    ks = sorted({round(k) for r in rows.values() for k, _ in r})
    lines = ["", "## eta_r against K at the default shift rate, 40 gamma (shift_rate_soft.json, shift_rate_stiffness_plateau.json)", "",
             "a/dx 2.5, window strain 3-15. Per factor 2: the least-squares slope of eta_r on log2 K over all six, relative to the "
             "mean.", "", "| case | " + " | ".join("K = %d" % k for k in ks) + " | spread 80-5120 | per factor 2 in K |",
             "|---|" + "---|" * (len(ks) + 2)]
    for case, r in rows.items():
        r.sort(key=lambda x: x[0])
        x = [math.log2(k) for k, _ in r]
        y = [v["mean"] for _, v in r]
        mx, my = sum(x) / len(x), sum(y) / len(y)
        slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)
        stiff = [v["mean"] for k, v in r if k > 70]
        lines.append("| %s | %s | %.2f %% | %+.2f %% |" % (case, " | ".join(cell(v) for _, v in r), spread(stiff), 100.0 * slope / my))
    return lines


def members_table():
    """The paper studies' members of README section 6 in the default form (scripts/shift_rate_paper_members.sh)
    against their committed momentum-form runs in results/paper/."""
    import math
    from paper_members_analysis import MEMBERS, committed
    base = os.path.join(os.path.dirname(RESULTS), "..", "out", "studies", "sound_speed", "shift_rate_members")
    lines = ["", "## The paper members in the default form (scripts/shift_rate_paper_members.sh)", "",
             "Each member run alone with the study's pinned momentum form taken out (transport form, shift rate 40 gamma, "
             "no P0), against its committed run in results/paper/ (momentum form, P0 = 30 max(eta_t gamma, N1)).", "",
             "momentum, background: the same member in the momentum form with the background boundary pressure "
             "(scripts/sound_speed_paper_members.sh, README section 6; fig01 and fig02 were committed with the mirrored one), "
             "and the change from it.", "",
             "| study | run | De | eta_r committed | momentum, background | eta_r default form | change from committed | "
             "in standard errors | change from momentum, background | spin then -> now | "
             "N1 then -> now | <Tr c> then -> now | drifting now | wall s now |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    found = 0
    for study, run in MEMBERS:
        path = os.path.join(base, "%s_%s" % (study, run), "runs", run, "summary.json")
        if not os.path.exists(path):
            continue
        found += 1
        with open(path) as f:
            now = json.load(f)
        par, then = committed(study, run)
        a, b = then["relative_viscosity"], now["relative_viscosity"]
        sigma = (b["mean"] - a["mean"]) / math.hypot(a["stderr"], b["stderr"])
        mean = lambda s, k: s[k]["mean"]
        section6 = os.path.join(base, "..", "paper_members", "%s_%s" % (study, run), "runs", run, "summary.json")
        m = None
        if os.path.exists(section6):
            with open(section6) as f:
                m = json.load(f)["relative_viscosity"]
        lines.append("| %s | %s | %g | %.4f ± %.4f | %s | %.4f ± %.4f | %+.2f %% | %+.1f | %s | %.3f -> %.3f | %.4g -> %.4g | %.4g -> %.4g | %s | %.0f |" % (
            study, run, par.get("fluid.polymer.deborah"), a["mean"], a["stderr"],
            "%.4f ± %.4f" % (m["mean"], m["stderr"]) if m else "-", b["mean"], b["stderr"],
            100 * (b["mean"] / a["mean"] - 1), sigma, "%+.2f %%" % (100 * (b["mean"] / m["mean"] - 1)) if m else "-",
            mean(then, "mean_spin_over_shear_rate"), mean(now, "mean_spin_over_shear_rate"),
            mean(then, "first_normal_stress_difference"), mean(now, "first_normal_stress_difference"),
            mean(then, "mean_trace_c"), mean(now, "mean_trace_c"), ", ".join(now["stationarity"]["drifting"]) or "-",
            now["wall_seconds"]))
    return lines if found else []


def window_table():
    """The default's windows: the wall viscosity's means over strain 3-9 and 9-15 and the trend test, per run of
    shift_rate_soft.json and shift_rate_stiffness_plateau.json (run.h5 through h5py)."""
    lines = ["", "## The default's windows (shift_rate_soft.json, shift_rate_stiffness_plateau.json)", "",
             "| case | K | wall viscosity 3-9 | 9-15 | change | window drifting |", "|---|---|---|---|---|---|"]
    for study in ("shift_rate_soft", "shift_rate_stiffness_plateau"):
        with open(os.path.join(OUT, study, "study.json")) as f:
            d = json.load(f)
        for point in d["points"]:
            par = point["parameters"]
            case = ("held sphere" if par.get("spheres.motion") == "fixed" else "free sphere") + (
                ", Oldroyd-B De 1" if par.get("fluid.polymer") else "")
            for member in point["members"]:
                halves = wall_halves(os.path.join(OUT, study, "runs", member["id"]))
                if halves is None:
                    return ["", "(window table left out: h5py and numpy are needed, apt install python3-h5py)"]
                drifting = member["summary"]["stationarity"]["quantities"]["relative_viscosity"].get("drifting")
                lines.append("| %s | %.0f | %.4f | %.4f | %+.2f %% | %s |" % (
                    case, par["fluid.sound_speed"] ** 2 / ETA_GAMMA, halves[0], halves[1], 100 * (halves[1] / halves[0] - 1),
                    "yes" if drifting else "no"))
    return lines


def time_step_table():
    rows = {}
    for par, s in study_runs("shift_rate_resolution"):
        if round(1.0 / par["dx"], 2) == 4.17 and par["numerics.shift_rate"] in (10, 40):
            rows.setdefault(par["numerics.shift_rate"], []).append((s["time_step"], s["relative_viscosity"]))
    for par, s in study_runs("shift_rate_time_step"):
        rows.setdefault(par["numerics.shift_rate"], []).append((s["time_step"], s["relative_viscosity"]))
    lines = ["", "## The rate against the time step, a/dx 4.17 (shift_rate_time_step.json)", "",
             "The full step is shift_rate_resolution.json's run. The shift by P0 gave 1.1152, 1.1123, 1.1087 at P0 = 70 "
             "and 1.1059, 1.1042, 1.1026 at P0 = 10 eta_t gamma (transport_form_time_step_fine.json).", "",
             "| beta | time step | eta_r |", "|---|---|---|"]
    for beta in sorted(rows):
        for dt, eta in sorted(rows[beta], key=lambda r: -r[0]):
            lines.append("| %g | %.5f | %s |" % (beta, dt, cell(eta)))
        means = [eta["mean"] for _, eta in rows[beta]]
        lines.append("| %g | spread | %.2f %% |" % (beta, spread(means)))
    return lines


def figure(rate, pressure):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing (apt install python3-matplotlib): no figure", file=sys.stderr)
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    for adx in sorted(rate):
        betas = sorted(rate[adx])
        line, = left.errorbar(betas, [rate[adx][b]["mean"] for b in betas], [rate[adx][b]["stderr"] for b in betas],
                              marker="o", capsize=2, label="rate, a/dx %.3g" % adx)[0:1]
        p = pressure.get(adx, {})
        if p:
            left.plot([p[k][1] for k in sorted(p)], [p[k][0]["mean"] for k in sorted(p)], "--", marker="s",
                      color=line.get_color(), alpha=0.6, label="P0 = 10-70, a/dx %.3g" % adx)
    left.set_xscale("log")
    left.set_xlabel("shift rate lambda / gamma (P0 shift: dt P0/(rho0 dx^2 gamma))")
    left.set_ylabel("eta_r")
    left.set_title("Oldroyd-B De 0.1, K 120")
    left.legend(fontsize=7)
    forms = ((("transport_form_sound_speed",), "P0 = 30 eta_t gamma held", ":"),
             (("transport_form_stiffness",), "P0 = 0.25 rho0 c_s^2", "--"), (("shift_rate_stiffness",), "rate 10 gamma", "-."),
             (("shift_rate_soft", "shift_rate_stiffness_plateau"), "rate 40 gamma (default)", "-"))
    colours = {}
    for studies, label, style in forms:
        rows = {}
        for par, s in (run for study in studies for run in study_runs(study)):
            case = ("held" if par.get("spheres.motion") == "fixed" else "free") + (", De 1" if par.get("fluid.polymer") else "")
            rows.setdefault(case, []).append((par["fluid.sound_speed"] ** 2 / ETA_GAMMA, s["relative_viscosity"]["mean"]))
        for case, r in rows.items():
            r.sort()
            kwargs = {"color": colours[case]} if case in colours else {}
            line, = right.plot([k for k, _ in r], [e for _, e in r], style, marker="o", label="%s: %s" % (case, label), **kwargs)
            colours.setdefault(case, line.get_color())
    right.set_xscale("log")
    right.set_xlabel("K = rho0 c_s^2 / (eta_t gamma)")
    right.set_ylabel("eta_r")
    right.set_title("a/dx 2.5, window strain 3-15")
    right.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, "shift_rate.png"), dpi=120)


def main():
    rate, pressure = resolution_rows()
    lines = ["<!-- written by studies/sound_speed/shift_rate_analysis.py -->",
             "# The transport form with the shift at a rate of its own (numerics.shift_rate)"]
    lines += resolution_table(rate, pressure) + time_step_table() + pure_fluid_table()
    lines += plateau_stiffness_table() + window_table() + members_table()
    lines += sound_speed_table("shift_rate_stiffness", "shift rate 10 gamma, no P0")
    lines += sound_speed_table("transport_form_sound_speed", "P0 = 30 eta_t gamma held")
    lines += sound_speed_table("transport_form_stiffness", "P0 = 0.25 rho0 c_s^2 (K/4 eta_t gamma)")
    with open(os.path.join(RESULTS, "shift_rate.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    figure(rate, pressure)


if __name__ == "__main__":
    main()
