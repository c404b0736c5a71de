// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/report/text_report.h"

#include "core/analysis/clause7.h"
#include "core/analysis/result_json.h"
#include "core/analysis/run_checks.h"
#include "core/formats/gnss_time.h"

#include <cmath>
#include <limits>

namespace brakelab::core {

namespace {

QString fmt(double v, int decimals, double scale = 1.0)
{
    return std::isfinite(v) ? QString::number(v * scale, 'f', decimals) : QStringLiteral("—");
}

/// "15.637 ± 0.046": the figure with its expanded uncertainty (k = 2) at the value's last digit,
/// rounded up (GUM 7.2.6); the value alone when no uncertainty was evaluated.
QString fmtU(const BrakeRunResult &r, UncertainFigure f, int decimals, double scale = 1.0)
{
    const double v = uncertainFigureValue(r, f);
    QString s = fmt(v, decimals, scale);
    const FigureUncertainty &fu = r.uncertainty.figures[std::size_t(f)];
    if (std::isfinite(v) && r.uncertainty.method != UncertaintyMethod::None && std::isfinite(fu.U)) {
        const double p = std::pow(10.0, decimals);
        s += QStringLiteral(" ± ") + fmt(std::ceil(fu.U * scale * p - 1e-6) / p, decimals);
    }
    return s;
}

QString line(const QString &label, const QString &value, const QString &unit,
             const QString &where = {})
{
    return QStringLiteral("  %1 %2 %3%4\n")
        .arg(label, -34)
        .arg(value, 17)
        .arg(unit, -6)
        .arg(where.isEmpty() ? QString() : QStringLiteral("  ") + where);
}

QString statusWord(CheckStatus s)
{
    switch (s) {
    case CheckStatus::Pass:
        return QStringLiteral("pass");
    case CheckStatus::Fail:
        return QStringLiteral("FAIL");
    case CheckStatus::ConditionalPass:
        return QStringLiteral("cond. pass");
    case CheckStatus::ConditionalFail:
        return QStringLiteral("cond. FAIL");
    case CheckStatus::Deviation:
        return QStringLiteral("DEVIATION");
    case CheckStatus::NotRecorded:
        return QStringLiteral("not recorded");
    case CheckStatus::NotEvaluable:
        break;
    }
    return QStringLiteral("n/a ");
}

/// Value in the unit the check reports, for display.
QString checkValue(const CheckResult &c, double v)
{
    if (!std::isfinite(v)) // not measured: no unit after the dash
        return fmt(v, 0);
    if (c.unit == QLatin1String("ratio"))
        return fmt(v, 1, 100.0) + QStringLiteral(" %");
    // The wind as GB/T 44415-2024 5.1.2 states its limit (3 m/s), not as a vehicle speed.
    if (c.id == QLatin1String("wind_speed"))
        return fmt(v, 1) + QStringLiteral(" m/s");
    if (c.unit == QLatin1String("m/s"))
        return fmt(v, 2, 3.6) + QStringLiteral(" km/h");
    // The form's temperature and humidity are read off instruments to a tenth at best.
    if (c.unit == QLatin1String("degC") || c.unit == QLatin1String("%"))
        return fmt(v, 1) + u' ' + c.unit;
    // Whole days of a certificate's validity, frequency bands, preparation items.
    if (c.unit == QLatin1String("d") || c.unit == QLatin1String("bands")
        || c.unit == QLatin1String("items"))
        return fmt(v, 0) + u' ' + c.unit;
    return fmt(v, c.unit == QLatin1String("Hz") ? 1 : 3) + u' ' + c.unit;
}

} // namespace

GpsTimeParts gpsTimeParts(double timeS)
{
    const qint64 ns = qint64(std::llround(timeS * 1e9));
    formats::CalendarDate date;
    qint64 utcNs = 0;
    formats::utcFromGpsNs(ns, date, utcNs);
    const double utcS = double(utcNs) * 1e-9;
    const int h = int(utcS / 3600), m = int(utcS / 60) % 60;
    const double sec = utcS - 3600.0 * h - 60.0 * m;
    GpsTimeParts out;
    out.week = ns / formats::kNsPerWeek;
    out.towS = double(ns - out.week * formats::kNsPerWeek) * 1e-9;
    out.utc = QStringLiteral("%1-%2-%3 %4:%5:%6")
                  .arg(date.year)
                  .arg(date.month, 2, 10, QLatin1Char('0'))
                  .arg(date.day, 2, 10, QLatin1Char('0'))
                  .arg(h, 2, 10, QLatin1Char('0'))
                  .arg(m, 2, 10, QLatin1Char('0'))
                  .arg(sec, 6, 'f', 3, QLatin1Char('0'));
    return out;
}

QString formatGpsTime(double timeS, bool absolute)
{
    if (!std::isfinite(timeS))
        return QStringLiteral("—");
    if (!absolute)
        return QStringLiteral("%1 s of the GPS day").arg(timeS, 0, 'f', 3);
    const GpsTimeParts t = gpsTimeParts(timeS);
    return QStringLiteral("%1 UTC (GPS week %2, %3 s)").arg(t.utc).arg(t.week).arg(t.towS, 0, 'f', 3);
}

QString formatUtcTimeOfDay(double timeS, bool absolute)
{
    if (!std::isfinite(timeS))
        return QStringLiteral("—");
    qint64 utcNs = 0;
    const qint64 ns = qint64(std::llround(timeS * 1e6)) * 1000; // to the microsecond, then ms
    if (absolute) {
        formats::CalendarDate date;
        formats::utcFromGpsNs(ns, date, utcNs);
    } else {
        const qint64 day = formats::kNsPerDay;
        utcNs = ((ns - qint64(formats::kCurrentLeapSeconds) * formats::kNsPerS) % day + day) % day;
    }
    const qint64 ms = (utcNs + 500'000) / 1'000'000;
    return QStringLiteral("%1:%2:%3.%4 UTC")
        .arg(ms / 3'600'000 % 24, 2, 10, QLatin1Char('0'))
        .arg(ms / 60'000 % 60, 2, 10, QLatin1Char('0'))
        .arg(ms / 1000 % 60, 2, 10, QLatin1Char('0'))
        .arg(ms % 1000, 3, 10, QLatin1Char('0'));
}

QString receiverSummary(const ReceiverIdentity &receiver, bool zh)
{
    QString name = receiver.vendor;
    if (!receiver.model.isEmpty())
        name += (name.isEmpty() ? QString() : QStringLiteral(" ")) + receiver.model;
    QStringList parts;
    if (!name.isEmpty())
        parts << name;
    if (!receiver.serial.isEmpty())
        parts << (zh ? QStringLiteral("序列号 %1") : QStringLiteral("serial number %1")).arg(receiver.serial);
    if (!receiver.firmware.isEmpty())
        parts << (zh ? QStringLiteral("固件 %1") : QStringLiteral("firmware %1")).arg(receiver.firmware);
    return parts.join(zh ? QStringLiteral("，") : QStringLiteral(", "));
}

QString receiverSignalsSummary(const ReceiverIdentity &receiver)
{
    QStringList parts;
    if (!receiver.constellations.isEmpty())
        parts << receiver.constellations.join(QStringLiteral(", "));
    if (!receiver.frequencies.isEmpty())
        parts << receiver.frequencies.join(QStringLiteral(", "));
    return parts.join(QStringLiteral("; "));
}

QString analysisToText(const RecordedRun &log, const LogAnalysis &analysis,
                       const TestConditions &cond)
{
    QString t;
    t += QStringLiteral("BrakeLab %1 — GB/T 44415-2024 evaluation of %2 (%3, %4 epochs, %5 Hz)\n")
             .arg(QStringLiteral(BRAKELAB_VERSION), log.sourcePath, log.format)
             .arg(log.epochs.size())
             .arg(analysis.nominalRateHz, 0, 'f', 1);
    if (const QString rx = receiverSummary(log.receiver, false); !rx.isEmpty())
        t += QStringLiteral("Receiver: %1\n").arg(rx);
    if (const QString used = receiverSignalsSummary(log.receiver); !used.isEmpty())
        t += QStringLiteral("Constellations and frequencies used: %1\n").arg(used);
    t += QStringLiteral("Processing: %1\n")
             .arg(cond.filter == FilterMode::Iso15037
                      ? QStringLiteral("ISO 15037-2 4.3.5 zero-phase low-pass (Butterworth 4th "
                                       "order, 5 Hz, forward-backward)")
                      : QStringLiteral("none: formulas on the recorded values"));
    if (cond.preset)
        t += QStringLiteral("Limits: GB 7258-2017, %1 (%2)%3\n")
                 .arg(cond.preset->categoryEn, cond.preset->load,
                      cond.preset->uncertain ? QStringLiteral(" [row unconfirmed]") : QString());
    if (cond.uncertainty.method != UncertaintyMethod::None)
        t += QStringLiteral("Uncertainty: %1, expanded U = k·u with k = 2 (about 95 %); figures "
                            "shown as value ± U\n")
                 .arg(cond.uncertainty.method == UncertaintyMethod::MonteCarlo
                          ? QStringLiteral("Monte Carlo (JJF 1059.2-2012)")
                          : QStringLiteral("law of propagation (GUM, JJF 1059.1-2012)"));
    if (analysis.budgetFromCertificate)
        t += QStringLiteral("Uncertainty budget: maximum errors from the certificate%1 (not the "
                            "defaults of GB/T 44415-2024 Table 1)\n")
                 .arg(analysis.instruments.receiver
                          ? QStringLiteral(" %1 of receiver %2")
                                .arg(analysis.instruments.receiver->certificate,
                                     analysis.instruments.receiver->serial)
                          : QString());
    if (log.rejectedMessages > 0)
        t += QStringLiteral("Decoder rejects: %1 (see warnings)\n").arg(log.rejectedMessages);
    for (const Warning &w : log.warnings)
        t += QStringLiteral("warning: %1\n")
                 .arg(Error{ErrorCode::Format, w.line, w.offset, w.detail}.toString());
    for (const Warning &w : analysis.warnings)
        t += QStringLiteral("warning: %1\n")
                 .arg(Error{ErrorCode::Format, w.line, w.offset, w.detail}.toString());

    // Runs cut by a lost receiver link (not evaluated) in their place among the others.
    std::size_t nextCut = 0;
    auto interruptedUpTo = [&](int index) {
        for (; nextCut < analysis.interrupted.size()
             && analysis.interrupted[nextCut].index < index;
             ++nextCut) {
            const InterruptedRun &r = analysis.interrupted[nextCut];
            t += QStringLiteral("\nRun %1: pedal at %2 — recording interrupted at %3 (receiver "
                                "disconnected); not judged\n")
                     .arg(r.index + 1)
                     .arg(formatGpsTime(r.pedalTimeS, log.absoluteTime),
                          formatGpsTime(r.timeS, log.absoluteTime));
        }
    };
    for (const BrakeRunResult &r : analysis.runs) {
        interruptedUpTo(r.index);
        QString state = r.valid ? QStringLiteral("valid") : QStringLiteral("INVALID");
        if (!r.verdicts.empty())
            state += QStringLiteral(", ")
                + (r.overall == CheckStatus::Pass                  ? QStringLiteral("PASS")
                       : r.overall == CheckStatus::Fail            ? QStringLiteral("FAIL")
                       : r.overall == CheckStatus::ConditionalPass ? QStringLiteral("CONDITIONAL PASS")
                       : r.overall == CheckStatus::ConditionalFail ? QStringLiteral("CONDITIONAL FAIL")
                                                                   : QStringLiteral("not judged"));
        if (r.trigger.isPedalEvent())
            t += QStringLiteral("\nRun %1: pedal at %2 — %3\n")
                     .arg(r.index + 1)
                     .arg(formatGpsTime(r.pedalTimeS, log.absoluteTime), state);
        else
            t += QStringLiteral("\nRun %1: trigger %2 at %3 (not the pedal switch of 5.4.2.4: a "
                                "deviation) — %4\n")
                     .arg(r.index + 1)
                     .arg(triggerText(r.trigger), formatGpsTime(r.pedalTimeS, log.absoluteTime),
                          state);
        t += line(QStringLiteral("Initial braking speed v_a0"), fmtU(r, UncertainFigure::InitialSpeed, 2, 3.6),
                  QStringLiteral("km/h"), QStringLiteral("7.1 (1)"));
        t += line(QStringLiteral("Braking distance S"), fmtU(r, UncertainFigure::BrakingDistance, 3),
                  QStringLiteral("m"), QStringLiteral("7.2 (5)"));
        t += line(QStringLiteral("MFDD"), fmtU(r, UncertainFigure::Mfdd, 2), QStringLiteral("m/s²"),
                  QStringLiteral("7.3 (6), v_b %1, v_e %2 km/h")
                      .arg(fmt(r.vBMps, 2, 3.6), fmt(r.vEMps, 2, 3.6)));
        QString trRef;
        if (r.coordinationReference == CoordinationReference::Prescribed)
            trRef = QStringLiteral("7.4, 75 % of prescribed MFDD: %1 m/s²")
                        .arg(fmt(r.coordinationThresholdMps2, 2));
        else if (r.coordinationReference == CoordinationReference::Measured)
            trRef = QStringLiteral("7.4, 75 % of measured MFDD: %1 m/s²")
                        .arg(fmt(r.coordinationThresholdMps2, 2));
        else
            trRef = QStringLiteral("7.4"); // no threshold: the MFDD is not evaluable
        t += line(QStringLiteral("Brake coordination time t_r"), fmtU(r, UncertainFigure::CoordinationTime, 3),
                  QStringLiteral("s"), trRef);
        // v_a0 too far from v'_0: no S_norm, and the line says why (docs/clause7-readings.md R14).
        const QString nominalWhy = clause7::nominalSpeedOutOfRange(r.vA0Mps, r.nominalSpeedMps)
            ? QStringLiteral(": not evaluable, v_a0 %1 km/h is more than 5 % from it")
                  .arg(fmt(r.vA0Mps, 2, 3.6))
            : QString();
        t += line(QStringLiteral("Corrected braking distance S_norm"),
                  fmtU(r, UncertainFigure::CorrectedDistance, 3), QStringLiteral("m"),
                  QStringLiteral("7.5 (7)(8) at %1 km/h").arg(fmt(r.nominalSpeedMps, 2, 3.6))
                      + nominalWhy);
        t += line(QStringLiteral("Distance correction ΔS"), fmt(r.distanceCorrectionM, 3),
                  QStringLiteral("m"), QStringLiteral("7.5 (8): S_norm - S"));
        t += line(QStringLiteral("Yaw angle Δψ"), fmtU(r, UncertainFigure::Yaw, 2), QStringLiteral("°"),
                  QStringLiteral("7.6 (9), heading: %1").arg(headingSourceKey(r.headingSource)));
        t += line(QStringLiteral("Stop offset d"), fmtU(r, UncertainFigure::StopOffset, 3), QStringLiteral("m"),
                  QStringLiteral("7.7.1"));
        t += line(QStringLiteral("Lateral path deviation"), fmtU(r, UncertainFigure::LateralDeviation, 3),
                  QStringLiteral("m"), QStringLiteral("Table A.1"));
        QString lane;
        if (std::isfinite(r.laneDepartureM))
            lane = (r.laneDepartureM > 0 ? QStringLiteral("leaves the %1 m lane")
                                         : QStringLiteral("inside the %1 m lane"))
                       .arg(fmt(r.laneWidthM, 2));
        t += line(QStringLiteral("Lane departure Δd"), fmtU(r, UncertainFigure::LaneDeparture, 3),
                  QStringLiteral("m"),
                  lane.isEmpty() ? QStringLiteral("7.7.2 (10)") : QStringLiteral("7.7.2 (10), ") + lane);
        t += line(QStringLiteral("Steepest grade over 50 m"), fmt(r.roadSlope, 2, 100.0),
                  QStringLiteral("%"),
                  QStringLiteral("5.2.2, over %1 m of track").arg(fmt(r.roadSlopeTrackM, 1)));
        if (r.antennaForwardM != 0.0 || r.antennaLeftM != 0.0)
            t += QStringLiteral("  Main antenna %1 m ahead, %2 m left of the vehicle centre "
                                "(6.2.3): positions are the centre's\n")
                     .arg(fmt(r.antennaForwardM, 2), fmt(r.antennaLeftM, 2));
        auto checkLines = [&](const QString &title, const std::vector<CheckResult> &list) {
            if (list.empty())
                return;
            t += title;
            for (const CheckResult &c : list) {
                // The instruments' and the preparation's limits are codes: their requirement
                // in words instead (run_checks.h).
                const QString required = stationCheckRequirement(c.id);
                const QString limit = !required.isEmpty()
                    ? QStringLiteral("(required: %1)").arg(required)
                    : std::isfinite(c.limit)
                    ? QStringLiteral("(limit %1%2)").arg(limitComparisonSign(c), checkValue(c, c.limit))
                    : QString();
                t += QStringLiteral("    %1  %2 %3 %4  %5%6\n")
                         .arg(statusWord(c.status), -12).arg(c.id, -22)
                         .arg(c.id == QLatin1String("pedal_event")
                                  ? formatUtcTimeOfDay(c.measured, log.absoluteTime)
                                  : checkValue(c, c.measured), 16)
                         .arg(limit)
                         .arg(c.clause)
                         .arg(c.detail.isEmpty() ? QString() : QStringLiteral(" — ") + c.detail);
            }
        };
        // The instruments of the run (ISO/IEC 17025 6.4, 7.5): only with a register.
        if (analysis.instruments.registerGiven) {
            const RunInstruments &ri = analysis.instruments;
            t += QStringLiteral("  Instruments (ISO/IEC 17025 6.4), certificates judged on %1:\n")
                     .arg(ri.testDate.isValid() ? ri.testDate.toString(Qt::ISODate)
                                                : QStringLiteral("no date known"));
            const std::vector<Instrument> all = ri.all();
            if (all.empty())
                t += QStringLiteral("    none of the register could be named\n");
            for (const Instrument &i : all)
                t += QStringLiteral("    %1 %2 serial %3, certificate %4 (%5), valid until %6: "
                                    "%7\n")
                         .arg(instrumentRoleKey(i.role), -12)
                         .arg(i.model.isEmpty() ? QStringLiteral("—") : i.model, i.serial,
                              i.certificate.isEmpty() ? QStringLiteral("—") : i.certificate,
                              i.laboratory.isEmpty() ? QStringLiteral("laboratory not given")
                                                     : i.laboratory,
                              i.validUntil.isValid() ? i.validUntil.toString(Qt::ISODate)
                                                     : QStringLiteral("—"),
                              calibrationStatusKey(calibrationStatus(i, ri.testDate)));
        }
        checkLines(QStringLiteral("  Checks:\n"), r.checks);
        checkLines(QStringLiteral("  Test conditions (5.1, 5.2.2):\n"), r.environment);
        if (!r.verdicts.empty()) {
            t += QStringLiteral("  Verdicts (GB 7258-2017 7.10.2), decision rule %1 (ILAC-G8:09/2019)%2:\n")
                     .arg(decisionRuleKey(r.verdicts.front().rule),
                          r.valid ? QString()
                                  : QStringLiteral(", not judged: the run is invalid"));
            for (const VerdictResult &v : r.verdicts) {
                const int dec = v.unit == QLatin1String("s") ? 3 : 2;
                t += QStringLiteral("    %1  %2 %3 %4 (limit %5)%6\n")
                         .arg(r.valid ? statusWord(v.status) : QStringLiteral("—   "))
                         .arg(v.id, -20)
                         .arg(fmt(v.measured, dec), 9)
                         .arg(v.unit, -6)
                         .arg(fmt(v.limit, dec))
                         .arg(r.valid && std::isfinite(v.conformanceProbability)
                                  ? QStringLiteral(", probability of conformance %1 %")
                                        .arg(fmt(100.0 * v.conformanceProbability, 1))
                                  : QString());
            }
        }
        for (const QString &note : r.notes)
            t += QStringLiteral("  note: %1\n").arg(note);
        for (const Deviation &d : r.deviations)
            t += QStringLiteral("  deviation (ISO 15037-2 5.1): %1\n").arg(d.detail);
    }
    interruptedUpTo(std::numeric_limits<int>::max());
    return t;
}

} // namespace brakelab::core
