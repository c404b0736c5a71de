// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#if defined(__linux__)
#include <sys/mman.h>
#endif

/// Hints to the kernel for the few very large buffers of a whole-file decode. A page fault costs
/// microseconds on a virtual machine (measured about 13 us here, docs/benchmarks.md), and a one-
/// hour log touches some 35 000 pages: faulting them one by one costs more than decoding them.
namespace brakelab::core {

/// Anonymous memory about to be written: back it with transparent huge pages where the kernel
/// offers them on request (THP "madvise" mode), so that 2 MB, not 4 KB, arrive per fault.
/// Only the 2 MB-aligned interior is advised; a no-op elsewhere.
inline void adviseHugePages(const void *p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
    if (e > b)
        (void)madvise(reinterpret_cast<void *>(b), e - b, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

/// A mapped file about to be read whole: map all its pages in one call instead of one fault
/// per page (Linux 5.14+; a no-op elsewhere or when refused).
inline void advisePopulateRead(const void *p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_POPULATE_READ)
    constexpr std::uintptr_t kPage = 4096;
    const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(p) & ~(kPage - 1);
    (void)madvise(reinterpret_cast<void *>(b), reinterpret_cast<std::uintptr_t>(p) + bytes - b,
                  MADV_POPULATE_READ);
#else
    (void)p;
    (void)bytes;
#endif
}

} // namespace brakelab::core
