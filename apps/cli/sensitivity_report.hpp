// The output of `whip sensitivity` (apps/studies/sensitivity_study.hpp): the
// per-parameter intervals as text or one JSON object.
#pragma once
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "apps/studies/sensitivity_study.hpp"

namespace whip::cli {

nlohmann::json sensitivity_json(const studies::SensitivityResult& r, const std::string& csv, const std::string& figure);
void print_sensitivity_text(const WhipTask& task, const studies::SensitivityResult& r, const std::string& csv,
                            const std::string& figure);

}  // namespace whip::cli
