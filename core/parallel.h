// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QtGlobal>

#include <algorithm>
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

} // namespace brakelab::core
