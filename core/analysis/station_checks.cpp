// SPDX-License-Identifier: GPL-3.0-or-later
// The checks of a test's instruments and preparation: the certificates of ISO/IEC 17025 6.4 and
// GB/T 44415-2024 5.4, the maximum errors of 5.4.1.5 Table 1, the signals of 5.4.1.1, the pedal
// device of 5.4.2.1-5.4.2.3 and the preparation of clause 6, 5.2.1 and 5.2.3 (docs/report.md,
// "Instruments and preparation").
#include "core/analysis/station_checks.h"

#include "core/formats/gnss_time.h"

#include <QTimeZone>

#include <algorithm>
#include <cmath>
#include <map>

namespace brakelab::core {

namespace {

const QString kGbt = QStringLiteral("GB/T 44415-2024 ");

// GB/T 44415-2024 5.4.1.5 Table 1: the receiver's maximum errors.
constexpr double kTable1TimeS = 1e-6;
constexpr double kTable1SpeedMps = 0.25 / 3.6;
constexpr double kTable1PositionM = 0.025;
constexpr double kTable1HeadingDeg = 0.3;
// 5.4.2.2: the pedal switch fires before 10 N; 5.4.2.3: force meter +-5 N, delay <= 5 ms.
constexpr double kMaxTriggerForceN = 10.0;
constexpr double kMaxPedalDelayS = 0.005;
constexpr double kMaxForceErrorN = 5.0;
// 5.4.1.1: multi-frequency.
constexpr int kMinBands = 2;

Note note(NoteCode code, double a = kNaN, QStringList names = {})
{
    Note n;
    n.code = code;
    n.values = {a, kNaN};
    n.names = std::move(names);
    return n;
}

CheckResult result(QString id, QString clause, CheckStatus status, double measured, double limit,
                   QString unit, Note reason = {})
{
    return {std::move(id), std::move(clause), status, measured, limit, std::move(unit),
            noteText(reason), reason};
}

/// The constellation a band belongs to ("L1" GPS, "B3I" BDS, ...); a band BrakeLab does not
/// know is its own group.
QString bandSystem(const QString &band)
{
    if (band.startsWith(u'L'))
        return QStringLiteral("GPS");
    if (band.startsWith(u'G'))
        return QStringLiteral("GLO");
    if (band.startsWith(u'E'))
        return QStringLiteral("GAL");
    if (band.startsWith(u'B'))
        return QStringLiteral("BDS");
    return band;
}

/// The most frequency bands one constellation is tracked on: a receiver on GPS L1 and BDS B1I
/// tracks two bands, but on each system one, and is no multi-frequency receiver (5.4.1.1: the
/// second frequency serves the ionosphere of each satellite).
int bandsOfOneSystem(const QStringList &frequencies)
{
    std::map<QString, int> per;
    for (const QString &f : frequencies)
        ++per[bandSystem(f)];
    int most = 0;
    for (const auto &[system, n] : per)
        most = std::max(most, n);
    return most;
}

CheckResult calibrationCheck(const RunInstruments &ri)
{
    const QString id = QStringLiteral("instrument_calibration");
    const QString clause = QStringLiteral("ISO/IEC 17025 6.4; ") + kGbt + QStringLiteral("5.4");
    const QString unit = QStringLiteral("d");
    if (!ri.registerGiven)
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 0.0, unit,
                      note(NoteCode::InstrumentsNotRecorded));
    // An instrument the register does not know measured the run: no certificate stands behind
    // it.
    QStringList unknown;
    if (!ri.unknownReceiverSerial.isEmpty())
        unknown << ri.unknownReceiverSerial;
    if (!ri.unknownPedalSerial.isEmpty())
        unknown << ri.unknownPedalSerial;
    if (!unknown.isEmpty())
        return result(id, clause, CheckStatus::Fail, kNaN, 0.0, unit,
                      note(NoteCode::InstrumentNotInRegister, kNaN, unknown));
    if (!ri.receiver)
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 0.0, unit,
                      note(NoteCode::ReceiverNotResolved, kNaN));
    if (!ri.testDate.isValid())
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 0.0, unit,
                      note(NoteCode::TestDateNotKnown));
    QStringList expired, missing, soon;
    double nearest = kNaN;  // days of validity left of the one nearest expiry
    double firstExpired = kNaN;
    for (const Instrument &i : ri.all()) {
        const CalibrationStatus s = calibrationStatus(i, ri.testDate);
        if (s == CalibrationStatus::NoCertificate) {
            missing << i.serial;
            continue;
        }
        const double left = double(ri.testDate.daysTo(i.validUntil));
        if (!(nearest <= left))
            nearest = left;
        if (s == CalibrationStatus::Expired) {
            expired << i.serial;
            // Calibrated after the test (NaN): the certificate does not cover the test date
            // either.
            if (expired.size() == 1)
                firstExpired = left < 0 ? -left : kNaN;
        } else if (s == CalibrationStatus::ExpiresSoon) {
            soon << i.serial;
        }
    }
    if (!expired.isEmpty())
        return result(id, clause, CheckStatus::Fail, nearest, 0.0, unit,
                      note(NoteCode::CertificateExpired, firstExpired, expired));
    if (!missing.isEmpty())
        return result(id, clause, CheckStatus::Fail, nearest, 0.0, unit,
                      note(NoteCode::NoCertificate, kNaN, missing));
    // A certificate about to expire is a pass and a notice (the reason is kept).
    return result(id, clause, CheckStatus::Pass, nearest, 0.0, unit,
                  soon.isEmpty() ? Note{} : note(NoteCode::CertificateExpiresSoon, nearest, soon));
}

