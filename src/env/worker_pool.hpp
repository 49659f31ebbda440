#pragma once
// A fixed set of worker threads that run one job split into parts, the calling thread taking part 0: the
// vector env's parallel step. Dispatch costs two condition-variable hand-offs and no allocation.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace finerl {

class WorkerPool {
 public:
  explicit WorkerPool(int extra_threads) {
    for (int t = 0; t < extra_threads; ++t) threads_.emplace_back([this, t] { work(t + 1); });
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    start_.notify_all();
    for (auto& t : threads_) t.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int parts() const { return static_cast<int>(threads_.size()) + 1; }

  // Calls f(part) for every part in [0, parts()) and returns when all have returned. f must not throw.
  template <class F>
  void run(F& f) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = &f;
      call_ = [](void* job, int part) { (*static_cast<F*>(job))(part); };
      pending_ = static_cast<int>(threads_.size());
      ++generation_;
    }
    start_.notify_all();
    f(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
  }

 private:
  void work(int part) {
    uint64_t seen = 0;
    for (;;) {
      void* job;
      void (*call)(void*, int);
      {
        std::unique_lock<std::mutex> lock(mutex_);
        start_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        job = job_;
        call = call_;
      }
      call(job, part);
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  void* job_ = nullptr;
  void (*call_)(void*, int) = nullptr;
  int pending_ = 0;
  uint64_t generation_ = 0;
  bool stop_ = false;
};

}  // namespace finerl
