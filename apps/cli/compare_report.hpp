// The output of `whip compare-optimizers`: table C.1 of an optimiser
// comparison (apps/studies/optimizer_comparison.hpp) as text and as JSON.
#pragma once
#include "apps/studies/optimizer_comparison.hpp"

namespace whip::cli {

void print_comparison_json(const studies::ComparisonStudyOptions& options, const studies::ComparisonStudyResult& result,
                           const std::string& out_dir);
void print_comparison_table(const studies::ComparisonStudyOptions& options,
                            const studies::ComparisonStudyResult& result);

}  // namespace whip::cli
