// SPDX-License-Identifier: GPL-3.0-or-later
// The table of a run's validity checks (run_checks.h). Each judge reads the run's processed
// channels and figures; the limits are the clauses' (docs/clause7-readings.md gives the readings:
// R7 the steadiness by mean rates, R10 the grade over 50 m, R11 ISO 15037-2 6.2.2 in full).
#include "core/analysis/run_checks.h"

#include "core/analysis/channels.h"
#include "core/analysis/station_checks.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

namespace brakelab::core {

namespace {

using namespace clause7;

constexpr double kMaxLongAccelMps2 = 0.3;       // 6.3.2
constexpr double kMaxYawRateDegS = 0.5;         // 6.3.2; ISO 15037-2 6.2.2 (mean and std)
constexpr double kMinRateHz = 20.0;             // 5.4.1.3
constexpr double kRateTolerance = 0.995;        // receiver clock jitter allowance on 20 Hz
constexpr double kSpeedSteadiness = 0.03;       // ISO 15037-2 6.2.2: +-3 %
constexpr double kGapFactor = 1.5;              // an interval > 1.5 nominal periods is a gap
constexpr double kMaxLongitudinalSlope = 0.010; // 5.2.2: <= 1.0 % over any 50 m

/// The clause of the steadiness checks when there is no window before the pedal to judge.
const char *const kSteadyClause = "GB/T 44415-2024 6.3.2";

Note note(NoteCode code, double a = kNaN, double b = kNaN)
{
    return {code, {a, b}};
}

QString str(const char *s)
{
    return QString::fromLatin1(s);
}

/// A check of the spec; the reason is kept only when it fails.
CheckResult check(const CheckSpec &s, bool pass, double measured, double limit, Note reason = {})
{
    if (pass)
        reason = {};
    return {str(s.id), str(s.clause), pass ? CheckStatus::Pass : CheckStatus::Fail, measured,
            limit, str(s.unit), noteText(reason), reason};
}

CheckResult notEvaluable(const CheckSpec &s, const QString &clause, const QString &unit,
                         Note reason, double limit = kNaN)
{
    return {str(s.id), clause, CheckStatus::NotEvaluable, kNaN, limit, unit, noteText(reason),
            reason};
}

/// Least-squares slope of y over x (mean rate of change); NaN for fewer than 2 points.
double lsSlope(const double *x, const double *y, std::size_t n)
{
    if (n < 2)
        return kNaN;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= double(n);
    my /= double(n);
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
    }
    return sxx > 0 ? sxy / sxx : kNaN;
}

/// The window before the pedal [w0, a) of a channel.
std::vector<double> window(std::span<const double> ch, const PedalWindow &w)
{
    return {ch.begin() + std::ptrdiff_t(w.w0), ch.begin() + std::ptrdiff_t(w.a)};
}

// ---- 5.4.2.4: the pedal event ------------------------------------------------------------------

CheckResult pedalEvent(const CheckSpec &s, const CheckInputs &in)
{
    const PedalWindow &win = in.f.window;
    if (!win.inside)
        return check(s, false, in.tA0, s.limit, win.why);
    CheckResult chk = check(s, true, in.tA0, s.limit);
    const RunTrigger &trigger = in.cond.trigger;
    if (!trigger.isPedalEvent()) {
        // Evaluated in full, but never conforming: 5.4.2.4 wants the pedal switch.
        chk.status = CheckStatus::Deviation;
        const bool channel = trigger.source == TriggerSource::Channel;
        chk.reason = note(channel ? NoteCode::TriggerChannel : NoteCode::TriggerDeceleration,
                          trigger.threshold);
        chk.detail = channel
            ? QStringLiteral("run started by the trigger %1 (channel %2 rising above %3), not by "
                             "the brake pedal switch on the receiver's event input (GB/T "
                             "44415-2024 5.4.2.4)")
                  .arg(triggerText(trigger), trigger.channel,
                       QString::number(trigger.threshold, 'g', 6))
            : QStringLiteral("run started by the trigger %1 (deceleration rising above %2 m/s^2), "
                             "not by the brake pedal switch on the receiver's event input (GB/T "
                             "44415-2024 5.4.2.4): t_a0 is later than the pedal's")
                  .arg(triggerText(trigger), QString::number(trigger.threshold, 'g', 6));
    }
    return chk;
}

// ---- 5.4.1.3, 6.2.6, 6.3.5, 6.3.4: the recording ----------------------------------------------

CheckResult dataRate(const CheckSpec &s, const CheckInputs &in)
{
    const Channels &c = in.c;
    std::vector<double> dts;
    for (std::size_t k = std::max(in.f.window.w0, in.span.start + 1); k <= in.runEnd; ++k)
        if (c.block[k] == c.block[k - 1])
            dts.push_back(c.t[k] - c.t[k - 1]);
    const double rate = dts.empty() ? 1.0 / in.nominalDt : 1.0 / medianOf(std::move(dts));
    return check(s, rate >= kMinRateHz * kRateTolerance, rate, kMinRateHz,
                 note(NoteCode::DataRateBelowMinimum, rate, kMinRateHz));
}

CheckResult rtkFixed(const CheckSpec &s, const CheckInputs &in)
{
    std::size_t fixed = 0, total = 0;
    for (std::size_t k = in.f.window.w0; k <= in.runEnd; ++k, ++total)
        fixed += in.c.fix[k] == fix::kRtkFixed ? 1 : 0;
    const double share = total ? double(fixed) / double(total) : 0.0;
    return check(s, fixed == total, share, 1.0,
                 note(NoteCode::NotRtkFixed, double(total - fixed), double(total)));
}

CheckResult noGap(const CheckSpec &s, const CheckInputs &in)
{
    const Channels &c = in.c;
    const std::size_t w0 = in.f.window.w0, start = in.span.start;
    double maxGap = 0;
    for (std::size_t k = std::max(w0, start + 1); k <= in.runEnd; ++k)
        maxGap = std::max(maxGap, c.t[k] - c.t[k - 1]);
    const bool gapBefore = w0 > start && c.block[w0] != c.block[w0 - 1]
        && c.t[w0 - 1] >= in.tA0 - kPrePedalWindowS - kGapFactor * in.nominalDt;
    if (gapBefore)
        maxGap = std::max(maxGap, c.t[w0] - c.t[w0 - 1]);
    const bool ok = !in.f.path.gap && !gapBefore && maxGap <= kGapFactor * in.nominalDt;
    return check(s, ok, maxGap, kGapFactor * in.nominalDt, note(NoteCode::RecordingGap, maxGap));
}

CheckResult prePedalDuration(const CheckSpec &s, const CheckInputs &in)
{
    const PedalWindow &win = in.f.window;
    return check(s, win.coveredS >= kPrePedalWindowS - kTimeSlackS, win.coveredS,
                 kPrePedalWindowS, note(NoteCode::PrePedalTooShort, win.coveredS, kPrePedalWindowS));
}

// ---- 6.3.2, ISO 15037-2 6.2.2: straight and steady before the pedal (docs R7, R11) -------------

/// A steadiness check that passed on less than the window 6.3.4 asks (a run whose recording
/// starts or resumes less than 1.5 s before the pedal): judged over what there is, and said so,
/// as the grade over a short track (pre_pedal_duration fails such a run).
CheckResult judgedOver(CheckResult chk, const PedalWindow &win)
{
    if (chk.status == CheckStatus::Pass && win.coveredS < kPrePedalWindowS - kTimeSlackS) {
        chk.reason = note(NoteCode::SteadyWindowShort, win.coveredS, kPrePedalWindowS);
        chk.detail = noteText(chk.reason);
    }
    return chk;
}

CheckResult longitudinalAccel(const CheckSpec &s, const CheckInputs &in)
{
    const PedalWindow &win = in.f.window;
    if (win.count < 2)
        return notEvaluable(s, str(kSteadyClause), QString(), note(NoteCode::NoDataBeforePedal));
    const std::vector<double> tt = window(in.c.t, win), vv = window(in.c.v, win);
    const double accel = lsSlope(tt.data(), vv.data(), win.count);
    return judgedOver(check(s, std::abs(accel) <= kMaxLongAccelMps2, std::abs(accel),
                            kMaxLongAccelMps2,
                            note(NoteCode::AccelerationBeforePedal, kMaxLongAccelMps2)),
                      win);
}

CheckResult yawRate(const CheckSpec &s, const CheckInputs &in)
{
    const PedalWindow &win = in.f.window;
    if (win.count < 2)
        return notEvaluable(s, str(kSteadyClause), QString(), note(NoteCode::NoDataBeforePedal));
    const std::vector<double> tt = window(in.c.t, win), pp = window(in.c.psi, win);
    if (!std::all_of(pp.begin(), pp.end(), [](double x) { return std::isfinite(x); }))
        return notEvaluable(s, str(s.clause), str(s.unit), note(NoteCode::NoHeadingBeforePedal),
                            kMaxYawRateDegS);
    const double rate = lsSlope(tt.data(), pp.data(), win.count);
    return judgedOver(check(s, std::abs(rate) <= kMaxYawRateDegS, std::abs(rate), kMaxYawRateDegS,
                            note(NoteCode::YawRateBeforePedal, kMaxYawRateDegS)),
                      win);
}

CheckResult speedSteadiness(const CheckSpec &s, const CheckInputs &in)
{
    const PedalWindow &win = in.f.window;
    if (win.count < 2)
        return notEvaluable(s, str(kSteadyClause), QString(), note(NoteCode::NoDataBeforePedal));
    const std::vector<double> vv = window(in.c.v, win);
    const double meanV = std::accumulate(vv.begin(), vv.end(), 0.0) / double(win.count);
    double maxDev = 0;
    for (double x : vv)
        maxDev = std::max(maxDev, std::abs(x - meanV));
    const double rel = meanV > 0 ? maxDev / meanV : kNaN;
    return judgedOver(check(s, rel <= kSpeedSteadiness, rel, kSpeedSteadiness,
                            note(NoteCode::SpeedNotSteady, kSpeedSteadiness)),
                      win);
}

CheckResult stopped(const CheckSpec &s, const CheckInputs &in)
{
    double minV = in.f.initial.vA0Mps;
    for (std::size_t k = in.f.window.a; k <= in.runEnd; ++k)
        minV = std::min(minV, in.c.v[k]);
    return check(s, in.f.stopped, minV, kStopSpeedMps, note(NoteCode::NotStopped));
}

CheckResult yawRateStdDevCheck(const CheckSpec &s, const CheckInputs &in)
{
    const PedalWindow &win = in.f.window;
    if (win.count < 3)
        return notEvaluable(s, str(s.clause), QString(), note(NoteCode::NoDataBeforePedal));
    const double sd = yawRateStdDev(in.c, win, in.span.end, in.nominalDt);
    if (!std::isfinite(sd))
        return notEvaluable(s, str(s.clause), str(s.unit), note(NoteCode::NoHeadingBeforePedal),
                            kMaxYawRateDegS);
    return check(s, sd <= kMaxYawRateDegS, sd, kMaxYawRateDegS,
                 note(NoteCode::YawRateNotSteady, kMaxYawRateDegS));
}

CheckResult speedHalves(const CheckSpec &s, const CheckInputs &in)
{
    const PedalWindow &win = in.f.window;
    if (win.count < 3)
        return notEvaluable(s, str(s.clause), QString(), note(NoteCode::NoDataBeforePedal));
    const auto [v1, v2] = halfWindowSpeeds(in.c, win, in.tA0);
    const double ref = 0.5 * (v1 + v2);
    const double rel = ref > 0 ? std::abs(v2 - v1) / ref : kNaN;
    if (!std::isfinite(rel))
        return notEvaluable(s, str(s.clause), str(s.unit), note(NoteCode::NoDataBeforePedal),
                            kSpeedSteadiness);
    return check(s, rel <= kSpeedSteadiness, rel, kSpeedSteadiness,
                 note(NoteCode::SpeedHalvesDiffer, kSpeedSteadiness));
}

// ---- 5.2.2: the longitudinal grade over any 50 m (docs R10) ------------------------------------

CheckResult roadSlopeCheck(const CheckSpec &s, const CheckInputs &in)
{
    const SlopeStep &slope = in.slope;
    if (!std::isfinite(slope.steepest))
        return notEvaluable(s, str(s.clause), str(s.unit), note(NoteCode::RoadSlopeNotEvaluable),
                            kMaxLongitudinalSlope);
    const bool shortTrack = slope.trackM < kSlopeWindowM;
    const bool pass = slope.steepest <= kMaxLongitudinalSlope;
    CheckResult chk = check(s, pass, slope.steepest, kMaxLongitudinalSlope,
                            note(NoteCode::RoadSlopeTooSteep, kMaxLongitudinalSlope,
                                 shortTrack ? slope.trackM : kNaN));
    if (pass && shortTrack) {
        // Judged over what there is, and said so.
        chk.reason = note(NoteCode::RoadSlopeShortTrack, slope.trackM, kSlopeWindowM);
        chk.detail = noteText(chk.reason);
    }
    return chk;
}

// ---- The instruments and the preparation (ISO/IEC 17025 6.4; station_checks.h) -----------------

CheckResult calibration(const CheckSpec &, const CheckInputs &in)
{
    return instrumentCalibrationCheck(in.instruments);
}

CheckResult accuracy(const CheckSpec &, const CheckInputs &in)
{
    return instrumentAccuracyCheck(in.instruments);
}

CheckResult gnssSignals(const CheckSpec &, const CheckInputs &in)
{
    return gnssSignalsCheck(in.instruments, in.receiver);
}

CheckResult pedalDevice(const CheckSpec &, const CheckInputs &in)
{
    return pedalDeviceCheck(in.instruments);
}

CheckResult preparation(const CheckSpec &, const CheckInputs &in)
{
    return preparationCheck(in.cond.station.preparation);
}

} // namespace

