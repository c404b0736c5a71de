// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/result_json.h"

#include "core/analysis/clause7.h"
#include "core/analysis/json_text.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <array>
#include <cmath>

namespace brakelab::core {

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

// ---- The documents ---------------------------------------------------------------------------
// Written once, straight to text (JsonTextWriter): each object's keys in ascending order of their
// UTF-16 code units, as QJsonObject keeps them, so that the text is the one
// QJsonDocument::toJson(QJsonDocument::Indented) gives for the same values
// (tests/core/tst_json_text.cpp). The QJsonObject forms below are this text read back: one
// definition of every key, whether the CLI prints the document or a session stores it.

namespace {

constexpr double kToKmh = 3.6;

/// A figure: null when not finite (not evaluable).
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

/// analysisToJson's object, with the log's "format", "receiver", "rejected_messages" and
/// "source" when `log` is given (logAnalysisToJson).
void writeAnalysis(JsonTextWriter &w, const LogAnalysis &a, const RecordedRun *log,
                   const std::function<void(std::size_t)> &beforeRun = {})
{
    w.beginObject();
    // The uncertainty budgets' maximum errors came from the certificates (docs/uncertainty.md).
    w.key("budget_from_certificate").boolean(a.budgetFromCertificate);
    if (log)
        writeText(w, "format", log->format);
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
    if (log) {
        w.key("receiver");
        writeReceiver(w, log->receiver);
        w.key("rejected_messages").number(double(log->rejectedMessages));
    }
    w.key("runs");
    w.beginArray();
    // The instruments the run was measured with (ISO/IEC 17025 7.5): only with a register.
    const RunInstruments *instruments = a.instruments.registerGiven ? &a.instruments : nullptr;
    for (std::size_t i = 0; i < a.runs.size(); ++i) {
        if (beforeRun)
            beforeRun(i);
        writeRun(w, a.runs[i], instruments);
    }
    w.endArray();
    if (log)
        writeText(w, "source", log->sourcePath);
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

/// The document `write` makes, read back.
template <typename Write>
QJsonDocument readBack(Write write)
{
    JsonTextWriter w;
    write(w);
    return QJsonDocument::fromJson(w.take());
}

} // namespace

void writeLogAnalysisJson(JsonTextWriter &w, const LogAnalysis &a, const RecordedRun &log,
                          const std::function<void(std::size_t)> &beforeRun)
{
    writeAnalysis(w, a, &log, beforeRun);
}

QJsonObject runToJson(const BrakeRunResult &r)
{
    return readBack([&r](JsonTextWriter &w) { writeRun(w, r, nullptr); }).object();
}

QJsonObject uncertaintyToJson(const RunUncertainty &u)
{
    return readBack([&u](JsonTextWriter &w) { writeUncertainty(w, u); }).object();
}

QJsonArray instrumentsToJson(const RunInstruments &ri)
{
    return readBack([&ri](JsonTextWriter &w) { writeInstruments(w, ri); }).array();
}

QJsonObject receiverToJson(const ReceiverIdentity &receiver)
{
    return readBack([&receiver](JsonTextWriter &w) { writeReceiver(w, receiver); }).object();
}

QJsonObject analysisToJson(const LogAnalysis &a)
{
    return readBack([&a](JsonTextWriter &w) { writeAnalysis(w, a, nullptr); }).object();
}

QJsonObject logAnalysisToJson(const LogAnalysis &a, const RecordedRun &log)
{
    return readBack([&a, &log](JsonTextWriter &w) { writeAnalysis(w, a, &log); }).object();
}

} // namespace brakelab::core
