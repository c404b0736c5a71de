// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The closed formulas of GB/T 44415-2024 clause 7, each with its partial derivatives beside it:
// the evaluation reads the value (brake_analysis.h's mfddFormula, distanceCorrection and
// laneDepartureFormula call these), the GUM's law of propagation reads the partials
// (docs/uncertainty.md U4). A change to a formula is one edit here. SI units.

#include <cmath>
#include <numbers>

namespace brakelab::core::clause7 {

/// Formula (6)'s partial derivatives in v_b, v_e, S_b and S_e.
struct MfddPartials {
    double vB = 0.0, vE = 0.0, sB = 0.0, sE = 0.0;
};

/// Formula (6) in SI (7.3): MFDD = (v_b^2 - v_e^2) / (2 (S_e - S_b)); with `d`, its partials.
inline double mfddWithPartials(double vBMps, double vEMps, double sBM, double sEM,
                               MfddPartials *d = nullptr)
{
    const double value = (vBMps * vBMps - vEMps * vEMps) / (2.0 * (sEM - sBM));
    if (d) {
        const double span = sEM - sBM;
        d->vB = vBMps / span;
        d->vE = -vEMps / span;
        d->sB = value / span;
        d->sE = -value / span;
    }
    return value;
}

/// Formula (8)'s partial derivatives in t_r, v_a0 and the MFDD (S_norm = S + delta S: 1 in S).
struct DistanceCorrectionPartials {
    double tr = 0.0, vA0 = 0.0, mfdd = 0.0;
};

/// Formula (8) in SI (7.5): delta S = t_r (v'_0 - v_a0) + (v'_0^2 - v_a0^2) / (2 MFDD); with `d`,
/// its partials.
inline double distanceCorrectionWithPartials(double trS, double v0Mps, double vA0Mps,
                                             double mfddMps2,
                                             DistanceCorrectionPartials *d = nullptr)
{
    if (d) {
        d->tr = v0Mps - vA0Mps;
        d->vA0 = -trS - vA0Mps / mfddMps2;
        d->mfdd = -(v0Mps * v0Mps - vA0Mps * vA0Mps) / (2.0 * mfddMps2 * mfddMps2);
    }
    return trS * (v0Mps - vA0Mps) + (v0Mps * v0Mps - vA0Mps * vA0Mps) / (2.0 * mfddMps2);
}

/// Formula (10)'s partial derivatives in d and in the yaw angle (per degree).
struct LaneDeparturePartials {
    double stopOffset = 0.0, yawDeg = 0.0;
};

/// Formula (10) (7.7.2): delta d = d + W/2 cos|yaw| + L/2 sin|yaw| - W_x/2; with `d`, its
/// partials.
inline double laneDepartureWithPartials(double stopOffsetM, double yawDeg, double vehicleWidthM,
                                        double vehicleLengthM, double laneWidthM,
                                        LaneDeparturePartials *d = nullptr)
{
    if (d) {
        constexpr double kDeg = std::numbers::pi / 180.0;
        const double y = std::abs(yawDeg) * kDeg, sy = yawDeg >= 0 ? 1.0 : -1.0;
        d->stopOffset = 1.0;
        d->yawDeg = sy * (-0.5 * vehicleWidthM * std::sin(y) + 0.5 * vehicleLengthM * std::cos(y))
            * kDeg;
    }
    const double yaw = std::abs(yawDeg) * M_PI / 180.0;
    return stopOffsetM + vehicleWidthM / 2.0 * std::cos(yaw) + vehicleLengthM / 2.0 * std::sin(yaw)
        - laneWidthM / 2.0;
}

} // namespace brakelab::core::clause7
