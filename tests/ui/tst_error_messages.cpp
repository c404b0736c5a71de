// SPDX-License-Identifier: GPL-3.0-or-later
// The messages of loading a log and of the live recorder as the operator reads them (STYLE 4: the
// core returns codes and details, the ui words them): each kind of bad file is opened in the
// main window in English and in Chinese, and its error dialog is read. In Chinese no English
// word may be left in it but format names, units and standard names.
#include "core/formats/csv_run.h"
#include "core/message.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "ui/fonts.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/live/live_panel.h"
#include "ui/main_window.h"
#include "ui/results_view.h"
#include "ui/units.h"

#include <QApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <functional>

using namespace brakelab;
using namespace brakelab::core;
using brakelab::ui::MainWindow;

namespace {

/// The Latin words a Chinese message may keep: format and protocol names, units, standards.
const QStringList kAllowed = {
    QStringLiteral("BrakeLab"),
    QStringLiteral("CSV"),
    QStringLiteral("NMEA"),
    QStringLiteral("UBX"),
    QStringLiteral("RTCM3"),
    QStringLiteral("NovAtel"),
    QStringLiteral("Unicore"),
    QStringLiteral("ASCII"),
    QStringLiteral("UTF"), // "UTF-8 编码", as Chinese texts write it
    QStringLiteral("binary"),
    QStringLiteral("VBO"),
    QStringLiteral("GNSS"),
    QStringLiteral("RTK"),
    QStringLiteral("GB"),
    QStringLiteral("T"),
    QStringLiteral("s"),
    QStringLiteral("ms"),
    QStringLiteral("Hz"),
    QStringLiteral("data"),
    QStringLiteral("brakelab"),
    QStringLiteral("run"),
    QStringLiteral("JSON"),
    QStringLiteral("SHA"),
    QStringLiteral("ISO"),
    QStringLiteral("UTF"), // UTF-8
    QStringLiteral("postgresql"),
    QStringLiteral("pgpass"),
    QStringLiteral("PGPASSWORD"),
    // Sentence and message names, and the command that still converts a log without speed.
    QStringLiteral("GGA"),
    QStringLiteral("RMC"),
    QStringLiteral("VTG"),
    QStringLiteral("BESTVEL"),
    QStringLiteral("NAV"),
    QStringLiteral("PVT"),
    QStringLiteral("cli"),
    QStringLiteral("convert"),
    // Names in the messages of reading a log: formats, blocks, logs, fields and their values.
    QStringLiteral("VBB"),
    QStringLiteral("vbb"), // the file name extension
    QStringLiteral("RTCM"), // "RTCM3" as the word pattern splits it
    QStringLiteral("VBOX"),
    QStringLiteral("SBF"),
    QStringLiteral("ExtEvent"),
    QStringLiteral("TIM"),
    QStringLiteral("TM"),
    QStringLiteral("EXTINT"),
    QStringLiteral("MARK"),
    QStringLiteral("TIME"),
    QStringLiteral("POS"),
    QStringLiteral("UNKNOWN"),
    QStringLiteral("VALID"),
    QStringLiteral("GPS"),
    QStringLiteral("UTC"),
    QStringLiteral("ZDA"),
    QStringLiteral("RELPOSNED"),
    QStringLiteral("CRC"),
    QStringLiteral("ns"),
    QStringLiteral("column"), // the VBO section "[column names]"
    QStringLiteral("names"),
    // The trigger as it is written (decel>3, Brake_Pressure_Front>2).
    QStringLiteral("decel"),
    QStringLiteral("Brake"),
    QStringLiteral("Pressure"),
    QStringLiteral("Front"),
};

/// The Latin words of `text` that a Chinese message should not hold, after the names of the
/// files and folders it rightly names.
QStringList foreignWords(QString text, const QStringList &names)
{
    for (const QString &n : names)
        text.replace(n, QStringLiteral(" ")); // "MARK" + name + "TIME" is two words, not one
    QStringList words;
    static const QRegularExpression word(QStringLiteral("[A-Za-z]+"));
    for (auto it = word.globalMatch(text); it.hasNext();) {
        const QString w = it.next().captured();
        if (!kAllowed.contains(w))
            words << w;
    }
    return words;
}

QString writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        return {};
    return path;
}

