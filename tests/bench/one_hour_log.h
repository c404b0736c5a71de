// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/sim/braking_simulator.h"

namespace brakelab::bench {

/// The benchmarks' one-hour log: 100 Hz, 500 braking runs from 30 km/h (400 230 epochs).
inline core::sim::SimConfig oneHourLog()
{
    core::sim::SimConfig cfg;
    cfg.rateHz = 100;
    cfg.runs = 500;
    cfg.nominalSpeedKmh = 30;
    cfg.coastS = 2.0;
    cfg.standstillS = 1.2;
    return cfg;
}

} // namespace brakelab::bench
