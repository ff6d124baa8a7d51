#include "apps/studies/landscape_study.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/studies/evaluation_log.hpp"
#include "core/error.hpp"
#include "core/io/folder_lock.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "core/text.hpp"
#include "optimize/task_settings.hpp"
#include "core/io/parallel.hpp"

namespace whip::studies {
namespace {

int parameter_index(const std::vector<std::string>& names, const std::string& name, TaskKind kind) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError(fmt::format("slice parameter '{}' is unknown: the {} task has {}", name, to_string(kind),
                                 fmt::join(names, ", ")));
  return static_cast<int>(it - names.begin());
}

ModelConfig with_damping(ModelConfig c, double b) {
  for (double& d : c.whip.damping) d = b;
  c.description += fmt::format(" (with damping {})", b);
  return c;
}

// The CSV's header line.
std::string csv_header(const std::string& a, const std::string& b) { return fmt::format("damping,{},{},L,t_star,ok\n", a, b); }

// The settings that change the table, one line each (issue 33): the task (its
// model as a hash of the model's full text), the grid and the dampings; never
// the output path, the threads, the verbosity or the order of the options.
std::vector<std::string> landscape_settings(const LandscapeStudyOptions& o, const LandscapeGrid& g,
                                            const std::vector<std::string>& names, const std::vector<double>& dampings) {
  const TaskSetup setup = make_task(o.task);
  const std::string model = model_settings_text(setup.task->model());
  std::vector<std::string> lines = {fmt::format("model {}", settings_hash(model))};
  std::istringstream rest(task_settings_text(*setup.task).substr(model.size()));
  for (std::string line; std::getline(rest, line);) lines.push_back(line);
  const auto axis = [&](int i, const std::vector<double>& v) {
    return fmt::format("{} {} values [{:.17g}, {:.17g}] hash {}", names[static_cast<std::size_t>(i)], v.size(), v.front(),
                       v.back(), settings_hash(fmt::format("{:.17g}", fmt::join(v, " "))));
  };
  lines.push_back(fmt::format("grid {} x {} held {:.17g}", axis(g.axis_a, g.a), axis(g.axis_b, g.b),
                              fmt::join(g.base.data(), g.base.data() + g.base.size(), " ")));
  lines.push_back(fmt::format("dampings {:.17g}", fmt::join(dampings, " ")));
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// Opens the CSV; resumed: its settings are checked, its complete lines are
// written back (a torn last line, cut by a kill, is dropped) and its rows
// returned, to be kept. An existing file is refused unless resumed or forced.
std::vector<std::string> open_csv(std::optional<OutputFile>& csv, const std::string& path, const std::string& header,
                                  const std::vector<std::string>& settings, const LandscapeStudyOptions& o) {
  const std::filesystem::path p = path;
  std::vector<std::string> rows;
  std::string kept;
  const bool exists = std::filesystem::exists(p);
  if (exists && !o.resume && !o.force)
    throw InputError(fmt::format("landscape table '{}' already exists: expected resume (continue it), force (overwrite "
                                 "it) or another file",
                                 path));
  if (o.resume && exists) {
    std::ifstream in(p, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    kept = text.substr(0, text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
    std::istringstream lines(kept);
    bool header_seen = false;
    std::vector<std::string> there;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("# setting ", 0) == 0 && !header_seen) there.push_back(line.substr(10));
      if (line.empty() || line[0] == '#') continue;
      if (!header_seen && line + "\n" != header)
        throw InputError(fmt::format("'{}' has the header '{}': expected '{}' to resume it", path, line,
                                     header.substr(0, header.size() - 1)));
      if (header_seen) rows.push_back(line);
      header_seen = true;
    }
    if (!kept.empty() && there.empty())
      throw InputError(fmt::format("'{}' has no '# setting' lines: expected a landscape table of this whip version to "
                                   "resume",
                                   path));
    if (there != settings)
      throw InputError(fmt::format("'{}' holds a landscape of other settings ({}): expected the same task, model, "
                                   "integrator, grid and dampings to resume it",
                                   path, first_line_difference(joined(there), joined(settings))));
  }
  csv.emplace(p, OutputFile::Mode::log);
  if (kept.empty()) {
    std::string head = csv_provenance_line(make_provenance(joined(settings)));
    for (const std::string& l : settings) head += "# setting " + l + "\n";
    csv->record(head + header);
  } else {
    csv->record(kept);
  }
  return rows;
}

std::string csv_row(double b, const LandscapeGrid& g, std::size_t k, const LandscapeResult& r) {
  return fmt::format("{:g},{:.17g},{:.17g},{:.17g},{:.6f},{}\n", b, g.a[k / g.b.size()], g.b[k % g.b.size()], r.L[k],
                     r.t_star[k], r.ok[k] ? 1 : 0);
}

// The kept rows of damping block `block` (rows block * n ...), checked against the grid's points.
LandscapeResult known_rows(const std::vector<std::string>& rows, std::size_t block, double b, const LandscapeGrid& g) {
  LandscapeResult known;
  const std::size_t n = g.size();
  for (std::size_t k = 0; k < n && block * n + k < rows.size(); ++k) {
    const std::string& line = rows[block * n + k];
    const std::string point = fmt::format("{:g},{:.17g},{:.17g},", b, g.a[k / g.b.size()], g.b[k % g.b.size()]);
    std::istringstream fields(line.substr(std::min(line.size(), point.size())));
    std::string L, t, ok;
    const bool read = std::getline(fields, L, ',') && std::getline(fields, t, ',') && std::getline(fields, ok);
    if (line.compare(0, point.size(), point) != 0 || !read || (ok != "0" && ok != "1"))
      throw InputError(fmt::format("resumed landscape row {} '{}': expected the point '{}' of this grid, then L, t_star, ok",
                                   block * n + k + 1, line, point));
    known.L.push_back(std::stod(L));
    known.t_star.push_back(std::stod(t));
    known.ok.push_back(ok == "1" ? 1 : 0);
  }
  return known;
}

LandscapeRun run_one(const LandscapeStudyOptions& o, const LandscapeGrid& grid, int threads, double b, bool sweep,
                     const LandscapeStream& stream) {
  TaskSetupOptions to = o.task;
  if (sweep) to.model = o.model_for_damping ? o.model_for_damping(b) : with_damping(o.task.model, b);
  const TaskSetup setup = make_task(to);
  LandscapeRun run;
  run.damping = b;
  run.model = setup.model_description;
  run.result = evaluate_landscape(*setup.task, grid, threads, [&](std::size_t done) {
    if (o.progress) o.progress(b, done, grid.size());
  }, stream);
  const LandscapeResult& res = run.result;
  double sum = 0.0;
  for (std::size_t k = 0; k < res.L.size(); ++k) {
    if (!res.ok[k]) continue;
    sum += res.L[k];
    run.L_max = std::max(run.L_max, res.L[k]);
  }
  const auto ok_count = static_cast<double>(res.L.size()) - res.failed;
  run.L_mean = ok_count > 0 ? sum / ok_count : 0.0;
  run.L_min = res.L[res.argmin];
  run.argmin = grid.point(res.argmin);
  run.thread_seconds_per_evaluation =
      res.wall_s * threads / static_cast<double>(std::max<std::size_t>(1, res.L.size()));
  return run;
}

}  // namespace

const std::vector<double>& default_damping_sweep() {
  static const std::vector<double> sweep = {0.005, 0.001, 0.0005, 0.0001};
  return sweep;
}

SampleStatistics statistics_from_log(const std::string& path, double threshold) {
  return sample_statistics(read_evaluations_csv(path), threshold);
}

SampleStatistics statistics_from_ranges(const std::string& ranges) {
  if (ranges == "thesis") return thesis_table_7_4();
  std::ifstream in(ranges);
  if (!in) throw InputError(fmt::format("ranges '{}' cannot be read: expected 'thesis' or a JSON file", ranges));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_statistics_json(ss.str(), fmt::format("'{}'", ranges));
}

LandscapeGrid landscape_grid(const LandscapeStudyOptions& o) {
  const TaskKind kind = o.task.kind;
  const MovementSpace space = movement_space(kind, o.task.movement, arm_dof(o.task.model.arm));
  const std::vector<std::string>& names = space.names;
  if (o.statistics.has_value() == o.slice.has_value())
    throw InputError("expected exactly one of the statistics (an evaluation log or ranges) and a slice");
  if (o.statistics) {
    if (o.statistics->names != names)
      throw InputError(fmt::format("the statistics' parameters are {}: the {} task has {}",
                                   fmt::join(o.statistics->names, ", "), to_string(kind), fmt::join(names, ", ")));
    return make_landscape_grid(*o.statistics, o.step);
  }
  const LandscapeSlice& s = *o.slice;
  if (s.centre.size() != space.size())
    throw InputError(fmt::format("slice centre has {} values: expected {} {} {} movement parameters", s.centre.size(),
                                 space.size(), to_string(kind), to_string(space.family)));
  if (s.param_a == s.param_b)
    throw InputError(fmt::format("slice parameters '{}' and '{}': expected two different parameters", s.param_a,
                                 s.param_b));
  int a = parameter_index(names, s.param_a, kind), b = parameter_index(names, s.param_b, kind);
  if (a > b) std::swap(a, b);
  return make_slice_grid(s.centre, a, b, s.half_width, o.step, space.lower, space.upper);
}

LandscapeStudyResult run_landscape_study(const LandscapeStudyOptions& o) {
  if (o.threads < 0) throw InputError(fmt::format("threads {}: expected >= 1 (or 0 for all cores)", o.threads));
  for (double b : o.dampings)
    if (!(b >= 0.0)) throw InputError(fmt::format("damping {}: expected a damping >= 0", b));
  LandscapeStudyResult r;
  r.names = movement_space(o.task.kind, o.task.movement, arm_dof(o.task.model.arm)).names;
  r.grid = landscape_grid(o);
  r.threads = worker_threads(o.threads, static_cast<long long>(r.grid.size()));
  const std::string& name_a = r.names[static_cast<std::size_t>(r.grid.axis_a)];
  const std::string& name_b = r.names[static_cast<std::size_t>(r.grid.axis_b)];
  const bool sweep = !o.dampings.empty();
  const std::vector<double> dampings =
      sweep ? o.dampings
            : std::vector<double>{o.task.model.whip.damping.empty() ? 0.0 : o.task.model.whip.damping.back()};
  std::optional<OutputFile> csv;
  std::optional<FolderLock> lock;
  std::vector<std::string> kept;
  if (!o.csv_path.empty()) {
    if (o.resume && o.force) throw InputError("resume with force: expected at most one of them");
    const std::filesystem::path p = o.csv_path;
    check_output_parent(p);
    lock.emplace(p, FolderLock::ForFile{});
    kept = open_csv(csv, o.csv_path, csv_header(name_a, name_b), landscape_settings(o, r.grid, r.names, dampings), o);
  }
  for (std::size_t j = 0; j < dampings.size(); ++j) {
    const double b = dampings[j];
    LandscapeStream stream;
    stream.known = known_rows(kept, j, b, r.grid);
    if (csv) stream.row = [&](std::size_t k, const LandscapeResult& res) { csv->record(csv_row(b, r.grid, k, res)); };
    r.runs.push_back(run_one(o, r.grid, r.threads, b, sweep, stream));
  }
  if (csv) csv->commit();
  return r;
}

}  // namespace whip::studies
