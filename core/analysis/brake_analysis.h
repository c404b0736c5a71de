// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// GB/T 44415-2024 clause 7: the evaluation of a log's braking runs (analyzeLog) and the
// formulas it composes. The types it reads and returns are core/analysis/run_result.h.

#include "core/analysis/run_result.h"
#include "core/model/recorded_run.h"
#include "core/result.h"

#include <functional>

namespace brakelab::core {

/// Evaluates every braking run of a log (GB/T 44415-2024 clause 7). Fails only when there is
/// nothing to evaluate at all (no usable epoch, no pedal event — its args name the log's channels
/// —, a trigger channel the log does not have, a trigger that never crosses); run-level problems
/// are reported as checks and NaN figures with notes.
Result<LogAnalysis> analyzeLog(const RecordedRun &log, const TestConditions &conditions);

/// Waits until run i of an analysis being finished is finished (its uncertainty and the decision
/// rule of its verdicts).
using RunReady = std::function<void(std::size_t i)>;
/// Reads an analysis whose runs are being finished: run i only after ready(i).
using AnalysisConsumer = std::function<void(const LogAnalysis &, const RunReady &ready)>;
/// analyzeLog for a caller that writes the runs out in order (brakelab-cli analyze --json):
/// `consume` gets the analysis as soon as every run's clause 7 figures are known, while the GUM
/// uncertainty of the runs is still being evaluated on the other threads, and reads run i only
/// after `ready(i)`; nothing else of the analysis changes meanwhile. With no uncertainty or the
/// Monte Carlo method every run is finished first. The result is analyzeLog's, after consume.
Result<LogAnalysis> analyzeLog(const RecordedRun &log, const TestConditions &conditions,
                               const AnalysisConsumer &consume);

// ---- The clause 7 formulas, exposed for tests and tools. Speeds in m/s, distances in m. ----

/// Formula (1)-(4): linear interpolation of a channel at t_a0 between epochs a-1 and a.
double interpolateAt(double t0, double t1, double y0, double y1, double t);
/// Formula (6) in SI: (v_b^2 - v_e^2) / (2 (S_e - S_b)); the printed 25.92 = 2 * 3.6^2 converts
/// km/h to m/s.
double mfddFormula(double vBMps, double vEMps, double sBM, double sEM);
/// Formula (8): delta S = t_r (v'_0 - v_a0) + (v'_0^2 - v_a0^2) / (2 MFDD) (SI form).
double distanceCorrection(double coordinationTimeS, double nominalSpeedMps, double vA0Mps,
                          double mfddMps2);
/// Formula (9): heading change folded into (-180, 180].
double yawFormula(double headingA0Deg, double headingStopDeg);
/// Formula (10).
double laneDepartureFormula(double stopOffsetM, double yawDeg, double vehicleWidthM,
                            double vehicleLengthM, double laneWidthM);

} // namespace brakelab::core