/// A check of values against their limits as ratios value/limit (NaN: not stated): the measured
/// value is the largest ratio, the limit 1; none stated is NotRecorded (`none`), one above 1
/// fails (`above`, naming the quantities). Compared with a relative margin: a certificate
/// stating exactly Table 1's value in other units (0.25 km/h) lies within it.
template<std::size_t N>
CheckResult ratioCheck(const QString &id, const QString &clause,
                       const std::pair<const char *, double> (&ratios)[N], NoteCode none,
                       NoteCode aboveLimit)
{
    const QString unit = QStringLiteral("ratio");
    double largest = kNaN;
    QStringList above;
    for (const auto &[name, ratio] : ratios) {
        if (!std::isfinite(ratio))
            continue;
        if (!(largest >= ratio))
            largest = ratio;
        if (ratio > 1.0 + 1e-9)
            above << QLatin1String(name);
    }
    if (!std::isfinite(largest))
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 1.0, unit, note(none));
    if (!above.isEmpty())
        return result(id, clause, CheckStatus::Fail, largest, 1.0, unit,
                      note(aboveLimit, largest, above));
    return result(id, clause, CheckStatus::Pass, largest, 1.0, unit);
}

CheckResult accuracyCheck(const RunInstruments &ri)
{
    const QString id = QStringLiteral("instrument_accuracy");
    const QString clause = kGbt + QStringLiteral("5.4.1.5 Table 1; ISO 15037-2 4.1");
    const QString unit = QStringLiteral("ratio");
    if (!ri.registerGiven)
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 1.0, unit,
                      note(NoteCode::InstrumentsNotRecorded));
    if (!ri.receiver)
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 1.0, unit,
                      ri.unknownReceiverSerial.isEmpty()
                          ? note(NoteCode::ReceiverNotResolved, kNaN)
                          : note(NoteCode::InstrumentNotInRegister, kNaN,
                                 {ri.unknownReceiverSerial}));
    const InstrumentMpe &m = ri.receiver->mpe;
    const std::pair<const char *, double> ratios[] = {
        {"time", m.timeS / kTable1TimeS},
        {"speed", m.speedMps / kTable1SpeedMps},
        {"position", m.positionM / kTable1PositionM},
        {"heading", m.headingDeg / kTable1HeadingDeg},
    };
    return ratioCheck(id, clause, ratios, NoteCode::MpeNotStated, NoteCode::MpeAboveTable1);
}

CheckResult signalsCheck(const RunInstruments &ri, const ReceiverIdentity &recorded)
{
    const QString id = QStringLiteral("gnss_signals");
    const QString clause = kGbt + QStringLiteral("5.4.1.1");
    const QString unit = QStringLiteral("bands");
    // What the recording says it used, else what the register says the receiver tracks.
    QStringList constellations = recorded.constellations;
    QStringList frequencies = recorded.frequencies;
    if (constellations.isEmpty() && ri.receiver)
        constellations = ri.receiver->constellations;
    if (frequencies.isEmpty() && ri.receiver)
        frequencies = ri.receiver->frequencies;
    // Constellations without BeiDou fail whether or not the bands are known.
    const double bands = frequencies.isEmpty() ? kNaN : double(bandsOfOneSystem(frequencies));
    if (!constellations.isEmpty() && !constellations.contains(QLatin1String("BDS")))
        return result(id, clause, CheckStatus::Fail, bands, kMinBands, unit,
                      note(NoteCode::NoBeidou, kNaN, constellations));
    if (constellations.isEmpty() || frequencies.isEmpty())
        return result(id, clause, CheckStatus::NotRecorded, kNaN, kMinBands, unit,
                      note(NoteCode::SignalsNotRecorded));
    if (bands < kMinBands)
        return result(id, clause, CheckStatus::Fail, bands, kMinBands, unit,
                      note(NoteCode::SingleFrequency, bands, frequencies));
    return result(id, clause, CheckStatus::Pass, bands, kMinBands, unit);
}

