// SPDX-License-Identifier: GPL-3.0-or-later
// The contract of `brakelab-cli instruments` (docs/cli.md; docs/archive.md, "The instrument
// register"): add, list, show and retire end to end on an archive folder of the test's own, the
// status of each certificate on a given day, the history, the errors that name the file and the
// key, and archive verify over the register.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Run {
    int code = -1;
    QByteArray out, err;
};

const char *kRegister = R"({"instruments": [
  {"role": "receiver", "vendor": "Septentrio", "model": "AsteRx SB3", "serial": "R-3021",
   "constellations": ["GPS", "BDS"], "frequencies": ["L1", "L5", "B1I", "B3I"],
   "certificate": "JZ2026-0131", "laboratory": "NIM", "calibrated": "2026-03-01",
   "valid_until": "2027-02-28",
   "mpe": {"time_s": 1e-6, "speed_kmh": 0.1, "position_m": 0.02, "heading_deg": 0.2}},
  {"role": "pedal_switch", "model": "PS-10", "serial": "P-77", "certificate": "LX-88",
   "valid_until": "2027-01-31", "trigger_force_n": 8, "delay_ms": 3}
]})";

/// The receiver alone, with its next certificate.
const char *kRenewed = R"({"role": "receiver", "vendor": "Septentrio", "model": "AsteRx SB3",
   "serial": "R-3021", "constellations": ["GPS", "BDS"], "frequencies": ["L1", "L5", "B1I", "B3I"],
   "certificate": "JZ2027-0007", "laboratory": "NIM", "calibrated": "2027-01-10",
   "valid_until": "2028-02-29",
   "mpe": {"time_s": 1e-6, "speed_kmh": 0.1, "position_m": 0.02, "heading_deg": 0.2}})";

} // namespace

