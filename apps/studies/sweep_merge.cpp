// The merge of a sweep's records (apps/studies/sweep_study.hpp): one table in
// point order, and the summary statistics.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/studies/sweep_records.hpp"
#include "apps/studies/sweep_study.hpp"
#include "core/error.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "core/io/schema_version.hpp"
#include "optimize/result_json.hpp"

namespace whip::studies {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string number(const json& v) { return v.is_number() ? fmt::format("{:.17g}", v.get<double>()) : ""; }

// The tip-speed objective's table also has the peak speed and its time.
bool has_tip_speed(const SweepSpec& spec) { return spec.task.objective == TaskObjectiveKind::tip_speed; }

std::string csv_row(const json& r, bool optimize, bool speed) {
  std::vector<std::string> cells = {std::to_string(r.at("index").get<long>())};
  for (const json& v : r.at("values")) cells.push_back(number(v));
  for (std::string& c : evaluation_cells(r, speed)) cells.push_back(std::move(c));
  if (optimize) {
    cells.push_back(std::to_string(r.at("evaluations").get<long>()));
    cells.push_back(std::to_string(r.at("failed_evaluations").get<long>()));
    for (const json& v : r.at("params")) cells.push_back(number(v));
  }
  cells.push_back(number(r.at("wall_s")));
  return fmt::format("{}\n", fmt::join(cells, ","));
}

std::string csv_header(const SweepSpec& spec, bool optimize) {
  std::vector<std::string> cells = {"index"};
  for (const SweepParameter& p : spec.parameters) cells.push_back(p.name);
  for (std::string& c : evaluation_columns(has_tip_speed(spec))) cells.push_back(std::move(c));
  if (optimize) {
    cells.emplace_back("evaluations");
    cells.emplace_back("failed_evaluations");
    for (const std::string& n : movement_space(spec.task.kind, spec.task.movement).names) cells.push_back("best_" + n);
  }
  cells.emplace_back("wall_s");  // the timing column, last
  return fmt::format("{}\n", fmt::join(cells, ","));
}

SweepSummary summarise(const SweepRecords& recs, long points, const SweepPlan& plan) {
  SweepSummary s;
  s.points = points;
  double sum = 0.0;
  for (const auto& [index, r] : recs.by_index) {
    s.point_seconds += r.at("wall_s").get<double>();
    if (!r.at("ok").get<bool>()) {
      ++s.failed;
      continue;
    }
    const double L = evaluation_from_json(r).L_star;
    if (s.ok == 0 || L < s.L_min) {
      s.L_min = L;
      s.argmin = index;
    }
    s.L_max = s.ok == 0 ? L : std::max(s.L_max, L);
    sum += L;
    ++s.ok;
  }
  s.L_mean = s.ok > 0 ? sum / static_cast<double>(s.ok) : 0.0;
  if (s.argmin >= 0) s.argmin_values = plan.point(s.argmin);
  return s;
}

}  // namespace

json SweepSummary::to_json(const std::vector<SweepParameter>& parameters) const {
  json values = json::object();
  for (std::size_t j = 0; j < parameters.size() && argmin >= 0; ++j)
    values[parameters[j].name] = argmin_values[static_cast<Eigen::Index>(j)];
  return {{"points", points}, {"ok", ok},         {"failed", failed}, {"skipped", skipped}, {"remaining", remaining},
          {"L_min", L_min},   {"L_mean", L_mean}, {"L_max", L_max},   {"argmin_index", argmin},
          {"argmin", values}, {"point_seconds", point_seconds}};
}

SweepSummary sweep_records_summary(const std::string& dir) {
  const SweepSpec spec = load_sweep_spec((fs::path(dir) / "spec.json").string());
  const SweepPlan plan(spec.parameters, spec.sample);
  const SweepRecords recs = read_sweep_records(dir, plan.size());
  SweepSummary s = summarise(recs, plan.size(), plan);
  s.remaining = plan.size() - static_cast<long>(recs.by_index.size());
  return s;
}

SweepSummary merge_sweep(const std::string& dir) {
  const fs::path spec_path = fs::path(dir) / "spec.json";
  if (!fs::exists(spec_path))
    throw InputError(fmt::format("output folder '{}' has no spec.json: expected a sweep's folder", dir));
  const SweepSpec spec = load_sweep_spec(spec_path.string());
  const SweepPlan plan(spec.parameters, spec.sample);
  const SweepRecords recs = read_sweep_records(dir, plan.size());
  const long missing = plan.size() - static_cast<long>(recs.by_index.size());
  if (missing > 0)
    throw InputError(fmt::format("sweep '{}': {} of {} points have no record: expected a complete sweep (resume it)",
                                 dir, missing, plan.size()));
  const bool optimize = spec.point == SweepPointKind::optimize;
  const Provenance provenance = make_provenance(spec.canonical);
  OutputFile csv(fs::path(dir) / "table.csv");
  csv << csv_provenance_line(provenance) << csv_header(spec, optimize);
  json rows = json::array();
  for (const auto& [index, r] : recs.by_index) {
    csv << csv_row(r, optimize, has_tip_speed(spec));
    rows.push_back(r);
  }
  csv.commit();
  std::vector<std::string> names;
  for (const SweepParameter& p : spec.parameters) names.push_back(p.name);
  write_file(fs::path(dir) / "table.json",
             with_schema_version({{"names", names}, {"settings_hash", provenance.settings_hash}, {"rows", rows}}).dump() +
                 "\n");
  const SweepSummary s = summarise(recs, plan.size(), plan);
  json summary = s.to_json(spec.parameters);
  summary["provenance"] = to_json(provenance);
  write_file(fs::path(dir) / "summary.json", with_schema_version(summary).dump(2) + "\n");
  return s;
}

}  // namespace whip::studies
