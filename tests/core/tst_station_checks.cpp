// SPDX-License-Identifier: GPL-3.0-or-later
// The checks of the instruments and the preparation (core/analysis/station_checks.h; ISO/IEC
// 17025 6.4; GB/T 44415-2024 5.4.1.1, 5.4.1.5 Table 1, 5.4.2.1-5.4.2.3, clause 6): on simulated
// runs through analyzeLog (the verdict stops or not, the deviations they list, the certificate's
// maximum errors in the uncertainty) and on hand-made registers (the measured ratios, worked out
// in the comments).
#include "core/analysis/brake_analysis.h"
#include "core/analysis/result_json.h"
#include "core/analysis/run_checks.h"
#include "core/analysis/station_checks.h"
#include "core/sim/braking_simulator.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

#include <cmath>

using namespace brakelab::core;

namespace {

/// The simulator's first epoch is GPS week 2400, TOW 200000 s: 1980-01-06 + 16800 days + 2 d
/// 7 h 33 min (less 18 leap seconds) = 2026-01-06 UTC.
const QDate kLogDate(2026, 1, 6);

sim::SimulatedSession session(int runs = 1)
{
    sim::SimConfig cfg;
    cfg.rateHz = 50.0;
    cfg.runs = runs;
    cfg.seed = 21;
    return sim::simulate(cfg);
}

TestConditions conditions()
{
    TestConditions c;
    c.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
    c.vehicleLengthM = 4.6;
    c.vehicleWidthM = 1.8;
    c.uncertainty.method = UncertaintyMethod::None;
    return c;
}

/// Every preparation item answered yes (the optional ones "na").
PreparationRecord allDone()
{
    PreparationRecord p;
    for (const PreparationItem &i : preparationItems())
        p.answers[QString::fromLatin1(i.id)] =
            i.mayBeNotApplicable ? PreparationAnswer::NotApplicable : PreparationAnswer::Yes;
    return p;
}

InstrumentRegister registerOf(const QByteArray &json)
{
    Result<InstrumentRegister> r = InstrumentRegister::fromJson(json);
    if (!r)
        qFatal("register: %s", qPrintable(r.error().toString()));
    return *r;
}

/// A receiver (certificate valid until `validUntil`) with the MPEs given as JSON, and a pedal
/// switch of 8 N and 3 ms.
QByteArray receiverAndPedal(const QString &validUntil, const QString &mpe = QStringLiteral(
                                "{\"time_s\": 1e-6, \"speed_kmh\": 0.1, \"position_m\": 0.02, "
                                "\"heading_deg\": 0.2}"))
{
    return QStringLiteral(R"({"instruments": [
  {"role": "receiver", "vendor": "Acme", "model": "RX-9", "serial": "RX001",
   "constellations": ["GPS", "BDS"], "frequencies": ["L1", "L5", "B1I", "B3I"],
   "certificate": "CAL-2025-17", "laboratory": "NIM", "calibrated": "2025-03-01",
   "valid_until": "%1", "mpe": %2},
  {"role": "pedal_switch", "model": "PS-1", "serial": "PS001", "certificate": "CAL-2025-18",
   "valid_until": "2026-12-31", "trigger_force_n": 8, "delay_ms": 3}
]})")
        .arg(validUntil, mpe)
        .toUtf8();
}

const CheckResult *findCheck(const BrakeRunResult &r, const char *id)
{
    for (const CheckResult &c : r.checks)
        if (c.id == QLatin1String(id))
            return &c;
    return nullptr;
}

const CheckResult &checkOf(const std::vector<CheckResult> &checks, const char *id)
{
    for (const CheckResult &c : checks)
        if (c.id == QLatin1String(id))
            return c;
    qFatal("no check %s", id);
}

const Deviation *findDeviation(const BrakeRunResult &r, const char *code, const char *check)
{
    for (const Deviation &d : r.deviations)
        if (d.code == QLatin1String(code) && d.checkId == QLatin1String(check))
            return &d;
    return nullptr;
}

LogAnalysis analyze(const RecordedRun &log, const TestConditions &c)
{
    Result<LogAnalysis> a = analyzeLog(log, c);
    if (!a)
        qFatal("analysis: %s", qPrintable(a.error().toString()));
    return *a;
}

