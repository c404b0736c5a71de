// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/sample_stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace brakelab::core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The order statistics i and i + 1 (0-based) of a sample for two ranks at once: exactly what
/// sorting it would put there, in O(n) without sorting. The values are counted in 1024 equal
/// buckets over [min, max] (the bucket index is monotone in the value, so the buckets are ordered
/// as their values); only the bucket(s) holding a rank are gathered and sorted. Several times
/// faster than nth_element on the few thousand samples of a last stage, whose partitions
/// mispredict every other branch.
class BucketSelect
{
public:
    static constexpr std::size_t kBuckets = 1024;

    void reset(double minimum, double maximum)
    {
        lo_ = minimum;
        // One bucket (a sort of the whole) where the range is empty, overflows or is so narrow
        // that its reciprocal does.
        const double scale = double(kBuckets) / (maximum - minimum);
        scale_ = maximum > minimum && std::isfinite(scale) ? scale : 0.0;
        count_.fill(0);
    }
    std::size_t bucket(double x) const
    {
        return std::min(kBuckets - 1, std::size_t((x - lo_) * scale_));
    }
    void add(double x) { ++count_[bucket(x)]; }

    /// Ranks (i, i + 1) and (j, j + 1) of v, i + 1 and j + 1 < v.size(), all of v added.
    std::array<double, 4> select(const std::vector<double> &v, std::size_t i, std::size_t j)
    {
        const Range ri = range(i), rj = range(j);
        low_.clear();
        high_.clear();
        for (double x : v) {
            const std::size_t k = bucket(x);
            if (k >= ri.first && k <= ri.last)
                low_.push_back(x);
            if (k >= rj.first && k <= rj.last)
                high_.push_back(x);
        }
        std::sort(low_.begin(), low_.end());
        std::sort(high_.begin(), high_.end());
        return {low_[i - ri.before], low_[i + 1 - ri.before], high_[j - rj.before],
                high_[j + 1 - rj.before]};
    }

private:
    struct Range {
        std::size_t first, last, before;
    };
    /// The buckets that hold ranks r and r + 1, and how many values lie below them.
    Range range(std::size_t r) const
    {
        std::size_t before = 0, b = 0;
        while (before + count_[b] <= r)
            before += count_[b++];
        std::size_t last = b;
        if (before + count_[b] <= r + 1) {
            ++last;
            while (count_[last] == 0)
                ++last;
        }
        return {b, last, before};
    }
    std::array<std::uint32_t, kBuckets> count_{};
    std::vector<double> low_, high_;
    double lo_ = 0.0, scale_ = 0.0;
};

} // namespace

SampleStats sampleStats(std::vector<double> v)
{
    SampleStats s;
    std::size_t n = 0;
    double sum = 0.0, minimum = kInf, maximum = -kInf;
    for (double x : v)
        if (std::isfinite(x)) {
            v[n++] = x;
            sum += x;
            minimum = std::min(minimum, x);
            maximum = std::max(maximum, x);
        }
    v.resize(n);
    if (n < 2)
        return s;
    s.mean = sum / double(n);
    thread_local BucketSelect buckets;
    buckets.reset(minimum, maximum);
    double ss = 0.0;
    for (double x : v) {
        ss += (x - s.mean) * (x - s.mean);
        buckets.add(x);
    }
    s.u = std::sqrt(ss / double(n - 1));
    // Probabilistically symmetric 95 % coverage interval (GUM-S1 7.7): the 2.5 % and 97.5 %
    // quantiles, interpolated between order statistics.
    const double xl = 0.025 * double(n - 1), xh = 0.975 * double(n - 1);
    const std::size_t il = std::size_t(xl), ih = std::min(std::size_t(xh), n - 2);
    const std::array<double, 4> o = buckets.select(v, il, ih);
    s.low = o[0] + (xl - double(il)) * (o[1] - o[0]);
    s.high = o[2] + (xh - double(ih)) * (o[3] - o[2]);
    return s;
}

} // namespace brakelab::core
