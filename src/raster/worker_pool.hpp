#pragma once
// The process's raster worker threads. One pool serves every context: a job
// runs on the calling thread (worker 0) and on pool threads 1 .. n-1, each
// calling job(worker) once; run() returns when all have returned. A second
// caller that finds the pool busy (another context flushing at the same
// time) runs its job alone, as worker 0: the result is the same, only slower.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace softgl::raster {

class WorkerPool {
 public:
  using Job = void (*)(void* data, int worker);

  // Null once the process is exiting (or the library unloading).
  static WorkerPool* shared();
  // Workers a context uses: SOFTGL_THREADS when set (1 .. kMaxThreads), else
  // one per core.
  static int configuredThreads();
  static constexpr int kMaxThreads = 64;

  // Runs job(data, w) for w in [0, workers) with workers <= the count asked;
  // returns the count that ran (1 when the pool is busy or workers <= 1).
  int run(int workers, Job job, void* data);

  WorkerPool() = default;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool();

 private:
  void ensureThreads(int count);  // with mutex_ held
  void loop(int index);

  std::mutex busy_;  // held by the thread whose job runs
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;  // pool thread i runs worker i + 1
  uint64_t generation_ = 0;           // bumped for each job
  int participants_ = 0;              // workers of the current job, caller included
  int remaining_ = 0;                 // pool workers of the current job still running
  Job job_ = nullptr;
  void* data_ = nullptr;
  bool stop_ = false;
  long pid_ = 0;  // threads do not survive fork(): a child runs jobs alone
};

}  // namespace softgl::raster
