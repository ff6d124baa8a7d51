// The output of `whip landscape`: the statistics of table 7.4, the grid and
// the runs of a landscape study (apps/studies/landscape_study.hpp), as text
// and as JSON.
#pragma once
#include <nlohmann/json.hpp>

#include "apps/studies/landscape_study.hpp"

namespace whip::cli {

nlohmann::json statistics_json(const SampleStatistics& statistics);
void print_statistics(const SampleStatistics& statistics);
// The grid's axes and the parameters held fixed; printed as text unless `json`.
nlohmann::json grid_json(const std::vector<std::string>& names, const LandscapeGrid& grid, double step, bool slice,
                         bool json);
nlohmann::json run_json(const studies::LandscapeStudyResult& result, const studies::LandscapeRun& run);
void print_run(const studies::LandscapeStudyResult& result, const studies::LandscapeRun& run);

}  // namespace whip::cli
