#include "thread_pool.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>

namespace candela::pipeline {

ThreadPool::ThreadPool(int threads)
    : heads_(static_cast<std::size_t>(threads)), tails_(static_cast<std::size_t>(threads)) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    start_.notify_all();
    for (auto& t : workers_) t.join();
}

bool ThreadPool::claimable() const {
    for (std::size_t w = 0; w < heads_.size(); ++w)
        if (heads_[w] < tails_[w]) return true;
    return false;
}

bool ThreadPool::claim(int worker, std::size_t& index) {
    const auto own = static_cast<std::size_t>(worker);
    if (heads_[own] < tails_[own]) {
        index = heads_[own]++;
        return true;
    }
    std::size_t victim = 0, most = 0; // the part with the most left, from its back
    for (std::size_t w = 0; w < heads_.size(); ++w)
        if (tails_[w] - heads_[w] > most) {
            most = tails_[w] - heads_[w];
            victim = w;
        }
    if (most == 0) return false;
    index = --tails_[victim];
    return true;
}

void ThreadPool::work(int worker) {
    // Items are claimed under the lock; jobs are coarse (a tile or a vertex batch), so the lock
    // is not contended enough to matter and keeps the claiming trivially correct.
    for (;;) {
        std::size_t i;
        {
            std::lock_guard lock(mutex_);
            if (!claim(worker, i)) return;
        }
        try {
            (*job_)(i, worker);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
            tails_ = heads_; // start nothing more
        }
    }
}

namespace {

// Draws come in quick succession (a frame is many glBegin/glEnd pairs), and a wake-up through
// the kernel costs tens of microseconds on a virtual machine, more than a small draw takes. So
// the workers watch for the next run, and the caller for the end of one, this long before
// sleeping; short enough that an idle pool costs nothing noticeable.
constexpr auto kSpin = std::chrono::microseconds(100);

template <typename Done>
bool spin_until(Done done) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (;;) {
        for (int i = 0; i < 64; ++i) {
            if (done()) return true;
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        }
        if (std::chrono::steady_clock::now() >= until) return done();
    }
}

} // namespace

void ThreadPool::worker_loop(int worker) {
    std::size_t seen = 0;
    for (;;) {
        spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; });
        {
            std::unique_lock lock(mutex_);
            start_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            ++busy_;
        }
        work(worker);
        {
            std::lock_guard lock(mutex_);
            --busy_;
        }
        done_.notify_all();
    }
}

void ThreadPool::run(std::size_t count, Job job) {
    if (count == 0) return;
    if (workers_.empty() || count == 1) {
        for (std::size_t i = 0; i < count; ++i) job(i, 0);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        std::fill(heads_.begin(), heads_.end(), count); // every item in the caller's part:
        std::fill(tails_.begin(), tails_.end(), count); // the workers take them from the back
        heads_[0] = 0;
        begin(job);
    }
    finish();
}

void ThreadPool::run_owned(std::span<const std::size_t> parts, Job job) {
    if (parts.size() != heads_.size() + 1 || parts.front() != 0 ||
        !std::is_sorted(parts.begin(), parts.end()))
        throw std::invalid_argument(
            "ThreadPool::run_owned: parts must be size() + 1 non-decreasing offsets from 0");
    const std::size_t count = parts.back();
    if (count == 0) return;
    if (workers_.empty()) {
        for (std::size_t i = 0; i < count; ++i) job(i, 0);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        for (std::size_t w = 0; w < heads_.size(); ++w) {
            heads_[w] = parts[w];
            tails_[w] = parts[w + 1];
        }
        begin(job);
    }
    finish();
}

// Under mutex_, in the same hold as the parts are set: a worker still leaving the last run
// must not see new items with the old job.
void ThreadPool::begin(Job& job) {
    job_ = &job;
    error_ = nullptr;
    ++generation_;
}

void ThreadPool::finish() {
    start_.notify_all();
    work(0);
    spin_until([&] { return busy_.load(std::memory_order_acquire) == 0; });
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return !claimable() && busy_ == 0; });
    job_ = nullptr;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

} // namespace candela::pipeline
