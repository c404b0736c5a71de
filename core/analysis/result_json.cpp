// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/result_json.h"

#include "core/analysis/clause7.h"
#include "core/analysis/json_text.h"

#include <QJsonArray>

#include <algorithm>
#include <array>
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

QJsonObject logAnalysisToJson(const LogAnalysis &analysis, const RecordedRun &log)
{
    QJsonObject o = analysisToJson(analysis);
    o[QLatin1String("source")] = log.sourcePath;
    o[QLatin1String("format")] = log.format;
    o[QLatin1String("receiver")] = receiverToJson(log.receiver);
    o[QLatin1String("rejected_messages")] = double(log.rejectedMessages);
    return o;
}

// ---- The same documents written straight to text -------------------------------------------
// Each object's keys in ascending order, as QJsonObject keeps them (JsonTextWriter does not
// sort); every key and value as the QJsonObject functions above give it. A key added there must
// be added here: tests/core/tst_json_text.cpp compares the two forms.

namespace {

/// num(): null when not finite.
void writeNum(JsonTextWriter &w, const char *key, double v, double scale = 1.0)
{
    w.key(key);
    if (std::isfinite(v))
        w.number(v * scale);
    else
        w.null();
}

void writeText(JsonTextWriter &w, const char *key, const QString &v)
{
    w.key(key);
    w.string(v);
}

void writeStringList(JsonTextWriter &w, const QStringList &list)
{
    w.beginArray();
    for (const QString &s : list)
        w.string(s);
    w.endArray();
}

void writeChecks(JsonTextWriter &w, const std::vector<CheckResult> &list)
{
    w.beginArray();
    for (const CheckResult &c : list) {
        w.beginObject();
        writeText(w, "clause", c.clause);
        if (!c.detail.isEmpty())
            writeText(w, "detail", c.detail);
        writeText(w, "id", c.id);
        writeNum(w, "limit", c.limit);
        writeNum(w, "measured", c.measured);
        writeText(w, "status", checkStatusKey(c.status));
        writeText(w, "unit", c.unit);
        w.endObject();
    }
    w.endArray();
}

void writeInstruments(JsonTextWriter &w, const RunInstruments &ri)
{
    w.beginArray();
    for (const Instrument &i : ri.all()) {
        w.beginObject();
        writeText(w, "certificate", i.certificate);
        writeText(w, "model", i.model);
        writeText(w, "role", instrumentRoleKey(i.role));
        writeText(w, "serial", i.serial);
        writeText(w, "status", calibrationStatusKey(calibrationStatus(i, ri.testDate)));
        w.key("valid_until");
        if (i.validUntil.isValid())
            w.string(i.validUntil.toString(Qt::ISODate));
        else
            w.null();
        w.endObject();
    }
    w.endArray();
}

/// The figures of uncertaintyToJson in the order of their keys.
const std::array<int, kUncertainFigureCount> &figuresByKey()
{
    static const std::array<int, kUncertainFigureCount> order = [] {
        std::array<int, kUncertainFigureCount> o{};
        for (int i = 0; i < kUncertainFigureCount; ++i)
            o[std::size_t(i)] = i;
        std::sort(o.begin(), o.end(), [](int a, int b) {
            return QLatin1String(uncertainFigureKey(UncertainFigure(a)))
                < QLatin1String(uncertainFigureKey(UncertainFigure(b)));
        });
        return o;
    }();
    return order;
}

void writeUncertainty(JsonTextWriter &w, const RunUncertainty &u)
{
    w.beginObject();
    if (u.method == UncertaintyMethod::MonteCarlo && !u.converged)
        w.key("converged").boolean(false);
    w.key("figures");
    w.beginObject();
    for (const int i : figuresByKey()) {
        const UncertainFigure f = UncertainFigure(i);
        const FigureUncertainty &fu = u.figures[std::size_t(i)];
        const double scale = uncertainFigureScale(f);
        w.key(uncertainFigureKey(f));
        w.beginObject();
        writeNum(w, "U", fu.U, scale);
        w.key("budget");
        w.beginArray();
        for (const BudgetContribution &b : fu.budget) {
            w.beginObject();
            writeText(w, "input", b.input);
            writeNum(w, "u", b.u, scale);
            w.endObject();
        }
        w.endArray();
        w.key("interval");
        w.beginArray();
        for (const double v : {fu.low, fu.high}) {
            if (std::isfinite(v))
                w.number(v * scale);
            else
                w.null();
        }
        w.endArray();
        w.key("monte_carlo").boolean(fu.monteCarlo);
        writeNum(w, "u", fu.u, scale);
        w.endObject();
    }
    w.endObject();
    w.key("k").number(u.k);
    writeText(w, "method", uncertaintyMethodKey(u.method));
    const NoiseModel &n = u.noise;
    w.key("noise");
    w.beginObject();
    w.key("from_data").boolean(n.fromData);
    w.key("heading_deg").number(n.headingDeg);
    w.key("heading_drift_deg2_per_s").number(n.headingDriftDeg2PerS);
    w.key("position_drift_m2_per_s").number(n.positionDriftM2PerS);
    w.key("position_m").number(n.positionM);
    w.key("speed_kmh").number(n.speedMps * 3.6);
    w.key("standstill_used").boolean(n.standstillUsed);
    w.key("up_drift_m2_per_s").number(n.upDriftM2PerS);
    w.key("up_m").number(n.upM);
    w.endObject();
    w.key("trials");
    if (u.method == UncertaintyMethod::MonteCarlo)
        w.number(double(u.trials));
    else
        w.null();
    w.endObject();
}

void writeRun(JsonTextWriter &w, const BrakeRunResult &r, const RunInstruments *instruments)
{
    w.beginObject();
    writeNum(w, "braking_distance_m", r.brakingDistanceM);
    w.key("checks");
    writeChecks(w, r.checks);
    writeNum(w, "coordination_time_s", r.coordinationTimeS);
    writeNum(w, "corrected_distance_m", r.correctedDistanceM);
    w.key("detail");
    w.beginObject();
    w.key("antenna_forward_m").number(r.antennaForwardM);
    w.key("antenna_left_m").number(r.antennaLeftM);
    w.key("coordination_reference")
        .ascii(r.coordinationReference == CoordinationReference::Prescribed ? "prescribed"
               : r.coordinationReference == CoordinationReference::Measured ? "measured"
                                                                            : "none");
    writeNum(w, "coordination_threshold_ms2", r.coordinationThresholdMps2);
    w.key("epochs");
    w.beginObject();
    w.key("a").integer(r.epochA);
    w.key("b").integer(r.epochB);
    w.key("e").integer(r.epochE);
    w.key("e0").integer(r.epochE0);
    w.endObject();
    writeNum(w, "heading_a0_deg", r.headingA0Deg);
    writeText(w, "heading_source", headingSourceKey(r.headingSource));
    writeNum(w, "heading_stop_deg", r.headingStopDeg);
    writeNum(w, "lane_width_m", r.laneWidthM);
    writeNum(w, "nominal_speed_kmh", r.nominalSpeedMps, kToKmh);
    w.key("nominal_speed_out_of_range")
        .boolean(clause7::nominalSpeedOutOfRange(r.vA0Mps, r.nominalSpeedMps));
    writeNum(w, "pedal_east_m", r.eastA0M);
    writeNum(w, "pedal_north_m", r.northA0M);
    writeNum(w, "pedal_up_m", r.upA0M);
    writeNum(w, "road_slope", r.roadSlope);
    writeNum(w, "road_slope_signed", r.roadSlopeSigned);
    writeNum(w, "road_slope_track_m", r.roadSlopeTrackM);
    writeNum(w, "s_b_m", r.sBM);
    writeNum(w, "s_e_m", r.sEM);
    writeNum(w, "stop_offset_signed_m", r.stopOffsetSignedM);
    writeNum(w, "v_b_kmh", r.vBMps, kToKmh);
    writeNum(w, "v_e_kmh", r.vEMps, kToKmh);
    writeNum(w, "vehicle_length_m", r.vehicleLengthM);
    writeNum(w, "vehicle_width_m", r.vehicleWidthM);
    w.endObject();
    w.key("deviations");
    w.beginArray();
    for (const Deviation &d : r.deviations) {
        w.beginObject();
        if (!d.checkId.isEmpty())
            writeText(w, "check", d.checkId);
        writeText(w, "code", d.code);
        writeText(w, "detail", d.detail);
        w.endObject();
    }
    w.endArray();
    writeNum(w, "distance_correction_m", r.distanceCorrectionM);
    if (!r.environment.empty()) {
        w.key("environment");
        writeChecks(w, r.environment);
    }
    writeText(w, "filter", filterModeKey(r.filter));
    w.key("index").integer(r.index);
    if (instruments) {
        w.key("instruments");
        writeInstruments(w, *instruments);
    }
    w.key("lane_departed");
    if (std::isfinite(r.laneDepartureM))
        w.boolean(r.laneDepartureM > 0);
    else
        w.null();
    writeNum(w, "lane_departure_m", r.laneDepartureM);
    writeNum(w, "lateral_deviation_m", r.lateralDeviationM);
    writeNum(w, "mfdd_ms2", r.mfddMps2);
    w.key("notes");
    writeStringList(w, r.notes);
    writeText(w, "overall", checkStatusKey(r.overall));
    writeNum(w, "pedal_time_s", r.pedalTimeS);
    writeNum(w, "stop_offset_m", r.stopOffsetM);
    w.key("trigger");
    w.beginObject();
    if (r.trigger.source == TriggerSource::Channel)
        writeText(w, "channel", r.trigger.channel);
    writeText(w, "source", triggerSourceKey(r.trigger.source));
    if (!r.trigger.isPedalEvent())
        writeNum(w, "threshold", r.trigger.threshold);
    w.endObject();
    if (r.uncertainty.method != UncertaintyMethod::None) {
        w.key("uncertainty");
        writeUncertainty(w, r.uncertainty);
    }
    writeNum(w, "v_a0_kmh", r.vA0Mps, kToKmh);
    w.key("valid").boolean(r.valid);
    w.key("verdicts");
    w.beginArray();
    for (const VerdictResult &v : r.verdicts) {
        w.beginObject();
        writeNum(w, "conformance_probability", v.conformanceProbability);
        writeText(w, "decision_rule", decisionRuleKey(v.rule));
        writeText(w, "id", v.id);
        writeNum(w, "limit", v.limit);
        writeNum(w, "measured", v.measured);
        writeText(w, "status", checkStatusKey(v.status));
        writeText(w, "unit", v.unit);
        w.endObject();
    }
    w.endArray();
    writeNum(w, "yaw_deg", r.yawDeg);
    w.endObject();
}

void writeReceiver(JsonTextWriter &w, const ReceiverIdentity &receiver)
{
    w.beginObject();
    if (!receiver.constellations.isEmpty()) {
        w.key("constellations");
        writeStringList(w, receiver.constellations);
    }
    if (!receiver.firmware.isEmpty())
        writeText(w, "firmware", receiver.firmware);
    if (!receiver.frequencies.isEmpty()) {
        w.key("frequencies");
        writeStringList(w, receiver.frequencies);
    }
    if (!receiver.model.isEmpty())
        writeText(w, "model", receiver.model);
    if (!receiver.serial.isEmpty())
        writeText(w, "serial", receiver.serial);
    if (!receiver.vendor.isEmpty())
        writeText(w, "vendor", receiver.vendor);
    w.endObject();
}

} // namespace

