// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/result_json.h"

#include "core/analysis/clause7.h"

#include <QJsonArray>

#include <cmath>

namespace brakelab::core {

namespace {
QJsonValue num(double v, double scale = 1.0)
{
    return std::isfinite(v) ? QJsonValue(v * scale) : QJsonValue(QJsonValue::Null);
}
constexpr double kToKmh = 3.6;
} // namespace

QString checkStatusKey(CheckStatus s)
{
    switch (s) {
    case CheckStatus::Pass:
        return QStringLiteral("pass");
    case CheckStatus::Fail:
        return QStringLiteral("fail");
    case CheckStatus::ConditionalPass:
        return QStringLiteral("conditional_pass");
    case CheckStatus::ConditionalFail:
        return QStringLiteral("conditional_fail");
    case CheckStatus::Deviation:
        return QStringLiteral("deviation");
    case CheckStatus::NotRecorded:
        return QStringLiteral("not_recorded");
    case CheckStatus::NotEvaluable:
        break;
    }
    return QStringLiteral("not_evaluable");
}

QString filterModeKey(FilterMode m)
{
    return m == FilterMode::Iso15037 ? QStringLiteral("iso15037") : QStringLiteral("none");
}

QString headingSourceKey(HeadingSource s)
{
    switch (s) {
    case HeadingSource::DualAntenna:
        return QStringLiteral("dual_antenna");
    case HeadingSource::CourseOverGround:
        return QStringLiteral("course_over_ground");
    case HeadingSource::None:
        break;
    }
    return QStringLiteral("none");
}

QJsonObject runToJson(const BrakeRunResult &r)
{
    QJsonObject o;
    o[QLatin1String("index")] = r.index;
    o[QLatin1String("pedal_time_s")] = num(r.pedalTimeS);
    {
        // What gave t_a0 (run_trigger.h): the pedal event, or a trigger (a deviation).
        QJsonObject t;
        t[QLatin1String("source")] = triggerSourceKey(r.trigger.source);
        if (r.trigger.source == TriggerSource::Channel)
            t[QLatin1String("channel")] = r.trigger.channel;
        if (!r.trigger.isPedalEvent())
            t[QLatin1String("threshold")] = num(r.trigger.threshold);
        o[QLatin1String("trigger")] = t;
    }
    o[QLatin1String("v_a0_kmh")] = num(r.vA0Mps, kToKmh);
    o[QLatin1String("braking_distance_m")] = num(r.brakingDistanceM);
    o[QLatin1String("mfdd_ms2")] = num(r.mfddMps2);
    o[QLatin1String("coordination_time_s")] = num(r.coordinationTimeS);
    o[QLatin1String("corrected_distance_m")] = num(r.correctedDistanceM);
    o[QLatin1String("distance_correction_m")] = num(r.distanceCorrectionM);
    o[QLatin1String("yaw_deg")] = num(r.yawDeg);
    o[QLatin1String("stop_offset_m")] = num(r.stopOffsetM);
    o[QLatin1String("lateral_deviation_m")] = num(r.lateralDeviationM);
    o[QLatin1String("lane_departure_m")] = num(r.laneDepartureM);
    o[QLatin1String("lane_departed")] = std::isfinite(r.laneDepartureM)
        ? QJsonValue(r.laneDepartureM > 0) : QJsonValue(QJsonValue::Null);

    QJsonObject detail;
    detail[QLatin1String("v_b_kmh")] = num(r.vBMps, kToKmh);
    detail[QLatin1String("v_e_kmh")] = num(r.vEMps, kToKmh);
    detail[QLatin1String("s_b_m")] = num(r.sBM);
    detail[QLatin1String("s_e_m")] = num(r.sEM);
    detail[QLatin1String("nominal_speed_kmh")] = num(r.nominalSpeedMps, kToKmh);
    // v_a0 more than 5 % from v'_0: corrected_distance_m is null for that reason (R14).
    detail[QLatin1String("nominal_speed_out_of_range")] =
        clause7::nominalSpeedOutOfRange(r.vA0Mps, r.nominalSpeedMps);
    detail[QLatin1String("coordination_threshold_ms2")] = num(r.coordinationThresholdMps2);
    detail[QLatin1String("coordination_reference")] =
        r.coordinationReference == CoordinationReference::Prescribed ? QStringLiteral("prescribed")
        : r.coordinationReference == CoordinationReference::Measured ? QStringLiteral("measured")
                                                                     : QStringLiteral("none");
    detail[QLatin1String("heading_a0_deg")] = num(r.headingA0Deg);
    detail[QLatin1String("heading_stop_deg")] = num(r.headingStopDeg);
    detail[QLatin1String("heading_source")] = headingSourceKey(r.headingSource);
    detail[QLatin1String("stop_offset_signed_m")] = num(r.stopOffsetSignedM);
    detail[QLatin1String("pedal_east_m")] = num(r.eastA0M);
    detail[QLatin1String("pedal_north_m")] = num(r.northA0M);
    detail[QLatin1String("pedal_up_m")] = num(r.upA0M);
    detail[QLatin1String("lane_width_m")] = num(r.laneWidthM);
    detail[QLatin1String("vehicle_length_m")] = num(r.vehicleLengthM);
    detail[QLatin1String("vehicle_width_m")] = num(r.vehicleWidthM);
    detail[QLatin1String("road_slope")] = num(r.roadSlope);
    detail[QLatin1String("road_slope_signed")] = num(r.roadSlopeSigned);
    detail[QLatin1String("road_slope_track_m")] = num(r.roadSlopeTrackM);
    detail[QLatin1String("antenna_forward_m")] = r.antennaForwardM;
    detail[QLatin1String("antenna_left_m")] = r.antennaLeftM;
    QJsonObject epochs;
    epochs[QLatin1String("a")] = r.epochA;
    epochs[QLatin1String("b")] = r.epochB;
    epochs[QLatin1String("e")] = r.epochE;
    epochs[QLatin1String("e0")] = r.epochE0;
    detail[QLatin1String("epochs")] = epochs;
    o[QLatin1String("detail")] = detail;
    o[QLatin1String("filter")] = filterModeKey(r.filter);

    auto checkArray = [](const std::vector<CheckResult> &list) {
        QJsonArray out;
        for (const CheckResult &c : list) {
            QJsonObject j;
            j[QLatin1String("id")] = c.id;
            j[QLatin1String("clause")] = c.clause;
            j[QLatin1String("status")] = checkStatusKey(c.status);
            j[QLatin1String("measured")] = num(c.measured);
            j[QLatin1String("limit")] = num(c.limit);
            j[QLatin1String("unit")] = c.unit;
            if (!c.detail.isEmpty())
                j[QLatin1String("detail")] = c.detail;
            out.append(j);
        }
        return out;
    };
    o[QLatin1String("checks")] = checkArray(r.checks);
    // The test conditions of the form (GB/T 44415-2024 5.1, 5.2.2): one that fails makes the run
    // invalid (docs/clause7-readings.md R13). Only when the evaluation had them.
    if (!r.environment.empty())
        o[QLatin1String("environment")] = checkArray(r.environment);
    QJsonArray verdicts;
    for (const VerdictResult &v : r.verdicts) {
        QJsonObject j;
        j[QLatin1String("id")] = v.id;
        j[QLatin1String("status")] = checkStatusKey(v.status);
        j[QLatin1String("measured")] = num(v.measured);
        j[QLatin1String("limit")] = num(v.limit);
        j[QLatin1String("unit")] = v.unit;
        j[QLatin1String("decision_rule")] = decisionRuleKey(v.rule);
        j[QLatin1String("conformance_probability")] = num(v.conformanceProbability);
        verdicts.append(j);
    }
    o[QLatin1String("verdicts")] = verdicts;
    o[QLatin1String("valid")] = r.valid;
    o[QLatin1String("overall")] = checkStatusKey(r.overall);
    o[QLatin1String("notes")] = QJsonArray::fromStringList(r.notes);
    QJsonArray deviations;
    for (const Deviation &d : r.deviations) {
        QJsonObject j;
        j[QLatin1String("code")] = d.code;
        if (!d.checkId.isEmpty())
            j[QLatin1String("check")] = d.checkId;
        j[QLatin1String("detail")] = d.detail;
        deviations.append(j);
    }
    o[QLatin1String("deviations")] = deviations;
    if (r.uncertainty.method != UncertaintyMethod::None)
        o[QLatin1String("uncertainty")] = uncertaintyToJson(r.uncertainty);
    return o;
}

QJsonObject uncertaintyToJson(const RunUncertainty &u)
{
    QJsonObject o;
    o[QLatin1String("method")] = uncertaintyMethodKey(u.method);
    o[QLatin1String("k")] = u.k;
    o[QLatin1String("trials")] = u.method == UncertaintyMethod::MonteCarlo
        ? QJsonValue(double(u.trials)) : QJsonValue(QJsonValue::Null);
    if (u.method == UncertaintyMethod::MonteCarlo && !u.converged)
        o[QLatin1String("converged")] = false;
    QJsonObject figures;
    for (int i = 0; i < kUncertainFigureCount; ++i) {
        const UncertainFigure f = UncertainFigure(i);
        const FigureUncertainty &fu = u.figures[std::size_t(i)];
        const double scale = uncertainFigureScale(f);
        QJsonObject j;
        j[QLatin1String("u")] = num(fu.u, scale);
        j[QLatin1String("U")] = num(fu.U, scale);
        j[QLatin1String("interval")] = QJsonArray{num(fu.low, scale), num(fu.high, scale)};
        j[QLatin1String("monte_carlo")] = fu.monteCarlo; // the interval is a sampled one (U7, U8)
        QJsonArray budget;
        for (const BudgetContribution &b : fu.budget) {
            QJsonObject e;
            e[QLatin1String("input")] = b.input;
            e[QLatin1String("u")] = num(b.u, scale);
            budget.append(e);
        }
        j[QLatin1String("budget")] = budget;
        figures[QLatin1String(uncertainFigureKey(f))] = j;
    }
    o[QLatin1String("figures")] = figures;
    const NoiseModel &n = u.noise;
    QJsonObject noise;
    noise[QLatin1String("from_data")] = n.fromData;
    noise[QLatin1String("position_m")] = n.positionM;
    noise[QLatin1String("up_m")] = n.upM;
    noise[QLatin1String("speed_kmh")] = n.speedMps * 3.6;
    noise[QLatin1String("heading_deg")] = n.headingDeg;
    noise[QLatin1String("position_drift_m2_per_s")] = n.positionDriftM2PerS;
    noise[QLatin1String("up_drift_m2_per_s")] = n.upDriftM2PerS;
    noise[QLatin1String("heading_drift_deg2_per_s")] = n.headingDriftDeg2PerS;
    noise[QLatin1String("standstill_used")] = n.standstillUsed;
    o[QLatin1String("noise")] = noise;
    return o;
}

QJsonArray instrumentsToJson(const RunInstruments &ri)
{
    QJsonArray out;
    for (const Instrument &i : ri.all()) {
        QJsonObject j;
        j[QLatin1String("role")] = instrumentRoleKey(i.role);
        j[QLatin1String("model")] = i.model;
        j[QLatin1String("serial")] = i.serial;
        j[QLatin1String("certificate")] = i.certificate;
        j[QLatin1String("valid_until")] = i.validUntil.isValid()
            ? QJsonValue(i.validUntil.toString(Qt::ISODate)) : QJsonValue(QJsonValue::Null);
        j[QLatin1String("status")] = calibrationStatusKey(calibrationStatus(i, ri.testDate));
        out.append(j);
    }
    return out;
}

QJsonObject analysisToJson(const LogAnalysis &a)
{
    QJsonArray runs;
    for (const BrakeRunResult &r : a.runs) {
        QJsonObject j = runToJson(r);
        // The instruments the run was measured with (ISO/IEC 17025 7.5): only with a register.
        if (a.instruments.registerGiven)
            j[QLatin1String("instruments")] = instrumentsToJson(a.instruments);
        runs.append(j);
    }
    QJsonArray warnings;
    for (const Warning &w : a.warnings) {
        QJsonObject j;
        j[QLatin1String("line")] = w.line;
        j[QLatin1String("detail")] = w.detail;
        warnings.append(j);
    }
    QJsonArray interrupted;
    for (const InterruptedRun &r : a.interrupted) {
        QJsonObject j;
        j[QLatin1String("index")] = r.index;
        j[QLatin1String("pedal_time_s")] = num(r.pedalTimeS);
        j[QLatin1String("interrupted_at_s")] = num(r.timeS);
        j[QLatin1String("journal_offset")] = double(r.journalOffset);
        j[QLatin1String("reason")] = QStringLiteral("receiver_disconnected");
        j[QLatin1String("detail")] = r.detail;
        interrupted.append(j);
    }
    QJsonObject o;
    o[QLatin1String("runs")] = runs;
    o[QLatin1String("interrupted")] = interrupted;
    o[QLatin1String("warnings")] = warnings;
    o[QLatin1String("nominal_rate_hz")] = num(a.nominalRateHz);
    // The uncertainty budgets' maximum errors came from the certificates (docs/uncertainty.md).
    o[QLatin1String("budget_from_certificate")] = a.budgetFromCertificate;
    return o;
}

QJsonObject receiverToJson(const ReceiverIdentity &receiver)
{
    QJsonObject o;
    auto text = [&o](const char *key, const QString &v) {
        if (!v.isEmpty())
            o[QLatin1String(key)] = v;
    };
    text("vendor", receiver.vendor);
    text("model", receiver.model);
    text("serial", receiver.serial);
    text("firmware", receiver.firmware);
    if (!receiver.constellations.isEmpty())
        o[QLatin1String("constellations")] = QJsonArray::fromStringList(receiver.constellations);
    if (!receiver.frequencies.isEmpty())
        o[QLatin1String("frequencies")] = QJsonArray::fromStringList(receiver.frequencies);
    return o;
}

} // namespace brakelab::core
