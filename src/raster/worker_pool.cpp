// The raster worker pool: threads started on first use, parked on a
// condition variable between jobs, joined when the library unloads.
#include "raster/worker_pool.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>

namespace softgl::raster {

namespace {
// Set once the pool's static destructor has run (exit, or the library being
// unloaded): a context flushed after that rasterizes on its own thread.
std::atomic<bool> gPoolGone{false};
}  // namespace

WorkerPool* WorkerPool::shared() {
  static WorkerPool pool;
  return gPoolGone.load(std::memory_order_acquire) ? nullptr : &pool;
}

int WorkerPool::configuredThreads() {
  static const int count = [] {
    if (const char* env = std::getenv("SOFTGL_THREADS"); env != nullptr && *env != '\0') {
      char* end = nullptr;
      const long v = std::strtol(env, &end, 10);
      if (end != env && *end == '\0' && v >= 1)
        return static_cast<int>(std::min<long>(v, kMaxThreads));
    }
    const unsigned cores = std::thread::hardware_concurrency();
    return std::clamp(static_cast<int>(cores), 1, kMaxThreads);
  }();
  return count;
}

WorkerPool::~WorkerPool() {
  gPoolGone.store(true, std::memory_order_release);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

void WorkerPool::ensureThreads(int count) {
  const long pid = static_cast<long>(getpid());
  if (pid_ != pid) {
    // A fork()ed child inherits the vector but not the threads.
    for (std::thread& t : threads_) t.detach();
    threads_.clear();
    pid_ = pid;
  }
  while (static_cast<int>(threads_.size()) < count) {
    const int index = static_cast<int>(threads_.size()) + 1;
    threads_.emplace_back([this, index] { loop(index); });
  }
}

int WorkerPool::run(int workers, Job job, void* data) {
  workers = std::clamp(workers, 1, kMaxThreads);
  std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
  if (workers == 1 || !busy.owns_lock()) {
    job(data, 0);
    return 1;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ensureThreads(workers - 1);
    job_ = job;
    data_ = data;
    participants_ = workers;
    remaining_ = workers - 1;
    ++generation_;
  }
  wake_.notify_all();
  job(data, 0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return remaining_ == 0; });
  job_ = nullptr;
  data_ = nullptr;
  return workers;
}

void WorkerPool::loop(int index) {
  uint64_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    if (index >= participants_) continue;
    const Job job = job_;
    void* data = data_;
    lock.unlock();
    job(data, index);
    lock.lock();
    if (--remaining_ == 0) done_.notify_one();
  }
}

}  // namespace softgl::raster