void writeLogAnalysisJson(JsonTextWriter &w, const LogAnalysis &a, const RecordedRun &log)
{
    w.beginObject();
    w.key("budget_from_certificate").boolean(a.budgetFromCertificate);
    writeText(w, "format", log.format);
    w.key("interrupted");
    w.beginArray();
    for (const InterruptedRun &r : a.interrupted) {
        w.beginObject();
        writeText(w, "detail", r.detail);
        w.key("index").integer(r.index);
        writeNum(w, "interrupted_at_s", r.timeS);
        w.key("journal_offset").number(double(r.journalOffset));
        writeNum(w, "pedal_time_s", r.pedalTimeS);
        w.key("reason").ascii("receiver_disconnected");
        w.endObject();
    }
    w.endArray();
    writeNum(w, "nominal_rate_hz", a.nominalRateHz);
    w.key("receiver");
    writeReceiver(w, log.receiver);
    w.key("rejected_messages").number(double(log.rejectedMessages));
    w.key("runs");
    w.beginArray();
    // The instruments the run was measured with (ISO/IEC 17025 7.5): only with a register.
    const RunInstruments *instruments = a.instruments.registerGiven ? &a.instruments : nullptr;
    for (const BrakeRunResult &r : a.runs)
        writeRun(w, r, instruments);
    w.endArray();
    writeText(w, "source", log.sourcePath);
    w.key("warnings");
    w.beginArray();
    for (const Warning &x : a.warnings) {
        w.beginObject();
        writeText(w, "detail", x.detail);
        w.key("line").integer(x.line);
        w.endObject();
    }
    w.endArray();
    w.endObject();
}

} // namespace brakelab::core
