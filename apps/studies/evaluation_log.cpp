#include "apps/studies/evaluation_log.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/text.hpp"

namespace whip::studies {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double parse_cell(const std::string& text, const std::string& source, int line, const std::string& column) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && !std::isnan(v)) return v;
  } catch (const std::exception&) {
  }
  throw InputError(fmt::format("{} line {} column '{}': '{}' is not a number: expected a number", source, line, column,
                               text));
}

}  // namespace

namespace {
std::filesystem::path log_path(const std::string& dir) {
  create_output_folder(dir);
  return std::filesystem::path(dir) / "evaluations.csv";
}
}  // namespace

EvaluationLogWriter::EvaluationLogWriter(const std::string& dir, const std::vector<std::string>& names,
                                         const Provenance& provenance)
    : out_(log_path(dir), OutputFile::Mode::log) {
  out_.record(csv_provenance_line(provenance) + fmt::format("index,{},L,wall_s,ok,phase\n", fmt::join(names, ",")));
}

void EvaluationLogWriter::append(const EvaluationRecord& rec) {
  std::string line = std::to_string(rec.index);
  for (Eigen::Index i = 0; i < rec.params.size(); ++i) line += fmt::format(",{:.17g}", rec.params[i]);
  out_.record(line + fmt::format(",{:.17g},{:.6f},{},{}\n", rec.value, rec.wall_s, rec.ok ? 1 : 0, rec.phase));
}

namespace {
std::filesystem::path rewritten(const std::string& dir, const std::string& kept) {
  const std::filesystem::path p = std::filesystem::path(dir) / "evaluations.csv";
  write_file(p, kept);  // whole, by rename: the torn line is gone
  return p;
}
}  // namespace

EvaluationLogWriter::EvaluationLogWriter(const std::string& dir, const std::string& kept)
    : out_(rewritten(dir, kept), OutputFile::Mode::append_log) {}

void EvaluationLogWriter::commit() { out_.commit(); }

ResumedLog read_log_for_resume(const std::string& dir) {
  const std::filesystem::path p = std::filesystem::path(dir) / "evaluations.csv";
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(fmt::format("'{}' cannot be read: expected the log of the run to resume", p.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_log_for_resume(ss.str(), fmt::format("'{}'", p.string()));
}

ResumedLog parse_log_for_resume(std::string text, const std::string& source) {
  ResumedLog r;
  r.text = std::move(text);
  r.text.erase(r.text.find_last_of('\n') == std::string::npos ? 0 : r.text.find_last_of('\n') + 1);
  const auto mark = r.text.find("settings=");
  if (r.text.rfind('#', 0) == 0 && mark != std::string::npos)
    r.settings_hash = r.text.substr(mark + 9, r.text.find_first_of(" \n", mark) - mark - 9);
  std::istringstream complete(r.text);
  std::string line;
  int lines = 0;
  while (std::getline(complete, line) && lines < 2) ++lines;
  if (lines < 2) {  // killed before its header was written: nothing to resume
    r.text.clear();
    return r;
  }
  complete.clear();
  complete.seekg(0);
  r.records = parse_evaluations_csv(complete, source);
  return r;
}

EvaluationLog parse_evaluations_csv(std::istream& in, const std::string& source) {
  std::string line;
  bool got = false;
  while ((got = static_cast<bool>(std::getline(in, line))) && !line.empty() && line[0] == '#') {
  }  // provenance lines (core/io/provenance.hpp)
  if (!got)
    throw InputError(fmt::format("{} is empty: expected an evaluations.csv header 'index,<parameters>,L,wall_s,ok'", source));
  const std::vector<std::string> header = split_csv(line);
  int col_l = -1, col_ok = -1;
  std::vector<int> param_cols;
  EvaluationLog log;
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    const std::string& h = header[static_cast<std::size_t>(c)];
    if (h == "L") {
      col_l = c;
    } else if (h == "ok") {
      col_ok = c;
    } else if (h == "index" || h == "wall_s" || h == "phase") {
      // not needed
    } else if (col_l < 0) {
      if (h.empty()) throw InputError(fmt::format("{} header column {} is empty: expected a parameter name", source, c + 1));
      param_cols.push_back(c);
      log.names.push_back(h);
    }
  }
  if (col_l < 0 || param_cols.empty())
    throw InputError(fmt::format("{} header '{}': expected 'index,<parameter names>,L,wall_s,ok' (the evaluation log "
                                 "of an optimisation)",
                                 source, trim(line)));
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv(line);
    if (cells.size() != header.size())
      throw InputError(fmt::format("{} line {} has {} columns: expected {} (as in the header)", source, line_no,
                                   cells.size(), header.size()));
    Eigen::VectorXd p(static_cast<Eigen::Index>(param_cols.size()));
    for (std::size_t i = 0; i < param_cols.size(); ++i)
      p[static_cast<Eigen::Index>(i)] = parse_cell(cells[static_cast<std::size_t>(param_cols[i])], source, line_no,
                                                    log.names[i]);
    log.params.push_back(std::move(p));
    log.values.push_back(parse_cell(cells[static_cast<std::size_t>(col_l)], source, line_no, "L"));
    log.ok.push_back(col_ok < 0 || parse_cell(cells[static_cast<std::size_t>(col_ok)], source, line_no, "ok") != 0.0);
  }
  return log;
}

EvaluationLog read_evaluations_csv(const std::string& path) {
  std::filesystem::path p = path;
  if (std::filesystem::is_directory(p)) p /= "evaluations.csv";
  std::ifstream in(p);
  if (!in)
    throw InputError(fmt::format("'{}' cannot be read: expected an evaluations.csv (the log of an optimisation)", p.string()));
  return parse_evaluations_csv(in, fmt::format("'{}'", p.string()));
}

}  // namespace whip::studies
