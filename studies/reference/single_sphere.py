#!/usr/bin/python3
"""Reference study: one sphere at phi = 0.05 in the paper's box (4.8 x 3.6 x 4.8, a = 1).

Runs, through build/vesph, (1) a resolution trend of the low-De relative viscosity
(Newtonian matrix with eta = eta_t = 8.46) at a/dx = 2.5 ... 5 (plus 6.7 with --fine);
(2) a particle-Reynolds-number check at one resolution; (3) the paper's Oldroyd-B fluid
at De = 0.1, 0.5, 1, 2. Each run's eta_r is the engine's: the wall-force viscosity over
that of its pure-matrix companion at the same dx (studies/matrix/matrix_companion.hpp),
which vesph runs and caches beside it. Writes
results/single_sphere/{runs.json, single_sphere.md} and a figure.
Usage: studies/reference/single_sphere.py [--fine] [--out results/single_sphere]
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VESPH = os.path.join(ROOT, "build", "vesph")
ETA_T, ETA_S, ETA_P = 8.46, 5.75, 2.71


def scene(dx, re_p, sphere, polymer_de=None, mach=0.1, strain=3.0):
    gamma = re_p * ETA_T  # Re_p = rho a^2 gamma / eta_t with rho = a = 1
    v_wall = 0.5 * gamma * 4.8
    fluid = {"density": 1.0, "sound_speed": v_wall / mach}
    if polymer_de is None:
        fluid["solvent_viscosity"] = ETA_T
    else:
        fluid["solvent_viscosity"] = ETA_S
        fluid["polymer"] = {"viscosity": ETA_P, "deborah": polymer_de}
        # Average from 6 relaxation times on (the polymer shear stress's start-up
        # transient e^-s is then 0.25 %), over at least 4 strain units.
        if polymer_de > 0.25:
            strain = max(strain, 6.0 * polymer_de + 4.0)
    average_from = strain / 2 if polymer_de is None else max(strain / 2, 6.0 * polymer_de)
    s = {"box": [4.8, 3.6, 4.8], "dx": dx, "fluid": fluid, "shear_rate": gamma,
         "initial_velocity": "couette",
         "run": {"strain": strain, "average_from_strain": average_from, "sample_every_strain": 0.05}}
    if polymer_de is not None and polymer_de >= 1.0:
        s["numerics"] = {"conformation": "log"}
    if sphere:
        s["spheres"] = {"radius": 1.0, "placement": "center"}
    return s


def run(name, spec, work):
    out = os.path.join(work, name)
    summary = os.path.join(out, "summary.json")
    if not os.path.exists(summary):  # finished runs are kept: re-running resumes the study
        os.makedirs(out, exist_ok=True)
        with open(os.path.join(out, "scene.json"), "w") as f:
            json.dump(spec, f, indent=2)
        subprocess.run([VESPH, "run", os.path.join(out, "scene.json"), "--out", out, "--quiet"], check=True)
    with open(summary) as f:
        return json.load(f)


def value(summary, key):
    v = summary.get(key)
    return (v["mean"], v["stderr"]) if isinstance(v, dict) and "mean" in v else (None, None)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "single_sphere"))
    ap.add_argument("--work", default=os.path.join(ROOT, "out", "single_sphere"))
    ap.add_argument("--fine", action="store_true", help="add a/dx = 6.7 (dx = 0.15)")
    args = ap.parse_args()
    if not os.path.exists(VESPH):
        sys.exit("build/vesph is missing: run bash scripts/build.sh first")
    os.makedirs(args.out, exist_ok=True)
    rows = []

    def record(kind, dx, re_p, de, sphere_summary):
        eta, eta_err = value(sphere_summary, "relative_viscosity")
        raw, raw_err = value(sphere_summary, "relative_viscosity_raw")
        if "matrix" not in sphere_summary:
            sys.exit("a run under %s has no matrix companion (written by an older vesph): remove %s and rerun" %
                     (args.work, args.work))
        matrix = sphere_summary["matrix"]
        fluid, fluid_err = value(matrix, "relative_viscosity")
        diss, diss_err = value(sphere_summary, "dissipation_relative_viscosity")
        spin, spin_err = value(sphere_summary, "mean_spin_over_shear_rate")
        row = {"kind": kind, "dx": dx, "a_over_dx": 1.0 / dx, "re_p": re_p, "deborah": de,
               "relative_viscosity": eta, "relative_viscosity_stderr": eta_err,
               "raw_relative_viscosity": raw, "raw_relative_viscosity_stderr": raw_err,
               "matrix_relative_viscosity": fluid, "matrix_relative_viscosity_stderr": fluid_err,
               "dissipation_relative_viscosity": diss, "dissipation_relative_viscosity_stderr": diss_err,
               "mean_spin_over_shear_rate": spin, "mean_spin_over_shear_rate_stderr": spin_err,
               "wall_seconds": sphere_summary["wall_seconds"] + matrix["wall_seconds"],
               "sphere_run_wall_seconds": sphere_summary["wall_seconds"],
               "steps": sphere_summary["steps"], "particles": sphere_summary["particles"]}
        rows.append(row)
        print(json.dumps(row), flush=True)

    resolutions = [0.4, 0.3, 0.24, 0.2] + ([0.15] if args.fine else [])
    re_p = 0.2
    for dx in resolutions:
        tag = f"dx{dx}_re{re_p}"
        sph = run("newtonian_sphere_" + tag, scene(dx, re_p, True), args.work)
        record("resolution", dx, re_p, 0.0, sph)
    dx_check = 0.24
    for re_check in [0.05]:
        tag = f"dx{dx_check}_re{re_check}"
        sph = run("newtonian_sphere_" + tag, scene(dx_check, re_check, True), args.work)
        record("reynolds", dx_check, re_check, 0.0, sph)
    dx_de = 0.2
    for de in [0.1, 0.5, 1.0, 2.0]:
        sph = run(f"oldroyd_b_sphere_dx{dx_de}_re{re_p}_de{de}_s{scene(dx_de, re_p, True, polymer_de=de)['run']['strain']:g}",
                  scene(dx_de, re_p, True, polymer_de=de), args.work)
        record("deborah", dx_de, re_p, de, sph)

    with open(os.path.join(args.out, "runs.json"), "w") as f:
        json.dump(rows, f, indent=1)
    write_table(rows, os.path.join(args.out, "single_sphere.md"))


def fmt(v, e=None, digits=4):
    if v is None:
        return "–"
    return f"{v:.{digits}f}" + (f" ± {e:.{digits}f}" if e is not None else "")


def write_table(rows, path):
    lines = ["# Single sphere, phi = 0.05, box 4.8 x 3.6 x 4.8 (a = 1)", "",
             "Generated by `studies/reference/single_sphere.py` (see results/README.md). eta_r = wall-force viscosity over the",
             "wall-force viscosity of the run's pure-matrix companion (same fluid, dx, L_z, shear rate, numerics; summary key",
             "relative_viscosity); raw = wall-force viscosity / eta_t (relative_viscosity_raw); matrix = the companion's",
             "viscosity / eta_t. Paper (SPH, a/dx = 10): 1.146; Batchelor & Green: 1.141. Errors are block-averaging",
             "standard errors of the time mean.", "",
             "| study | a/dx | Re_p | De | eta_r | raw eta/eta_t | matrix eta/eta_t | dissipation eta_r (3.3) | <omega_y>/shear rate | wall s (sphere + matrix) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| {kind} | {aod:.2f} | {re:g} | {de:g} | {eta} | {corr} | {fl} | {diss} | {spin} | {wall:.0f} |".format(
            kind=r["kind"], aod=r["a_over_dx"], re=r["re_p"], de=r["deborah"],
            eta=fmt(r["relative_viscosity"], r["relative_viscosity_stderr"]),
            fl=fmt(r["matrix_relative_viscosity"], r["matrix_relative_viscosity_stderr"]),
            corr=fmt(r["raw_relative_viscosity"], r["raw_relative_viscosity_stderr"]),
            diss=fmt(r["dissipation_relative_viscosity"], r["dissipation_relative_viscosity_stderr"]),
            spin=fmt(r["mean_spin_over_shear_rate"], r["mean_spin_over_shear_rate_stderr"]),
            wall=r["wall_seconds"]))
    res = sorted([r for r in rows if r["kind"] == "resolution"], key=lambda r: r["dx"])
    if len(res) >= 2:
        # First-order (the wall and surface slip are O(dx)) Richardson extrapolation from the two finest runs.
        fine, coarse = res[0], res[1]
        def extrapolate(key):
            slope = (coarse[key] - fine[key]) / (coarse["dx"] - fine["dx"])
            return fine[key] - slope * fine["dx"]
        lines += ["", "First-order Richardson extrapolation to dx -> 0 from a/dx = %.3g and %.3g (Re_p = %g):" %
                  (1 / coarse["dx"], 1 / fine["dx"], fine["re_p"]),
                  "eta_r -> %.4f, raw eta/eta_t -> %.4f, <omega_y>/shear rate -> %.4f." %
                  (extrapolate("relative_viscosity"), extrapolate("raw_relative_viscosity"),
                   extrapolate("mean_spin_over_shear_rate"))]
    rey = [r for r in rows if r["kind"] == "reynolds"]
    same = [r for r in res if rey and abs(r["dx"] - rey[0]["dx"]) < 1e-12]
    if rey and same:
        a, b = same[0], rey[0]
        lines += ["", "Re_p check at a/dx = %.3g: eta_r %.4f at Re_p = %g vs %.4f at Re_p = %g "
                  "(difference %+.4f; block errors about %.4f)." %
                  (1 / a["dx"], a["relative_viscosity"], a["re_p"], b["relative_viscosity"],
                   b["re_p"], a["relative_viscosity"] - b["relative_viscosity"],
                   (a["relative_viscosity_stderr"] ** 2 + b["relative_viscosity_stderr"] ** 2) ** 0.5)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
