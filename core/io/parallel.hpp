// A small thread pool for independent jobs (the landscape grid, the optimiser
// comparison, the sweep runner): `threads` std::threads take job indices from
// a shared source, so each job runs exactly once, whatever the thread count.
// Results must go to per-index slots (or records carrying their index); then
// they do not depend on the thread count.
#pragma once
#include <functional>

namespace whip {

// The number of hardware threads (at least 1).
int hardware_threads();

// The most worker threads one run starts (docs/cli.md, "Limits").
constexpr int max_worker_threads = 1024;
// The threads a run of `work` independent items uses: `requested` (<= 0: all
// hardware threads) clamped to 1 <= threads <= min(work, max_worker_threads),
// so that a huge --threads never starts idle threads or exhausts the system.
int worker_threads(int requested, long long work);

// The next job index, or -1 when none is left; called under no lock, so it
// must be thread-safe (an atomic counter, or a request to a remote dispatcher).
using JobSource = std::function<int()>;

// Runs job(worker, i) for every i the source hands out, on `threads` threads
// (<= 0: hardware_threads()); `worker` is 0..threads-1, the thread's own number
// (a per-worker output file). The first exception a job throws stops the
// workers taking further jobs and is rethrown here after all have joined. With
// threads == 1 it runs on the calling thread. When the system refuses a thread
// (a process or memory limit), it runs on the threads that started, or on the
// calling thread if none did: never an abort.
void run_workers(int threads, const JobSource& next, const std::function<void(int worker, int job)>& job);

// Runs job(i) for i = 0..n-1 on `threads` threads (<= 0: hardware_threads()),
// in ascending order of i as threads become free (run_workers over a counter).
void parallel_for(int n, int threads, const std::function<void(int)>& job);

}  // namespace whip
