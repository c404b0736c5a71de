// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace brakelab::core {

/// The inputs of the GUM's non-linear last stage (docs/uncertainty.md U8) where no lane inputs
/// are given: the signed stop offset X and, where it is drawn, the signed offset Lat where the
/// lateral deviation is largest, as the linear model gives them: an expectation, a normal part
/// and at most one rectangular input, (X, Lat) = mean + N(0, cov) + rect U with U uniform on
/// [-1, 1] (rect is the change at the input's half-width).
struct OffsetModel {
    double meanX = 0.0, meanLat = 0.0;
    double varX = 0.0, covXLat = 0.0, varLat = 0.0;
    double rectX = 0.0, rectLat = 0.0;
};

/// A figure's standard deviation and its probabilistically symmetric 95 % coverage interval
/// (the 2.5 % and 97.5 % quantiles, GUM-S1 7.7) from its distribution.
struct DistributionStats {
    double u = 0.0, low = 0.0, high = 0.0;
};

/// d = |X| (7.7.1): the folded distribution of a normal convolved with a rectangular one, in
/// closed form (its distribution function and first two moments).
DistributionStats stopOffsetStats(const OffsetModel &m);

/// The lateral deviation max(|Lat|, |X|) (7.7.1): P(|X| <= t, |Lat| <= t) as a one-dimensional
/// integral over the normal part of X (Gauss-Legendre between its kinks), the rectangular input
/// and the normal part of Lat given X integrated in closed form; the moments by integrating the
/// distribution function.
DistributionStats lateralDeviationStats(const OffsetModel &m);

} // namespace brakelab::core