class TstCliInstruments : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QProcessEnvironment m_env;

    QString path(const QString &name) const { return m_dir.filePath(name); }
    QString db() const { return path(QStringLiteral("archive")); }

    Run cli(const QStringList &args) const
    {
        QProcess p;
        p.setProcessEnvironment(m_env);
        p.start(QStringLiteral(BRAKELAB_CLI), args);
        p.waitForFinished(120000);
        return { p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
                 p.readAllStandardOutput(), p.readAllStandardError() };
    }

    Run instruments(const QStringList &args) const
    {
        return cli(QStringList { QStringLiteral("instruments") } + args
                   + QStringList { QStringLiteral("--db"), db() });
    }

    void write(const QString &name, const QByteArray &bytes)
    {
        QFile f(path(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bytes);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_env = QProcessEnvironment::systemEnvironment();
        m_env.remove(QStringLiteral("BRAKELAB_ARCHIVE"));
        m_env.remove(QStringLiteral("BRAKELAB_STATION_KEY"));
        m_env.insert(QStringLiteral("HOME"), path(QStringLiteral("home")));
        m_env.insert(QStringLiteral("XDG_DATA_HOME"), path(QStringLiteral("home/.local/share")));
        m_env.insert(QStringLiteral("XDG_CONFIG_HOME"), path(QStringLiteral("home/.config")));
        m_env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        write(QStringLiteral("register.json"), kRegister);
        write(QStringLiteral("renewed.json"), kRenewed);
    }

    void addListShowRetire()
    {
        // Added: two new instruments; again: nothing changed.
        Run r = instruments({ QStringLiteral("add"), path(QStringLiteral("register.json")) });
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("R-3021: version 1 saved (new instrument)\n"
                                   "P-77: version 1 saved (new instrument)\n"
                                   "2 instrument versions saved, 0 unchanged\n"));
        r = instruments({ QStringLiteral("add"), path(QStringLiteral("register.json")) });
        QCOMPARE(r.code, 0);
        QCOMPARE(r.out, QByteArray("0 instrument versions saved, 2 unchanged\n"));
        // One instrument object: the receiver's next version.
        r = instruments({ QStringLiteral("add"), path(QStringLiteral("renewed.json")), QStringLiteral("--json") });
        QVERIFY2(r.code == 0, r.err.constData());
        QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QLatin1String("unchanged")).toInt(), 0);
        QJsonArray saved = o.value(QLatin1String("saved")).toArray();
        QCOMPARE(saved.size(), 1);
        QCOMPARE(saved.at(0).toObject().value(QLatin1String("serial")).toString(), QStringLiteral("R-3021"));
        QCOMPARE(saved.at(0).toObject().value(QLatin1String("version")).toInt(), 2);
        QCOMPARE(saved.at(0).toObject().value(QLatin1String("sha256")).toString().size(), 64);

        // The status on a given day: the switch's certificate ends 2027-01-31.
        r = instruments({ QStringLiteral("list"), QStringLiteral("--json"), QStringLiteral("--date"),
                          QStringLiteral("2027-02-10") });
        QVERIFY2(r.code == 0, r.err.constData());
        o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QLatin1String("date")).toString(), QStringLiteral("2027-02-10"));
        QJsonArray list = o.value(QLatin1String("instruments")).toArray();
        QCOMPARE(list.size(), 2);
        QCOMPARE(list.at(0).toObject().value(QLatin1String("serial")).toString(), QStringLiteral("R-3021"));
        QCOMPARE(list.at(0).toObject().value(QLatin1String("certificate")).toString(), QStringLiteral("JZ2027-0007"));
        QCOMPARE(list.at(0).toObject().value(QLatin1String("version")).toInt(), 2);
        QCOMPARE(list.at(0).toObject().value(QLatin1String("status")).toString(), QStringLiteral("valid"));
        QCOMPARE(list.at(1).toObject().value(QLatin1String("status")).toString(), QStringLiteral("expired"));
        // 2027-01-15: 16 days before the end of the switch's certificate (within 30: soon).
        r = instruments({ QStringLiteral("list"), QStringLiteral("--date"), QStringLiteral("2027-01-15") });
        QVERIFY2(r.code == 0, r.err.constData());
        const QStringList rows = QString::fromUtf8(r.out).split(u'\n', Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 3);
        QVERIFY(rows.at(0).startsWith(QLatin1String("ROLE")));
        QVERIFY2(rows.at(1).contains(QLatin1String("receiver")) && rows.at(1).contains(QLatin1String("AsteRx SB3"))
                     && rows.at(1).contains(QLatin1String("JZ2027-0007")) && rows.at(1).contains(QLatin1String("2028-02-29"))
                     && rows.at(1).endsWith(QLatin1String("valid")),
                 qPrintable(rows.at(1)));
        QVERIFY2(rows.at(2).contains(QLatin1String("pedal_switch")) && rows.at(2).contains(QLatin1String("P-77"))
                     && rows.at(2).endsWith(QLatin1String("expires in 16 days")),
                 qPrintable(rows.at(2)));

        // Retired: a version of its own; not twice.
        r = instruments({ QStringLiteral("retire"), QStringLiteral("P-77"), QStringLiteral("--date"),
                          QStringLiteral("2026-06-30") });
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("P-77 retired on 2026-06-30 (version 2)\n"));
        r = instruments({ QStringLiteral("retire"), QStringLiteral("P-77") });
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("the instrument P-77 was retired on 2026-06-30 already"), r.err.constData());
        r = instruments({ QStringLiteral("list"), QStringLiteral("--json"), QStringLiteral("--date"),
                          QStringLiteral("2026-07-01") });
        list = QJsonDocument::fromJson(r.out).object().value(QLatin1String("instruments")).toArray();
        QCOMPARE(list.at(1).toObject().value(QLatin1String("status")).toString(), QStringLiteral("retired"));
        QCOMPARE(list.at(1).toObject().value(QLatin1String("retired")).toString(), QStringLiteral("2026-06-30"));

        // The history of the receiver: added, then a new certificate.
        r = instruments({ QStringLiteral("show"), QStringLiteral("R-3021"), QStringLiteral("--date"),
                          QStringLiteral("2027-03-01") });
        QVERIFY2(r.code == 0, r.err.constData());
        const QString text = QString::fromUtf8(r.out);
        QVERIFY2(text.startsWith(QLatin1String("R-3021  receiver  Septentrio AsteRx SB3\n")), qPrintable(text));
        QVERIFY2(text.contains(QLatin1String("certificate: JZ2027-0007 (NIM), calibrated 2027-01-10")), qPrintable(text));
        QVERIFY2(text.contains(QLatin1String("valid until: 2028-02-29 (valid on 2027-03-01)")), qPrintable(text));
        QVERIFY2(text.contains(QLatin1String("maximum errors: time 1e-06 s, speed 0.1 km/h, position 0.02 m, heading 0.2 deg")),
                 qPrintable(text));
        const QRegularExpression v1(QStringLiteral("\n  version 1  \\d{4}-\\d\\d-\\d\\d \\d\\d:\\d\\d:\\d\\d UTC  by \\S+  added\n"));
        QVERIFY2(v1.match(text).hasMatch(), qPrintable(text));
        QVERIFY2(text.contains(QLatin1String("  changed calibrated, certificate, valid_until\n")), qPrintable(text));
        r = instruments({ QStringLiteral("show"), QStringLiteral("P-77"), QStringLiteral("--json") });
        QVERIFY2(r.code == 0, r.err.constData());
        o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QLatin1String("instrument")).toObject().value(QLatin1String("status")).toString(),
                 QStringLiteral("retired"));
        const QJsonArray history = o.value(QLatin1String("history")).toArray();
        QCOMPARE(history.size(), 2);
        QCOMPARE(history.at(0).toObject().value(QLatin1String("version")).toInt(), 1);
        QCOMPARE(history.at(1).toObject().value(QLatin1String("changed")).toArray(),
                 QJsonArray { QStringLiteral("retired") });
        QVERIFY(!history.at(1).toObject().value(QLatin1String("login")).toString().isEmpty());
        QVERIFY(history.at(1).toObject().value(QLatin1String("signed_by")).isNull());
        r = instruments({ QStringLiteral("show"), QStringLiteral("X-1") });
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("holds no instrument with the serial number X-1"), r.err.constData());

        // archive verify walks the register's chains too.
        r = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"), db() });
        QVERIFY2(r.code == 0, r.out.constData());
        QVERIFY2(r.out.contains("register: 4 instrument versions of 2 instruments, each chained to the one before\n"),
                 r.out.constData());
        r = cli({ QStringLiteral("archive"), QStringLiteral("verify"), QStringLiteral("--db"), db(),
                  QStringLiteral("--json") });
        o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QLatin1String("instrument_versions")).toInt(), 4);
        QCOMPARE(o.value(QLatin1String("instruments")).toInt(), 2);
    }

    void archiveAddReadsTheArchivesRegister()
    {
        // An archive with a register (the test above): archive add reads it for the run's
        // checks without a word on stderr, and saves the test.
        QCOMPARE(cli({ QStringLiteral("simulate"), QStringLiteral("--runs"), QStringLiteral("1"),
                       QStringLiteral("--rate"), QStringLiteral("20"), QStringLiteral("-o"),
                       path(QStringLiteral("one.csv")) })
                     .code,
                 0);
        const Run r = cli({ QStringLiteral("archive"), QStringLiteral("add"), path(QStringLiteral("one.csv")),
                            QStringLiteral("--lang"), QStringLiteral("en"), QStringLiteral("--db"), db(),
                            QStringLiteral("--preset"), QStringLiteral("passenger-unladen") });
        QVERIFY2(r.code == 0, r.err.constData());
        QCOMPARE(r.out, QByteArray("1\n"));
        QVERIFY2(!r.err.contains("instrument register"), r.err.constData());
    }

    void aBadFileIsNamedWithItsKey_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::addRow("unknown key of an instrument")
            << QByteArray(R"({"instruments": [{"role": "receiver", "serial": "A"},
                                              {"role": "force_meter", "serial": "F", "colour": "red"}]})")
            << QStringLiteral("instruments[1]: unknown key 'colour'");
        QTest::addRow("unknown key of the file")
            << QByteArray(R"({"instruments": [], "station": "x"})")
            << QStringLiteral("bad.json: register: unknown key 'station'");
        QTest::addRow("wrong type")
            << QByteArray(R"({"instruments": [{"role": "pedal_switch", "serial": "P", "trigger_force_n": "8"}]})")
            << QStringLiteral("instruments[0].trigger_force_n");
        QTest::addRow("unknown key of one instrument")
            << QByteArray(R"({"role": "receiver", "serial": "A", "mpe": {"speed": 0.1}})")
            << QStringLiteral("instrument.mpe: unknown key 'speed'");
        QTest::addRow("not JSON") << QByteArray("{\"instruments\": [") << QStringLiteral("not an instrument register");
    }

    void aBadFileIsNamedWithItsKey()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        write(QStringLiteral("bad.json"), json);
        const QString bad = path(QStringLiteral("bad.json"));
        const Run r = cli({ QStringLiteral("instruments"), QStringLiteral("add"), bad,
                            QStringLiteral("--db"), path(QStringLiteral("untouched")) });
        QCOMPARE(r.code, 3);
        const QString e = QString::fromUtf8(r.err);
        QVERIFY2(e.startsWith(QStringLiteral("brakelab-cli: %1: ").arg(bad)), qPrintable(e));
        QVERIFY2(e.contains(expected), qPrintable(e));
        // Nothing was saved: the archive was not even created.
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("untouched"))));
    }

    void usageErrors()
    {
        QCOMPARE(cli({ QStringLiteral("instruments") }).code, 2);
        Run r = cli({ QStringLiteral("instruments"), QStringLiteral("--help") });
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("retire SERIAL"));
        QCOMPARE(cli({ QStringLiteral("instruments"), QStringLiteral("lend") }).code, 2);
        QCOMPARE(instruments({ QStringLiteral("retire") }).code, 2);
        r = instruments({ QStringLiteral("retire"), QStringLiteral("R-3021"), QStringLiteral("--date"),
                          QStringLiteral("2026-13-01") });
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--date needs a date YYYY-MM-DD, not '2026-13-01'"), r.err.constData());
        QCOMPARE(instruments({ QStringLiteral("add") }).code, 2);
        // Reading an archive that is not there: an error, and none is created.
        r = cli({ QStringLiteral("instruments"), QStringLiteral("list"), QStringLiteral("--db"),
                  path(QStringLiteral("none")) });
        QCOMPARE(r.code, 3);
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("none"))));
    }
};

QTEST_GUILESS_MAIN(TstCliInstruments)
#include "tst_cli_instruments.moc"
