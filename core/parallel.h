// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QtGlobal>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

/// Data parallelism for whole-file work (decode, ENU conversion, evaluation of many runs): plain
/// std::thread, no pool, because each use is one fork/join over a large range.
namespace brakelab::core {

/// Threads whole-file work may use: the hardware's, or BRAKELAB_THREADS when set (1 = serial;
/// the benchmarks compare both in one run).
inline int workerThreads()
{
    if (const char *env = std::getenv("BRAKELAB_THREADS")) {
        const int n = std::atoi(env);
        if (n >= 1)
            return std::min(n, 64);
    }
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : int(std::min(hw, 64u));
}

/// fn(begin, end) over [0, count) cut into contiguous ranges of at least minPerRange items, at
/// most workerThreads() of them; the first range runs on the calling thread. fn must not throw.
template<class Fn>
void parallelRanges(std::size_t count, std::size_t minPerRange, Fn &&fn)
{
    const std::size_t byLoad = minPerRange > 0 ? count / minPerRange : count;
    const std::size_t n = std::max<std::size_t>(1, std::min<std::size_t>(byLoad, std::size_t(workerThreads())));
    if (n <= 1) {
        fn(std::size_t(0), count);
        return;
    }
    std::vector<std::thread> workers;
    workers.reserve(n - 1);
    for (std::size_t k = 1; k < n; ++k)
        workers.emplace_back([&fn, k, n, count] { fn(count * k / n, count * (k + 1) / n); });
    fn(std::size_t(0), count / n);
    for (std::thread &t : workers)
        t.join();
}

/// fn(i) for every i in [0, count), handed out one at a time to at most workerThreads() threads
/// (the calling thread among them). For items of uneven cost (runs with and without a stage that
/// samples), and on a machine whose host takes time from one core: no thread then waits for a
/// fixed share another thread has not finished. fn must not throw; items must be independent.
template<class Fn>
void parallelItems(std::size_t count, Fn &&fn)
{
    const std::size_t n = std::min<std::size_t>(count, std::size_t(workerThreads()));
    if (n <= 1) {
        for (std::size_t i = 0; i < count; ++i)
            fn(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next.fetch_add(1, std::memory_order_relaxed); i < count;
             i = next.fetch_add(1, std::memory_order_relaxed))
            fn(i);
    };
    std::vector<std::thread> workers;
    workers.reserve(n - 1);
    for (std::size_t k = 1; k < n; ++k)
        workers.emplace_back(work);
    work();
    for (std::thread &t : workers)
        t.join();
}

} // namespace brakelab::core
