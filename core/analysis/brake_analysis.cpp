// SPDX-License-Identifier: GPL-3.0-or-later
// GB/T 44415-2024 clause 7 evaluation of braking runs: the steps of core/analysis/clause7.h
// composed into figures, the validity checks of clauses 5 and 6 (and ISO 15037-2 6.2; one
// table, core/analysis/run_checks.h), the
// GB 7258-2017 verdicts and the deviations ISO 15037-2 5.1 asks to list. The readings of
// ambiguous clauses are written down in docs/clause7-readings.md.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/log_evaluation.h"

#include "core/analysis/channels.h"
#include "core/analysis/clause7.h"
#include "core/analysis/clause7_formulas.h"
#include "core/analysis/run_checks.h"
#include "core/analysis/station_checks.h"
#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <thread>

namespace brakelab::core {

namespace {

using namespace clause7;

constexpr double kSeriesMarginS = 1.0; // plot context after the stop

Note note(NoteCode code, double a = kNaN, double b = kNaN)
{
    return {code, {a, b}};
}

void addNote(BrakeRunResult &r, Note n)
{
    r.notes << noteText(n);
    r.noteCodes.push_back(n);
}

/// The form's nominal speed v'0 (to which S_norm is corrected, 7.5) is not the preset's initial
/// speed, at which GB 7258-2017 7.10.2's distance limit holds (more than 0.5 km/h apart: the
/// form's spin box steps in 1 km/h).
bool nominalIsNotPresetSpeed(const BrakeRunResult &r, const LimitPreset &p)
{
    return std::isfinite(r.nominalSpeedMps) && std::isfinite(p.initialSpeedMps)
        && std::abs(r.nominalSpeedMps - p.initialSpeedMps) > 0.5 / 3.6;
}

Deviation deviation(QString code, Note n, QString checkId = {}, QString unit = {})
{
    QString text = noteText(n);
    if (n.code == NoteCode::CheckFailed && std::isfinite(n.values[0]))
        text = QStringLiteral("%1 %2, limit %3 %2")
                   .arg(QString::number(n.values[0], 'g', 4), unit,
                        QString::number(n.values[1], 'g', 4));
    if (!checkId.isEmpty())
        text = checkId + QStringLiteral(": ") + text;
    return {std::move(code), std::move(checkId), n, std::move(unit), text};
}

/// ISO 15037-2 5.1: "any deviation from this standard shall be listed in the test report".
std::vector<Deviation> collectDeviations(const BrakeRunResult &r, const TestConditions &cond,
                                         const Channels &c, std::size_t from, std::size_t to)
{
    std::vector<Deviation> out;
    for (const CheckResult &chk : r.checks) {
        if (chk.status == CheckStatus::Pass)
            continue;
        if (chk.status == CheckStatus::NotRecorded) {
            // The station has not recorded what the check needs (no register, an unanswered
            // preparation item): listed, never a silent pass, but not a failure.
            out.push_back(deviation(QStringLiteral("not_recorded"), chk.reason, chk.id,
                                    chk.unit));
            continue;
        }
        if (chk.status == CheckStatus::Deviation) {
            // A run started by a trigger, not by the pedal switch (5.4.2.4): its own code.
            out.push_back(deviation(QStringLiteral("trigger"), chk.reason));
            out.back().detail = chk.detail;
            continue;
        }
        if (chk.id == QLatin1String("rtk_fixed") && chk.status == CheckStatus::Fail) {
            out.push_back(deviation(QStringLiteral("rtk_float"), chk.reason));
            continue;
        }
        const Note why = chk.reason.isEmpty()
            ? note(NoteCode::CheckFailed, chk.measured, chk.limit)
            : chk.reason;
        out.push_back(deviation(chk.status == CheckStatus::Fail ? QStringLiteral("check_failed")
                                                                : QStringLiteral("check_not_evaluable"),
                                why, chk.id, chk.unit));
    }
    if (!r.trigger.isPedalEvent()
        && std::none_of(out.begin(), out.end(),
                        [](const Deviation &d) { return d.code == QLatin1String("trigger"); }))
        out.push_back(deviation(QStringLiteral("trigger"),
                                note(r.trigger.source == TriggerSource::Channel
                                         ? NoteCode::TriggerChannel
                                         : NoteCode::TriggerDeceleration,
                                     r.trigger.threshold)));
    if (r.filter == FilterMode::None)
        out.push_back(deviation(QStringLiteral("filter_none"), note(NoteCode::DeviationFilterNone)));
    if (r.headingSource == HeadingSource::CourseOverGround)
        out.push_back(deviation(QStringLiteral("heading_course_over_ground"),
                                note(NoteCode::DeviationHeadingCog)));
    if (cond.antennaForwardM != 0.0 || cond.antennaLeftM != 0.0) {
        out.push_back(deviation(QStringLiteral("antenna_off_centre"),
                                note(NoteCode::DeviationAntennaOffCentre, cond.antennaForwardM,
                                     cond.antennaLeftM)));
        if (c.leverArmMissingHeading) {
            bool affected = false;
            for (std::size_t k = from; k <= to && !affected; ++k)
                affected = !std::isfinite(c.psi[k]);
            if (affected)
                out.push_back(deviation(QStringLiteral("lever_arm_without_heading"),
                                        note(NoteCode::DeviationLeverArmNoHeading)));
        }
    }
    if (cond.preset && cond.preset->uncertain)
        out.push_back(deviation(QStringLiteral("limit_uncertain"),
                                note(NoteCode::DeviationLimitUncertain)));
    if (nominalSpeedOutOfRange(r.vA0Mps, r.nominalSpeedMps))
        out.push_back(deviation(QStringLiteral("nominal_speed_far"),
                                note(NoteCode::DeviationNominalSpeedFar, r.vA0Mps,
                                     r.nominalSpeedMps)));
    if (cond.preset && nominalIsNotPresetSpeed(r, *cond.preset))
        out.push_back(deviation(QStringLiteral("nominal_speed_not_preset"),
                                note(NoteCode::DistanceLimitAtOtherSpeed, r.nominalSpeedMps,
                                     cond.preset->initialSpeedMps)));
    if (!cond.environment) {
        out.push_back(deviation(QStringLiteral("environment_not_recorded"),
                                note(NoteCode::DeviationEnvironmentNotRecorded)));
    } else {
        for (const CheckResult &env : *cond.environment) {
            if (env.status == CheckStatus::NotEvaluable)
                out.push_back(deviation(QStringLiteral("environment_missing"),
                                        note(NoteCode::ValueNotGiven), env.id));
            else if (env.status == CheckStatus::Fail)
                out.push_back(deviation(QStringLiteral("check_failed"),
                                        env.reason.isEmpty()
                                            ? note(NoteCode::CheckFailed, env.measured, env.limit)
                                            : env.reason,
                                        env.id, env.unit));
        }
    }
    return out;
}

/// Every check of the run passes, and the run was made under the test conditions of GB/T
/// 44415-2024 5.1 (temperature 0-40 degC, wind <= 3 m/s, humidity <= 95 %) and on a road of 5.2.2
/// (transverse slope <= 2.0 %). Clause 5 states them as "检验要求", requirements of the
/// inspection like the data rate of 5.4.1.3, so a run made outside them is no test (docs R13).
/// A condition not given is not a failure: ISO 15037-2 5.1 lists it as a deviation; nor is a
/// check whose inputs the station has not recorded (NotRecorded: no instrument register, an
/// unanswered preparation item). A station check that fails (an expired certificate, ISO/IEC
/// 17025 6.4; a preparation item answered "no") makes the run invalid: its result is not issued.
/// Keeps the environment checks in r.environment.
bool runValid(BrakeRunResult &r, const TestConditions &cond)
{
    r.environment = cond.environment ? *cond.environment : std::vector<CheckResult>{};
    const auto pass = [](const CheckResult &x) {
        return x.status == CheckStatus::Pass || x.status == CheckStatus::NotRecorded;
    };
    const auto fail = [](const CheckResult &x) { return x.status == CheckStatus::Fail; };
    return std::all_of(r.checks.begin(), r.checks.end(), pass)
        && std::none_of(r.environment.begin(), r.environment.end(), fail);
}

/// Evaluates the run of one pedal event on channels [span.start, span.end), whose figures
/// (evaluateFigures of the same span, pedal and conditions) are `f`. `instruments` and
/// `receiver` are the log's, for the checks of the instruments (run_checks.h).
BrakeRunResult evaluateRun(const Channels &c, RunSpan span, const RunFigures &f, double tA0,
                           int index, const TestConditions &cond, double nominalDt,
                           const RunInstruments &instruments, const ReceiverIdentity &receiver)
{
    BrakeRunResult r;
    r.index = index;
    r.pedalTimeS = tA0;
    r.trigger = cond.trigger;
    r.filter = cond.filter;
    r.antennaForwardM = cond.antennaForwardM;
    r.antennaLeftM = cond.antennaLeftM;
    const std::size_t start = span.start, n = span.end;
    const QString gbt = QStringLiteral("GB/T 44415-2024 ");

    const PedalWindow &win = f.window;
    r.firstEpoch = c.epoch[start];
    r.lastEpoch = c.epoch[n - 1];
    if (!win.inside) {
        const SlopeStep noSlope;
        r.checks = judgeRunChecks(
            {c, span, f, tA0, nominalDt, n - 1, noSlope, cond, instruments, receiver});
        addNote(r, win.why);
        r.valid = runValid(r, cond);
        r.deviations = collectDeviations(r, cond, c, start, n - 1);
        return r;
    }
    const std::size_t a = win.a, w0 = win.w0;
    r.epochA = c.epoch[a];

    // Formulas (1)-(4).
    r.vA0Mps = f.initial.vA0Mps;
    r.eastA0M = f.initial.eastM;
    r.northA0M = f.initial.northM;
    r.upA0M = f.initial.upM;

    // e0 (7.2.2) and formula (5).
    const std::size_t e0 = f.e0;
    const bool stopped = f.stopped;
    const std::size_t pathEnd = f.pathEnd;
    if (stopped) {
        r.epochE0 = c.epoch[e0];
        r.brakingDistanceM = f.brakingDistanceM;
        r.stopEastM = c.e[e0];
        r.stopNorthM = c.n[e0];
    } else {
        addNote(r, note(NoteCode::NoStop, kStopSpeedMps));
    }

    // MFDD (7.3, formula 6).
    const MfddStep &m = f.mfdd;
    if (m.b >= 0) {
        r.epochB = c.epoch[std::size_t(m.b)];
        r.epochE = c.epoch[std::size_t(m.e)];
        r.vBMps = m.vBMps;
        r.vEMps = m.vEMps;
        r.sBM = m.sBM;
        r.sEM = m.sEM;
        r.mfddMps2 = m.mfddMps2;
    } else {
        addNote(r, note(NoteCode::MfddNotEvaluable));
    }

    // t_r (7.4).
    const CoordinationStep &tr = f.coordination;
    if (tr.prescribedNotReached)
        addNote(r, note(NoteCode::PrescribedMfddNotReached, f.prescribedMfddMps2));
    else if (tr.reference == CoordinationReference::Measured
             && !std::isfinite(f.prescribedMfddMps2))
        // 7.4's fallback: say so, since an inspection with a preset refers to its limit and
        // gives another t_r for the same log (docs/clause7-readings.md R5).
        addNote(r, note(NoteCode::NoPrescribedMfdd, f.mfdd.mfddMps2));
    r.coordinationTimeS = tr.timeS;
    r.coordinationThresholdMps2 = tr.thresholdMps2;
    r.coordinationReference = tr.reference;
    if (!std::isfinite(r.coordinationTimeS))
        addNote(r, note(NoteCode::CoordinationTimeNotEvaluable));

    // S_norm (7.5).
    r.nominalSpeedMps = f.nominalSpeedMps;
    if (!std::isfinite(r.nominalSpeedMps))
        addNote(r, note(NoteCode::NoNominalSpeed));
    else if (f.nominalSpeedOutOfRange)
        addNote(r, note(NoteCode::NominalSpeedOutOfRange, r.vA0Mps, r.nominalSpeedMps));
    r.distanceCorrectionM = f.distanceCorrectionM;
    r.correctedDistanceM = f.correctedDistanceM;

    // Heading at t_a0 and at the stop (7.6, formula 9).
    const HeadingStep &h = f.heading;
    r.headingSource = h.source;
    r.headingA0Deg = h.a0Deg;
    r.headingStopDeg = h.stopDeg;
    if (h.stopFromMotion)
        addNote(r, note(NoteCode::HeadingFromCourseOverGround, kCogMinSpeedMps));
    r.yawDeg = f.yawDeg;
    if (!std::isfinite(r.yawDeg))
        addNote(r, note(NoteCode::NoHeading));

    // Baseline (7.7.1), d and the lateral path deviation.
    if (f.line.ok) {
        r.baselineEastM = f.line.eastM;
        r.baselineNorthM = f.line.northM;
        r.baselineDirEast = f.line.dirEast;
        r.baselineDirNorth = f.line.dirNorth;
        if (stopped) {
            r.stopOffsetSignedM = f.offset.signedM;
            r.stopOffsetM = f.offset.stopOffsetM;
            r.lateralDeviationM = f.offset.lateralDeviationM;
        }
    } else {
        addNote(r, note(NoteCode::NoBaseline));
    }

    // Lane departure (7.7.2, formula 10).
    r.laneWidthM = f.laneWidthM;
    r.vehicleLengthM = f.vehicleLengthM;
    r.vehicleWidthM = f.vehicleWidthM;
    if (!std::isfinite(r.laneWidthM) || !std::isfinite(r.vehicleLengthM)
        || !std::isfinite(r.vehicleWidthM))
        addNote(r, note(NoteCode::LaneInputsMissing));
    r.laneDepartureM = f.laneDepartureM;

    // ---- Validity checks (one table, run_checks.h) ----------------------------------------------
    const std::size_t runEnd = pathEnd;
    const SlopeStep slope = roadSlope(c, span, a, runEnd);
    r.roadSlope = slope.steepest;
    r.roadSlopeSigned = slope.signedGrade;
    r.roadSlopeTrackM = slope.trackM;
    r.checks = judgeRunChecks(
        {c, span, f, tA0, nominalDt, runEnd, slope, cond, instruments, receiver});
    r.valid = runValid(r, cond);

    // ---- GB 7258-2017 verdicts --------------------------------------------------------------
    if (cond.preset) {
        const LimitPreset &p = *cond.preset;
        const QString gb = QStringLiteral("GB 7258-2017 7.10.2");
        auto verdict = [&](QString id, double measured, double limit, bool pass, QString unit) {
            VerdictResult v{std::move(id), CheckStatus::NotEvaluable, measured, limit,
                            std::move(unit), gb, Note{}};
            if (std::isfinite(measured) && std::isfinite(limit))
                v.status = pass ? CheckStatus::Pass : CheckStatus::Fail;
            return v;
        };
        // The distance limit holds at the prescribed initial speed: judge S_norm, the distance
        // corrected to that speed (3.6), when it could be computed (docs R9).
        const double sJudged = std::isfinite(r.correctedDistanceM) ? r.correctedDistanceM
                                                                   : kNaN;
        VerdictResult dist = verdict(QStringLiteral("distance"), sJudged, p.maxDistanceM,
                                     sJudged <= p.maxDistanceM, QStringLiteral("m"));
        // S_norm is corrected to the form's nominal speed v'0; GB 7258's distance limit holds at
        // the preset's initial speed. Another v'0 gives a distance the limit does not speak of
        // (docs/clause7-readings.md R9).
        if (nominalIsNotPresetSpeed(r, p)) {
            dist.status = CheckStatus::NotEvaluable;
            dist.reason = note(NoteCode::DistanceLimitAtOtherSpeed, r.nominalSpeedMps,
                               p.initialSpeedMps);
            dist.detail = gb + QStringLiteral(": ") + noteText(dist.reason);
        } else if (nominalSpeedOutOfRange(r.vA0Mps, r.nominalSpeedMps)) {
            // The limit holds at v'_0, and this run was not braked near it (R14).
            dist.reason = note(NoteCode::NominalSpeedOutOfRange, r.vA0Mps, r.nominalSpeedMps);
            dist.detail = gb + QStringLiteral(": ") + noteText(dist.reason);
        }
        const VerdictResult mf = verdict(QStringLiteral("mfdd"), r.mfddMps2, p.minMfddMps2,
                                         r.mfddMps2 >= p.minMfddMps2, QStringLiteral("m/s^2"));
        const Note either = note(NoteCode::DistanceOrMfddSuffices);
        VerdictResult braking{QStringLiteral("braking"), CheckStatus::NotEvaluable, kNaN, kNaN,
                              QString(), gb + QStringLiteral(": ") + noteText(either), either};
        if (dist.status == CheckStatus::Pass || mf.status == CheckStatus::Pass)
            braking.status = CheckStatus::Pass;
        else if (dist.status == CheckStatus::Fail || mf.status == CheckStatus::Fail)
            braking.status = CheckStatus::Fail;
        const VerdictResult lane = verdict(QStringLiteral("lane"), r.laneDepartureM, 0.0,
                                           r.laneDepartureM <= 0.0, QStringLiteral("m"));
        const VerdictResult trv = verdict(QStringLiteral("coordination_time"),
                                          r.coordinationTimeS, p.maxCoordinationTimeS,
                                          r.coordinationTimeS <= p.maxCoordinationTimeS,
                                          QStringLiteral("s"));
        r.verdicts = {braking, dist, mf, lane, trv};
        const bool allPass = braking.status == CheckStatus::Pass
            && lane.status == CheckStatus::Pass && trv.status == CheckStatus::Pass;
        const bool anyFail = braking.status == CheckStatus::Fail
            || lane.status == CheckStatus::Fail || trv.status == CheckStatus::Fail;
        if (!r.valid)
            r.overall = CheckStatus::NotEvaluable;
        else
            r.overall = allPass ? CheckStatus::Pass
                                : (anyFail ? CheckStatus::Fail : CheckStatus::NotEvaluable);
    }

    // ---- Series for plots and reports --------------------------------------------------------
    std::size_t s1 = runEnd;
    while (s1 + 1 < c.t.size() && c.t[s1 + 1] <= c.t[runEnd] + kSeriesMarginS)
        ++s1;
    const std::size_t sFirst = std::min(w0, a - 1);
    r.lastEpoch = c.epoch[s1];
    r.firstEpoch = c.epoch[sFirst];
    for (std::vector<double> *v : {&r.series.timeS, &r.series.speedMps, &r.series.rawSpeedMps,
                                   &r.series.decelMps2, &r.series.eastM, &r.series.northM})
        v->reserve(s1 + 1 - sFirst);
    for (std::size_t k = sFirst; k <= s1; ++k) {
        r.series.timeS.push_back(c.t[k]);
        r.series.speedMps.push_back(c.v[k]);
        r.series.rawSpeedMps.push_back(c.rawV[k]);
        r.series.decelMps2.push_back(c.decel[k]);
        r.series.eastM.push_back(c.e[k]);
        r.series.northM.push_back(c.n[k]);
    }
    r.deviations = collectDeviations(r, cond, c, sFirst, runEnd);
    return r;
}

} // namespace

double interpolateAt(double t0, double t1, double y0, double y1, double t)
{
    return y0 + (y1 - y0) * (t - t0) / (t1 - t0);
}

double mfddFormula(double vBMps, double vEMps, double sBM, double sEM)
{
    return clause7::mfddWithPartials(vBMps, vEMps, sBM, sEM);
}

double distanceCorrection(double coordinationTimeS, double nominalSpeedMps, double vA0Mps,
                          double mfddMps2)
{
    return clause7::distanceCorrectionWithPartials(coordinationTimeS, nominalSpeedMps, vA0Mps,
                                                   mfddMps2);
}

double yawFormula(double headingA0Deg, double headingStopDeg)
{
    const double d = headingStopDeg - headingA0Deg;
    if (d > -180.0 && d < 180.0)
        return d;
    if (d >= 180.0)
        return d - 360.0;
    return 360.0 - (headingA0Deg - headingStopDeg);
}

double laneDepartureFormula(double stopOffsetM, double yawDeg, double vehicleWidthM,
                            double vehicleLengthM, double laneWidthM)
{
    return clause7::laneDepartureWithPartials(stopOffsetM, yawDeg, vehicleWidthM, vehicleLengthM,
                                              laneWidthM);
}

namespace {

/// The first cut of the receiver link that falls after the pedal event and before the stop
/// (epoch index e0, -1 when none): by the order of the bytes in the journal where both have an
/// offset, by time otherwise.
const LinkCut *cutBeforeStop(const RecordedRun &log, const EventMark &ev, int e0)
{
    for (const LinkCut &cut : log.linkCuts) {
        const bool afterPedal = ev.sourceOffset >= 0 && cut.offset >= 0
            ? ev.sourceOffset < cut.offset
            : ev.timeS <= cut.timeS;
        if (!afterPedal)
            continue;
        if (e0 < 0)
            return &cut;
        const GnssEpoch &stop = log.epochs[std::size_t(e0)];
        const bool stopAfter = stop.sourceOffset >= 0 && cut.offset >= 0
            ? stop.sourceOffset >= cut.offset
            : !(stop.timeS <= cut.timeS);
        if (stopAfter)
            return &cut;
        return nullptr; // stopped before this cut; later cuts are later still
    }
    return nullptr;
}

/// Why a log has fewer than two epochs with time, position and speed: the quantity it lacks, so
/// the operator knows what to record (a static log without velocity, NMEA with RMC but no GGA).
Error tooFewUsableEpochs(const RecordedRun &log)
{
    qint64 timed = 0, positioned = 0, withSpeed = 0, horizontalAndSpeed = 0, withHeight = 0;
    for (const GnssEpoch &e : log.epochs) {
        if (!std::isfinite(e.timeS))
            continue;
        ++timed;
        const bool horizontal = std::isfinite(e.eastM) && std::isfinite(e.northM);
        const bool speed = std::isfinite(e.speedMps);
        positioned += e.hasPosition();
        withSpeed += speed;
        horizontalAndSpeed += horizontal && speed;
        withHeight += std::isfinite(e.upM);
    }
    auto n = [](qint64 v) { return QString::number(v); };
    if (horizontalAndSpeed >= 2 && withHeight == 0)
        return Error::coded(ErrorCode::NoData,
                            log.format == QLatin1String("nmea") ? MessageCode::NmeaWithoutGga
                                                                : MessageCode::EpochsWithoutHeight,
                            {n(timed), n(horizontalAndSpeed)});
    if (positioned >= 2 && withSpeed < 2)
        return Error::coded(ErrorCode::NoData, MessageCode::EpochsWithoutSpeed,
                            {n(timed), n(positioned), n(withSpeed), log.format});
    if (positioned < 2 && horizontalAndSpeed < 2)
        return Error::coded(ErrorCode::NoData, MessageCode::EpochsWithoutPosition,
                            {n(timed), n(positioned), n(withSpeed)});
    return Error::coded(ErrorCode::NoData, MessageCode::TooFewUsableEpochs);
}

/// The channels a log has beside its epochs, for the messages that name them.
QStringList channelNames(const RecordedRun &log)
{
    QStringList names;
    for (const LoggedChannel &ch : log.channels)
        names << ch.name;
    return names;
}

/// The events that start the runs: the pedal events of the log, or the crossings of the trigger
/// (run_trigger.h) as events without a source line.
Result<std::vector<EventMark>> runStarts(const RecordedRun &log, const RunTrigger &trigger,
                                         const Channels &c)
{
    if (trigger.isPedalEvent()) {
        if (log.pedalEvents.empty())
            return Error::coded(ErrorCode::NotEvaluable, MessageCode::NoPedalEvent,
                                channelNames(log));
        return log.pedalEvents;
    }
    std::vector<double> times;
    double highest = kNaN;
    if (trigger.source == TriggerSource::Channel) {
        const LoggedChannel *found = nullptr;
        for (const LoggedChannel &ch : log.channels)
            if (ch.name == trigger.channel) {
                found = &ch;
                break;
            }
        if (!found) // "brake_pressure_front" for "Brake_Pressure_Front", when only one fits
            for (const LoggedChannel &ch : log.channels)
                if (ch.name.compare(trigger.channel, Qt::CaseInsensitive) == 0) {
                    if (found) {
                        found = nullptr;
                        break;
                    }
                    found = &ch;
                }
        if (!found)
            return Error::coded(ErrorCode::InvalidArgument, MessageCode::TriggerChannelUnknown,
                                QStringList{trigger.channel} + channelNames(log));
        times = risingCrossings(found->timeS, found->values, trigger.threshold);
        for (double v : found->values)
            if (std::isfinite(v) && !(v <= highest))
                highest = v;
    } else {
        times = risingCrossings(c.t, c.decel, trigger.threshold, c.block);
        for (double v : c.decel)
            if (std::isfinite(v) && !(v <= highest))
                highest = v;
    }
    if (times.empty())
        return Error::coded(ErrorCode::NotEvaluable, MessageCode::TriggerNoCrossing,
                            {triggerText(trigger),
                             std::isfinite(highest) ? QString::number(highest, 'g', 6)
                                                    : QString()});
    std::vector<EventMark> events;
    events.reserve(times.size());
    for (double t : times)
        events.push_back({t, 1, -1, -1});
    return events;
}

} // namespace

/// What prepare() keeps for finishRun(): its own copies, no reference into the caller's data.
struct LogEvaluation::State {
    TestConditions cond;                ///< the caller's, its preset pointing to `preset`
    std::optional<LimitPreset> preset;
    RawChannels raw;
    Channels c; ///< views of `raw`: State is never moved (held by pointer)
    double nominalDt = kNaN;
    std::vector<RunSpan> spans; ///< the channels each run was evaluated on
    /// Each run's figures on them: the uncertainty and the log's noise start from these.
    std::vector<clause7::RunFigures> figures;
    UncertaintyOptions uo;      ///< with the log's noise and the certificate's budget
    DecisionRule rule = DecisionRule::Simple;
    LogAnalysis out;
};

LogEvaluation::LogEvaluation(std::unique_ptr<State> state) : m_state(std::move(state)) {}
LogEvaluation::LogEvaluation(LogEvaluation &&) noexcept = default;
LogEvaluation &LogEvaluation::operator=(LogEvaluation &&) noexcept = default;
LogEvaluation::~LogEvaluation() = default;

std::size_t LogEvaluation::runCount() const { return m_state->out.runs.size(); }
LogAnalysis &LogEvaluation::analysis() { return m_state->out; }
const LogAnalysis &LogEvaluation::analysis() const { return m_state->out; }
const TestConditions &LogEvaluation::conditions() const { return m_state->cond; }

Result<LogEvaluation> LogEvaluation::prepare(const RecordedRun &log,
                                             const TestConditions &conditions)
{
    auto state = std::make_unique<State>();
    State &st = *state;
    st.cond = conditions;
    if (conditions.preset) {
        st.preset = *conditions.preset;
        st.cond.preset = &*st.preset;
    }
    const TestConditions &cond = st.cond;
    LogAnalysis &out = st.out;
    // Nominal epoch interval: the median positive interval of the log.
    std::vector<double> dts;
    dts.reserve(log.epochs.size());
    for (std::size_t i = 1; i < log.epochs.size(); ++i) {
        const double dt = log.epochs[i].timeS - log.epochs[i - 1].timeS;
        if (dt > 0 && std::isfinite(dt))
            dts.push_back(dt);
    }
    if (dts.empty())
        return Error::coded(ErrorCode::NoData, MessageCode::TooFewTimedEpochs);
    st.nominalDt = medianOf(std::move(dts));
    const double nominalDt = st.nominalDt;
    out.nominalRateHz = 1.0 / nominalDt;

    st.raw = selectEpochs(log, out.warnings);
    const RawChannels &raw = st.raw;
    ProcessOptions po;
    po.filter = cond.filter;
    po.nominalDtS = nominalDt;
    po.antennaForwardM = cond.antennaForwardM;
    po.antennaLeftM = cond.antennaLeftM;
    Channels &c = st.c;
    processChannels(raw, 0, raw.size(), po, c);
    if (c.t.size() < 2)
        return tooFewUsableEpochs(log);
    Result<std::vector<EventMark>> starts = runStarts(log, cond.trigger, c);
    if (!starts)
        return starts.error();
    const bool byTrigger = !cond.trigger.isPedalEvent();
    // The instruments and the preparation, once per log (ISO/IEC 17025 6.4; GB/T 44415-2024
    // 5.4, clause 6): the same checks for every run.
    out.instruments = runInstruments(cond.station, log.receiver, firstEpochUtc(log).date());
    qint64 crossingsInRuns = 0;     // a trigger's crossings inside a run: one warning for all
    double firstCrossingInRun = kNaN;

    std::vector<EventMark> events = std::move(*starts);
    std::stable_sort(events.begin(), events.end(),
                     [](const EventMark &x, const EventMark &y) { return x.timeS < y.timeS; });
    std::size_t start = 0;
    double busyUntil = -std::numeric_limits<double>::infinity();
    double lastPedal = kNaN;
    std::vector<RunSpan> &spans = st.spans;
    int runNumber = 0;          // runs cut by the link keep their number, as live
    for (const EventMark &ev : events) {
        if (!std::isfinite(ev.timeS)) {
            out.warnings.push_back(
                Warning::coded(ev.sourceLine, ev.sourceOffset, MessageCode::WarnPedalNoTime));
            continue;
        }
        if (ev.timeS <= busyUntil && byTrigger) {
            // A brake-pressure channel pulses (ABS, a second press) while the vehicle is still
            // braking: the crossing belongs to the run in progress (docs R15).
            if (crossingsInRuns++ == 0)
                firstCrossingInRun = ev.timeS;
            continue;
        }
        if (ev.timeS <= busyUntil) {
            // A run starts after the previous run's stop: switch bounce or a second press while
            // the vehicle is still braking belongs to the run in progress.
            out.warnings.push_back(Warning::coded(
                ev.sourceLine, ev.sourceOffset, MessageCode::WarnPedalInsideRun,
                {QString::number(ev.timeS, 'f', 3), QString::number(lastPedal, 'f', 3)}));
            continue;
        }
        const std::size_t n = c.t.size();
        std::size_t runEnd = n;
        RunFigures f = evaluateFigures(c, {start, n}, ev.timeS, cond);
        BrakeRunResult r = evaluateRun(c, {start, n}, f, ev.timeS, runNumber, cond, nominalDt,
                                       out.instruments, log.receiver);
        const auto nextEvent = std::upper_bound(events.begin(), events.end(), ev.timeS,
                                                [](double t, const EventMark &m) { return t < m.timeS; });
        // A trigger's next crossing before this run's stop, after the vehicle sped up again
        // (more than kReaccelMps over its lowest speed since t_a0): the driver braked and drove on
        // (a race car's braking before a bend), so this run does not stop (docs R15).
        bool droveOn = false;
        auto cutAt = nextEvent;
        if (byTrigger && r.epochA >= 0) {
            constexpr double kReaccelMps = 1.0;
            const double stopT = r.epochE0 < 0 ? std::numeric_limits<double>::infinity()
                                               : log.epochs[std::size_t(r.epochE0)].timeS;
            double lowest = std::numeric_limits<double>::infinity();
            std::size_t k = start;
            for (; cutAt != events.end() && cutAt->timeS < stopT && !droveOn; ++cutAt) {
                for (; k < n && c.t[k] <= cutAt->timeS && !droveOn; ++k) {
                    if (c.t[k] < ev.timeS)
                        continue;
                    lowest = std::min(lowest, c.v[k]);
                    droveOn = c.v[k] > lowest + kReaccelMps;
                }
                if (droveOn)
                    break;
            }
        }
        if ((r.epochE0 < 0 || droveOn) && r.epochA >= 0) {
            // No stop before the end of the log: the run cannot extend past the next pedal event,
            // or it would borrow the next run's braking for its MFDD.
            const auto next = droveOn ? cutAt : nextEvent;
            if (next != events.end()) {
                const std::size_t end = std::size_t(
                    std::lower_bound(c.t.begin(), c.t.end(), next->timeS) - c.t.begin());
                if (end > start + 1) {
                    f = evaluateFigures(c, {start, end}, ev.timeS, cond);
                    r = evaluateRun(c, {start, end}, f, ev.timeS, runNumber, cond, nominalDt,
                                    out.instruments, log.receiver);
                    runEnd = end;
                }
            }
        }
        lastPedal = ev.timeS;
        if (const LinkCut *cut = cutBeforeStop(log, ev, r.epochE0)) {
            // The receiver link was cut between the pedal and the stop: the run's last epoch is
            // where the cable went, not where the vehicle stopped (7.2.2 needs e0), and its data
            // before the cut have no gap (6.3.5 would pass). Not evaluated, as live.
            InterruptedRun ir;
            ir.index = runNumber++;
            ir.pedalTimeS = ev.timeS;
            ir.timeS = cut->timeS;
            ir.journalOffset = cut->offset;
            ir.detail = QStringLiteral("run %1 (pedal at %2 s): recording interrupted at %3 s "
                                       "(receiver disconnected); not evaluated")
                            .arg(ir.index + 1)
                            .arg(ir.pedalTimeS, 0, 'f', 3)
                            .arg(ir.timeS, 0, 'f', 3);
            out.interrupted.push_back(std::move(ir));
            // The next run starts after the cut, as after a stop.
            if (std::isfinite(cut->timeS)) {
                const auto it = std::upper_bound(c.t.begin(), c.t.end(), cut->timeS);
                start = std::min(std::size_t(it - c.t.begin()), n - 1);
                busyUntil = cut->timeS;
            }
            continue;
        }
        ++runNumber;
        spans.push_back({start, runEnd});
        st.figures.push_back(std::move(f));
        if (r.epochE0 >= 0) {
            // The next run starts after this run's stop (channel index of e0).
            const auto it = std::lower_bound(c.epoch.begin(), c.epoch.end(), r.epochE0);
            start = std::size_t(it - c.epoch.begin());
            busyUntil = c.t[start];
        }
        out.runs.push_back(std::move(r));
    }

    if (crossingsInRuns > 0)
        out.warnings.push_back(
            {-1, -1,
             QStringLiteral("%1 crossing(s) of the trigger %2 inside a run in progress ignored "
                            "(the first at %3 s): a run starts after the previous run's stop")
                 .arg(crossingsInRuns)
                 .arg(triggerText(cond.trigger))
                 .arg(firstCrossingInRun, 0, 'f', 3)});

    // Measurement uncertainty of every figure and the decision rule of every verdict
    // (core/analysis/uncertainty.h), run by run in finishRun().
    UncertaintyOptions &uo = st.uo;
    uo = cond.uncertainty;
    // The certificate's maximum errors replace the defaults of Table 1 unless a budget was given
    // (docs/uncertainty.md): the budget of this log only.
    if (!uo.budgetGiven)
        out.budgetFromCertificate = budgetFromCertificate(out.instruments, uo.budget);
    if (uo.method != UncertaintyMethod::None && uo.budget.noiseFromData && !uo.logNoise) {
        std::vector<std::pair<std::size_t, std::size_t>> sp;
        std::vector<const clause7::RunFigures *> figures;
        for (std::size_t i = 0; i < out.runs.size(); ++i)
            if (out.runs[i].epochA >= 0) {
                sp.push_back({spans[i].start, spans[i].end});
                figures.push_back(&st.figures[i]);
            }
        uo.logNoise = estimateLogNoise(raw, c, sp, figures);
    }
    st.rule = uo.method == UncertaintyMethod::None ? DecisionRule::Simple : uo.rule;
    return LogEvaluation(std::move(state));
}

bool LogEvaluation::finishRun(std::size_t i, const std::function<bool(double)> &progress)
{
    State &st = *m_state;
    BrakeRunResult &r = st.out.runs[i];
    if (st.uo.method != UncertaintyMethod::None && r.epochA >= 0) {
        // The log's options, copied only to carry a progress callback (the threads share them).
        std::optional<UncertaintyOptions> withProgress;
        if (progress) {
            withProgress = st.uo;
            withProgress->progress = progress;
        }
        r.uncertainty = evaluateRunUncertainty(st.raw, st.c, st.spans[i].start, st.spans[i].end,
                                               st.figures[i], r, st.cond, st.nominalDt,
                                               withProgress ? *withProgress : st.uo);
        if (r.uncertainty.cancelled)
            return false;
    }
    applyDecisionRule(r, st.rule);
    return true;
}

namespace {

/// Every run of `ev` finished by the GUM on worker threads, handed out one by one, while
/// `consume` reads the analysis on this one, run i after ready(i).
void finishGumWhileConsuming(LogEvaluation &ev, const AnalysisConsumer &consume)
{
    std::vector<std::atomic<bool>> done(ev.runCount());
    std::thread workers([&] {
        parallelItems(done.size(), [&](std::size_t i) {
            ev.finishRun(i);
            done[i].store(true, std::memory_order_release);
            done[i].notify_all();
        });
    });
    struct Join {
        std::thread &t;
        ~Join() { t.join(); }
    } join{workers};
    consume(ev.analysis(), [&done](std::size_t i) {
        while (!done[i].load(std::memory_order_acquire))
            done[i].wait(false, std::memory_order_acquire);
    });
}

} // namespace

Result<LogAnalysis> analyzeLog(const RecordedRun &log, const TestConditions &cond)
{
    return analyzeLog(log, cond, {});
}

Result<LogAnalysis> analyzeLog(const RecordedRun &log, const TestConditions &cond,
                               const AnalysisConsumer &consume)
{
    Result<LogEvaluation> prepared = LogEvaluation::prepare(log, cond);
    if (!prepared)
        return prepared.error();
    LogEvaluation &ev = *prepared;
    const std::size_t count = ev.runCount();
    // GUM runs are independent and cheap: all cores over the runs, handed out one by one, a
    // consumer reading the finished ones meanwhile (with one thread: one after the other, then
    // the consumer); Monte Carlo uses all cores within each run, with the progress over all of
    // them.
    if (cond.uncertainty.method == UncertaintyMethod::Gum && consume && workerThreads() > 1) {
        finishGumWhileConsuming(ev, consume);
        return std::move(ev.analysis());
    }
    if (cond.uncertainty.method == UncertaintyMethod::None) {
        for (std::size_t i = 0; i < count; ++i)
            ev.finishRun(i); // the decision rule only
    } else if (cond.uncertainty.method == UncertaintyMethod::Gum) {
        parallelItems(count, [&](std::size_t i) { ev.finishRun(i); });
    } else {
        const std::function<bool(double)> &progress = cond.uncertainty.progress;
        for (std::size_t i = 0; i < count; ++i) {
            std::function<bool(double)> runProgress;
            if (progress)
                runProgress = [&, i](double f) {
                    return progress((double(i) + f) / double(count));
                };
            if (!ev.finishRun(i, runProgress))
                return Error{ErrorCode::Cancelled, -1, -1,
                             QStringLiteral("the uncertainty evaluation was cancelled")};
        }
    }
    if (consume)
        consume(ev.analysis(), [](std::size_t) {});
    return std::move(ev.analysis());
}

} // namespace brakelab::core
