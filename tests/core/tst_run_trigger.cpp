// SPDX-License-Identifier: GPL-3.0-or-later
// Runs started by a trigger instead of the pedal switch (core/analysis/run_trigger.h): the text
// form, the crossing interpolated between two samples, re-arming, the deviation they are, and the
// messages of a log without a pedal event. Simulated runs with truth and the real race car log.
#include "core/analysis/brake_analysis.h"
#include "core/analysis/limits.h"
#include "core/analysis/result_json.h"
#include "core/formats/csv_run.h"
#include "core/formats/log_reader.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"
#include "tests/test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include <cmath>

using namespace brakelab::core;

namespace {

/// A simulated run with its pedal event replaced by a brake-pressure channel at the epochs:
/// p(t) = 2 + slope (t - t_pedal), within [0, 60] bar, so that it rises through 2 bar exactly at
/// the pedal time, between two samples; `pulseAtS` > 0 dips it to 0 for one sample that long
/// after the pedal (a crossing inside the run).
RecordedRun withPressure(const sim::SimulatedSession &s, double slope, double pulseAtS = 0)
{
    RecordedRun run = s.run;
    run.pedalEvents.clear();
    LoggedChannel ch{QStringLiteral("brake_pressure"), QStringLiteral("bar"), {}, {}};
    for (const GnssEpoch &e : run.epochs) {
        double p = 0;
        for (const sim::RunTruth &t : s.truths)
            if (e.timeS > t.pedalTimeS - 1.0 && e.timeS < t.stopTimeS + 0.5)
                p = std::clamp(2.0 + slope * (e.timeS - t.pedalTimeS), 0.0, 60.0);
        ch.timeS.push_back(e.timeS);
        ch.values.push_back(p);
    }
    if (pulseAtS > 0) {
        const double at = s.truths[0].pedalTimeS + pulseAtS;
        for (std::size_t k = 0; k < ch.timeS.size(); ++k)
            if (ch.timeS[k] >= at) {
                ch.values[k] = 0.0;
                break;
            }
    }
    run.channels.push_back(std::move(ch));
    return run;
}

const QJsonObject check(const QJsonObject &run, const QString &id)
{
    for (const QJsonValue &c : run.value(QLatin1String("checks")).toArray())
        if (c.toObject().value(QLatin1String("id")).toString() == id)
            return c.toObject();
    return {};
}

} // namespace

class TestRunTrigger : public QObject
{
    Q_OBJECT

private slots:
    void parsesAndWritesTheText()
    {
        Result<RunTrigger> t = parseTrigger(QStringLiteral(" Brake_Pressure_Front > 2 "));
        QVERIFY(t);
        QCOMPARE(t->source, TriggerSource::Channel);
        QCOMPARE(t->channel, QStringLiteral("Brake_Pressure_Front"));
        QCOMPARE(t->threshold, 2.0);
        QCOMPARE(triggerText(*t), QStringLiteral("Brake_Pressure_Front>2"));
        t = parseTrigger(QStringLiteral("DECEL>3.5"));
        QVERIFY(t);
        QCOMPARE(t->source, TriggerSource::Deceleration);
        QCOMPARE(triggerText(*t), QStringLiteral("decel>3.5"));
        QCOMPARE(*parseTrigger(triggerText(*t)), *t);
        t = parseTrigger(QStringLiteral("pedal"));
        QVERIFY(t && t->isPedalEvent());
        QCOMPARE(triggerText(*t), QStringLiteral("pedal"));

        const Result<RunTrigger> noOp = parseTrigger(QStringLiteral("Brake_Pressure_Front"));
        QVERIFY(!noOp);
        QCOMPARE(noOp.error().message, MessageCode::TriggerSyntax);
        QVERIFY(noOp.error().detail.contains(QLatin1String("CHANNEL>VALUE")));
        const Result<RunTrigger> word = parseTrigger(QStringLiteral("p>high"));
        QVERIFY(!word);
        QCOMPARE(word.error().message, MessageCode::TriggerThreshold);
        QVERIFY(word.error().detail.contains(QLatin1String("\"high\"")));
        QVERIFY(!parseTrigger(QStringLiteral("decel>-1")));
        QVERIFY(!parseTrigger(QStringLiteral(">2")));
        QVERIFY(!parseTrigger(QStringLiteral("a>2>3")));
    }

