// The landscape's grid points on the point runner (landscape_study.hpp).
#include <chrono>

#include <fmt/format.h>

#include "apps/studies/landscape_study.hpp"
#include "apps/studies/point_runner.hpp"
#include "core/error.hpp"
#include "core/io/interrupt.hpp"
#include "core/io/parallel.hpp"

namespace whip::studies {

LandscapeResult evaluate_landscape(const WhipTask& task, const LandscapeGrid& grid, int threads,
                                   const std::function<void(std::size_t done)>& progress,
                                   const LandscapeStream& stream) {
  if (grid.base.size() != task.parameter_count())
    throw InputError(fmt::format("the landscape has {} parameters: the {} task's {} movement expects {}",
                                 grid.base.size(), to_string(task.kind()), to_string(task.space().family),
                                 task.parameter_count()));
  const std::size_t n = grid.size();
  const std::size_t known = std::min(n, stream.known.L.size());
  LandscapeResult r;
  r.L.assign(n, failed_evaluation_penalty);
  r.t_star.assign(n, 0.0);
  r.ok.assign(n, 0);
  std::copy_n(stream.known.L.begin(), known, r.L.begin());
  std::copy_n(stream.known.t_star.begin(), known, r.t_star.begin());
  std::copy_n(stream.known.ok.begin(), known, r.ok.begin());
  PointRunOptions run;
  for (std::size_t k = known; k < n; ++k) run.todo.push_back(static_cast<long>(k));
  run.threads = threads <= 0 ? hardware_threads() : threads;
  std::vector<char> evaluated(n, 0);
  std::size_t done = known, next_row = known;
  const auto start = std::chrono::steady_clock::now();
  ThreadEngine engine;
  run_points(
      run, engine,
      [&](long k) {
        const TaskEvaluation e = task.evaluate(grid.point(static_cast<std::size_t>(k)));
        return nlohmann::json{{"index", k}, {"L", e.L_star}, {"t_star", e.t_star}, {"ok", e.ok}};
      },
      [&](long index, const nlohmann::json& rec) {  // under the runner's lock
        const auto k = static_cast<std::size_t>(index);
        r.L[k] = rec["L"].get<double>();
        r.t_star[k] = rec["t_star"].get<double>();
        r.ok[k] = rec["ok"].get<bool>() ? 1 : 0;
        evaluated[k] = 1;
        if (progress) progress(++done);
        if (stream.row)
          for (; next_row < n && evaluated[next_row]; ++next_row) stream.row(next_row, r);  // in grid order
      });
  throw_if_interrupted(fmt::format("the landscape stopped after {} of {} points", done, n));
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t k = 0; k < n; ++k) {
    if (!r.ok[k]) ++r.failed;
    if (r.L[k] < r.L[r.argmin]) r.argmin = k;
  }
  return r;
}

}  // namespace whip::studies
