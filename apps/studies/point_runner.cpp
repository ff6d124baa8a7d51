#include "apps/studies/point_runner.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>

#include "apps/studies/sweep_records.hpp"
#include "core/error.hpp"
#include "core/io/interrupt.hpp"
#include "core/io/output_file.hpp"
#include "core/io/parallel.hpp"

namespace whip::studies {

void ThreadEngine::run(const std::vector<long>& todo, int threads, const std::function<void(int, long)>& work,
                       const std::function<void(long)>& handed_out) {
  std::atomic<long> next{0};
  std::mutex m;
  const auto n = static_cast<long>(todo.size());
  const JobSource source = [&]() -> int {
    const long k = next.fetch_add(1);
    if (k >= n) return -1;
    if (handed_out) {
      const std::lock_guard<std::mutex> lock(m);
      handed_out(k + 1);
    }
    return static_cast<int>(k);
  };
  run_workers(std::max(1, threads), source,
              [&](int w, int k) { work(w, todo[static_cast<std::size_t>(k)]); });
}

void run_points(const PointRunOptions& o, SweepEngine& engine, const PointFunction& point, const RecordSink& sink) {
  const bool in_memory = o.shard_dir.empty();
  if (in_memory && engine.ranks() > 1)
    throw InputError("the points' records are kept in memory, in one process: expected a records folder for MPI ranks");
  const int threads = std::max(1, o.threads);
  std::vector<std::optional<OutputFile>> shards(static_cast<std::size_t>(threads));
  std::mutex sink_mutex;
  const auto total = static_cast<long>(o.todo.size());
  std::optional<InterruptPolling> polling;  // SIGINT / SIGTERM: the points not started are skipped
  if (o.poll_interrupts) polling.emplace();
  engine.run(
      o.todo, threads,
      [&](int w, long index) {
        if (interrupt_requested()) return;
        const nlohmann::json record = point(index);
        if (!in_memory) {
          std::optional<OutputFile>& shard = shards[static_cast<std::size_t>(w)];
          if (!shard) shard.emplace(sweep_shard_path(o.shard_dir, engine.rank(), w, o.attempt), OutputFile::Mode::log);
          shard->record(record.dump() + "\n");
        }
        if (sink) {
          const std::lock_guard<std::mutex> lock(sink_mutex);
          sink(index, record);
        }
      },
      [&](long k) {
        if (o.progress) o.progress(k, total);
      });
  for (auto& shard : shards)
    if (shard) shard->commit();
}

}  // namespace whip::studies