    void crossingsInterpolateAndReArm()
    {
        const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7};
        // Starts above (no crossing), falls, rises 1 -> 5 between t=2 and 3 (crossing at 2.25),
        // stays above, falls to the threshold (re-armed) and rises again.
        const std::vector<double> v{9, 1, 1, 5, 6, 2, 4, kNaN};
        const std::vector<double> c = risingCrossings(t, v, 2.0);
        QCOMPARE(c.size(), std::size_t(2));
        QCOMPARE(c[0], 2.25);
        QCOMPARE(c[1], 5.0); // 2 at t=5 is at the threshold: it re-arms, and 4 at t=6 is above
        // A missing sample disarms it: no crossing interpolated across it.
        const std::vector<double> w{0, kNaN, 5, 0, 0, 5, 5, 5};
        const std::vector<double> d = risingCrossings(t, w, 2.0);
        QCOMPARE(d.size(), std::size_t(1));
        QCOMPARE(d[0], 4.4);
    }

    /// The simulated run written as a run CSV with its pressure channel and read back: t_a0 is the
    /// crossing interpolated by hand from the two samples around it, which the channel's shape puts
    /// at the true pedal time; S matches the truth within docs/accuracy.md; JSON says trigger.
    void channelTriggerGivesTheInterpolatedCrossing()
    {
        sim::SimConfig cfg;
        cfg.rateHz = 20.0;
        cfg.runs = 1;
        cfg.seed = 4242;
        const sim::SimulatedSession s = sim::simulate(cfg);
        const RecordedRun written = withPressure(s, 40.0);
        const Result<RecordedRun> back = formats::readRunCsv(formats::writeRunCsv(written));
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QVERIFY(back->pedalEvents.empty());
        QCOMPARE(back->channels.size(), std::size_t(1));
        const LoggedChannel &ch = back->channels[0];
        QCOMPARE(ch.name, QStringLiteral("brake_pressure"));
        QCOMPARE(ch.values.size(), back->epochs.size());

        // The crossing by hand: the last sample at or below 2 bar and the first above.
        std::size_t k = 1;
        while (k < ch.values.size() && !(ch.values[k - 1] <= 2.0 && ch.values[k] > 2.0))
            ++k;
        QVERIFY(k < ch.values.size());
        const double t0 = ch.timeS[k - 1], t1 = ch.timeS[k];
        const double hand = t0 + (2.0 - ch.values[k - 1]) / (ch.values[k] - ch.values[k - 1]) * (t1 - t0);
        QVERIFY(hand > t0 && hand < t1); // between two samples, not on one
        QVERIFY(std::abs(hand - s.truths[0].pedalTimeS) < 2e-4);

        TestConditions cond;
        cond.preset = LimitTable::builtin().find(QStringLiteral("passenger-unladen"));
        cond.trigger = *parseTrigger(QStringLiteral("brake_pressure>2"));
        const Result<LogAnalysis> a = analyzeLog(*back, cond);
        QVERIFY2(a, qPrintable(a ? QString() : a.error().toString()));
        QCOMPARE(a->runs.size(), std::size_t(1));
        const BrakeRunResult &r = a->runs[0];
        QVERIFY(std::abs(r.pedalTimeS - hand) < 1e-9);
        QVERIFY2(std::abs(r.brakingDistanceM - s.truths[0].brakingDistanceM) < 0.03,
                 qPrintable(QStringLiteral("S %1, truth %2")
                                .arg(r.brakingDistanceM, 0, 'f', 4)
                                .arg(s.truths[0].brakingDistanceM, 0, 'f', 4)));
        QVERIFY(!r.valid);
        QVERIFY(r.overall != CheckStatus::Pass);

        const QJsonObject j = runToJson(r);
        const QJsonObject trig = j.value(QLatin1String("trigger")).toObject();
        QCOMPARE(trig.value(QLatin1String("source")).toString(), QStringLiteral("channel"));
        QCOMPARE(trig.value(QLatin1String("channel")).toString(), QStringLiteral("brake_pressure"));
        QCOMPARE(trig.value(QLatin1String("threshold")).toDouble(), 2.0);
        const QJsonObject pe = check(j, QStringLiteral("pedal_event"));
        QCOMPARE(pe.value(QLatin1String("status")).toString(), QStringLiteral("deviation"));
        QVERIFY(pe.value(QLatin1String("detail")).toString().contains(
            QLatin1String("brake_pressure>2")));
        bool listed = false;
        for (const QJsonValue &d : j.value(QLatin1String("deviations")).toArray())
            listed = listed || d.toObject().value(QLatin1String("code")).toString() == QLatin1String("trigger");
        QVERIFY(listed);

        // The same run with its pedal event is a conforming test: the trigger alone makes it not.
        TestConditions pedal = cond;
        pedal.trigger = {};
        const Result<LogAnalysis> p = analyzeLog(s.run, pedal);
        QVERIFY(p && p->runs.size() == 1);
        QVERIFY(p->runs[0].valid);
        QCOMPARE(check(runToJson(p->runs[0]), QStringLiteral("pedal_event"))
                     .value(QLatin1String("status")).toString(),
                 QStringLiteral("pass"));
        QCOMPARE(runToJson(p->runs[0]).value(QLatin1String("trigger")).toObject(),
                 QJsonObject({{QStringLiteral("source"), QStringLiteral("pedal_event")}}));
    }

    /// A crossing inside the run in progress does not start another run: one warning for it.
    void crossingInsideARunIsIgnoredOnce()
    {
        sim::SimConfig cfg;
        cfg.rateHz = 20.0;
        cfg.runs = 2;
        cfg.seed = 77;
        const sim::SimulatedSession s = sim::simulate(cfg);
        TestConditions cond;
        cond.trigger = *parseTrigger(QStringLiteral("brake_pressure>2"));
        const Result<LogAnalysis> a = analyzeLog(withPressure(s, 40.0, 1.0), cond);
        QVERIFY(a);
        QCOMPARE(a->runs.size(), std::size_t(2));
        QVERIFY(std::abs(a->runs[1].pedalTimeS - s.truths[1].pedalTimeS) < 0.05);
        int warned = 0;
        for (const Warning &w : a->warnings)
            warned += w.detail.contains(QLatin1String("crossing(s) of the trigger")) ? 1 : 0;
        QCOMPARE(warned, 1);
    }

    /// decel>3 finds the run; its t_a0 is after the pedal by the dead time and part of the ramp.
    void decelerationTriggerFindsTheRun()
    {
        sim::SimConfig cfg;
        cfg.rateHz = 50.0;
        cfg.runs = 1;
        cfg.seed = 9;
        const sim::SimulatedSession s = sim::simulate(cfg);
        RecordedRun run = s.run;
        run.pedalEvents.clear();
        TestConditions cond;
        cond.trigger = *parseTrigger(QStringLiteral("decel>3"));
        const Result<LogAnalysis> a = analyzeLog(run, cond);
        QVERIFY2(a, qPrintable(a ? QString() : a.error().toString()));
        QCOMPARE(a->runs.size(), std::size_t(1));
        const sim::RunTruth &t = s.truths[0];
        QVERIFY(a->runs[0].pedalTimeS > t.decelStartTimeS);
        QVERIFY(a->runs[0].pedalTimeS < t.rampEndTimeS + 0.1);
        QVERIFY(a->runs[0].brakingDistanceM < t.brakingDistanceM);
        QCOMPARE(runToJson(a->runs[0]).value(QLatin1String("trigger")).toObject().value(
                     QLatin1String("source")).toString(),
                 QStringLiteral("deceleration"));
        QVERIFY(!runToJson(a->runs[0]).value(QLatin1String("trigger")).toObject().contains(
            QLatin1String("channel")));
    }

    void unknownChannelListsTheChannels()
    {
        sim::SimConfig cfg;
        cfg.rateHz = 20.0;
        cfg.runs = 1;
        const sim::SimulatedSession s = sim::simulate(cfg);
        TestConditions cond;
        cond.trigger = *parseTrigger(QStringLiteral("Brake_Pressure_Front>2"));
        const Result<LogAnalysis> a = analyzeLog(withPressure(s, 40.0), cond);
        QVERIFY(!a);
        QCOMPARE(a.error().message, MessageCode::TriggerChannelUnknown);
        QVERIFY(a.error().detail.contains(QLatin1String("brake_pressure")));
        // No pedal event and no trigger: the message names --trigger and the channels.
        RecordedRun noPedal = withPressure(s, 40.0);
        const Result<LogAnalysis> b = analyzeLog(noPedal, TestConditions{});
        QVERIFY(!b);
        QCOMPARE(b.error().message, MessageCode::NoPedalEvent);
        QVERIFY(b.error().detail.contains(QLatin1String("--trigger")));
        QVERIFY(b.error().detail.contains(QLatin1String("brake_pressure")));
    }

    /// The session file keeps the form's trigger as its text; a pedal form writes no key.
    void sessionFileKeepsTheTrigger()
    {
        Session s;
        QVERIFY(!s.toJson(QString(), 0)
                     .value(QLatin1String("form"))
                     .toObject()
                     .contains(QLatin1String("trigger")));
        s.form.trigger = *parseTrigger(QStringLiteral("Brake_Pressure_Front>2.5"));
        const QJsonObject j = s.toJson(QString(), 0);
        QCOMPARE(j.value(QLatin1String("form")).toObject().value(QLatin1String("trigger")).toString(),
                 QStringLiteral("Brake_Pressure_Front>2.5"));
        const Result<SessionFileContent> back = parseSessionJson(QJsonDocument(j).toJson());
        QVERIFY(back);
        QVERIFY(back->form == s.form);
        QCOMPARE(s.conditions().trigger, s.form.trigger);
        QJsonObject bad = j;
        QJsonObject form = bad.value(QLatin1String("form")).toObject();
        form[QLatin1String("trigger")] = QStringLiteral("decel>0");
        bad[QLatin1String("form")] = form;
        const Result<SessionFileContent> no = parseSessionJson(QJsonDocument(bad).toJson());
        QVERIFY(!no);
        QCOMPARE(no.error().message, MessageCode::TriggerThreshold);
    }

    /// The VBOX brake stop as .vbb and as its .vbo re-encoding: the same further channels, with
    /// the VBB channels' units and the VBO's [channel units] (blank lines counted).
    void vbbAndVboKeepTheirFurtherChannels()
    {
        BRAKELAB_REQUIRE_SHARED(vbo, "real/racelogic-brakestop-100hz.vbo");
        BRAKELAB_REQUIRE_SHARED(vbb, "real/racelogic-brakestop-100hz.vbb");
        const Result<RecordedRun> a = formats::readLogFile(vbo);
        const Result<RecordedRun> b = formats::readLogFile(vbb);
        QVERIFY(a && b);
        auto find = [](const RecordedRun &r, const QString &name) -> const LoggedChannel * {
            for (const LoggedChannel &c : r.channels)
                if (c.name.compare(name, Qt::CaseInsensitive) == 0)
                    return &c;
            return nullptr;
        };
        const LoggedChannel *hpos = find(*a, QStringLiteral("RMS_HPOS"));
        QVERIFY(hpos);
        QCOMPARE(hpos->unit, QStringLiteral("m"));
        QCOMPARE(find(*a, QStringLiteral("RMS_HVEL"))->unit, QStringLiteral("m/s"));
        QVERIFY(find(*a, QStringLiteral("Longacc")));
        QVERIFY(!find(*a, QStringLiteral("velocity"))); // read into epochs, not a channel
        QCOMPARE(hpos->timeS.size(), hpos->values.size());
        QVERIFY(std::is_sorted(hpos->timeS.begin(), hpos->timeS.end()));
        // The VBB names its channels by their titles ("Long accel", unit "g"), the .vbo by its
        // column names ("Longacc"): the same samples.
        const LoggedChannel *bl = find(*b, QStringLiteral("Long accel"));
        const LoggedChannel *al = find(*a, QStringLiteral("Longacc"));
        QVERIFY(bl && al);
        QCOMPARE(bl->unit, QStringLiteral("g"));
        QVERIFY(!find(*b, QStringLiteral("Velocity")));
        QCOMPARE(bl->values.size(), al->values.size());
        const std::size_t mid = bl->values.size() / 2;
        QVERIFY2(std::abs(bl->values[mid] - al->values[mid]) < 1e-3,
                 qPrintable(QStringLiteral("%1 %2").arg(bl->values[mid]).arg(al->values[mid])));
        QVERIFY(std::abs(bl->timeS[mid] - al->timeS[mid]) < 1e-3);
    }

    /// The real race car log (VBOX HD2, 25 Hz, CAN brake pressure, no trigger column).
    void realRaceCarByBrakePressure()
    {
        BRAKELAB_REQUIRE_SHARED(path, "real/vbox-hd2-racecar-25hz.vbo");
        const Result<RecordedRun> log = formats::readLogFile(path);
        QVERIFY(log);
        const auto it = std::find_if(log->channels.begin(), log->channels.end(),
                                     [](const LoggedChannel &c) {
                                         return c.name == QLatin1String("Brake_Pressure_Front");
                                     });
        QVERIFY(it != log->channels.end());
        QCOMPARE(it->unit, QStringLiteral("bar"));
        const auto rpm = std::find_if(log->channels.begin(), log->channels.end(),
                                      [](const LoggedChannel &c) {
                                          return c.name == QLatin1String("Engine_Speed");
                                      });
        QVERIFY(rpm != log->channels.end());
        QCOMPARE(rpm->unit, QStringLiteral("RPM"));

        const Result<LogAnalysis> none = analyzeLog(*log, TestConditions{});
        QVERIFY(!none);
        QVERIFY(none.error().detail.contains(QLatin1String("Brake_Pressure_Front")));

        TestConditions cond;
        cond.trigger = *parseTrigger(QStringLiteral("Brake_Pressure_Front>2"));
        const Result<LogAnalysis> a = analyzeLog(*log, cond);
        QVERIFY2(a, qPrintable(a ? QString() : a.error().toString()));
        // By hand (awk over the file): the first row is 19:00:13.040 UTC; the 23rd rise above
        // 2 bar is between 19:03:27.240 (1.59 bar) and 19:03:27.280 (2.56 bar), at
        // 27.240 + 0.41/0.97 * 0.040 = 27.256907 s: 194.216907 s after the first row. That is
        // the stop in the pit box; the brakings on the track before it do not stop.
        const double first = log->epochs.front().timeS;
        const BrakeRunResult *pit = nullptr;
        int notStopped = 0;
        for (const BrakeRunResult &r : a->runs) {
            if (std::abs(r.pedalTimeS - first - 194.216907) < 1e-5)
                pit = &r;
            notStopped += r.epochA >= 0 && r.epochE0 < 0 ? 1 : 0;
        }
        QVERIFY(pit);
        QVERIFY(pit->epochE0 >= 0);
        QVERIFY(pit->vA0Mps * 3.6 > 50 && pit->vA0Mps * 3.6 < 60);
        QVERIFY(notStopped >= 15); // listed as not stopped, not dropped
        QCOMPARE(a->runs.size(), std::size_t(23));
    }
};

QTEST_GUILESS_MAIN(TestRunTrigger)
#include "tst_run_trigger.moc"
