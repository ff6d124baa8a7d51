// The one runner of independent points. The sweep (sweep_study.hpp), the
// landscape grid (landscape_study.hpp) and the optimiser comparison
// (optimizer_comparison.hpp) all hand it their points: it gives them out one at
// a time, as workers become free, on an engine (threads on one machine, or MPI
// ranks: apps/mpi/), and delivers each point's record either to the caller
// (in memory, under a lock) or to the worker's shard file, appended complete
// and flushed, so that a killed run can be resumed (sweep_records.hpp).
// SIGINT / SIGTERM (when polled): the points not yet started are skipped (the
// caller then throws Interrupted with its own message).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace whip::studies {

// How the points are split. The threaded engine is the default; an MPI engine
// splits them over ranks (each with its own threads).
class SweepEngine {
 public:
  virtual ~SweepEngine() = default;
  virtual int rank() const { return 0; }
  virtual int ranks() const { return 1; }
  virtual void barrier() {}
  // After one rank failed alone (the others may wait for it): print its one
  // line and end every rank with the exit code. Engines of one process never need it.
  virtual void abort(const std::string& message, int exit_code) { (void)message, (void)exit_code; }
  // Runs work(worker, index) once for every index of `todo`, handed out one at a
  // time as workers become free, on `threads` threads per rank. `worker` is
  // unique within the rank. `handed_out(count)` is called on rank 0 as points go out.
  virtual void run(const std::vector<long>& todo, int threads, const std::function<void(int, long)>& work,
                   const std::function<void(long)>& handed_out) = 0;
};

class ThreadEngine : public SweepEngine {
 public:
  void run(const std::vector<long>& todo, int threads, const std::function<void(int, long)>& work,
           const std::function<void(long)>& handed_out) override;
};

struct PointRunOptions {
  std::vector<long> todo;  // the indices to run, in the order they are handed out
  int threads = 1;         // per rank (>= 1)
  // Where the records go. Empty: to `on_record`, in memory (one process only).
  // Otherwise the shard files of sweep_shard_path(shard_dir, rank, worker, attempt).
  std::string shard_dir;
  int attempt = 1;
  // On rank 0: (points handed out so far, points to run).
  std::function<void(long handed_out, long total)> progress;
  // Whether the run polls SIGINT / SIGTERM between points (core/io/interrupt.hpp).
  // Off: a signal keeps the program's immediate exit (points that run for long
  // and cannot stop inside, such as whole optimisations).
  bool poll_interrupts = true;
};

// A point's record: a JSON object that holds its "index".
using PointFunction = std::function<nlohmann::json(long index)>;
// In memory: called under a lock as each point completes, in completion order.
using RecordSink = std::function<void(long index, const nlohmann::json& record)>;

// Runs point(index) for every index of options.todo on the engine. The first
// exception a point throws stops the workers and is rethrown.
void run_points(const PointRunOptions& options, SweepEngine& engine, const PointFunction& point,
                const RecordSink& on_record = {});

}  // namespace whip::studies
