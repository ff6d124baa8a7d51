// The output of `whip integrators`: the table, the summary and the JSON of a
// work-precision study (apps/studies/work_precision_study.hpp).
#pragma once
#include "apps/studies/work_precision_study.hpp"

namespace whip::cli {

void print_work_precision_header(const studies::WorkPrecisionStudyOptions& options,
                                 const studies::WorkPrecisionStudyResult& reference);
void print_work_precision_row(const WorkPrecisionRun& run);
void print_work_precision_summary(const studies::WorkPrecisionStudyOptions& options,
                                  const studies::WorkPrecisionStudyResult& result);
void print_work_precision_json(const studies::WorkPrecisionStudyOptions& options,
                               const studies::WorkPrecisionStudyResult& result);

}  // namespace whip::cli
