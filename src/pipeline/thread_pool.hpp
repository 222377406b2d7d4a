#pragma once
// A fixed pool of worker threads. run(n, job) calls job(i, worker) for every i in [0, n), spread
// over the workers and the calling thread, and returns when all are done. Which worker runs which
// i varies; callers make results independent of that (each i owns its own output). An exception
// thrown by a job stops further items from starting and is rethrown by run().
// run_owned gives each worker a part of the items to start with: worker w (0 is the calling
// thread; the others keep their number for the pool's life) runs [parts[w], parts[w + 1]) from
// the front, then takes items from the back of the part with the most left. Items that keep
// their worker from run to run (the renderer's tiles) keep their data in that core's caches.

#include "function_ref.hpp"

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace candela::pipeline {

class ThreadPool {
  public:
    using Job = FunctionRef<void(std::size_t index, int worker)>;

    explicit ThreadPool(int threads); // threads >= 1, including the caller
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(workers_.size()) + 1; }
    void run(std::size_t count, Job job);
    /// parts: size() + 1 non-decreasing offsets, parts[0] == 0; the items are [0, parts.back()).
    void run_owned(std::span<const std::size_t> parts, Job job);

  private:
    void worker_loop(int worker);
    void work(int worker);
    bool claim(int worker, std::size_t& index); // under mutex_
    bool claimable() const;                     // under mutex_
    void begin(Job& job);                       // under mutex_, with the parts set
    void finish();                              // wakes the workers, works, waits for all, rethrows

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    const Job* job_ = nullptr;
    std::exception_ptr error_;
    // Item i of part w is claimed when heads_[w] passes it (its worker) or tails_[w] does
    // (another worker, from the back).
    std::vector<std::size_t> heads_, tails_;
    // Written under mutex_; read without it while spinning (thread_pool.cpp, spin_until).
    std::atomic<std::size_t> generation_{0};
    std::atomic<int> busy_{0};
    bool stop_ = false;
};

} // namespace candela::pipeline
