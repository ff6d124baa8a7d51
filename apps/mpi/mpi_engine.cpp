#include "apps/mpi/mpi_engine.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/parallel.hpp"

namespace whip::mpi {
namespace {

constexpr int kRequest = 1;   // worker -> rank 0: the next point, please
constexpr int kReply = 2;     // rank 0 -> worker: a position in todo, or -1
constexpr int kFinished = 3;  // worker rank -> rank 0: all its threads are done

class MpiEngine : public studies::SweepEngine {
 public:
  MpiEngine() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw InputError("the MPI library gives no MPI_THREAD_SERIALIZED support: expected OpenMPI with threads");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  }
  ~MpiEngine() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  void barrier() override { MPI_Barrier(MPI_COMM_WORLD); }
  void abort(const std::string& message, int exit_code) override {
    std::fprintf(stderr, "%s\n", message.c_str());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, exit_code);
    std::_Exit(exit_code);
  }

  void run(const std::vector<long>& todo, int threads, const std::function<void(int, long)>& work,
           const std::function<void(long)>& handed_out) override {
    const std::function<void(int, int)> job = [&](int w, int k) { work(w, todo[static_cast<std::size_t>(k)]); };
    if (rank_ == 0)
      serve(static_cast<long>(todo.size()), threads, job, handed_out);
    else
      ask(threads, job);
  }

 private:
  // Rank 0: its workers take from the counter in a thread; the main thread answers the other ranks.
  void serve(long n, int threads, const std::function<void(int, int)>& job, const std::function<void(long)>& handed_out) {
    std::mutex m;
    long next = 0;
    const auto take = [&]() -> long {
      const std::lock_guard<std::mutex> lock(m);
      if (next >= n) return -1;
      ++next;
      if (handed_out) handed_out(next);
      return next - 1;
    };
    std::exception_ptr error;
    std::thread local([&] {
      try {
        run_workers(threads, [&] { return static_cast<int>(take()); }, job);
      } catch (...) {
        error = std::current_exception();
      }
    });
    int finished = 0;
    while (finished < ranks_ - 1) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {  // poll gently (the workers ask one point ahead): a blocking receive would spin a core
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      long dummy = 0;
      MPI_Recv(&dummy, 1, MPI_LONG, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (st.MPI_TAG == kFinished) {
        ++finished;
        continue;
      }
      const long k = take();
      MPI_Send(&k, 1, MPI_LONG, st.MPI_SOURCE, kReply, MPI_COMM_WORLD);
    }
    local.join();
    if (error) std::rethrow_exception(error);
  }

  // The other ranks: each worker asks rank 0 (one MPI call at a time) until none is left. The rank
  // keeps one request ahead: as a worker takes its point, the next one is already asked for, so the
  // worker never waits on rank 0's poll and rank 0 can poll rarely.
  void ask(int threads, const std::function<void(int, int)>& job) {
    std::mutex m;
    bool exhausted = false, pending = false;
    long reply = -1;
    MPI_Request reply_request = MPI_REQUEST_NULL;
    const auto request_next = [&] {
      long request = 0;
      MPI_Send(&request, 1, MPI_LONG, 0, kRequest, MPI_COMM_WORLD);
      MPI_Irecv(&reply, 1, MPI_LONG, 0, kReply, MPI_COMM_WORLD, &reply_request);
      pending = true;
    };
    const auto await_reply = [&] {  // without spinning a core that other workers of this rank compute on
      for (int done = 0;;) {
        MPI_Test(&reply_request, &done, MPI_STATUS_IGNORE);
        if (done) break;
        std::this_thread::sleep_for(std::chrono::microseconds(50));
      }
      pending = false;
    };
    const JobSource next = [&]() -> int {
      const std::lock_guard<std::mutex> lock(m);
      if (exhausted) return -1;
      if (!pending) request_next();
      await_reply();
      const long k = reply;
      if (k < 0) {
        exhausted = true;
        return -1;
      }
      request_next();
      return static_cast<int>(k);
    };
    std::exception_ptr error;
    try {
      run_workers(threads, next, job);
    } catch (...) {
      error = std::current_exception();
    }
    if (pending) await_reply();  // a failed worker left a request out; rank 0 answers it before the end
    long done = 0;
    MPI_Send(&done, 1, MPI_LONG, 0, kFinished, MPI_COMM_WORLD);
    if (error) std::rethrow_exception(error);
  }

  int rank_ = 0, ranks_ = 1;
};

}  // namespace

std::unique_ptr<studies::SweepEngine> launched_engine() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return std::make_unique<MpiEngine>();
  return nullptr;
}

}  // namespace whip::mpi