RunInstruments instrumentsOf(const QByteArray &json, const ReceiverIdentity &recorded = {},
                             const QString &receiverSerial = {}, const QString &pedalSerial = {})
{
    StationSetup s;
    s.instruments = registerOf(json);
    s.receiverSerial = receiverSerial;
    s.pedalSerial = pedalSerial;
    return runInstruments(s, recorded, kLogDate);
}

double uOf(const FigureUncertainty &fu, const char *input)
{
    for (const BudgetContribution &b : fu.budget)
        if (b.input == QLatin1String(input))
            return b.u;
    return 0.0;
}

} // namespace

class TestStationChecks : public QObject
{
    Q_OBJECT
private slots:
    void logDateIsTheFirstEpochsUtcDate()
    {
        const sim::SimulatedSession s = session();
        QCOMPARE(firstEpochUtc(s.run).date(), kLogDate);
        RecordedRun ofDay = s.run;
        ofDay.absoluteTime = false; // seconds of a GPS day name no date
        QVERIFY(!firstEpochUtc(ofDay).isValid());
    }

    void expiredCertificateStopsTheVerdict_data()
    {
        QTest::addColumn<int>("rule");
        QTest::newRow("simple") << int(DecisionRule::Simple);
        QTest::newRow("guarded") << int(DecisionRule::Guarded);
    }

    void expiredCertificateStopsTheVerdict()
    {
        QFETCH(int, rule);
        const sim::SimulatedSession s = session();
        TestConditions c = conditions();
        c.uncertainty.method = UncertaintyMethod::Gum;
        c.uncertainty.rule = DecisionRule(rule);
        c.station.preparation = allDone();
        // Valid until 2026-12-31: the run is judged (the simulated car brakes at 7.5 m/s^2, far
        // within passenger-unladen's limits).
        c.station.instruments = registerOf(receiverAndPedal(QStringLiteral("2026-12-31")));
        const LogAnalysis ok = analyze(s.run, c);
        QCOMPARE(ok.runs.size(), std::size_t(1));
        const CheckResult *cal = findCheck(ok.runs[0], "instrument_calibration");
        QVERIFY(cal);
        QCOMPARE(cal->status, CheckStatus::Pass);
        // 2026-01-06 to 2026-12-31: 359 days left (the pedal switch's date is the same).
        QCOMPARE(cal->measured, 359.0);
        QCOMPARE(cal->unit, QStringLiteral("d"));
        QVERIFY(ok.runs[0].valid);
        QVERIFY(ok.runs[0].overall == CheckStatus::Pass
                || ok.runs[0].overall == CheckStatus::ConditionalPass);

        // Valid until 2025-12-31: expired six days before the test.
        c.station.instruments = registerOf(receiverAndPedal(QStringLiteral("2025-12-31")));
        const LogAnalysis bad = analyze(s.run, c);
        const BrakeRunResult &r = bad.runs[0];
        cal = findCheck(r, "instrument_calibration");
        QVERIFY(cal);
        QCOMPARE(cal->status, CheckStatus::Fail);
        QCOMPARE(cal->measured, -6.0);
        QCOMPARE(cal->reason.code, NoteCode::CertificateExpired);
        QCOMPARE(cal->reason.values[0], 6.0);
        QCOMPARE(cal->reason.names, QStringList{QStringLiteral("RX001")});
        QVERIFY(!r.valid);
        QCOMPARE(r.overall, CheckStatus::NotEvaluable); // result not issued, in every rule
        QVERIFY(findDeviation(r, "check_failed", "instrument_calibration"));
        // The run's JSON names the instruments with their status on the test date.
        const QJsonObject j = analysisToJson(bad);
        const QJsonArray inst = j.value(QLatin1String("runs")).toArray().at(0).toObject()
                                    .value(QLatin1String("instruments")).toArray();
        QCOMPARE(inst.size(), 2);
        QCOMPARE(inst.at(0).toObject().value(QLatin1String("serial")).toString(),
                 QStringLiteral("RX001"));
        QCOMPARE(inst.at(0).toObject().value(QLatin1String("status")).toString(),
                 QStringLiteral("expired"));
        QCOMPARE(inst.at(0).toObject().value(QLatin1String("valid_until")).toString(),
                 QStringLiteral("2025-12-31"));
        QCOMPARE(inst.at(1).toObject().value(QLatin1String("role")).toString(),
                 QStringLiteral("pedal_switch"));
        QCOMPARE(inst.at(1).toObject().value(QLatin1String("status")).toString(),
                 QStringLiteral("valid"));
    }

