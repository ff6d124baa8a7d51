// A small thread pool for independent jobs (the landscape grid, the optimiser
// comparison): `threads` std::threads take job indices 0..n-1 from a shared
// counter, so each job runs exactly once, whatever the thread count. Results
// must go to per-index slots; then they do not depend on the thread count.
#pragma once
#include <functional>

namespace whip {

// The number of hardware threads (at least 1).
int hardware_threads();

// Runs job(i) for i = 0..n-1 on `threads` threads (<= 0: hardware_threads()),
// in ascending order of i as threads become free. The first exception a job
// throws stops the handing out of further jobs and is rethrown here after all
// threads have joined. With threads == 1 (or n <= 1) it runs on the calling thread.
void parallel_for(int n, int threads, const std::function<void(int)>& job);

}  // namespace whip
