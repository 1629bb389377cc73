"""The single-sphere convergence study's error budget (studies/single_sphere_convergence.json).

The study's own reference (study.json "convergence") is the a/dx -> 0 Richardson limit at the
base setting plus the change at each other parameter's last value. That leaves two things out,
which this script adds:
  - the compressibility: at the base K = rho c_s^2/(eta_t gamma) = 257 the measured law
    (results/sound_speed/compressibility_law.json: eta_r = eta_inf (1 - b K^-p)) puts eta_r
    0.50 % low; the converged value is the Richardson limit over (1 - b K^-p). The study's
    four K (12, 69, 257, 320, through fluid.sound_speed_tolerance) check the law on this fluid:
    the spread of their law-corrected values is the correction's uncertainty;
  - the total error: the Richardson limit's uncertainty, the law's, the change from Re_p 0.2 to
    0.05 at fixed K (inertia) and the base run's change between its window's halves
    (stationarity), in quadrature.
Then every run's error against the converged value and its cost: the cheapest run within 1, 2
and 5 %, and the error of the paper studies' resolution (a/dx 2.5), which scripts/paper.sh draws
as the band on results/paper/.

Writes results/convergence/single_sphere_convergence/{error_budget.json, README.md}. Run by
scripts/convergence_studies.sh after the study."""
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RESULTS = os.path.join(ROOT, "results", "convergence", "single_sphere_convergence")
RUNS = os.path.join(ROOT, "out", "studies", "single_sphere_convergence", "runs")
LAW = os.path.join(ROOT, "results", "sound_speed", "compressibility_law.json")
QUANTITY = "relative_viscosity"
THRESHOLDS = [0.01, 0.02, 0.05]
# Published single-sphere values at phi = 0.05 (low De), for the table.
PUBLISHED = [("Vazquez-Quesada et al. 2019, SPH a/dx 10", 1.146), ("Batchelor & Green 1972", 1.141),
             ("Yang et al. 2016, FEM", 1.124)]


def main():
    study = json.load(open(os.path.join(RESULTS, "study.json")))
    law = json.load(open(LAW))["law"]
    b, p = law["b"], law["p"]
    conv = study["convergence"]
    runs = {r["id"]: r for r in conv["runs"]}

    def summary(run_id):
        return json.load(open(os.path.join(RUNS, run_id, "summary.json")))

    def value(run_id):
        q = runs[run_id]["quantities"][QUANTITY]
        return q["value"], q["stderr"]

    budget = []
    for g, group in enumerate(conv["groups"]):
        members = [r for r in conv["runs"] if r["group"] == g]
        base = next(r["id"] for r in members if not r["varied"])
        by_varied = lambda path: [r for r in members if r["varied"] == path]
        rich = group["quantities"][QUANTITY]
        k_base = summary(base)["sound_speed"]["stiffness"]
        factor = 1.0 / (1.0 - b * k_base ** -p)
        converged = rich["limit"] * factor
        # The law on this fluid: each K's eta_r corrected to K -> infinity.
        tolerance_runs = [base] + [r["id"] for r in by_varied("fluid.sound_speed_tolerance")]
        corrected = []
        for run_id in tolerance_runs:
            k = summary(run_id)["sound_speed"]["stiffness"]
            v, e = value(run_id)
            corrected.append({"run": run_id, "stiffness": k, "eta_r": v, "stderr": e,
                              "corrected": v / (1.0 - b * k ** -p)})
        corrected.sort(key=lambda c: c["stiffness"])
        mean = sum(c["corrected"] for c in corrected) / len(corrected)
        law_spread = (math.sqrt(sum((c["corrected"] - mean) ** 2 for c in corrected) / (len(corrected) - 1)) / mean
                      if len(corrected) > 1 else float("nan"))
        v0, e0 = value(base)

        def change(path):
            r = by_varied(path)[0]
            v, e = value(r["id"])
            return {"run": r["id"], "value": r["parameters"][path], "eta_r": v,
                    "relative_change": v / v0 - 1, "relative_sigma": math.hypot(e, e0) / v0}

        inertia = change("shear_rate")
        # The window: the base run's change between its window's halves (summary.json
        # stationarity). A mean over a window still drifting differs from the steady value by about
        # that much, so it is taken in full.
        trend = summary(base)["stationarity"]["quantities"][QUANTITY]
        halves = 0.5 * (trend["first_half"]["mean"] + trend["second_half"]["mean"])
        window = {"first_half": trend["first_half"], "second_half": trend["second_half"],
                  "relative_change": trend["drift"] / halves, "drift_sigma": trend["drift_sigma"]}
        components = {
            "richardson_limit": rich["limit_uncertainty"] / rich["limit"],
            "compressibility_law": law_spread,
            "inertia_re_p_0.2_to_0.05": max(abs(inertia["relative_change"]), inertia["relative_sigma"]),
            "window_halves": abs(window["relative_change"]),
        }
        total = math.sqrt(sum(c * c for c in components.values()))
        errors = []
        for r in members:
            v, e = value(r["id"])
            errors.append({"run": r["id"], "setting": r["setting"],
                           "eta_r": v, "error": abs(v / converged - 1), "wall_seconds": r["wall_seconds"]})
        cheapest = {}
        for t in THRESHOLDS:
            within = [x for x in errors if x["error"] <= t]
            cheapest[str(t)] = min(within, key=lambda x: x["wall_seconds"]) if within else None
        coarse = next(x for x in errors if x["setting"] == "dx = 0.4")
        budget.append({"parameters": group["parameters"], "base_run": base, "base_eta_r": v0, "base_stderr": e0,
                       "base_stiffness": k_base, "richardson": rich, "law_factor": factor,
                       "converged": converged, "total_relative_error": total, "components": components,
                       "law_check": corrected, "inertia": inertia, "window": window, "runs": errors,
                       "cheapest": cheapest, "a_dx_2.5_error": coarse["error"]})

    out = {"law": {"b": b, "p": p}, "groups": budget,
           "paper_setting_error": max(g["a_dx_2.5_error"] for g in budget),
           "paper_setting": "a/dx 2.5 at the chosen K (the paper studies: a/dx 2.5, K 320), against the converged value"}
    with open(os.path.join(RESULTS, "error_budget.json"), "w") as f:
        json.dump(out, f, indent=1)
    write_readme(out)
    print(f"wrote {RESULTS}/error_budget.json and README.md")


