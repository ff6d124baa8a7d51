// The evaluation log of a whip-task optimisation, written and read in one
// place: DIR/evaluations.csv, header `index,<parameter names>,L,wall_s,ok`, one
// row per evaluation, flushed as it completes (an interrupted run keeps its
// rows), and DIR/best.json {L_star, params, names}.
#pragma once
#include <fstream>
#include <istream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimize/landscape.hpp"
#include "optimize/optimizer.hpp"

namespace whip::studies {

class EvaluationLogWriter {
 public:
  // Creates `dir` and writes the header; throws InputError naming the output
  // directory when it cannot be written.
  EvaluationLogWriter(const std::string& dir, const std::vector<std::string>& names);
  void append(const EvaluationRecord& record);  // one row, flushed

 private:
  std::ofstream out_;
};

// DIR/best.json: {"L_star", "params", "names"}.
void write_best_json(const std::string& dir, double L_star, const Eigen::VectorXd& params,
                     const std::vector<std::string>& names);

// The reader: `index`, `wall_s` and `ok` are optional columns. Throws
// InputError naming the file, line and column on malformed input.
EvaluationLog parse_evaluations_csv(std::istream& in, const std::string& source);
// `path` is the evaluations.csv, or the directory holding it.
EvaluationLog read_evaluations_csv(const std::string& path);

}  // namespace whip::studies
