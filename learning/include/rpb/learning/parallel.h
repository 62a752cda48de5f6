// The project's thread pool, in two shapes for two kinds of work: `parallel_for` spreads a set
// of long independent tasks (runs, experiment units) over threads it starts for the call, and
// `WorkerPool` keeps its threads for many short batches (a batched step of many worlds, about a
// microsecond of work per world). Both follow one contract: tasks share nothing, so results never
// depend on the number of threads, and the first exception stops the tasks not yet started and
// is rethrown once every thread has left the work.
#pragma once

#include <chrono>
#include <functional>
#include <memory>

namespace rpb {

/// Calls `task(i)` for every i in [0, count) on min(jobs, count) threads, in increasing order of
/// i per thread pick. The first exception stops the tasks not yet started and is rethrown once
/// every thread has finished. `tick`, when set, runs on the calling thread every `period` while
/// tasks run, and once at the end.
void parallel_for(int count, int jobs, const std::function<void(int)>& task,
                  const std::function<void()>& tick = {},
                  std::chrono::milliseconds period = std::chrono::milliseconds(500));

/// Worker threads kept for many short batches. Starting threads costs tens of microseconds, as
/// much as a whole batched step of a thousand grid worlds, so parallel_for's threads-per-call
/// would cost more than the work; a WorkerPool starts its workers once. The calling thread takes
/// part in every batch, and between batches a worker spins for kSpin before it sleeps, so that a
/// batch that follows closely (the next step of a training loop) starts at once.
class WorkerPool {
 public:
  /// How long a worker or the caller waits actively before it sleeps.
  static constexpr std::chrono::microseconds kSpin{50};

  /// A pool of `threads` threads in all: the calling thread and threads - 1 workers (>= 1).
  /// Throws std::invalid_argument for fewer than one.
  explicit WorkerPool(int threads);
  /// Stops and joins the workers.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// The number of threads a batch runs on, the caller included.
  int threads() const;

  /// Calls `task(begin, end)` for consecutive blocks of at most `block` indices covering
  /// [0, count), the blocks taken in increasing order by whichever thread is free, and returns
  /// once every block is done. The first exception stops the blocks not yet started and is
  /// rethrown. One batch at a time: calls from several threads are served one after another.
  void run(int count, int block, const std::function<void(int begin, int end)>& task);

 private:
  struct Shared;
  std::unique_ptr<Shared> shared_;
};

}  // namespace rpb
