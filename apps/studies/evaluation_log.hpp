// The evaluation log of a whip-task optimisation, written and read in one
// place: DIR/evaluations.csv, a provenance line (core/io/provenance.hpp), the
// header `index,<parameter names>,L,wall_s,ok,phase`, then one row per
// evaluation, written whole and flushed as it completes (an interrupted run
// keeps its rows).
#pragma once
#include <istream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "optimize/landscape.hpp"
#include "optimize/optimizer.hpp"

namespace whip::studies {

class EvaluationLogWriter {
 public:
  // Creates `dir` and writes the provenance and the header; throws InputError
  // naming the path when it cannot be created, IoError when a write fails.
  EvaluationLogWriter(const std::string& dir, const std::vector<std::string>& names, const Provenance& provenance);
  // Continues a resumed log: `kept` (its complete lines, ResumedLog::text) is
  // written back whole first, so that a torn last line is gone, then appended to.
  EvaluationLogWriter(const std::string& dir, const std::string& kept);
  void append(const EvaluationRecord& record);  // one row, flushed
  void commit();                                // flush and close

 private:
  OutputFile out_;
};

// The reader: `index`, `wall_s`, `ok` and `phase` are optional columns, and
// '#' lines (provenance) are skipped. Throws
// InputError naming the file, line and column on malformed input.
EvaluationLog parse_evaluations_csv(std::istream& in, const std::string& source);
// `path` is the evaluations.csv, or the directory holding it.
EvaluationLog read_evaluations_csv(const std::string& path);

// DIR/evaluations.csv of a killed or finished run, for resuming it: its
// complete records (a torn last line, cut by a kill, is dropped), the text up
// to its last complete line, and the settings hash of its provenance line.
struct ResumedLog {
  EvaluationLog records;
  std::string text;
  std::string settings_hash;
};
ResumedLog read_log_for_resume(const std::string& dir);
// The same from the log's text (tests/fuzz/fuzz_evaluations_csv.cpp fuzzes it).
ResumedLog parse_log_for_resume(std::string text, const std::string& source);

}  // namespace whip::studies