def write_readme(out):
    pct = lambda x: f"{100 * x:.2f} %"
    lines = ["# Single-sphere convergence: the converged eta_r and its error budget", "",
             "<!-- tables written by studies/convergence/single_sphere_convergence_analysis.py -->", "",
             "Regenerate: `bash scripts/convergence_studies.sh single_sphere_convergence` (the study, then this",
             "analysis). Study: `studies/single_sphere_convergence.json` (its description says what is varied).", "",
             "## Converged eta_r", "",
             "| De | base eta_r (a/dx 3.33, K 257) | Richardson a/dx -> inf | order | x law factor | converged | total error | "
             "Richardson | law | inertia | window halves |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for g in out["groups"]:
        c, r = g["components"], g["richardson"]
        order = f'{r["order"]:.2f}' + ("" if r["order_observed"] else " (assumed)") if r.get("order") else "-"
        lines.append(
            f'| {g["parameters"]["fluid.polymer.deborah"]} | {g["base_eta_r"]:.4f} ± {g["base_stderr"]:.4f} | '
            f'{r["limit"]:.4f} | {order} | {g["law_factor"]:.4f} | **{g["converged"]:.4f}** | **{pct(g["total_relative_error"])}** | '
            f'{pct(c["richardson_limit"])} | {pct(c["compressibility_law"])} | {pct(c["inertia_re_p_0.2_to_0.05"])} | '
            f'{pct(c["window_halves"])} |')
    lines += ["", "Published, low De: " + ", ".join(f"{n} {v}" for n, v in PUBLISHED) + ".", "",
              "## The compressibility law on this fluid", "",
              "eta_r at each K of the study (a/dx 3.33) and over (1 - b K^-p): the law holds where these agree.", "",
              "| De | " + " | ".join(f"K {c['stiffness']:.0f}" for c in out["groups"][0]["law_check"]) + " |",
              "|---|" + "---|" * len(out["groups"][0]["law_check"])]
    for g in out["groups"]:
        lines.append(f'| {g["parameters"]["fluid.polymer.deborah"]} | ' +
                     " | ".join(f'{c["eta_r"]:.4f} -> {c["corrected"]:.4f}' for c in g["law_check"]) + " |")
    lines += ["", "## Error against run time (each run against the converged value)", "",
              "| De | setting | eta_r | error | wall s |", "|---|---|---|---|---|"]
    for g in out["groups"]:
        for x in sorted(g["runs"], key=lambda x: x["wall_seconds"]):
            lines.append(f'| {g["parameters"]["fluid.polymer.deborah"]} | {x["setting"]} | {x["eta_r"]:.4f} | '
                         f'{pct(x["error"])} | {x["wall_seconds"]:.1f} |')
    lines += ["", "Cheapest run within each error against the converged value (that value is itself uncertain by "
              "the total error above, so a threshold below it is not resolved):", "", "| De | " + " | ".join(f"{pct(t)}" for t in THRESHOLDS) + " |",
              "|---|" + "---|" * len(THRESHOLDS)]
    for g in out["groups"]:
        cells = []
        for t in THRESHOLDS:
            x = g["cheapest"][str(t)]
            cells.append("not reached" if x is None else f'{x["setting"]}: {x["wall_seconds"]:.1f} s')
        lines.append(f'| {g["parameters"]["fluid.polymer.deborah"]} | ' + " | ".join(cells) + " |")
    lines += ["", f'The paper studies\' resolution (a/dx 2.5): error up to {pct(out["paper_setting_error"])} '
              "against the converged value; scripts/paper.sh draws it as the band on results/paper/.", ""]
    notes = os.path.join(RESULTS, "NOTES.md")
    if os.path.exists(notes):
        lines += [open(notes).read()]
    with open(os.path.join(RESULTS, "README.md"), "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    if not os.path.exists(os.path.join(RESULTS, "study.json")):
        sys.exit(f"no {RESULTS}/study.json: run the study first (bash scripts/convergence_studies.sh single_sphere_convergence)")
    main()