/// Opens one file in a fresh window and returns the text of the error dialog it raised.
QString loadError(const QString &path)
{
    MainWindow w;
    QStringList errors;
    w.setErrorReporter([&](const QString &, const QString &text) { errors << text; });
    QSignalSpy spy(&w, &MainWindow::loadingFinished);
    w.openFiles({path});
    if (spy.count() == 0 && !spy.wait(30000))
        return QStringLiteral("(no end of loading)");
    return errors.join(QStringLiteral("\n--\n"));
}

/// Opens one session file in a fresh window and returns the title and text it reported.
QString sessionError(const QString &path)
{
    MainWindow w;
    QStringList errors;
    w.setErrorReporter([&](const QString &t, const QString &text) { errors << t + u'\n' + text; });
    if (w.openSession(path))
        return QStringLiteral("(opened)");
    return errors.join(QStringLiteral("\n--\n"));
}

/// A session file that parses, with `change` applied to its JSON object.
QByteArray sessionJson(const std::function<void(QJsonObject &)> &change)
{
    QJsonObject source;
    source[QStringLiteral("path")] = QStringLiteral("/station/logs/lane1.csv");
    source[QStringLiteral("sha256")] = QString(64, u'a');
    source[QStringLiteral("format")] = QStringLiteral("csv");
    QJsonObject root;
    root[QStringLiteral("format")] = QStringLiteral("brakelab-session");
    root[QStringLiteral("version")] = 1;
    root[QStringLiteral("form")]
        = QJsonObject { { QStringLiteral("plate"), QStringLiteral("京A12345") } };
    root[QStringLiteral("settings")]
        = QJsonObject { { QStringLiteral("filter"), QStringLiteral("none") } };
    root[QStringLiteral("sources")] = QJsonArray { source, source };
    change(root);
    return QJsonDocument(root).toJson();
}

/// A session file whose bytes are not UTF-8: a lone 0xB1 where the plate's 京 began; `offset`
/// is its byte offset (docs/archive.md, "Limits").
QByteArray notUtf8Session(int *offset)
{
    QByteArray b = sessionJson([](QJsonObject &) {});
    const QByteArray plate = QStringLiteral("京A12345").toUtf8();
    *offset = int(b.indexOf(plate));
    b.replace(plate, QByteArray("\xB1" "A12345"));
    return b;
}

/// Replaces the value at `path` ("form", "wind_speed_ms") in `root`.
void setIn(QJsonObject &root, const QStringList &path, const QJsonValue &v)
{
    if (path.size() == 1) {
        root[path.first()] = v;
        return;
    }
    QJsonObject o = root.value(path.first()).toObject();
    setIn(o, path.mid(1), v);
    root[path.first()] = o;
}

RecordedRun simulatedRun()
{
    sim::SimConfig cfg;
    cfg.rateHz = 20;
    cfg.runs = 1;
    cfg.seed = 3;
    return sim::simulate(cfg).run;
}

} // namespace