CheckResult pedalCheck(const RunInstruments &ri)
{
    const QString id = QStringLiteral("pedal_device");
    const QString clause = kGbt + QStringLiteral("5.4.2.1-5.4.2.3");
    const QString unit = QStringLiteral("ratio");
    if (!ri.registerGiven)
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 1.0, unit,
                      note(NoteCode::InstrumentsNotRecorded));
    if (!ri.pedalDevice)
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 1.0, unit,
                      note(NoteCode::PedalDeviceNotRecorded));
    const Instrument &p = *ri.pedalDevice;
    const std::pair<const char *, double> ratios[] = {
        {"trigger_force", p.triggerForceN / kMaxTriggerForceN},
        {"delay", p.delayS / kMaxPedalDelayS},
        {"force_error", p.mpe.forceN / kMaxForceErrorN},
    };
    return ratioCheck(id, clause, ratios, NoteCode::PedalDeviceNotRecorded,
                      NoteCode::PedalDeviceOutOfLimit);
}

CheckResult preparationItemsCheck(const PreparationRecord &prep)
{
    const QString id = QStringLiteral("preparation");
    const QString clause = kGbt + QStringLiteral("6, 5.2.1, 5.2.3");
    const QString unit = QStringLiteral("items");
    QStringList no, unanswered;
    for (const PreparationItem &item : preparationItems()) {
        const QString itemId = QString::fromLatin1(item.id);
        switch (prep.answer(itemId)) {
        case PreparationAnswer::No: no << itemId; break;
        case PreparationAnswer::Unanswered: unanswered << itemId; break;
        case PreparationAnswer::Yes:
        case PreparationAnswer::NotApplicable: break;
        }
    }
    if (!no.isEmpty())
        return result(id, clause, CheckStatus::Fail, double(no.size()), 0.0, unit,
                      note(NoteCode::PreparationAnsweredNo, kNaN, no));
    if (!unanswered.isEmpty())
        // Not answered is not known: no count of items met or failed is shown for it.
        return result(id, clause, CheckStatus::NotRecorded, kNaN, 0.0, unit,
                      note(NoteCode::PreparationUnanswered, kNaN, unanswered));
    return result(id, clause, CheckStatus::Pass, 0.0, 0.0, unit);
}

} // namespace

QDateTime firstEpochUtc(const RecordedRun &log)
{
    // The first epoch of an absolute-time log: its GPS time counts from the GPS epoch (a time of
    // day alone names no date).
    if (!log.absoluteTime || log.epochs.empty() || !std::isfinite(log.epochs.front().timeS))
        return {};
    const qint64 gpsNs = qint64(std::llround(log.epochs.front().timeS * 1e9));
    formats::CalendarDate date;
    qint64 nsOfDay = 0;
    formats::utcFromGpsNs(gpsNs, date, nsOfDay);
    if (!date.valid())
        return {};
    return QDateTime(QDate(date.year, date.month, date.day),
                     QTime::fromMSecsSinceStartOfDay(int(nsOfDay / formats::kNsPerMs)),
                     QTimeZone::utc());
}

RunInstruments runInstruments(const StationSetup &setup, const ReceiverIdentity &recorded,
                              const QDate &logDate)
{
    const QDate testDate = setup.testDate.isValid() ? setup.testDate : logDate;
    if (!setup.instruments) {
        RunInstruments ri;
        ri.testDate = testDate;
        return ri;
    }
    return resolveRunInstruments(*setup.instruments, recorded, setup.receiverSerial,
                                 setup.pedalSerial, testDate);
}

CheckResult instrumentCalibrationCheck(const RunInstruments &instruments)
{
    return calibrationCheck(instruments);
}

CheckResult instrumentAccuracyCheck(const RunInstruments &instruments)
{
    return accuracyCheck(instruments);
}

CheckResult gnssSignalsCheck(const RunInstruments &instruments, const ReceiverIdentity &recorded)
{
    return signalsCheck(instruments, recorded);
}

CheckResult pedalDeviceCheck(const RunInstruments &instruments)
{
    return pedalCheck(instruments);
}

CheckResult preparationCheck(const PreparationRecord &preparation)
{
    return preparationItemsCheck(preparation);
}

std::vector<CheckResult> stationChecks(const RunInstruments &instruments,
                                       const ReceiverIdentity &recorded,
                                       const PreparationRecord &preparation)
{
    return {calibrationCheck(instruments), accuracyCheck(instruments),
            signalsCheck(instruments, recorded), pedalCheck(instruments),
            preparationItemsCheck(preparation)};
}

bool budgetFromCertificate(const RunInstruments &instruments, UncertaintyBudget &budget)
{
    bool changed = false;
    auto take = [&changed](double certified, double &into) {
        if (std::isfinite(certified)) {
            into = certified;
            changed = true;
        }
    };
    if (instruments.receiver) {
        const InstrumentMpe &m = instruments.receiver->mpe;
        take(m.speedMps, budget.speedMpeMps);
        take(m.positionM, budget.positionMpeM);
        take(m.headingDeg, budget.headingMpeDeg);
        take(m.timeS, budget.timeMpeS);
    }
    if (instruments.pedalDevice && std::isfinite(instruments.pedalDevice->delayS)) {
        budget.pedalDelayMaxS = std::max(instruments.pedalDevice->delayS, budget.pedalDelayMinS);
        changed = true;
    }
    return changed;
}

} // namespace brakelab::core
