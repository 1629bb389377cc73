#pragma once
// DIR/study.json and DIR/study.h5 from whatever runs of the study have finished
// (unfinished and failed members are listed with their status).
#include <nlohmann/json.hpp>

#include <string>

#include "studies/study/study_plan.hpp"

namespace vesph::studies {

// Returns study.json's content; writes both files atomically.
nlohmann::json aggregate_study(const StudyPlan& plan, const std::string& directory);

}  // namespace vesph::studies