const std::vector<CheckSpec> &runCheckTable()
{
    static const std::vector<CheckSpec> table = {
        {"pedal_event", "GB/T 44415-2024 5.4.2.4", "s", kNaN,
         "Pedal event inside the data", false, pedalEvent},
        {"data_rate", "GB/T 44415-2024 5.4.1.3", "Hz", kMinRateHz, "Data update rate", true,
         dataRate},
        {"rtk_fixed", "GB/T 44415-2024 6.2.6", "ratio", 1.0, "RTK fixed solution", true,
         rtkFixed},
        {"no_gap", "GB/T 44415-2024 6.3.5", "s", kNaN, "No gap in the recording", true, noGap},
        {"pre_pedal_duration", "GB/T 44415-2024 6.3.4", "s", kPrePedalWindowS,
         "Gap-free recording before the pedal", true, prePedalDuration},
        {"longitudinal_accel", "GB/T 44415-2024 6.3.2", "m/s^2", kMaxLongAccelMps2,
         "Longitudinal acceleration before the pedal", true, longitudinalAccel},
        {"yaw_rate", "GB/T 44415-2024 6.3.2", "deg/s", kMaxYawRateDegS,
         "Yaw rate before the pedal", true, yawRate},
        {"speed_steadiness", "ISO 15037-2 6.2.2", "ratio", kSpeedSteadiness,
         "Steady speed before the pedal", true, speedSteadiness},
        {"stopped", "GB/T 44415-2024 7.2.2", "m/s", kStopSpeedMps, "Vehicle came to a stop", true,
         stopped},
        {"yaw_rate_stddev", "ISO 15037-2 6.2.2", "deg/s", kMaxYawRateDegS,
         "Yaw rate steadiness before the pedal", true, yawRateStdDevCheck},
        {"speed_halves", "ISO 15037-2 6.2.2", "ratio", kSpeedSteadiness,
         "Mean speed of the two halves before the pedal", true, speedHalves},
        {"road_slope", "GB/T 44415-2024 5.2.2", "ratio", kMaxLongitudinalSlope,
         "Longitudinal grade over any 50 m", true, roadSlopeCheck},
        {"instrument_calibration", "ISO/IEC 17025 6.4; GB/T 44415-2024 5.4", "d", 0.0,
         "Instruments calibrated and within validity", false, calibration},
        {"instrument_accuracy", "GB/T 44415-2024 5.4.1.5 Table 1; ISO 15037-2 4.1", "ratio", 1.0,
         "Receiver's certified maximum errors", false, accuracy},
        {"gnss_signals", "GB/T 44415-2024 5.4.1.1", "bands", 2.0,
         "BeiDou and multi-frequency signals", false, gnssSignals},
        {"pedal_device", "GB/T 44415-2024 5.4.2.1-5.4.2.3", "ratio", 1.0,
         "Pedal switch or force meter", false, pedalDevice},
        {"preparation", "GB/T 44415-2024 6, 5.2.1, 5.2.3", "items", 0.0,
         "Preparation of the test", false, preparation},
    };
    return table;
}