class TstErrorMessages : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        ui::Fonts::install();
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_error_messages"));
        QSettings().clear();
        QVERIFY(m_dir.isValid());
    }

    void cleanupTestCase()
    {
        QSettings().clear();
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- Each kind of file that cannot be loaded, in both languages -------------------------
    void loadErrors_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("english"); ///< the English dialog holds this
        QTest::addColumn<QString>("chinese"); ///< the Chinese dialog holds this

        RecordedRun noPedal = simulatedRun();
        noPedal.pedalEvents.clear();
        const QByteArray csv = formats::writeRunCsv(simulatedRun(), true);
        const QByteArray ubx = sim::writeUbx(simulatedRun());

        QTest::newRow("empty file")
            << "empty.nmea" << QByteArray() << "The file is empty (0 bytes)." << "文件是空的";
        QTest::newRow("not a log")
            << "notes.txt" << QByteArray("Shopping list\nmilk, bread and some coffee\n").repeated(20)
            << "No receiver message BrakeLab can decode was found" << "未找到 BrakeLab 能解码的接收机报文";
        QTest::newRow("binary noise")
            << "noise.bin" << QByteArray(5000, '\xA5')
            << "5000 bytes: no receiver message" << "5000 字节：没有接收机报文";
        QTest::newRow("no pedal event")
            << "no_pedal.csv" << formats::writeRunCsv(noPedal, true)
            << "The log holds no brake-pedal event: connect the pedal switch"
            << "记录中没有制动踏板促动信号";
        QTest::newRow("truncated csv")
            << "cut.csv" << csv.left(csv.indexOf('\n') + 1)
            << "The run CSV has no column header line: the file is cut short."
            << "文件不完整";
        QTest::newRow("truncated ubx")
            << "cut.ubx" << ubx.left(60)
            << "3 messages rejected, 60 bytes unrecognised" << "3 条报文被拒收，60 字节无法识别";
        QTest::newRow("csv version")
            << "v2.csv" << QByteArray("# brakelab-run 2\ntime_s,east_m\n")
            << "The run CSV is of version 2" << "版本 2";
        QTest::newRow("vbo without data")
            << "head.vbo" << QByteArray("File created on 01/02/2024 @ 10:00:00\n[header]\nsatellites\ntime\n")
            << "no [data] section" << "[data]";
        QTest::newRow("nmea without position")
            << "gsv.nmea" << sim::nmeaSentence("GPGSV,1,1,01,05,40,083,46").repeated(30)
            << "No epoch with a position or speed was decoded" << "没有解码出带位置或速度的测量点";
        // RMC gives time, position and speed; the fix quality and the height come from GGA.
        QByteArray rmcOnly;
        for (const QByteArray &l : sim::writeNmea(simulatedRun()).split('\n'))
            if (!l.contains("GGA,"))
                rmcOnly += l + '\n';
        QTest::newRow("nmea without gga")
            << "rmc.nmea" << rmcOnly
            << "No GGA sentence: " << "没有 GGA 语句";
    }

    void loadErrors()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        QFETCH(QString, english);
        QFETCH(QString, chinese);
        const QString path = m_dir.filePath(name);
        QFile::remove(path);
        QVERIFY(bytes.isEmpty() ? writeFile(path, QByteArray("x")) == path && QFile(path).resize(0)
                                : writeFile(path, bytes) == path);

        ui::Language::set(QStringLiteral("en"));
        const QString en = loadError(path);
        QVERIFY2(en.startsWith(name + QStringLiteral(": ")), qPrintable(en));
        QVERIFY2(en.contains(english), qPrintable(en));

        ui::Language::set(QStringLiteral("zh_CN"));
        const QString zh = loadError(path);
        QVERIFY2(zh.contains(chinese), qPrintable(zh));
        const QStringList foreign = foreignWords(zh, {path, name});
        QVERIFY2(foreign.isEmpty(),
                 qPrintable(QStringLiteral("%1\nEnglish words: %2")
                                .arg(zh, foreign.join(QStringLiteral(", ")))));
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- What reading a log found, shown with the run, in both languages ----------------
    void decodingMessagesShownInBothLanguages()
    {
        // A simulated NMEA run with two sentences damaged (checksum) and a line of noise: the run
        // is evaluated, and the window lists the rejects with their lines.
        sim::SimConfig cfg;
        cfg.rateHz = 20;
        QByteArray nmea = sim::writeNmea(sim::simulate(cfg).run);
        QList<QByteArray> lines = nmea.split('\n');
        QVERIFY(lines.size() > 200);
        for (const int i : {100, 150}) { // one hex digit of the checksum changed
            const qsizetype star = lines[i].lastIndexOf('*');
            QVERIFY(star > 0);
            lines[i][star + 1] = lines[i].at(star + 1) == '0' ? '1' : '0';
        }
        lines.insert(120, QByteArray("~~~~ line noise ~~~~\r"));
        const QString path = writeFile(m_dir.filePath(QStringLiteral("damaged.nmea")), lines.join('\n'));
        QVERIFY(!path.isEmpty());
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            ui::Language::set(lang);
            MainWindow w;
            QSignalSpy spy(&w, &MainWindow::loadingFinished);
            w.openFiles({path});
            QVERIFY(spy.count() > 0 || spy.wait(30000));
            QString status;
            for (QLabel *l : w.statusBar()->findChildren<QLabel *>())
                status += l->text();
            QVERIFY2(status.contains(lang == QLatin1String("en") ? QStringLiteral("3 messages from reading the logs")
                                                                 : QStringLiteral("读取记录时有 3 条提示")),
                     qPrintable(status));
            const QStringList texts = w.resultsView()->decodingTexts();
            QVERIFY2(texts.size() >= 3, qPrintable(texts.join(u'\n')));
            const QString all = texts.join(u'\n');
            if (lang == QLatin1String("en")) {
                QVERIFY2(all.contains(QStringLiteral("Line 101: NMEA frame rejected: bad checksum")), qPrintable(all));
                QVERIFY2(all.contains(QStringLiteral("Line 121:")) && all.contains(QStringLiteral("unrecognised bytes skipped.")), qPrintable(all));
            } else {
                QVERIFY2(all.contains(QStringLiteral("第 101 行：NMEA 帧被拒收：校验和错误")), qPrintable(all));
                const QStringList foreign = foreignWords(all, {});
                QVERIFY2(foreign.isEmpty(), qPrintable(all + QStringLiteral("\nEnglish: ") + foreign.join(u',')));
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }

    // ---- A session file that cannot be opened, in both languages ------------------------
    void brokenSessions_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("key"); ///< the key both languages name ("" for none)
        QTest::addColumn<QString>("english"); ///< the English dialog holds this
        QTest::addColumn<QString>("chinese"); ///< the Chinese dialog holds this

        QTest::newRow("moved away")
            << QByteArray() << QString() << "could not be opened: The file does not exist"
            << "文件不存在";
        QTest::newRow("cut short") << QByteArray("{\"format\": \"brakelab-session\", \"vers")
                                   << QString() << "Byte offset 37: The file is not valid JSON"
                                   << "字节偏移 37：该文件不是有效的 JSON 文件";
        QTest::newRow("other JSON") << sessionJson([](QJsonObject &r) {
            r[QStringLiteral("format")] = QStringLiteral("gpx");
        }) << QString() << "not a BrakeLab session"
                                    << "不是 BrakeLab 会话";
        QTest::newRow("newer version")
            << sessionJson([](QJsonObject &r) { r[QStringLiteral("version")] = 99; }) << QString()
            << "The session file is of version 99"
            << "会话文件的版本为 99";
        QTest::newRow("wind as text") << sessionJson([](QJsonObject &r) {
            setIn(r, { QStringLiteral("form"), QStringLiteral("wind_speed_ms") },
                QStringLiteral("calm"));
        }) << "form.wind_speed_ms"
                                      << "form.wind_speed_ms must be a number or empty."
                                      << "form.wind_speed_ms 必须是数值或空值。";
        QTest::newRow("test time") << sessionJson([](QJsonObject &r) {
            setIn(r, { QStringLiteral("form"), QStringLiteral("test_time") },
                QStringLiteral("yesterday"));
        }) << "form.test_time"
                                   << "form.test_time is not a date and time"
                                   << "form.test_time 不是日期和时间";
        QTest::newRow("axle key")
            << sessionJson([](QJsonObject &r) {
                   setIn(r, { QStringLiteral("form"), QStringLiteral("heavy_vehicle") },
                       QJsonObject { { QStringLiteral("axles"),
                           QJsonArray { QJsonObject { { QStringLiteral("tyre_colour"), 4 } } } } });
               })
            << "form.heavy_vehicle.axles[0]"
            << "form.heavy_vehicle.axles[0] holds the unknown key 'tyre_colour'."
            << "form.heavy_vehicle.axles[0] 中有未知的键“tyre_colour”。";
        QTest::newRow("filter") << sessionJson([](QJsonObject &r) {
            setIn(r, { QStringLiteral("settings"), QStringLiteral("filter") },
                QStringLiteral("median"));
        }) << "settings.filter"
                                << "settings.filter must be one of: iso15037, none."
                                << "settings.filter 只能取以下值之一：iso15037，none。";
        QTest::newRow("trials") << sessionJson([](QJsonObject &r) {
            setIn(r, { QStringLiteral("settings"), QStringLiteral("uncertainty") },
                QJsonObject { { QStringLiteral("trials"), 2.5 } });
        }) << "settings.uncertainty.trials"
                                << "settings.uncertainty.trials must be 0 (the adaptive number of "
                                   "trials) or a whole number from 100 to 100000000."
                                << "settings.uncertainty.trials 必须为 0（自适应试验次数）或 100 至 "
                                   "100000000 之间的整数。";
        // Too few trials for a 95 % interval: the same bounds as the command line's --trials.
        QTest::newRow("ten trials") << sessionJson([](QJsonObject &r) {
            setIn(r, { QStringLiteral("settings"), QStringLiteral("uncertainty") },
                QJsonObject { { QStringLiteral("trials"), 10 } });
        }) << "settings.uncertainty.trials"
                                    << "or a whole number from 100 to 100000000."
                                    << "100 至 100000000 之间的整数";
        QTest::newRow("second log without SHA-256") << sessionJson([](QJsonObject &r) {
            QJsonArray sources = r.value(QStringLiteral("sources")).toArray();
            QJsonObject second = sources.at(1).toObject();
            second.remove(QStringLiteral("sha256"));
            sources[1] = second;
            r[QStringLiteral("sources")] = sources;
        }) << QString() << "Log file 2 of the session has no SHA-256."
                                                    << "会话中第 2 个记录文件缺少 SHA-256。";
        QTest::newRow("plate too long") << sessionJson([](QJsonObject &r) {
            setIn(r, { QStringLiteral("form"), QStringLiteral("plate") }, QString(1000000, u'A'));
        }) << "form.plate"
                                        << "Plate number has 1000000 characters: BrakeLab takes at most 20."
                                        << "号牌号码 有 1000000 个字符：BrakeLab 最多接受 20 个。";
        QTest::newRow("NUL in the operator") << sessionJson([](QJsonObject &r) {
            setIn(r, { QStringLiteral("form"), QStringLiteral("operator") },
                QStringLiteral("张伟") + QChar(u'\0'));
        }) << "form.operator"
                                             << "form.operator is not UTF-8 text without NUL characters (at byte 6)."
                                             << "form.operator 不是不含空字符的 UTF-8 文本（位于第 6 字节）。";
        int offset = 0;
        const QByteArray notUtf8 = notUtf8Session(&offset);
        QTest::newRow("not UTF-8")
            << notUtf8 << QStringLiteral("broken-not-UTF-8.brakelab")
            << QStringLiteral("is not UTF-8 text without NUL characters (at byte %1).").arg(offset)
            << QStringLiteral("不是不含空字符的 UTF-8 文本（位于第 %1 字节）。").arg(offset);
    }

    void brokenSessions()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, key);
        QFETCH(QString, english);
        QFETCH(QString, chinese);
        const QString name = QStringLiteral("broken-%1.brakelab")
                                 .arg(QString::fromLatin1(QTest::currentDataTag()))
                                 .replace(u' ', u'-');
        const QString path = m_dir.filePath(name);
        if (!bytes.isNull())
            QCOMPARE(writeFile(path, bytes), path);

        ui::Language::set(QStringLiteral("en"));
        const QString en = sessionError(path);
        QVERIFY2(en.contains(english), qPrintable(en));
        QVERIFY2(en.contains(path), qPrintable(en));

        ui::Language::set(QStringLiteral("zh_CN"));
        const QString zh = sessionError(path);
        QVERIFY2(zh.contains(chinese), qPrintable(zh));
        QVERIFY2(zh.contains(path), qPrintable(zh));
        QStringList names { path };
        if (!key.isEmpty())
            names << key;
        // The values the file may take are keys too ("iso15037, none").
        names << QStringLiteral("iso15037") << QStringLiteral("none")
              << QStringLiteral("tyre_colour");
        const QStringList foreign = foreignWords(zh, names);
        QVERIFY2(foreign.isEmpty(),
            qPrintable(QStringLiteral("%1\nEnglish words: %2")
                           .arg(zh, foreign.join(QStringLiteral(", ")))));
        ui::Language::set(QStringLiteral("en"));
    }

    /// The dialog of a broken session file as the operator sees it; with BRAKELAB_SHOT_DIR set,
    /// grabbed to PNG in both languages.
    void sessionDialogAsShown()
    {
        const QString path = writeFile(
            m_dir.filePath(QStringLiteral("lane1-0915.brakelab")), sessionJson([](QJsonObject &r) {
                setIn(r, { QStringLiteral("form"), QStringLiteral("wind_speed_ms") },
                    QStringLiteral("2 m/s"));
            }));
        QVERIFY(!path.isEmpty());
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            ui::Language::set(lang);
            MainWindow w;
            w.resize(1366, 768);
            w.show();
            QTimer::singleShot(0, &w, [&w, path] { w.openSession(path); });
            QMessageBox *box = nullptr;
            for (int i = 0; i < 100 && !box; ++i) {
                QTest::qWait(20);
                for (QWidget *tw : QApplication::topLevelWidgets())
                    if (auto *b = qobject_cast<QMessageBox *>(tw); b && b->isVisible())
                        box = b;
            }
            QVERIFY(box);
            const QString text = box->text();
            QVERIFY2(text.contains(QStringLiteral("form.wind_speed_ms")), qPrintable(text));
            if (lang != QLatin1String("en")) {
                const QStringList foreign = foreignWords(
                    text + box->windowTitle(), { path, QStringLiteral("form.wind_speed_ms") });
                QVERIFY2(foreign.isEmpty(), qPrintable(text + u'\n' + foreign.join(u' ')));
            }
            const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
            if (!shots.isEmpty()) {
                QCoreApplication::processEvents();
                box->grab().save(
                    QDir(shots).filePath(QStringLiteral("session_error_%1.png").arg(lang)));
            }
            box->close();
        }
        ui::Language::set(QStringLiteral("en"));
    }

    /// The dialogs of a session file above the limits (a plate of 1 000 000 characters, bytes
    /// that are not UTF-8); with BRAKELAB_SHOT_DIR set, grabbed to PNG in both languages.
    void limitDialogsAsShown()
    {
        int offset = 0;
        const QString tooLong = writeFile(
            m_dir.filePath(QStringLiteral("lane2-1030.brakelab")), sessionJson([](QJsonObject &r) {
                setIn(r, { QStringLiteral("form"), QStringLiteral("plate") }, QString(1000000, u'A'));
            }));
        const QString notUtf8
            = writeFile(m_dir.filePath(QStringLiteral("lane2-1045.brakelab")), notUtf8Session(&offset));
        QVERIFY(!tooLong.isEmpty() && !notUtf8.isEmpty());
        for (const QString &lang : { QStringLiteral("en"), QStringLiteral("zh_CN") }) {
            for (const auto &[path, shot] : { std::pair { tooLong, "too_long" }, std::pair { notUtf8, "not_utf8" } }) {
                ui::Language::set(lang);
                MainWindow w;
                w.resize(1366, 768);
                w.show();
                QTimer::singleShot(0, &w, [&w, path] { w.openSession(path); });
                QMessageBox *box = nullptr;
                for (int i = 0; i < 200 && !box; ++i) {
                    QTest::qWait(20);
                    for (QWidget *tw : QApplication::topLevelWidgets())
                        if (auto *b = qobject_cast<QMessageBox *>(tw); b && b->isVisible())
                            box = b;
                }
                QVERIFY(box);
                const QString text = box->text();
                const bool zh = lang != QLatin1String("en");
                if (QLatin1String(shot) == QLatin1String("too_long"))
                    QVERIFY2(text.contains(zh ? QStringLiteral("号牌号码 有 1000000 个字符：BrakeLab 最多接受 20 个。")
                                              : QStringLiteral("Plate number has 1000000 characters: BrakeLab takes at most 20.")),
                             qPrintable(text));
                else
                    QVERIFY2(text.contains(zh ? QStringLiteral("（位于第 %1 字节）").arg(offset)
                                              : QStringLiteral("(at byte %1)").arg(offset)),
                             qPrintable(text));
                if (zh) {
                    const QStringList foreign = foreignWords(
                        text + box->windowTitle(),
                        { path, QFileInfo(path).fileName(), QStringLiteral("form.plate") });
                    QVERIFY2(foreign.isEmpty(), qPrintable(text + u'\n' + foreign.join(u' ')));
                }
                const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
                if (!shots.isEmpty()) {
                    QCoreApplication::processEvents();
                    box->grab().save(QDir(shots).filePath(
                        QStringLiteral("session_%1_%2.png").arg(QLatin1String(shot), lang)));
                }
                box->close();
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }

    /// The dialog itself (the default reporter: a QMessageBox), several bad files at once, as the
    /// operator sees it; with BRAKELAB_SHOT_DIR set, grabbed to PNG in both languages.
    void dialogAsShown()
    {
        RecordedRun noPedal = simulatedRun();
        noPedal.pedalEvents.clear();
        const QStringList paths{
            writeFile(m_dir.filePath(QStringLiteral("no_pedal_event.csv")),
                      formats::writeRunCsv(noPedal, true)),
            writeFile(m_dir.filePath(QStringLiteral("photo.jpg")), QByteArray(3000, '\xA5')),
            writeFile(m_dir.filePath(QStringLiteral("cut_short.csv")),
                      QByteArrayLiteral("# brakelab-run 1\n")),
        };
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            ui::Language::set(lang);
            MainWindow w;
            w.resize(1366, 768);
            w.show();
            QSignalSpy spy(&w, &MainWindow::loadingFinished);
            w.openFiles(paths);
            QVERIFY(spy.count() > 0 || spy.wait(30000));
            QMessageBox *box = nullptr;
            for (int i = 0; i < 50 && !box; ++i) {
                for (QWidget *tw : QApplication::topLevelWidgets())
                    if (auto *b = qobject_cast<QMessageBox *>(tw); b && b->isVisible())
                        box = b;
                if (!box)
                    QTest::qWait(20);
            }
            QVERIFY(box);
            const QString text = box->text();
            if (lang == QLatin1String("en")) {
                QVERIFY2(text.contains(QStringLiteral("no brake-pedal event")), qPrintable(text));
            } else {
                QVERIFY2(text.contains(QStringLiteral("制动踏板促动信号")), qPrintable(text));
                const QStringList foreign = foreignWords(
                    text + box->windowTitle(),
                    {QStringLiteral("no_pedal_event.csv"), QStringLiteral("photo.jpg"),
                     QStringLiteral("cut_short.csv")});
                QVERIFY2(foreign.isEmpty(), qPrintable(text + u'\n' + foreign.join(u' ')));
            }
            const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
            if (!shots.isEmpty()) {
                QCoreApplication::processEvents();
                box->grab().save(QDir(shots).filePath(QStringLiteral("load_error_%1.png").arg(lang)));
                w.grab().save(QDir(shots).filePath(QStringLiteral("load_window_%1.png").arg(lang)));
            }
            box->close();
        }
        ui::Language::set(QStringLiteral("en"));
    }

    void missingFile()
    {
        const QString path = m_dir.filePath(QStringLiteral("gone.ubx"));
        ui::Language::set(QStringLiteral("en"));
        QVERIFY2(loadError(path).contains(QStringLiteral("The file does not exist")),
                 qPrintable(loadError(path)));
        ui::Language::set(QStringLiteral("zh_CN"));
        const QString zh = loadError(path);
        QVERIFY2(zh.contains(QStringLiteral("文件不存在")), qPrintable(zh));
        QVERIFY2(foreignWords(zh, {path, QStringLiteral("gone.ubx")}).isEmpty(), qPrintable(zh));
        ui::Language::set(QStringLiteral("en"));
    }

    /// Every code has its words in both languages, Chinese ones without English words.
    void everyCodeTranslated()
    {
        const QStringList args{QStringLiteral("/tmp/x"), QStringLiteral("7")};
        for (int c = 1; c < kMessageCodeCount; ++c) {
            const auto code = MessageCode(c);
            ui::Language::set(QStringLiteral("en"));
            const QString en = ui::Labels::message(code, args);
            ui::Language::set(QStringLiteral("zh_CN"));
            const QString zh = ui::Labels::message(code, args);
            QVERIFY2(!en.isEmpty() && !messageText(code, args).isEmpty(), qPrintable(QString::number(c)));
            QVERIFY2(zh != en, qPrintable(en));
            QVERIFY2(foreignWords(zh, {args[0]}).isEmpty(), qPrintable(zh));
        }
        ui::Language::set(QStringLiteral("en"));
    }

    /// The CLI and the JSON keep the core's English: the same words as before.
    void coreKeepsItsEnglish()
    {
        const Error e = Error::coded(ErrorCode::NotEvaluable, MessageCode::NoPedalEvent);
        QCOMPARE(e.detail, QStringLiteral("the log holds no brake-pedal event: connect the pedal "
                                          "switch to the receiver's event input (GB/T 44415-2024 "
                                          "5.4.2.4). To evaluate this log anyway, start the runs "
                                          "with --trigger CHANNEL>VALUE (the log has no further "
                                          "channel) or --trigger decel>VALUE (the deceleration in "
                                          "m/s^2); such runs are listed as a deviation"));
        // With channels, it names them (the real race car log: Brake_Pressure_Front).
        QVERIFY(Error::coded(ErrorCode::NotEvaluable, MessageCode::NoPedalEvent,
                             {QStringLiteral("Engine_Speed"), QStringLiteral("Brake_Pressure_Front")})
                    .detail.contains(QLatin1String("channels in the log: Engine_Speed, "
                                                   "Brake_Pressure_Front")));
        StreamSummary s;
        s.bytes = 100;
        s.rejected = 1;
        s.unrecognisedBytes = 4;
        s.frames = {{QStringLiteral("NMEA"), 3}};
        QCOMPARE(Error::coded(ErrorCode::Format, MessageCode::StreamNotALog, s.toArgs()).detail,
                 QStringLiteral("not a receiver log BrakeLab understands (100 bytes: 3 NMEA; 1 "
                                "rejected, 4 bytes unrecognised)"));
    }

    // ---- The live recorder's messages ------------------------------------------------------
    void liveRunNotEvaluable()
    {
        live::LiveNotice n;
        n.kind = live::LiveNotice::Kind::RunNotEvaluable;
        n.run = 3;
        n.error = Error::coded(ErrorCode::NoData, MessageCode::TooFewUsableEpochs);
        n.detail = QStringLiteral("run 3 (pedal at 12.000 s) could not be evaluated: ")
            + n.error.toString();
        ui::Language::set(QStringLiteral("en"));
        const ui::Units units;
        QCOMPARE(ui::LivePanel::noticeText(n, units),
                 QStringLiteral("Run 3 could not be evaluated: The log holds fewer than two epochs "
                                "with time, position and speed."));
        ui::Language::set(QStringLiteral("zh_CN"));
        const QString zh = ui::LivePanel::noticeText(n, units);
        QVERIFY2(zh.contains(QStringLiteral("第 3 次制动")), qPrintable(zh));
        QVERIFY2(foreignWords(zh, {}).isEmpty(), qPrintable(zh));
        ui::Language::set(QStringLiteral("en"));
    }

    void liveJournalError()
    {
        const QString dir = m_dir.filePath(QStringLiteral("rec-1"));
        live::LiveStatus st;
        st.connection = live::ConnectionState::Failed;
        st.portName = QStringLiteral("/dev/ttyS9");
        st.fault = Error::coded(ErrorCode::Io, MessageCode::JournalExists, {dir});
        st.detail = st.fault.detail;
        for (const QString &lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            ui::Language::set(lang);
            ui::LivePanel panel;
            panel.showStatus(st);
            const QString row = panel.itemText(ui::LivePanel::Item::Connection);
            if (lang == QLatin1String("en")) {
                QVERIFY2(row.contains(QStringLiteral("already holds a recording")), qPrintable(row));
            } else {
                QVERIFY2(row.contains(QStringLiteral("已有一次记录")), qPrintable(row));
                QVERIFY2(foreignWords(row, {dir, st.portName}).isEmpty(), qPrintable(row));
            }
        }
        ui::Language::set(QStringLiteral("en"));
    }
};

QTEST_MAIN(TstErrorMessages)
#include "tst_error_messages.moc"
