#include "rpb/learning/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace rpb {

void parallel_for(int count, int jobs, const std::function<void(int)>& task,
                  const std::function<void()>& tick, std::chrono::milliseconds period) {
  if (jobs < 1) throw std::invalid_argument("the number of jobs must be at least 1");
  if (count <= 0) {
    if (tick) tick();
    return;
  }
  std::atomic<int> next{0};
  int exited = 0;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < count;) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next.store(count);
      }
    }
    std::lock_guard lock(mutex);
    ++exited;
    finished.notify_all();
  };
  const int threads_wanted = std::min(jobs, count);
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(threads_wanted));
  for (int t = 0; t < threads_wanted; ++t) threads.emplace_back(worker);
  {
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, period, [&] { return exited >= threads_wanted; })) {
      if (!tick) continue;
      lock.unlock();
      tick();
      lock.lock();
    }
  }
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  if (tick) tick();
}

namespace {

// A short pause of a spinning thread.
inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins until `ready()` or for WorkerPool::kSpin; returns whether `ready()` held.
template <class Ready>
bool spin_until(const Ready& ready) {
  const auto deadline = std::chrono::steady_clock::now() + WorkerPool::kSpin;
  for (int i = 0;; ++i) {
    if (ready()) return true;
    if (i % 64 == 63 && std::chrono::steady_clock::now() >= deadline) return false;
    relax();
  }
}

}  // namespace

struct WorkerPool::Shared {
  std::mutex mutex;                          // guards the sleeps, `failure` and the start of a batch
  std::condition_variable wake;              // a batch began, or the pool stops
  std::condition_variable done;              // the last worker left a batch
  std::mutex batch;                          // one batch at a time
  std::atomic<std::uint64_t> generation{0};  // batches begun
  std::atomic<bool> stopping{false};
  std::atomic<int> busy{0};  // workers that have not yet left the current batch
  // The current batch.
  const std::function<void(int, int)>* task = nullptr;
  int count = 0;
  int block = 1;
  std::atomic<int> next{0};  // the first index not yet taken
  std::exception_ptr failure;
  std::vector<std::thread> workers;

  // Takes blocks of the current batch until none is left.
  void work() {
    for (;;) {
      const int begin = next.fetch_add(block);
      if (begin >= count) return;
      try {
        (*task)(begin, std::min(count, begin + block));
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next.store(count);
      }
    }
  }

  void worker_loop() {
    std::uint64_t seen = 0;
    for (;;) {
      const auto begun = [&] { return generation.load(std::memory_order_acquire) != seen; };
      if (!spin_until(begun)) {
        std::unique_lock lock(mutex);
        wake.wait(lock, begun);
      }
      seen = generation.load(std::memory_order_acquire);
      if (stopping.load()) return;
      work();
      if (busy.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard lock(mutex);
        done.notify_one();
      }
    }
  }
};

WorkerPool::WorkerPool(int threads) : shared_(std::make_unique<Shared>()) {
  if (threads < 1) throw std::invalid_argument("a worker pool needs at least 1 thread");
  for (int t = 1; t < threads; ++t) shared_->workers.emplace_back([s = shared_.get()] { s->worker_loop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(shared_->mutex);
    shared_->stopping.store(true);
    shared_->generation.fetch_add(1, std::memory_order_release);
  }
  shared_->wake.notify_all();
  for (auto& t : shared_->workers) t.join();
}

int WorkerPool::threads() const { return static_cast<int>(shared_->workers.size()) + 1; }

void WorkerPool::run(int count, int block, const std::function<void(int, int)>& task) {
  if (count <= 0) return;
  if (block < 1) throw std::invalid_argument("a block must hold at least 1 index");
  Shared& s = *shared_;
  std::lock_guard batch(s.batch);
  s.task = &task;
  s.count = count;
  s.block = block;
  s.next.store(0);
  s.failure = nullptr;
  const int workers = static_cast<int>(s.workers.size());
  if (workers > 0) {
    s.busy.store(workers);
    {
      std::lock_guard lock(s.mutex);
      s.generation.fetch_add(1, std::memory_order_release);
    }
    s.wake.notify_all();
  }
  s.work();
  if (workers > 0) {
    const auto finished = [&] { return s.busy.load(std::memory_order_acquire) == 0; };
    if (!spin_until(finished)) {
      std::unique_lock lock(s.mutex);
      s.done.wait(lock, finished);
    }
  }
  s.task = nullptr;
  if (s.failure) std::rethrow_exception(std::exchange(s.failure, nullptr));
}

}  // namespace rpb