const CheckSpec *runCheckSpec(const QString &id)
{
    for (const CheckSpec &s : runCheckTable())
        if (id == QLatin1String(s.id))
            return &s;
    return nullptr;
}

std::vector<CheckResult> judgeRunChecks(const CheckInputs &in)
{
    std::vector<CheckResult> out;
    out.reserve(runCheckTable().size());
    for (const CheckSpec &s : runCheckTable())
        if (in.f.window.inside || !s.needsPedalWindow)
            out.push_back(s.judge(s, in));
    return out;
}

LimitComparison limitComparison(const CheckResult &check)
{
    const QString &id = check.id;
    if (id == QLatin1String("rtk_fixed"))
        return LimitComparison::Exactly;
    if (id == QLatin1String("stopped"))
        return LimitComparison::Below;
    if (id == QLatin1String("data_rate") || id == QLatin1String("pre_pedal_duration")
        || id == QLatin1String("gnss_signals") || id == QLatin1String("instrument_calibration"))
        return LimitComparison::AtLeast;
    // Below the range (5.1.1), the limit the check holds is the range's lower end (a value
    // inside the range holds the upper end, report/session.cpp).
    if (id == QLatin1String("ambient_temperature") && check.status == CheckStatus::Fail
        && check.measured < check.limit)
        return LimitComparison::AtLeast;
    return LimitComparison::AtMost;
}

QString limitComparisonSign(const CheckResult &check)
{
    switch (limitComparison(check)) {
    case LimitComparison::AtMost: return QStringLiteral("≤ ");
    case LimitComparison::AtLeast: return QStringLiteral("≥ ");
    case LimitComparison::Below: return QStringLiteral("< ");
    case LimitComparison::Exactly: break;
    }
    return QString();
}

QString stationCheckRequirement(const QString &id)
{
    // ISO/IEC 17025 6.4; GB/T 44415-2024 5.4.1.5 Table 1, 5.4.1.1, 5.4.2.1-5.4.2.3, clause 6.
    if (id == QLatin1String("instrument_calibration"))
        return QStringLiteral("valid on the test date");
    if (id == QLatin1String("instrument_accuracy"))
        return QStringLiteral("within Table 1");
    if (id == QLatin1String("gnss_signals"))
        return QStringLiteral("BDS, ≥ 2 frequency bands");
    if (id == QLatin1String("pedal_device"))
        return QStringLiteral("within 5.4.2.1-5.4.2.3");
    if (id == QLatin1String("preparation"))
        return QStringLiteral("each item met or not applicable");
    return QString();
}

} // namespace brakelab::core
