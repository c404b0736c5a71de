// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <limits>
#include <vector>

namespace brakelab::core {

/// Mean, standard deviation and the probabilistically symmetric 95 % coverage interval of a
/// sample (GUM-S1 7.6, 7.7): what the Monte Carlo method and the GUM's sampled last stage report.
struct SampleStats {
    double mean = std::numeric_limits<double>::quiet_NaN();
    double u = std::numeric_limits<double>::quiet_NaN(); ///< standard deviation (n - 1)
    double low = std::numeric_limits<double>::quiet_NaN();  ///< the 2.5 % quantile
    double high = std::numeric_limits<double>::quiet_NaN(); ///< the 97.5 % quantile
};

/// The statistics of the finite values of v (others are left out; all NaN with fewer than two).
/// A quantile p is interpolated between the order statistics floor(p (n - 1)) and the next,
/// exactly as from the sorted sample, in O(n).
SampleStats sampleStats(std::vector<double> v);

} // namespace brakelab::core
