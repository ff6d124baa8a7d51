// The output of `whip spectrum`: each run of a spectrum study
// (apps/studies/spectrum_study.hpp) as text and JSON, and figure 5-2.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/cli/plot_script.hpp"
#include "apps/studies/spectrum_study.hpp"

namespace whip::cli {

const PlotKind& spectrum_plot_kind();
nlohmann::json spectrum_run_json(const studies::SpectrumRun& run);
void print_spectrum_run(const studies::SpectrumRun& run);
// Figure 5-2: per run the record and the spectrum as CSV, the summary as JSON,
// then the script; returns the image's path.
std::string plot_spectrum(const std::string& arg, const nlohmann::json& summary,
                          const std::vector<studies::SpectrumRun>& runs);

}  // namespace whip::cli
