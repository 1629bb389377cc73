#pragma once
// Errors of a convergence study's runs against its reference, their cost, the
// Pareto set per quantity and the cheapest settings within the error thresholds.
#include <nlohmann/json.hpp>

#include <string>

#include "studies/study/study_plan.hpp"

namespace vesph::studies {

// Reads every finished run's summary.json (and run.h5 for a start-up reference)
// under DIR/runs/ and returns the study.json "convergence" section:
//   reference, refine, quantities, thresholds,
//   groups[g]: {parameters, quantities: {q: {reference, limit, order, order_observed, note, corrections}}},
//   runs[p]: {id, group, varied, parameters, status, wall_seconds, particle_steps,
//             quantities: {q: {value, stderr, reference, error, noise}}},
//   pareto[g]: {q: [run ids]}, cheapest[g]: {q: {threshold: run id | null}},
//   recommended: {q: {threshold: {setting, worst_error, wall_seconds} | null}}
// (a setting is the base scene or one path at one value, the same in every group).
nlohmann::json analyse_convergence(const StudyPlan& plan, const std::string& directory);

}  // namespace vesph::studies
