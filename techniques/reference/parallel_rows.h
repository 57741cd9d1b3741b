#pragma once
// Rows of an image shared out to worker threads (dynamic: a row at a time, so a slow region
// does not stall one thread), with optional progress on stderr and exception forwarding.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace shadowlab::reference {

// A trace stopped by TraceOptions::cancel: its result was no longer wanted.
struct TraceCancelled : std::runtime_error {
    TraceCancelled() : std::runtime_error("the trace was cancelled") {}
};

}  // namespace shadowlab::reference

namespace shadowlab::reference::detail {

inline unsigned workerCount(unsigned requested, uint32_t rows) {
    unsigned n = requested ? requested : std::max(1u, std::thread::hardware_concurrency());
    return std::max(1u, std::min<unsigned>(n, std::max<uint32_t>(rows, 1)));
}

// Calls fn(row, scratch) for every row in [0, rows), each worker with its own default-constructed
// Scratch (ray buffers), and afterCall(scratch) once per worker at its end (error checks,
// statistics). The first
// exception thrown by any worker stops the others and is rethrown here.
// rowsDone (optional) counts finished rows for a progress bar; cancel (optional), once set,
// stops every worker at its next row and throws TraceCancelled.
template <typename Scratch, typename Fn, typename After>
void parallelRows(uint32_t rows, unsigned threads, bool progress, Fn&& fn, After&& afterCall,
                  std::atomic<uint32_t>* rowsDone = nullptr,
                  const std::atomic<bool>* cancel = nullptr) {
    using Clock = std::chrono::steady_clock;
    constexpr int64_t kProgressPeriodMs = 2000;
    const auto start = Clock::now();
    std::atomic<uint32_t> next{0}, done{0};
    std::atomic<int64_t> lastPrintMs{0};
    std::atomic<bool> failed{false};
    std::mutex errorMutex;
    std::exception_ptr error;
    auto worker = [&] {
        try {
            Scratch scratch;
            while (!failed.load(std::memory_order_relaxed)) {
                if (cancel && cancel->load(std::memory_order_relaxed)) throw TraceCancelled();
                uint32_t row = next.fetch_add(1);
                if (row >= rows) break;
                fn(row, scratch);
                uint32_t finished = done.fetch_add(1) + 1;
                if (rowsDone) rowsDone->store(finished, std::memory_order_relaxed);
                if (!progress) continue;
                int64_t now =
                    std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start)
                        .count();
                int64_t last = lastPrintMs.load();
                if (now - last >= kProgressPeriodMs &&
                    lastPrintMs.compare_exchange_strong(last, now)) {
                    std::fprintf(stderr, "reference: %u%% (%u of %u rows, %.1f s)\n",
                                 unsigned(uint64_t(finished) * 100 / rows), finished, rows,
                                 double(now) / 1000.0);
                }
            }
            afterCall(scratch);
        } catch (...) {
            std::lock_guard lock(errorMutex);
            if (!error) error = std::current_exception();
            failed = true;
        }
    };
    std::vector<std::thread> pool;
    unsigned n = workerCount(threads, rows);
    for (unsigned i = 1; i < n; ++i) pool.emplace_back(worker);
    worker();  // the calling thread works too
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace shadowlab::reference::detail