    void missingCertificateFails()
    {
        // The pedal switch has no certificate number: "no_certificate", a failure.
        const RunInstruments ri = instrumentsOf(QByteArrayLiteral(R"({"instruments": [
  {"role": "receiver", "serial": "RX001", "certificate": "C1", "valid_until": "2026-06-30"},
  {"role": "pedal_switch", "serial": "PS001", "valid_until": "2026-12-31"}]})"));
        const CheckResult cal = checkOf(stationChecks(ri, {}, allDone()),
                                        "instrument_calibration");
        QCOMPARE(cal.status, CheckStatus::Fail);
        QCOMPARE(cal.reason.code, NoteCode::NoCertificate);
        QCOMPARE(cal.reason.names, QStringList{QStringLiteral("PS001")});
        // The one nearest expiry of those with a date: 2026-01-06 to 2026-06-30 = 175 days.
        QCOMPARE(cal.measured, 175.0);
    }

    void expiresSoonIsAPassWithANotice()
    {
        const sim::SimulatedSession s = session();
        TestConditions c = conditions();
        c.station.preparation = allDone();
        // 2026-01-06 + 20 days = 2026-01-26: within the 30 days of a notice.
        c.station.instruments = registerOf(receiverAndPedal(QStringLiteral("2026-01-26")));
        const LogAnalysis a = analyze(s.run, c);
        const BrakeRunResult &r = a.runs[0];
        const CheckResult *cal = findCheck(r, "instrument_calibration");
        QVERIFY(cal);
        QCOMPARE(cal->status, CheckStatus::Pass);
        QCOMPARE(cal->measured, 20.0);
        QCOMPARE(cal->reason.code, NoteCode::CertificateExpiresSoon);
        QCOMPARE(cal->reason.values[0], 20.0);
        QVERIFY(cal->detail.contains(QLatin1String("RX001")));
        QVERIFY(r.valid);
        QVERIFY(!findDeviation(r, "check_failed", "instrument_calibration"));
        QVERIFY(!findDeviation(r, "not_recorded", "instrument_calibration"));
        const QJsonArray inst = analysisToJson(a).value(QLatin1String("runs")).toArray().at(0)
                                    .toObject().value(QLatin1String("instruments")).toArray();
        QCOMPARE(inst.at(0).toObject().value(QLatin1String("status")).toString(),
                 QStringLiteral("expires_soon"));
    }

    void certificateDateIsTheFormsElseTheLogs()
    {
        StationSetup setup;
        setup.instruments = registerOf(receiverAndPedal(QStringLiteral("2026-12-31")));
        QCOMPARE(runInstruments(setup, {}, kLogDate).testDate, kLogDate);
        setup.testDate = QDate(2027, 1, 2);
        const RunInstruments later = runInstruments(setup, {}, kLogDate);
        QCOMPARE(later.testDate, QDate(2027, 1, 2));
        const CheckResult cal = checkOf(stationChecks(later, {}, allDone()),
                                        "instrument_calibration");
        QCOMPARE(cal.status, CheckStatus::Fail); // both expired on 2026-12-31
        QCOMPARE(cal.measured, -2.0);
        QCOMPARE(cal.reason.names, (QStringList{QStringLiteral("RX001"), QStringLiteral("PS001")}));
        // No date at all: the certificates cannot be judged.
        setup.testDate = {};
        const CheckResult none = checkOf(stationChecks(runInstruments(setup, {}, {}), {},
                                                       allDone()),
                                         "instrument_calibration");
        QCOMPARE(none.status, CheckStatus::NotRecorded);
        QCOMPARE(none.reason.code, NoteCode::TestDateNotKnown);
    }

    void mpeAboveTable1FailsInstrumentAccuracy()
    {
        // Certified: time 0.5 us, speed 0.4 km/h, position 20 mm, heading 0.3 deg. Table 1
        // allows 1 us, 0.25 km/h, 25 mm, 0.3 deg: ratios 0.5, 1.6, 0.8, 1.0; the largest 1.6,
        // above 1 for the speed only.
        const RunInstruments ri = instrumentsOf(receiverAndPedal(
            QStringLiteral("2026-12-31"),
            QStringLiteral("{\"time_s\": 5e-7, \"speed_kmh\": 0.4, \"position_m\": 0.02, "
                           "\"heading_deg\": 0.3}")));
        const CheckResult acc = checkOf(stationChecks(ri, {}, allDone()), "instrument_accuracy");
        QCOMPARE(acc.status, CheckStatus::Fail);
        QVERIFY(std::abs(acc.measured - 1.6) < 1e-12);
        QCOMPARE(acc.limit, 1.0);
        QCOMPARE(acc.unit, QStringLiteral("ratio"));
        QCOMPARE(acc.reason.code, NoteCode::MpeAboveTable1);
        QCOMPARE(acc.reason.names, QStringList{QStringLiteral("speed")});

        // The default certificate of receiverAndPedal: 0.1/0.25 = 0.4, 0.02/0.025 = 0.8,
        // 0.2/0.3 = 0.667, 1: the largest is the time's, exactly Table 1: a pass at 1.
        const CheckResult ok = checkOf(stationChecks(instrumentsOf(receiverAndPedal(
                                                         QStringLiteral("2026-12-31"))),
                                                     {}, allDone()),
                                       "instrument_accuracy");
        QCOMPARE(ok.status, CheckStatus::Pass);
        QVERIFY(std::abs(ok.measured - 1.0) < 1e-12);

        // Through the analysis: the run is invalid, its overall not judged.
        const sim::SimulatedSession s = session();
        TestConditions c = conditions();
        c.station.preparation = allDone();
        c.station.instruments = registerOf(receiverAndPedal(
            QStringLiteral("2026-12-31"), QStringLiteral("{\"speed_kmh\": 0.4}")));
        const LogAnalysis a = analyze(s.run, c);
        QVERIFY(!a.runs[0].valid);
        QCOMPARE(a.runs[0].overall, CheckStatus::NotEvaluable);

        // No maximum error stated: not recorded.
        const CheckResult none = checkOf(
            stationChecks(instrumentsOf(receiverAndPedal(QStringLiteral("2026-12-31"),
                                                         QStringLiteral("{}"))),
                          {}, allDone()),
            "instrument_accuracy");
        QCOMPARE(none.status, CheckStatus::NotRecorded);
        QCOMPARE(none.reason.code, NoteCode::MpeNotStated);
    }

    void gnssSignalsFromTheRecordingElseTheRegister()
    {
        const RunInstruments ri = instrumentsOf(receiverAndPedal(QStringLiteral("2026-12-31")));
        // The register says GPS + BDS on L1, L5, B1I, B3I: two bands of GPS, two of BDS.
        CheckResult g = checkOf(stationChecks(ri, {}, allDone()), "gnss_signals");
        QCOMPARE(g.status, CheckStatus::Pass);
        QCOMPARE(g.measured, 2.0);
        QCOMPARE(g.limit, 2.0);
        QCOMPARE(g.unit, QStringLiteral("bands"));

        // The recording says what was used, and it wins: GPS and GLONASS only, no BeiDou.
        ReceiverIdentity rec;
        rec.constellations = {QStringLiteral("GPS"), QStringLiteral("GLO")};
        rec.frequencies = {QStringLiteral("L1"), QStringLiteral("L2"), QStringLiteral("G1")};
        g = checkOf(stationChecks(ri, rec, allDone()), "gnss_signals");
        QCOMPARE(g.status, CheckStatus::Fail);
        QCOMPARE(g.reason.code, NoteCode::NoBeidou);
        QCOMPARE(g.measured, 2.0); // L1 + L2 of GPS
        QCOMPARE(g.reason.names, rec.constellations);

        // Constellations without BeiDou fail even when the log names no band.
        ReceiverIdentity noBands;
        noBands.constellations = {QStringLiteral("GPS"), QStringLiteral("GLO")};
        g = checkOf(stationChecks(RunInstruments{}, noBands, allDone()), "gnss_signals");
        QCOMPARE(g.status, CheckStatus::Fail);
        QCOMPARE(g.reason.code, NoteCode::NoBeidou);
        QVERIFY(std::isnan(g.measured));
        // BeiDou named, the bands not (and no register): not recorded.
        noBands.constellations << QStringLiteral("BDS");
        g = checkOf(stationChecks(RunInstruments{}, noBands, allDone()), "gnss_signals");
        QCOMPARE(g.status, CheckStatus::NotRecorded);

        // BeiDou on one band and GPS on one: two bands in all, but one per system.
        rec.constellations = {QStringLiteral("GPS"), QStringLiteral("BDS")};
        rec.frequencies = {QStringLiteral("L1"), QStringLiteral("B1I")};
        g = checkOf(stationChecks(ri, rec, allDone()), "gnss_signals");
        QCOMPARE(g.status, CheckStatus::Fail);
        QCOMPARE(g.reason.code, NoteCode::SingleFrequency);
        QCOMPARE(g.measured, 1.0);

        // A recording of BDS B1I + B3I passes without any register.
        rec.frequencies = {QStringLiteral("B1I"), QStringLiteral("B3I")};
        g = checkOf(stationChecks(RunInstruments{}, rec, allDone()), "gnss_signals");
        QCOMPARE(g.status, CheckStatus::Pass);
        QCOMPARE(g.measured, 2.0);

        // Neither the recording nor a register: not recorded, never a silent pass.
        g = checkOf(stationChecks(RunInstruments{}, {}, allDone()), "gnss_signals");
        QCOMPARE(g.status, CheckStatus::NotRecorded);
        QCOMPARE(g.reason.code, NoteCode::SignalsNotRecorded);
    }

    void pedalDeviceLimits()
    {
        const auto pedal = [](const QString &device) {
            return instrumentsOf(QStringLiteral(R"({"instruments": [
  {"role": "receiver", "serial": "RX001", "certificate": "C1", "valid_until": "2026-12-31"},
  %1]})")
                                     .arg(device)
                                     .toUtf8());
        };
        // 8 N of 10 N, 3 ms of 5 ms: ratios 0.8 and 0.6.
        CheckResult p = checkOf(stationChecks(pedal(QStringLiteral(
                                                  R"({"role": "pedal_switch", "serial": "P1",
                                                      "trigger_force_n": 8, "delay_ms": 3})")),
                                              {}, allDone()),
                                "pedal_device");
        QCOMPARE(p.status, CheckStatus::Pass);
        QVERIFY(std::abs(p.measured - 0.8) < 1e-12);
        // A delay of 6 ms: 1.2 of the 5 ms of 5.4.2.3.
        p = checkOf(stationChecks(pedal(QStringLiteral(
                                      R"({"role": "pedal_switch", "serial": "P1",
                                          "trigger_force_n": 8, "delay_ms": 6})")),
                                  {}, allDone()),
                    "pedal_device");
        QCOMPARE(p.status, CheckStatus::Fail);
        QVERIFY(std::abs(p.measured - 1.2) < 1e-12);
        QCOMPARE(p.reason.names, QStringList{QStringLiteral("delay")});
        // A force meter of +-6 N against 5 N, and 12 N trigger force against 10 N: 1.2 both.
        p = checkOf(stationChecks(pedal(QStringLiteral(
                                      R"({"role": "force_meter", "serial": "F1",
                                          "trigger_force_n": 12, "mpe": {"force_n": 6}})")),
                                  {}, allDone()),
                    "pedal_device");
        QCOMPARE(p.status, CheckStatus::Fail);
        QVERIFY(std::abs(p.measured - 1.2) < 1e-12);
        QCOMPARE(p.reason.names,
                 (QStringList{QStringLiteral("trigger_force"), QStringLiteral("force_error")}));
        // A pedal device without any of the values, and none at all: not recorded.
        p = checkOf(stationChecks(pedal(QStringLiteral(R"({"role": "pedal_switch", "serial": "P1"})")),
                                  {}, allDone()),
                    "pedal_device");
        QCOMPARE(p.status, CheckStatus::NotRecorded);
        p = checkOf(stationChecks(instrumentsOf(QByteArrayLiteral(
                                      R"({"instruments": [{"role": "receiver", "serial": "R"}]})")),
                                  {}, allDone()),
                    "pedal_device");
        QCOMPARE(p.status, CheckStatus::NotRecorded);
        QCOMPARE(p.reason.code, NoteCode::PedalDeviceNotRecorded);
    }

    void preparationNoStopsTheVerdictUnansweredIsNotRecorded()
    {
        const sim::SimulatedSession s = session();
        TestConditions c = conditions();
        c.station.instruments = registerOf(receiverAndPedal(QStringLiteral("2026-12-31")));
        c.station.preparation = allDone();
        const LogAnalysis done = analyze(s.run, c);
        const CheckResult *prep = findCheck(done.runs[0], "preparation");
        QVERIFY(prep);
        QCOMPARE(prep->status, CheckStatus::Pass);
        QCOMPARE(prep->measured, 0.0);
        QVERIFY(done.runs[0].valid);

        // The tyres (6.1.1) answered no: the result is not issued.
        c.station.preparation.answers[QStringLiteral("tyres")] = PreparationAnswer::No;
        const LogAnalysis no = analyze(s.run, c);
        prep = findCheck(no.runs[0], "preparation");
        QCOMPARE(prep->status, CheckStatus::Fail);
        QCOMPARE(prep->measured, 1.0);
        QCOMPARE(prep->reason.code, NoteCode::PreparationAnsweredNo);
        QCOMPARE(prep->reason.names, QStringList{QStringLiteral("tyres")});
        QVERIFY(!no.runs[0].valid);
        QCOMPARE(no.runs[0].overall, CheckStatus::NotEvaluable);

        // The coast gear (6.3.3) not answered: a not_recorded deviation, the run stays valid.
        c.station.preparation = allDone();
        c.station.preparation.answers.erase(QStringLiteral("coast_gear"));
        const LogAnalysis open = analyze(s.run, c);
        prep = findCheck(open.runs[0], "preparation");
        QCOMPARE(prep->status, CheckStatus::NotRecorded);
        // Not answered is not known: no count of items shown (it was 0, read as "0 items").
        QVERIFY(std::isnan(prep->measured));
        QCOMPARE(prep->reason.names, QStringList{QStringLiteral("coast_gear")});
        QVERIFY(open.runs[0].valid);
        QCOMPARE(open.runs[0].overall, done.runs[0].overall);
        const Deviation *d = findDeviation(open.runs[0], "not_recorded", "preparation");
        QVERIFY(d);
        QVERIFY(d->detail.contains(QLatin1String("coast_gear")));
    }

    void limitsAreReadWithTheirComparison()
    {
        // The station checks' limits are codes: the reports print their requirement in words.
        for (const QString &id : stationCheckIds())
            QVERIFY2(!stationCheckRequirement(id).isEmpty(), qPrintable(id));
        QVERIFY(stationCheckRequirement(QStringLiteral("data_rate")).isEmpty());
        CheckResult c;
        c.id = QStringLiteral("data_rate"); // 5.4.1.3: at least 20 Hz
        QCOMPARE(limitComparisonSign(c), QStringLiteral("≥ "));
        c.id = QStringLiteral("stopped"); // 7.2.2: below 0.5 km/h
        QCOMPARE(limitComparisonSign(c), QStringLiteral("< "));
        c.id = QStringLiteral("rtk_fixed"); // every epoch
        QCOMPARE(limitComparisonSign(c), QString());
        c.id = QStringLiteral("no_gap");
        QCOMPARE(limitComparisonSign(c), QStringLiteral("≤ "));
        // 5.1.1, 0-40 °C: inside the range the check holds the upper end; failed below it, the
        // lower end, a minimum.
        c.id = QStringLiteral("ambient_temperature");
        c.status = CheckStatus::Pass;
        c.measured = 18.0;
        c.limit = 40.0;
        QCOMPARE(limitComparisonSign(c), QStringLiteral("≤ "));
        c.status = CheckStatus::Fail;
        c.measured = -5.0;
        c.limit = 0.0;
        QCOMPARE(limitComparisonSign(c), QStringLiteral("≥ "));
        c.measured = 45.0;
        c.limit = 40.0;
        QCOMPARE(limitComparisonSign(c), QStringLiteral("≤ "));
    }

    void withoutARegisterTheChecksAreNotRecordedDeviations()
    {
        const sim::SimulatedSession s = session();
        const LogAnalysis a = analyze(s.run, conditions());
        const BrakeRunResult &r = a.runs[0];
        QVERIFY(!a.instruments.registerGiven);
        QVERIFY(!a.budgetFromCertificate);
        // The five station checks come last, in their order.
        QVERIFY(r.checks.size() >= 5);
        const char *ids[] = {"instrument_calibration", "instrument_accuracy", "gnss_signals",
                             "pedal_device", "preparation"};
        for (int k = 0; k < 5; ++k) {
            const CheckResult &c = r.checks[r.checks.size() - 5 + std::size_t(k)];
            QCOMPARE(c.id, QLatin1String(ids[k]));
            QCOMPARE(c.status, CheckStatus::NotRecorded);
            QVERIFY(!c.detail.isEmpty());
            QVERIFY2(findDeviation(r, "not_recorded", ids[k]), ids[k]);
        }
        QCOMPARE(r.checks[r.checks.size() - 5].reason.code, NoteCode::InstrumentsNotRecorded);
        // Nothing fails that could not be known: the run is judged.
        QVERIFY(r.valid);
        QVERIFY(r.overall == CheckStatus::Pass);
        const QJsonObject run = analysisToJson(a).value(QLatin1String("runs")).toArray().at(0)
                                    .toObject();
        QVERIFY(!run.contains(QLatin1String("instruments")));
        QCOMPARE(analysisToJson(a).value(QLatin1String("budget_from_certificate")).toBool(true),
                 false);
    }

    void receiverResolution()
    {
        const QByteArray two = QByteArrayLiteral(R"({"instruments": [
  {"role": "receiver", "serial": "A1", "certificate": "CA", "valid_until": "2026-12-31"},
  {"role": "receiver", "serial": "B2", "certificate": "CB", "valid_until": "2026-03-01"}]})");
        // The serial the log names.
        ReceiverIdentity rec;
        rec.serial = QStringLiteral("B2");
        RunInstruments ri = instrumentsOf(two, rec, QStringLiteral("A1"));
        QVERIFY(ri.receiver);
        QCOMPARE(ri.receiver->serial, QStringLiteral("B2"));
        // 2026-01-06 to 2026-03-01: 54 days, no notice.
        QCOMPARE(checkOf(stationChecks(ri, rec, allDone()), "instrument_calibration").measured,
                 54.0);
        // The log names none: --receiver-serial.
        ri = instrumentsOf(two, {}, QStringLiteral("A1"));
        QVERIFY(ri.receiver);
        QCOMPARE(ri.receiver->serial, QStringLiteral("A1"));
        // Neither: two receivers, none chosen.
        ri = instrumentsOf(two);
        QVERIFY(!ri.receiver);
        const std::vector<CheckResult> none = stationChecks(ri, {}, allDone());
        QCOMPARE(checkOf(none, "instrument_calibration").status, CheckStatus::NotRecorded);
        QCOMPARE(checkOf(none, "instrument_calibration").reason.code,
                 NoteCode::ReceiverNotResolved);
        QCOMPARE(checkOf(none, "instrument_accuracy").status, CheckStatus::NotRecorded);
        // A serial the register does not hold: measured by an unknown instrument, a failure.
        rec.serial = QStringLiteral("Z9");
        ri = instrumentsOf(two, rec);
        QCOMPARE(ri.unknownReceiverSerial, QStringLiteral("Z9"));
        const CheckResult unknown = checkOf(stationChecks(ri, rec, allDone()),
                                            "instrument_calibration");
        QCOMPARE(unknown.status, CheckStatus::Fail);
        QCOMPARE(unknown.reason.code, NoteCode::InstrumentNotInRegister);
        QCOMPARE(unknown.reason.names, QStringList{QStringLiteral("Z9")});
        // The only receiver of the register.
        ri = instrumentsOf(receiverAndPedal(QStringLiteral("2026-12-31")));
        QVERIFY(ri.receiver && ri.pedalDevice);
        QCOMPARE(ri.receiver->serial, QStringLiteral("RX001"));
        QCOMPARE(ri.pedalDevice->serial, QStringLiteral("PS001"));
    }

    void certificateMpesMoveTheUncertainty()
    {
        // Noise off (not from the data, white 0) so that the maximum errors make U(v_a0). The
        // budget is the station's own, not a --budget: the certificate replaces its MPEs.
        const sim::SimulatedSession s = session();
        TestConditions c = conditions();
        c.uncertainty.method = UncertaintyMethod::Gum;
        c.uncertainty.budget.noiseFromData = false;
        c.uncertainty.budgetGiven = false;
        c.station.preparation = allDone();
        const LogAnalysis table1 = analyze(s.run, c);
        QVERIFY(!table1.budgetFromCertificate);

        // A certificate with Table 1's values except half the speed error (0.125 km/h).
        c.station.instruments = registerOf(receiverAndPedal(
            QStringLiteral("2026-12-31"),
            QStringLiteral("{\"time_s\": 1e-6, \"speed_kmh\": 0.125, \"position_m\": 0.025, "
                           "\"heading_deg\": 0.3}")));
        const LogAnalysis cert = analyze(s.run, c);
        QVERIFY(cert.budgetFromCertificate);
        QCOMPARE(analysisToJson(cert).value(QLatin1String("budget_from_certificate")).toBool(),
                 true);
        const FigureUncertainty &f0 =
            table1.runs[0].uncertainty.figures[int(UncertainFigure::InitialSpeed)];
        const FigureUncertainty &f1 =
            cert.runs[0].uncertainty.figures[int(UncertainFigure::InitialSpeed)];
        // The speed MPE is rectangular: u = a / sqrt(3) with sensitivity 1 (a level shift of
        // every speed shifts v_a0 by as much): 0.25 km/h = 0.069444 m/s -> 0.040094 m/s; half
        // of it with the certificate.
        const double uTable1 = 0.25 / 3.6 / std::sqrt(3.0);
        QVERIFY2(std::abs(uOf(f0, "speed_mpe") - uTable1) < 1e-3 * uTable1,
                 qPrintable(QString::number(uOf(f0, "speed_mpe"), 'g', 8)));
        QVERIFY2(std::abs(uOf(f1, "speed_mpe") - uTable1 / 2) < 1e-3 * uTable1,
                 qPrintable(QString::number(uOf(f1, "speed_mpe"), 'g', 8)));
        // The other inputs of v_a0 (pedal delay 0-5 ms and time 1 us against the coasting
        // deceleration, about 0.15 m/s^2 -> 2e-4 m/s) are the same in both. The GUM:
        // U = 2 sqrt(u_speed^2 + u_other^2), so U1/U0 = sqrt(u_s^2/4 + o^2) / sqrt(u_s^2 + o^2).
        double other2 = 0;
        for (const BudgetContribution &b : f0.budget)
            if (b.input != QLatin1String("speed_mpe"))
                other2 += b.u * b.u;
        QVERIFY2(other2 < std::pow(1e-3, 2), qPrintable(QString::number(std::sqrt(other2))));
        const double expected = std::sqrt(uTable1 * uTable1 / 4 + other2)
            / std::sqrt(uTable1 * uTable1 + other2);
        const double ratio = f1.U / f0.U;
        QVERIFY2(std::abs(ratio - expected) < 2e-3,
                 qPrintable(QStringLiteral("U %1 -> %2, ratio %3, expected %4")
                                .arg(f0.U).arg(f1.U).arg(ratio).arg(expected)));
        QVERIFY(ratio > 0.49 && ratio < 0.52);

        // A budget given (--budget) overrides the certificate.
        c.uncertainty.budgetGiven = true;
        const LogAnalysis given = analyze(s.run, c);
        QVERIFY(!given.budgetFromCertificate);
        QVERIFY(std::abs(given.runs[0].uncertainty.figures[int(UncertainFigure::InitialSpeed)].U
                         - f0.U)
                < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestStationChecks)
#include "tst_station_checks.moc"
