// SPDX-License-Identifier: GPL-3.0-or-later
// The brakelab-cli contract (docs/cli.md): exit codes, JSON keys, one-line errors naming the
// line. Runs the real executable on files made in a temporary folder.
#include "tests/test_support.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/test_support.h"

#include <cmath>

namespace {

struct Run {
    int code = -1;
    QByteArray out, err;
};

Run cli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(BRAKELAB_CLI), args);
    p.waitForFinished(120000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

} // namespace

class TestCli : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString path(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const Run r = cli({QStringLiteral("simulate"), QStringLiteral("--runs"), QStringLiteral("2"),
                           QStringLiteral("--rate"), QStringLiteral("50"), QStringLiteral("-o"),
                           path("two.csv"), QStringLiteral("--truth"), path("two.truth.json"),
                           QStringLiteral("--mfdd-spec"), QStringLiteral("6.2")});
        QCOMPARE(r.code, 0);
    }

    void analyzeJsonHasTheContractKeys()
    {
        const Run r = cli({QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--json"),
                           QStringLiteral("--preset"), QStringLiteral("passenger-unladen"),
                           QStringLiteral("--vehicle-length"), QStringLiteral("4.6"),
                           QStringLiteral("--vehicle-width"), QStringLiteral("1.8")});
        QCOMPARE(r.code, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        const QJsonArray runs = root.value(QLatin1String("runs")).toArray();
        QCOMPARE(runs.size(), 2);
        QFile truthFile(path("two.truth.json"));
        QVERIFY(truthFile.open(QIODevice::ReadOnly));
        const QJsonArray truth =
            QJsonDocument::fromJson(truthFile.readAll()).object().value(QLatin1String("runs")).toArray();
        for (int i = 0; i < 2; ++i) {
            const QJsonObject o = runs[i].toObject();
            for (const char *key : {"v_a0_kmh", "braking_distance_m", "mfdd_ms2",
                                    "coordination_time_s", "corrected_distance_m", "yaw_deg",
                                    "stop_offset_m", "lateral_deviation_m", "lane_departure_m",
                                    "pedal_time_s", "checks", "verdicts"})
                QVERIFY2(o.contains(QLatin1String(key)), key);
            // The numbers are the evaluation's, not placeholders: close to the simulator's truth.
            const QJsonObject t = truth[i].toObject();
            QVERIFY(qAbs(o[QLatin1String("braking_distance_m")].toDouble()
                         - t[QLatin1String("braking_distance_m")].toDouble()) < 0.05);
            QVERIFY(qAbs(o[QLatin1String("v_a0_kmh")].toDouble()
                         - t[QLatin1String("v_a0_kmh")].toDouble()) < 0.1);
            QVERIFY(qAbs(o[QLatin1String("coordination_time_s")].toDouble()
                         - t[QLatin1String("coordination_time_s")].toDouble()) < 0.02);
            QCOMPARE(o[QLatin1String("valid")].toBool(), true);
        }
    }

    void analyzeJsonNamesTheReceiver()
    {
        // The log-level "receiver": what the .vbb header says; absent keys when unknown.
        BRAKELAB_REQUIRE_SHARED(vbb, "real/racelogic-brakestop-100hz.vbb");
        const Run a = cli({QStringLiteral("analyze"), vbb, QStringLiteral("--json")});
        QCOMPARE(a.code, 0);
        const QJsonObject rx = QJsonDocument::fromJson(a.out)[QLatin1String("receiver")].toObject();
        QCOMPARE(rx.value(QLatin1String("vendor")).toString(), QStringLiteral("Racelogic"));
        QCOMPARE(rx.value(QLatin1String("model")).toString(), QStringLiteral("VBOX 27490"));
        QCOMPARE(rx.value(QLatin1String("serial")).toString(), QStringLiteral("12411"));
        QCOMPARE(rx.value(QLatin1String("firmware")).toString(),
                 QStringLiteral("00.00 build 0543 / GNSS 5.5.2+2306270006"));
        QVERIFY(!rx.contains(QLatin1String("constellations")));
        QVERIFY(!rx.contains(QLatin1String("frequencies")));
        // A run CSV says nothing of its receiver: an empty object.
        const Run c = cli({QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--json")});
        QCOMPARE(c.code, 0);
        const QJsonObject root = QJsonDocument::fromJson(c.out).object();
        QVERIFY(root.contains(QLatin1String("receiver")));
        QVERIFY(root.value(QLatin1String("receiver")).toObject().isEmpty());
    }

    void analyzeMetaEnvironmentOutOfRangeIsInvalid()
    {
        // analyze --meta reads META.json as report and archive add do: the form's vehicle and
        // preset, and the test conditions of GB/T 44415-2024 5.1, so its JSON says what the
        // record will say. Wind 6.5 m/s > 3 m/s (5.1.2): every run invalid, not "fail".
        auto meta = [&](const char *name, double windMs) {
            QFile f(path(name));
            if (!f.open(QIODevice::WriteOnly))
                return QString();
            QJsonObject o;
            o[QLatin1String("preset")] = QStringLiteral("passenger-unladen");
            o[QLatin1String("vehicle_length_m")] = 4.6;
            o[QLatin1String("vehicle_width_m")] = 1.8;
            o[QLatin1String("ambient_temperature_c")] = 18.0;
            o[QLatin1String("wind_speed_ms")] = windMs;
            o[QLatin1String("humidity_percent")] = 60.0;
            o[QLatin1String("transverse_slope_percent")] = 1.0;
            f.write(QJsonDocument(o).toJson());
            return f.fileName();
        };
        auto runs = [&](const QString &metaPath) {
            const Run r = cli({QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--json"),
                               QStringLiteral("--uncertainty"), QStringLiteral("none"),
                               QStringLiteral("--meta"), metaPath});
            if (r.code != 0)
                qWarning("%s", r.err.constData());
            return QJsonDocument::fromJson(r.out).object().value(QLatin1String("runs")).toArray();
        };
        const QJsonArray calm = runs(meta("calm.json", 2.0));
        QCOMPARE(calm.size(), 2);
        for (const QJsonValue &v : calm) {
            QCOMPARE(v[QLatin1String("valid")].toBool(), true);
            // The preset and the vehicle of META.json: judged.
            QCOMPARE(v[QLatin1String("overall")].toString(), QStringLiteral("pass"));
        }
        const QJsonArray windy = runs(meta("windy.json", 6.5));
        QCOMPARE(windy.size(), 2);
        for (const QJsonValue &v : windy) {
            QCOMPARE(v[QLatin1String("valid")].toBool(), false);
            QCOMPARE(v[QLatin1String("overall")].toString(), QStringLiteral("not_evaluable"));
            QString wind;
            for (const QJsonValue &e : v[QLatin1String("environment")].toArray())
                if (e[QLatin1String("id")].toString() == QLatin1String("wind_speed"))
                    wind = e[QLatin1String("status")].toString();
            QCOMPARE(wind, QStringLiteral("fail"));
        }
        // The text report states the wind as 5.1.2 does, in m/s, and gives an invalid run's
        // verdicts no probability of conformance (they are not judged).
        const Run text = cli({QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--meta"),
                              path("windy.json")});
        QCOMPARE(text.code, 0);
        const QString out = QString::fromUtf8(text.out);
        QVERIFY2(QRegularExpression(QStringLiteral("FAIL +wind_speed +6\\.5 m/s \\(limit ≤ 3\\.0 m/s\\)"))
                     .match(out).hasMatch(),
                 qPrintable(out));
        QVERIFY2(out.contains(QStringLiteral("18.0 degC (limit ≤ 40.0 degC)")), qPrintable(out));
        QVERIFY2(out.contains(QLatin1String("not judged: the run is invalid")), qPrintable(out));
        QVERIFY2(!out.contains(QLatin1String("probability of conformance")), qPrintable(out));
        // An option of analyze still takes precedence over META.json.
        const Run noPreset = cli({QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--json"),
                                  QStringLiteral("--meta"), path("calm.json"),
                                  QStringLiteral("--preset"), QStringLiteral("nonexistent")});
        QCOMPARE(noPreset.code, 2);
        // A META.json that is not one is exit 3, naming the file.
        QFile bad(path("bad-meta.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\"wind\": 1}");
        bad.close();
        const Run badMeta = cli({QStringLiteral("analyze"), path("two.csv"),
                                 QStringLiteral("--meta"), path("bad-meta.json")});
        QCOMPARE(badMeta.code, 3);
        QVERIFY(badMeta.err.contains("bad-meta.json"));
    }

    void readableTable()
    {
        const Run r = cli({QStringLiteral("analyze"), path("two.csv")});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("Braking distance S"));
        QVERIFY(r.out.contains("Run 2"));
    }

    // ---- The real VBOX brake stop from about 112 km/h -----------------------------------
    void realBrakeStopAtAnotherNominalSpeed()
    {
        BRAKELAB_REQUIRE_SHARED(vbo, "real/racelogic-brakestop-100hz.vbo");
        // The preset's 50 km/h is not the speed this run was braked at: no S_norm, and the text
        // and the JSON say why with both speeds (docs/clause7-readings.md R14).
        const Run t = cli({QStringLiteral("analyze"), vbo, QStringLiteral("--preset"),
                           QStringLiteral("passenger-unladen")});
        QCOMPARE(t.code, 0);
        const QString text = QString::fromUtf8(t.out);
        QVERIFY2(!text.contains(QStringLiteral("12.5")) && !text.contains(QStringLiteral("-48.")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("at 50.00 km/h: not evaluable, v_a0 112.14 km/h is "
                                              "more than 5 % from it")),
                 qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("v_a0 112.1 km/h is more than 5 % from the nominal "
                                             "braking speed v'0 50.0 km/h")));
        const Run j = cli({QStringLiteral("analyze"), vbo, QStringLiteral("--preset"),
                           QStringLiteral("passenger-unladen"), QStringLiteral("--json")});
        QCOMPARE(j.code, 0);
        const QJsonObject run = QJsonDocument::fromJson(j.out).object()[QLatin1String("runs")]
                                    .toArray().first().toObject();
        QVERIFY(run[QLatin1String("corrected_distance_m")].isNull());
        QVERIFY(run[QLatin1String("distance_correction_m")].isNull());
        QVERIFY(run[QLatin1String("detail")].toObject()[QLatin1String("nominal_speed_out_of_range")]
                    .toBool());
        // At its own speed the distance is corrected (a nominal 110 km/h is within 5 %).
        const Run at110 = cli({QStringLiteral("analyze"), vbo, QStringLiteral("--json"),
                               QStringLiteral("--nominal-speed"), QStringLiteral("110")});
        const QJsonObject r110 = QJsonDocument::fromJson(at110.out).object()[QLatin1String("runs")]
                                     .toArray().first().toObject();
        QVERIFY(r110[QLatin1String("corrected_distance_m")].toDouble() > 50.0);
    }

    void realBrakeStopCoordinationTimeNamesItsReference()
    {
        BRAKELAB_REQUIRE_SHARED(vbo, "real/racelogic-brakestop-100hz.vbo");
        // Without a preset there is no prescribed MFDD: 7.4 falls back to 75 % of the measured
        // MFDD, and the run says so. With the application's default preset (passenger-unladen,
        // 6.2 m/s²) t_r refers to 75 % of 6.2 m/s², as in the application's window.
        auto firstRun = [](const Run &r) {
            return QJsonDocument::fromJson(r.out).object()[QLatin1String("runs")].toArray().first()
                .toObject();
        };
        const QJsonObject bare = firstRun(cli({QStringLiteral("analyze"), vbo, QStringLiteral("--json")}));
        const QJsonObject preset = firstRun(cli({QStringLiteral("analyze"), vbo, QStringLiteral("--json"),
                                                 QStringLiteral("--preset"),
                                                 QStringLiteral("passenger-unladen")}));
        const QJsonObject bd = bare[QLatin1String("detail")].toObject();
        const QJsonObject pd = preset[QLatin1String("detail")].toObject();
        QCOMPARE(bd[QLatin1String("coordination_reference")].toString(), QStringLiteral("measured"));
        QVERIFY(std::abs(bd[QLatin1String("coordination_threshold_ms2")].toDouble()
                         - 0.75 * bare[QLatin1String("mfdd_ms2")].toDouble()) < 1e-9);
        QCOMPARE(pd[QLatin1String("coordination_reference")].toString(), QStringLiteral("prescribed"));
        QVERIFY(std::abs(pd[QLatin1String("coordination_threshold_ms2")].toDouble() - 0.75 * 6.2) < 1e-9);
        const double trBare = bare[QLatin1String("coordination_time_s")].toDouble();
        const double trPreset = preset[QLatin1String("coordination_time_s")].toDouble();
        QVERIFY2(trBare > trPreset + 0.01, qPrintable(QStringLiteral("%1 %2").arg(trBare).arg(trPreset)));
        // Only the fallback carries the note that explains the difference.
        auto hasNote = [](const QJsonObject &run) {
            for (const QJsonValue &n : run[QLatin1String("notes")].toArray())
                if (n.toString().startsWith(QStringLiteral("no prescribed MFDD")))
                    return true;
            return false;
        };
        QVERIFY(hasNote(bare));
        QVERIFY(!hasNote(preset));
        // The same with --mfdd-spec 6.2 and no preset: the prescribed MFDD is what decides.
        const QJsonObject spec = firstRun(cli({QStringLiteral("analyze"), vbo, QStringLiteral("--json"),
                                               QStringLiteral("--mfdd-spec"), QStringLiteral("6.2")}));
        QCOMPARE(spec[QLatin1String("coordination_time_s")].toDouble(), trPreset);
    }

    // ---- A log that cannot hold a braking run says what it lacks ---------------------------
    void staticLogWithoutSpeedSaysSo()
    {
        BRAKELAB_REQUIRE_SHARED(asc, "real/novatel-oemv-static-1hz.asc");
        const Run r = cli({QStringLiteral("analyze"), asc});
        QCOMPARE(r.code, 3);
        const QString err = QString::fromUtf8(r.err);
        // 84 BESTPOS epochs, one BESTVEL: positions but no speed, and what can still be done.
        QVERIFY2(err.contains(QStringLiteral("no speed: of ")) && err.contains(QStringLiteral("BESTVEL"))
                     && err.contains(QStringLiteral("brakelab-cli convert")),
                 qPrintable(err));
        QVERIFY(!err.contains(QStringLiteral("fewer than two epochs")));
        QCOMPARE(cli({QStringLiteral("convert"), asc, QStringLiteral("-o"), path("static.csv")}).code, 0);
    }

    void rmcOnlyNmeaNamesTheMissingSentence()
    {
        const Run sim = cli({QStringLiteral("simulate"), QStringLiteral("--format"),
                             QStringLiteral("nmea"), QStringLiteral("--rate"), QStringLiteral("20")});
        QCOMPARE(sim.code, 0);
        QByteArray rmcOnly;
        for (const QByteArray &l : sim.out.split('\n'))
            if (!l.contains("GGA,"))
                rmcOnly += l + '\n';
        QFile f(path("rmc-only.nmea"));
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(rmcOnly) == rmcOnly.size());
        f.close();
        const Run r = cli({QStringLiteral("analyze"), path("rmc-only.nmea")});
        QCOMPARE(r.code, 3);
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.contains(QStringLiteral("no GGA sentence")) && err.contains(QStringLiteral("RMC"))
                     && err.contains(QStringLiteral("fix quality")) && err.contains(QStringLiteral("height")),
                 qPrintable(err));
        QVERIFY(!err.contains(QStringLiteral("fewer than two epochs")));
    }

    void realBrakeStopTextShowsClockTimes()
    {
        BRAKELAB_REQUIRE_SHARED(vbo, "real/racelogic-brakestop-100hz.vbo");
        const Run t = cli({QStringLiteral("analyze"), vbo});
        QCOMPARE(t.code, 0);
        const QString text = QString::fromUtf8(t.out);
        // The pedal check's value is the UTC time of day, not GPS seconds.
        static const QRegularExpression pedal(QStringLiteral("pedal_event +11:28:30\\.958 UTC "));
        QVERIFY2(pedal.match(text).hasMatch(), qPrintable(text));
        QVERIFY(!text.contains(QStringLiteral("1381836528")));
        // Δd is not evaluable without L and W: the clause ends without a dangling separator.
        static const QRegularExpression lane(QStringLiteral("Lane departure Δd .*7\\.7\\.2 \\(10\\)\\n"));
        QVERIFY2(lane.match(text).hasMatch(), qPrintable(text));
        QVERIFY(!text.contains(QStringLiteral("7.7.2 (10), \n")));
    }

    void badArgumentsExit2_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("no command") << QStringList{};
        QTest::newRow("unknown command") << QStringList{QStringLiteral("frobnicate")};
        QTest::newRow("unknown option")
            << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"), QStringLiteral("--bogus")};
        QTest::newRow("bad number") << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"),
                                                   QStringLiteral("--lane-width"), QStringLiteral("wide")};
        QTest::newRow("bad filter") << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"),
                                                   QStringLiteral("--filter"), QStringLiteral("fir")};
        QTest::newRow("bad preset") << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"),
                                                   QStringLiteral("--preset"), QStringLiteral("tank")};
        QTest::newRow("no file") << QStringList{QStringLiteral("analyze")};
        QTest::newRow("bad uncertainty") << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"),
                                                        QStringLiteral("--uncertainty"), QStringLiteral("guess")};
        QTest::newRow("bad decision") << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"),
                                                     QStringLiteral("--decision"), QStringLiteral("lenient")};
        QTest::newRow("too few trials") << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"),
                                                       QStringLiteral("--trials"), QStringLiteral("10")};
        QTest::newRow("trigger without threshold")
            << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"), QStringLiteral("--trigger"),
                           QStringLiteral("Brake_Pressure_Front")};
        QTest::newRow("trigger threshold not a number")
            << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"), QStringLiteral("--trigger"),
                           QStringLiteral("decel>hard")};
        QTest::newRow("trigger on a live recording")
            << QStringList{QStringLiteral("record"), QStringLiteral("--port"), QStringLiteral("/dev/null"),
                           QStringLiteral("--out"), QStringLiteral("/nonexistent/rec"),
                           QStringLiteral("--trigger"), QStringLiteral("decel>3")};
        QTest::newRow("missing budget") << QStringList{QStringLiteral("analyze"), QStringLiteral("x.csv"),
                                                       QStringLiteral("--budget"), QStringLiteral("/nonexistent/b.json")};
    }
    void badArgumentsExit2()
    {
        QFETCH(QStringList, args);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY(!r.err.isEmpty());
    }

    /// The evaluation options have one reader: every command that evaluates logs refuses a bad
    /// value with the exit code and the message of `analyze`.
    void everyCommandReadsTheOptionsAlike_data()
    {
        QTest::addColumn<QStringList>("option");
        QTest::newRow("antenna") << QStringList{QStringLiteral("--antenna-position"),
                                                QStringLiteral("60,0")};
        QTest::newRow("filter") << QStringList{QStringLiteral("--filter"), QStringLiteral("fir")};
        QTest::newRow("method") << QStringList{QStringLiteral("--uncertainty"), QStringLiteral("MC")};
        QTest::newRow("rule") << QStringList{QStringLiteral("--decision"), QStringLiteral("guard")};
        QTest::newRow("preset") << QStringList{QStringLiteral("--preset"), QStringLiteral("tank")};
        QTest::newRow("speed") << QStringList{QStringLiteral("--nominal-speed"), QStringLiteral("0")};
        QTest::newRow("base") << QStringList{QStringLiteral("--base"), QStringLiteral("1,2")};
        QTest::newRow("format") << QStringList{QStringLiteral("--format"), QStringLiteral("gpx")};
        QTest::newRow("trigger") << QStringList{QStringLiteral("--trigger"),
                                                QStringLiteral("decel>hard")};
    }
    void everyCommandReadsTheOptionsAlike()
    {
        QFETCH(QStringList, option);
        const auto lastLine = [](const QByteArray &err) {
            const QList<QByteArray> lines = err.trimmed().split('\n');
            return lines.isEmpty() ? QByteArray() : lines.last();
        };
        const Run analyze = cli(QStringList{QStringLiteral("analyze"), path("two.csv")} + option);
        QCOMPARE(analyze.code, 2);
        QVERIFY(lastLine(analyze.err).startsWith("brakelab-cli: "));
        QList<QStringList> commands{
            {QStringLiteral("archive"), QStringLiteral("add"), path("two.csv"),
             QStringLiteral("--db"), path("options-archive")},
            {QStringLiteral("record"), QStringLiteral("--port"), QStringLiteral("/dev/null"),
             QStringLiteral("--out"), path("options-recording")},
        };
#ifdef BRAKELAB_CLI_PRINTS_RECORD
        commands.append({QStringLiteral("report"), path("two.csv"), QStringLiteral("-o"),
                         path("options.pdf")});
#endif
        for (const QStringList &command : commands) {
            const Run r = cli(command + option);
            QVERIFY2(r.code == 2, qPrintable(command.first()));
            QCOMPARE(lastLine(r.err), lastLine(analyze.err));
        }
        // Refused before the archive is opened: nothing was created.
        QVERIFY(!QFileInfo::exists(path("options-archive")));
    }

    void simulateTakesTheAntennaPositionAsAnalyze()
    {
        // Within the bounds of analyze: recorded at that lever arm, analyzed with it.
        const Run ok = cli({QStringLiteral("simulate"), QStringLiteral("--rate"), QStringLiteral("20"),
                            QStringLiteral("-o"), path("lever.csv"),
                            QStringLiteral("--antenna-position"), QStringLiteral("50,-10")});
        QCOMPARE(ok.code, 0);
        const Run a = cli({QStringLiteral("analyze"), path("lever.csv"), QStringLiteral("--json"),
                           QStringLiteral("--antenna-position"), QStringLiteral("50,-10")});
        QCOMPARE(a.code, 0);
        const QJsonObject run = QJsonDocument::fromJson(a.out).object()[QLatin1String("runs")][0]
                                    .toObject()[QLatin1String("detail")].toObject();
        QCOMPARE(run.value(QLatin1String("antenna_forward_m")).toDouble(), 50.0);
        QCOMPARE(run.value(QLatin1String("antenna_left_m")).toDouble(), -10.0);
        // Beyond them, or not two numbers: refused as analyze refuses them.
        for (const char *bad : {"60,0", "0,10.5", "inf,0", "front"}) {
            const QStringList option{QStringLiteral("--antenna-position"), QString::fromLatin1(bad)};
            const Run s = cli(QStringList{QStringLiteral("simulate"), QStringLiteral("-o"),
                                          path("lever-bad.csv")} + option);
            const Run r = cli(QStringList{QStringLiteral("analyze"), path("two.csv")} + option);
            QVERIFY2(s.code == 2, bad);
            QCOMPARE(s.err, r.err);
        }
    }

    void badInputExit3WithTheLine()
    {
        QFile f(path("broken.csv"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# brakelab-run 1\n# pedal,5\ntime_s,east_m,north_m,up_m,speed_kmh\n"
                "2,0,0,0,1\n1,0,0,0,1\n");
        f.close();
        const Run r = cli({QStringLiteral("analyze"), path("broken.csv")});
        QCOMPARE(r.code, 3);
        QCOMPARE(r.err.count('\n'), 1); // one line
        QVERIFY2(r.err.contains("line 5"), r.err.constData());
        const Run missing = cli({QStringLiteral("analyze"), path("does-not-exist.csv")});
        QCOMPARE(missing.code, 3);
    }

    void noPedalExit3()
    {
        QFile f(path("nopedal.csv"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# brakelab-run 1\ntime_s,east_m,north_m,up_m,speed_kmh\n1,0,0,0,1\n2,0,1,0,1\n");
        f.close();
        const Run r = cli({QStringLiteral("analyze"), path("nopedal.csv")});
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.contains("pedal"));
    }

    /// The real race car log has no pedal event: the message names --trigger and its channels;
    /// with --trigger Brake_Pressure_Front>2 its runs are found (the pit stop at 19:03:27.2569
    /// UTC, by hand from the file: 27.240 + (2 - 1.59) / (2.56 - 1.59) * 0.040 s).
    void raceCarByTrigger()
    {
        BRAKELAB_REQUIRE_SHARED(vbo, "real/vbox-hd2-racecar-25hz.vbo");
        const Run none = cli({QStringLiteral("analyze"), vbo});
        QCOMPARE(none.code, 3);
        QVERIFY(none.err.contains("--trigger"));
        QVERIFY(none.err.contains("Brake_Pressure_Front"));
        const Run typo = cli({QStringLiteral("analyze"), vbo, QStringLiteral("--trigger"),
                              QStringLiteral("Brake_Presure_Front>2")});
        QCOMPARE(typo.code, 3);
        QVERIFY(typo.err.contains("\"Brake_Presure_Front\" is not in the log"));
        QVERIFY(typo.err.contains("Brake_Pressure_Front"));
        const Run r = cli({QStringLiteral("analyze"), vbo, QStringLiteral("--json"),
                           QStringLiteral("--trigger"), QStringLiteral("Brake_Pressure_Front>2")});
        QCOMPARE(r.code, 0);
        const QJsonArray runs = QJsonDocument::fromJson(r.out).object().value(QLatin1String("runs")).toArray();
        QCOMPARE(runs.size(), 23);
        const QJsonObject pit = runs.last().toObject();
        const QJsonObject trig = pit.value(QLatin1String("trigger")).toObject();
        QCOMPARE(trig.value(QLatin1String("source")).toString(), QStringLiteral("channel"));
        QCOMPARE(trig.value(QLatin1String("channel")).toString(), QStringLiteral("Brake_Pressure_Front"));
        QCOMPARE(trig.value(QLatin1String("threshold")).toDouble(), 2.0);
        // 19:03:27.256907 UTC of 2025-08-01 as GPS seconds (18 leap seconds): GPS week 2377.
        const double expected = 2377 * 604800.0 + 5 * 86400.0 + 19 * 3600 + 3 * 60 + 27.256907 + 18;
        QVERIFY2(std::abs(pit.value(QLatin1String("pedal_time_s")).toDouble() - expected) < 1e-4,
                 qPrintable(QString::number(pit.value(QLatin1String("pedal_time_s")).toDouble(), 'f', 6)));
        QVERIFY(!pit.value(QLatin1String("valid")).toBool());
        bool deviation = false;
        for (const QJsonValue &c : pit.value(QLatin1String("checks")).toArray())
            if (c.toObject().value(QLatin1String("id")).toString() == QLatin1String("pedal_event"))
                deviation = c.toObject().value(QLatin1String("status")).toString() == QLatin1String("deviation");
        QVERIFY(deviation);
        int notStopped = 0;
        for (const QJsonValue &v : runs)
            for (const QJsonValue &c : v.toObject().value(QLatin1String("checks")).toArray())
                if (c.toObject().value(QLatin1String("id")).toString() == QLatin1String("stopped")
                    && c.toObject().value(QLatin1String("status")).toString() == QLatin1String("fail"))
                    ++notStopped;
        QCOMPARE(notStopped, 22);

        // convert keeps the further channels as run CSV columns: the same runs from the CSV.
        QCOMPARE(cli({QStringLiteral("convert"), vbo, QStringLiteral("-o"), path("race.csv")}).code, 0);
        const Run c = cli({QStringLiteral("analyze"), path("race.csv"), QStringLiteral("--json"),
                           QStringLiteral("--trigger"), QStringLiteral("Brake_Pressure_Front>2")});
        QCOMPARE(c.code, 0);
        const QJsonArray again = QJsonDocument::fromJson(c.out).object().value(QLatin1String("runs")).toArray();
        QCOMPARE(again.size(), 23);
        QVERIFY(std::abs(again.last().toObject().value(QLatin1String("pedal_time_s")).toDouble()
                         - pit.value(QLatin1String("pedal_time_s")).toDouble()) < 1e-4);
        QVERIFY(std::abs(again.last().toObject().value(QLatin1String("braking_distance_m")).toDouble()
                         - pit.value(QLatin1String("braking_distance_m")).toDouble()) < 1e-3);
    }

    void uncertaintyContract()
    {
        // docs/cli.md: every figure key with u, U, its interval and budget; every verdict with its
        // rule and probability; GUM by default.
        const QStringList base{QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--json"),
                               QStringLiteral("--preset"), QStringLiteral("passenger-unladen"),
                               QStringLiteral("--vehicle-length"), QStringLiteral("4.6"),
                               QStringLiteral("--vehicle-width"), QStringLiteral("1.8")};
        const Run r = cli(base);
        QCOMPARE(r.code, 0);
        const QJsonObject run = QJsonDocument::fromJson(r.out)[QLatin1String("runs")][0].toObject();
        const QJsonObject un = run.value(QLatin1String("uncertainty")).toObject();
        QCOMPARE(un.value(QLatin1String("method")).toString(), QStringLiteral("gum"));
        QCOMPARE(un.value(QLatin1String("k")).toDouble(), 2.0);
        QVERIFY(un.value(QLatin1String("trials")).isNull());
        const QJsonObject figs = un.value(QLatin1String("figures")).toObject();
        for (const char *key : {"v_a0_kmh", "braking_distance_m", "mfdd_ms2", "coordination_time_s",
                                "corrected_distance_m", "yaw_deg", "stop_offset_m",
                                "lateral_deviation_m", "lane_departure_m"}) {
            const QJsonObject f = figs.value(QLatin1String(key)).toObject();
            QVERIFY2(f.value(QLatin1String("u")).toDouble() > 0, key);
            QVERIFY2(f.value(QLatin1String("U")).toDouble() >= 1.5 * f.value(QLatin1String("u")).toDouble(), key);
            const QJsonArray iv = f.value(QLatin1String("interval")).toArray();
            const double value = run.value(QLatin1String(key)).toDouble();
            QVERIFY2(iv.size() == 2 && iv[0].toDouble() <= value + 1e-9 && iv[1].toDouble() >= value - 1e-9, key);
            QVERIFY2(!f.value(QLatin1String("budget")).toArray().isEmpty(), key);
        }
        // The pedal switch's delay (0-5 ms, 5.4.2.3) is an input of S with about v_a0 x 1.44 ms.
        double pedal = 0;
        for (const QJsonValue &b : figs.value(QLatin1String("braking_distance_m"))[QLatin1String("budget")].toArray())
            if (b[QLatin1String("input")].toString() == QLatin1String("pedal_delay"))
                pedal = b[QLatin1String("u")].toDouble();
        const double va0 = run.value(QLatin1String("v_a0_kmh")).toDouble() / 3.6;
        QVERIFY2(std::abs(pedal - va0 * 0.005 / std::sqrt(12.0)) < 0.15 * va0 * 0.005 / std::sqrt(12.0),
                 qPrintable(QString::number(pedal)));
        for (const QJsonValue &v : run.value(QLatin1String("verdicts")).toArray()) {
            QCOMPARE(v[QLatin1String("decision_rule")].toString(), QStringLiteral("simple"));
            QVERIFY(v.toObject().contains(QLatin1String("conformance_probability")));
        }
        // A budget file removes the inputs it sets to 0; none leaves no uncertainty at all.
        QFile bf(path("budget.json"));
        QVERIFY(bf.open(QIODevice::WriteOnly));
        bf.write(R"({"pedal_delay_s": [0, 0], "speed_mpe_kmh": 0})");
        bf.close();
        const Run b = cli(base + QStringList{QStringLiteral("--budget"), path("budget.json")});
        QCOMPARE(b.code, 0);
        const QJsonObject sb = QJsonDocument::fromJson(b.out)[QLatin1String("runs")][0][QLatin1String("uncertainty")]
                                   [QLatin1String("figures")][QLatin1String("braking_distance_m")].toObject();
        for (const QJsonValue &e : sb.value(QLatin1String("budget")).toArray())
            if (e[QLatin1String("input")].toString() == QLatin1String("pedal_delay"))
                QCOMPARE(e[QLatin1String("u")].toDouble(), 0.0);
        QVERIFY(sb.value(QLatin1String("u")).toDouble()
                < figs.value(QLatin1String("braking_distance_m"))[QLatin1String("u")].toDouble());
        const Run none = cli(base + QStringList{QStringLiteral("--uncertainty"), QStringLiteral("none")});
        QCOMPARE(none.code, 0);
        QVERIFY(!QJsonDocument::fromJson(none.out)[QLatin1String("runs")][0].toObject().contains(QLatin1String("uncertainty")));
        // A short Monte Carlo: the method and the number of trials asked for.
        const Run mc = cli(base + QStringList{QStringLiteral("--uncertainty"), QStringLiteral("mc"),
                                              QStringLiteral("--trials"), QStringLiteral("300")});
        QCOMPARE(mc.code, 0);
        const QJsonObject umc = QJsonDocument::fromJson(mc.out)[QLatin1String("runs")][0][QLatin1String("uncertainty")].toObject();
        QCOMPARE(umc.value(QLatin1String("method")).toString(), QStringLiteral("mc"));
        QCOMPARE(umc.value(QLatin1String("trials")).toInt(), 300);
        // The text table: value ± U.
        const Run text = cli({QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--preset"),
                              QStringLiteral("passenger-unladen")});
        QVERIFY(text.out.contains(" ± "));
        QVERIFY(text.out.contains("decision rule simple"));
    }

    void literalFilterDiffers()
    {
        // --filter none applies the formulas to the noisy samples: S grows by decimetres (the
        // reason for ISO 15037-2 4.3.5), so the two outputs must differ.
        const Run iso = cli({QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--json")});
        const Run raw = cli({QStringLiteral("analyze"), path("two.csv"), QStringLiteral("--json"),
                             QStringLiteral("--filter"), QStringLiteral("none")});
        const double sIso = QJsonDocument::fromJson(iso.out)[QLatin1String("runs")][0]
                                [QLatin1String("braking_distance_m")].toDouble();
        const double sRaw = QJsonDocument::fromJson(raw.out)[QLatin1String("runs")][0]
                                [QLatin1String("braking_distance_m")].toDouble();
        QVERIFY2(sRaw - sIso > 0.1, qPrintable(QStringLiteral("%1 %2").arg(sIso).arg(sRaw)));
    }

    void analyzeVbb()
    {
        // A Racelogic .vbb is read like any log (detected from its "VBB" start) and gives the
        // stop its .vbo re-encoding gives; a broken one exits 3 naming the offset.
        BRAKELAB_REQUIRE_SHARED(vbb, "real/racelogic-brakestop-100hz.vbb");
        BRAKELAB_REQUIRE_SHARED(vbo, "real/racelogic-brakestop-100hz.vbo");
        const Run a = cli({QStringLiteral("analyze"), vbb, QStringLiteral("--json")});
        const Run b = cli({QStringLiteral("analyze"), vbo, QStringLiteral("--json")});
        QCOMPARE(a.code, 0);
        QCOMPARE(b.code, 0);
        const QJsonObject ra = QJsonDocument::fromJson(a.out)[QLatin1String("runs")][0].toObject();
        const QJsonObject rb = QJsonDocument::fromJson(b.out)[QLatin1String("runs")][0].toObject();
        QVERIFY(qAbs(ra[QLatin1String("braking_distance_m")].toDouble()
                     - rb[QLatin1String("braking_distance_m")].toDouble()) < 0.02);
        QVERIFY(qAbs(ra[QLatin1String("v_a0_kmh")].toDouble() - rb[QLatin1String("v_a0_kmh")].toDouble())
                < 0.05);
        QVERIFY(ra[QLatin1String("v_a0_kmh")].toDouble() > 100);
        QFile in(vbb);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QFile cut(path("cut.vbb"));
        QVERIFY(cut.open(QIODevice::WriteOnly));
        cut.write(in.read(5000)); // ends inside the first EEPROM dump
        cut.close();
        const Run c = cli({QStringLiteral("analyze"), path("cut.vbb")});
        QCOMPARE(c.code, 3);
        QCOMPARE(c.err.count('\n'), 1);
        QVERIFY2(c.err.contains("offset"), c.err.constData());
    }
    void simulateUnicoreIsReadBack()
    {
        const Run sim = cli({QStringLiteral("simulate"), QStringLiteral("--format"),
                             QStringLiteral("unicore"), QStringLiteral("--rate"), QStringLiteral("50"),
                             QStringLiteral("-o"), path("sim.unicore"), QStringLiteral("--truth"),
                             path("sim.unicore.truth.json")});
        QCOMPARE(sim.code, 0);
        const Run r = cli({QStringLiteral("analyze"), path("sim.unicore"), QStringLiteral("--json")});
        QCOMPARE(r.code, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(root[QLatin1String("format")].toString(), QStringLiteral("unicore"));
        QFile tf(path("sim.unicore.truth.json"));
        QVERIFY(tf.open(QIODevice::ReadOnly));
        const QJsonObject t = QJsonDocument::fromJson(tf.readAll()).object()[QLatin1String("runs")]
                                  .toArray()[0].toObject();
        const QJsonObject o = root[QLatin1String("runs")].toArray()[0].toObject();
        QVERIFY(qAbs(o[QLatin1String("braking_distance_m")].toDouble()
                     - t[QLatin1String("braking_distance_m")].toDouble()) < 0.05);
        QVERIFY(qAbs(o[QLatin1String("v_a0_kmh")].toDouble() - t[QLatin1String("v_a0_kmh")].toDouble())
                < 0.1);
    }

    void receiverProfileOption()
    {
        const Run sim = cli({QStringLiteral("simulate"), QStringLiteral("--format"),
                             QStringLiteral("nmea"), QStringLiteral("--runs"), QStringLiteral("2"),
                             QStringLiteral("--rate"), QStringLiteral("20"), QStringLiteral("-o"),
                             path("p.nmea")});
        QCOMPARE(sim.code, 0);
        // The same log with the vendor's pedal sentence instead of #MARK1TIMEA (same time: the
        // MARK1TIMEA body's GPS seconds of week - 18 s as UTC time of day).
        QFile in(path("p.nmea"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray vendor;
        for (const QByteArray &line : in.readAll().split('\n')) {
            if (!line.startsWith("#MARK1TIMEA")) {
                if (!line.isEmpty())
                    vendor += line + '\n';
                continue;
            }
            const QList<QByteArray> body = line.mid(line.indexOf(';') + 1).split(',');
            const double tod = std::fmod(body[1].toDouble() - 18.0, 86400.0);
            const int hh = int(tod / 3600), mm = int((tod - hh * 3600) / 60);
            const QByteArray text = "PXYZ,EVT," + QByteArray::number(hh).rightJustified(2, '0')
                + QByteArray::number(mm).rightJustified(2, '0')
                + QByteArray::number(tod - hh * 3600 - mm * 60, 'f', 7).rightJustified(10, '0') + ",1";
            quint8 x = 0;
            for (char c : text)
                x ^= quint8(c);
            vendor += "$" + text + "*" + QByteArray::number(x, 16).rightJustified(2, '0').toUpper() + "\r\n";
        }
        QFile vf(path("p-vendor.nmea"));
        QVERIFY(vf.open(QIODevice::WriteOnly));
        vf.write(vendor);
        vf.close();
        QFile pf(path("xyz.json"));
        QVERIFY(pf.open(QIODevice::WriteOnly));
        pf.write("{\n  \"name\": \"XYZ\",\n  \"sentences\": [ { \"tag\": \"$PXYZ,EVT\",\n"
                 "    \"time\": { \"field\": 2, \"format\": \"hhmmss\" } } ]\n}\n");
        pf.close();
        auto pedalTimes = [](const Run &r) {
            QList<double> t;
            for (const QJsonValue &v : QJsonDocument::fromJson(r.out).object()[QLatin1String("runs")].toArray())
                t.append(v.toObject()[QLatin1String("pedal_time_s")].toDouble());
            return t;
        };
        const Run ref = cli({QStringLiteral("analyze"), path("p.nmea"), QStringLiteral("--json")});
        const Run got = cli({QStringLiteral("analyze"), path("p-vendor.nmea"), QStringLiteral("--json"),
                             QStringLiteral("--receiver-profile"), path("xyz.json")});
        QCOMPARE(got.code, 0);
        const QList<double> a = pedalTimes(ref), b = pedalTimes(got);
        QCOMPARE(b.size(), 2);
        QCOMPARE(a.size(), b.size());
        for (int i = 0; i < a.size(); ++i)
            QVERIFY(qAbs(a[i] - b[i]) < 1e-6);
        // Without the profile the vendor's log has no pedal event.
        const Run none = cli({QStringLiteral("analyze"), path("p-vendor.nmea")});
        QVERIFY(none.code != 0);
        // A malformed profile: the file, its line and the key.
        QFile bad(path("bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\n  \"name\": \"XYZ\",\n  \"sentences\": [ { \"tag\": \"$PXYZ,EVT\", \"chanel\": 1,\n"
                  "    \"time\": { \"field\": 2 } } ]\n}\n");
        bad.close();
        const Run m = cli({QStringLiteral("analyze"), path("p-vendor.nmea"), QStringLiteral("--receiver-profile"),
                           path("bad.json")});
        QCOMPARE(m.code, 2);
        QVERIFY2(m.err.contains("bad.json: line 3:") && m.err.contains("chanel"), m.err.constData());
        // A profile that does not fit the log names its sentence.
        const Run unfit = cli({QStringLiteral("analyze"), path("p.nmea"), QStringLiteral("--receiver-profile"),
                               path("xyz.json")});
        QCOMPARE(unfit.code, 3);
        QVERIFY2(unfit.err.contains("no $PXYZ,EVT sentence"), unfit.err.constData());
    }

    // ---- The instrument register: --instruments, --receiver-serial, --pedal-serial ---------
    QString writeFile(const char *name, const QByteArray &bytes)
    {
        QFile f(path(name));
        if (!f.open(QIODevice::WriteOnly))
            return QString();
        f.write(bytes);
        return f.fileName();
    }

    /// The receivers given and a pedal switch of 8 N, 3 ms; `speedKmh` the receivers' speed MPE.
    static QByteArray registerJson(const QByteArray &receivers, const char *speedKmh = "0.25")
    {
        return QStringLiteral(R"({"instruments": [%1,
  {"role": "pedal_switch", "model": "PS-1", "serial": "PS001", "certificate": "CAL-P",
   "valid_until": "2099-12-31", "trigger_force_n": 8, "delay_ms": 3}]})")
            .arg(QString::fromUtf8(receivers))
            .arg(QString::fromLatin1(speedKmh))
            .toUtf8();
    }

    /// A receiver of Table 1's errors except the speed ("%1", filled by registerJson).
    static QByteArray receiver(const char *serial, const char *validUntil)
    {
        return QStringLiteral(R"(
  {"role": "receiver", "model": "RX-9", "serial": "%1", "certificate": "CAL-%1",
   "valid_until": "%2", "constellations": ["GPS", "BDS"], "frequencies": ["L1", "L5", "B1I", "B3I"],
   "mpe": {"time_s": 1e-6, "speed_kmh": %3, "position_m": 0.025, "heading_deg": 0.3}})")
                .arg(QString::fromLatin1(serial), QString::fromLatin1(validUntil),
                     QStringLiteral("%1"))
            .toUtf8();
    }

    QJsonObject analyzeJson(const QStringList &extra, int expectedCode = 0)
    {
        const Run r = cli(QStringList{QStringLiteral("analyze"), path("two.csv"),
                                      QStringLiteral("--json"), QStringLiteral("--preset"),
                                      QStringLiteral("passenger-unladen"),
                                      QStringLiteral("--vehicle-length"), QStringLiteral("4.6"),
                                      QStringLiteral("--vehicle-width"), QStringLiteral("1.8")}
                          + extra);
        if (r.code != expectedCode)
            qWarning("exit %d: %s", r.code, r.err.constData());
        return QJsonDocument::fromJson(r.out).object();
    }

    static QJsonObject checkOf(const QJsonObject &run, const char *id)
    {
        for (const QJsonValue &c : run.value(QLatin1String("checks")).toArray())
            if (c[QLatin1String("id")].toString() == QLatin1String(id))
                return c.toObject();
        return {};
    }

    static bool hasDeviation(const QJsonObject &run, const char *code, const char *check)
    {
        for (const QJsonValue &d : run.value(QLatin1String("deviations")).toArray())
            if (d[QLatin1String("code")].toString() == QLatin1String(code)
                && d[QLatin1String("check")].toString() == QLatin1String(check))
                return true;
        return false;
    }

    void instrumentsDecideWhetherTheResultIsIssued()
    {
        const QString good = writeFile("reg-good.json",
                                       registerJson(receiver("RX001", "2099-12-31")));
        const QString expired = writeFile("reg-expired.json",
                                          registerJson(receiver("RX001", "2000-01-01")));
        const QStringList quiet{QStringLiteral("--uncertainty"), QStringLiteral("none")};
        // A valid certificate: judged, and the run names its instruments.
        const QJsonArray ok = analyzeJson(quiet + QStringList{QStringLiteral("--instruments"), good})
                                  .value(QLatin1String("runs")).toArray();
        QCOMPARE(ok.size(), 2);
        for (const QJsonValue &v : ok) {
            const QJsonObject run = v.toObject();
            QCOMPARE(run.value(QLatin1String("valid")).toBool(), true);
            QCOMPARE(run.value(QLatin1String("overall")).toString(), QStringLiteral("pass"));
            QCOMPARE(checkOf(run, "instrument_calibration").value(QLatin1String("status")).toString(),
                     QStringLiteral("pass"));
            QCOMPARE(checkOf(run, "instrument_accuracy").value(QLatin1String("measured")).toDouble(),
                     1.0); // Table 1's own values
            QCOMPARE(checkOf(run, "gnss_signals").value(QLatin1String("status")).toString(),
                     QStringLiteral("pass"));
            QCOMPARE(checkOf(run, "pedal_device").value(QLatin1String("measured")).toDouble(), 0.8);
            const QJsonArray inst = run.value(QLatin1String("instruments")).toArray();
            QCOMPARE(inst.size(), 2);
            const QJsonObject rx = inst.at(0).toObject();
            QCOMPARE(rx.value(QLatin1String("role")).toString(), QStringLiteral("receiver"));
            QCOMPARE(rx.value(QLatin1String("model")).toString(), QStringLiteral("RX-9"));
            QCOMPARE(rx.value(QLatin1String("serial")).toString(), QStringLiteral("RX001"));
            QCOMPARE(rx.value(QLatin1String("certificate")).toString(), QStringLiteral("CAL-RX001"));
            QCOMPARE(rx.value(QLatin1String("valid_until")).toString(), QStringLiteral("2099-12-31"));
            QCOMPARE(rx.value(QLatin1String("status")).toString(), QStringLiteral("valid"));
            // The preparation was not answered: listed, the run stays valid.
            QVERIFY(hasDeviation(run, "not_recorded", "preparation"));
        }
        // An expired certificate: not judged, and the deviation names the check.
        const QJsonArray bad =
            analyzeJson(quiet + QStringList{QStringLiteral("--instruments"), expired})
                .value(QLatin1String("runs")).toArray();
        QCOMPARE(bad.size(), 2);
        for (const QJsonValue &v : bad) {
            const QJsonObject run = v.toObject();
            QCOMPARE(run.value(QLatin1String("valid")).toBool(), false);
            QCOMPARE(run.value(QLatin1String("overall")).toString(), QStringLiteral("not_evaluable"));
            const QJsonObject cal = checkOf(run, "instrument_calibration");
            QCOMPARE(cal.value(QLatin1String("status")).toString(), QStringLiteral("fail"));
            QCOMPARE(cal.value(QLatin1String("unit")).toString(), QStringLiteral("d"));
            QVERIFY(cal.value(QLatin1String("measured")).toDouble() < -9000); // 2000 -> 2026
            QVERIFY(cal.value(QLatin1String("detail")).toString().contains(QLatin1String("RX001")));
            QVERIFY(hasDeviation(run, "check_failed", "instrument_calibration"));
            QCOMPARE(run.value(QLatin1String("instruments")).toArray().at(0)
                         [QLatin1String("status")].toString(),
                     QStringLiteral("expired"));
        }
        // The guarded rule does not issue it either.
        const QJsonArray guarded =
            analyzeJson({QStringLiteral("--instruments"), expired, QStringLiteral("--decision"),
                         QStringLiteral("guarded")})
                .value(QLatin1String("runs")).toArray();
        QCOMPARE(guarded.at(0)[QLatin1String("overall")].toString(), QStringLiteral("not_evaluable"));
        // Without a register: the checks are not recorded, listed, and nothing fails.
        const QJsonObject none = analyzeJson(quiet);
        const QJsonObject run = none.value(QLatin1String("runs")).toArray().at(0).toObject();
        QVERIFY(!run.contains(QLatin1String("instruments")));
        QCOMPARE(run.value(QLatin1String("valid")).toBool(), true);
        for (const char *id : {"instrument_calibration", "instrument_accuracy", "gnss_signals",
                               "pedal_device", "preparation"}) {
            QCOMPARE(checkOf(run, id).value(QLatin1String("status")).toString(),
                     QStringLiteral("not_recorded"));
            QVERIFY2(hasDeviation(run, "not_recorded", id), id);
        }
        QCOMPARE(none.value(QLatin1String("budget_from_certificate")).toBool(true), false);
        // The text report lists the instruments and the checks.
        const Run text = cli({QStringLiteral("analyze"), path("two.csv"),
                              QStringLiteral("--instruments"), expired});
        QCOMPARE(text.code, 0);
        const QString t = QString::fromUtf8(text.out);
        QVERIFY2(t.contains(QLatin1String("Instruments (ISO/IEC 17025 6.4)"))
                     && t.contains(QLatin1String("serial RX001, certificate CAL-RX001"))
                     && t.contains(QLatin1String("valid until 2000-01-01: expired")),
                 qPrintable(t));
        QVERIFY2(QRegularExpression(QStringLiteral("FAIL +instrument_calibration"))
                     .match(t).hasMatch(),
                 qPrintable(t));
    }

    void receiverChosenBySerial()
    {
        // Two receivers, one expired: the log (a run CSV) names none, --receiver-serial does.
        const QString two = writeFile(
            "reg-two.json",
            registerJson(receiver("RXA", "2000-01-01") + "," + receiver("RXB", "2099-12-31")));
        const QStringList base{QStringLiteral("--uncertainty"), QStringLiteral("none"),
                               QStringLiteral("--instruments"), two};
        auto first = [](const QJsonObject &o) {
            return o.value(QLatin1String("runs")).toArray().at(0).toObject();
        };
        const QJsonObject b = first(analyzeJson(base + QStringList{QStringLiteral("--receiver-serial"),
                                                                   QStringLiteral("RXB")}));
        QCOMPARE(b.value(QLatin1String("instruments")).toArray().at(0)[QLatin1String("serial")]
                     .toString(),
                 QStringLiteral("RXB"));
        QCOMPARE(b.value(QLatin1String("valid")).toBool(), true);
        const QJsonObject a = first(analyzeJson(base + QStringList{QStringLiteral("--receiver-serial"),
                                                                   QStringLiteral("RXA")}));
        QCOMPARE(a.value(QLatin1String("valid")).toBool(), false);
        // None chosen: which receiver measured is not recorded; the run stays valid.
        const QJsonObject n = first(analyzeJson(base));
        QCOMPARE(checkOf(n, "instrument_calibration").value(QLatin1String("status")).toString(),
                 QStringLiteral("not_recorded"));
        QCOMPARE(n.value(QLatin1String("valid")).toBool(), true);
        // A serial the register does not hold: measured by an unknown instrument.
        const QJsonObject z = first(analyzeJson(base + QStringList{QStringLiteral("--receiver-serial"),
                                                                   QStringLiteral("ZZ9")}));
        const QJsonObject cal = checkOf(z, "instrument_calibration");
        QCOMPARE(cal.value(QLatin1String("status")).toString(), QStringLiteral("fail"));
        QVERIFY(cal.value(QLatin1String("detail")).toString().contains(QLatin1String("ZZ9")));
        QCOMPARE(z.value(QLatin1String("valid")).toBool(), false);
        // The pedal device by --pedal-serial: one the register lacks fails too.
        const QJsonObject p = first(analyzeJson(base + QStringList{QStringLiteral("--receiver-serial"),
                                                                   QStringLiteral("RXB"),
                                                                   QStringLiteral("--pedal-serial"),
                                                                   QStringLiteral("PS404")}));
        QVERIFY(checkOf(p, "instrument_calibration").value(QLatin1String("detail")).toString()
                    .contains(QLatin1String("PS404")));
    }

    void badRegisterExit2NamingFileAndKey()
    {
        const QString bad = writeFile(
            "reg-bad.json",
            R"({"instruments": [{"role": "receiver", "serail": "RX001"}]})");
        const Run r = cli({QStringLiteral("analyze"), path("two.csv"),
                           QStringLiteral("--instruments"), bad});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("reg-bad.json") && r.err.contains("instruments[0]")
                     && r.err.contains("serail"),
                 r.err.constData());
        const Run missing = cli({QStringLiteral("analyze"), path("two.csv"),
                                 QStringLiteral("--instruments"), path("absent.json")});
        QCOMPARE(missing.code, 2);
        QVERIFY(missing.err.contains("absent.json"));
    }

    void certificateReplacesTheBudgetUnlessGiven()
    {
        // Half Table 1's speed error: the speed_mpe input of v_a0 halves; --budget overrides.
        const QString half = writeFile("reg-half.json",
                                       registerJson(receiver("RX001", "2099-12-31"), "0.125"));
        auto speedMpe = [](const QJsonObject &o) {
            for (const QJsonValue &b : o[QLatin1String("runs")][0][QLatin1String("uncertainty")]
                                        [QLatin1String("figures")][QLatin1String("v_a0_kmh")]
                                        [QLatin1String("budget")].toArray())
                if (b[QLatin1String("input")].toString() == QLatin1String("speed_mpe"))
                    return b[QLatin1String("u")].toDouble();
            return -1.0;
        };
        const QJsonObject table1 = analyzeJson({});
        const QJsonObject cert = analyzeJson({QStringLiteral("--instruments"), half});
        QCOMPARE(cert.value(QLatin1String("budget_from_certificate")).toBool(), true);
        // u = a / sqrt(3): 0.25 km/h -> 0.1443 km/h, 0.125 km/h -> 0.0722 km/h.
        QVERIFY2(std::abs(speedMpe(table1) - 0.25 / std::sqrt(3.0)) < 1e-3,
                 qPrintable(QString::number(speedMpe(table1))));
        QVERIFY2(std::abs(speedMpe(cert) - 0.125 / std::sqrt(3.0)) < 1e-3,
                 qPrintable(QString::number(speedMpe(cert))));
        QFile bf(path("budget-default.json"));
        QVERIFY(bf.open(QIODevice::WriteOnly));
        bf.write("{}");
        bf.close();
        const QJsonObject given = analyzeJson({QStringLiteral("--instruments"), half,
                                               QStringLiteral("--budget"), bf.fileName()});
        QCOMPARE(given.value(QLatin1String("budget_from_certificate")).toBool(true), false);
        QVERIFY(std::abs(speedMpe(given) - speedMpe(table1)) < 1e-9);
    }

    /// `report --budget` with Table 1's values is a budget given, as in `analyze`: the record is
    /// evaluated with it, not with the certificate's errors.
    void reportTakesABudgetEqualToTable1AsGiven()
    {
#ifndef BRAKELAB_CLI_PRINTS_RECORD
        QSKIP("brakelab-cli built without the record painter");
#endif
        const QString half = writeFile("reg-half2.json",
                                       registerJson(receiver("RX001", "2099-12-31"), "0.125"));
        const QString budget = writeFile("budget-table1.json", "{}");
        auto report = [&](const QStringList &extra) {
            const QString json = path("report-budget.json");
            QFile::remove(json);
            const Run r = cli(QStringList{QStringLiteral("report"), path("two.csv"),
                                          QStringLiteral("-o"), path("report-budget.pdf"),
                                          QStringLiteral("--json"), json,
                                          QStringLiteral("--instruments"), half}
                              + extra);
            if (r.code != 0)
                qWarning("exit %d: %s", r.code, r.err.constData());
            QFile f(json);
            f.open(QIODevice::ReadOnly);
            // {"analysis": [one per log], "record": …}
            return QJsonDocument::fromJson(f.readAll())
                .object()[QLatin1String("analysis")][0]
                .toObject();
        };
        QCOMPARE(report({}).value(QLatin1String("budget_from_certificate")).toBool(false), true);
        QCOMPARE(report({QStringLiteral("--budget"), budget})
                     .value(QLatin1String("budget_from_certificate"))
                     .toBool(true),
                 false);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
