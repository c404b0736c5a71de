// SPDX-License-Identifier: GPL-3.0-or-later
// The inspection record (GB/T 44415-2024 Annex A Table A.1) as PDF, headless: simulated runs are
// written with the core's simulator, evaluated into a session, painted by RecordPainter and read
// back with poppler-utils (pdftotext, pdffonts, pdfinfo; skipped when missing). `brakelab-cli
// report` and `verify` are run as a user would.
#include "core/analysis/limits.h"
#include "tests/test_support.h"
#include "core/formats/csv_run.h"
#include "core/formats/log_reader.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"
#include "ui/language.h"
#include "ui/load_worker.h"
#include "ui/report/record_painter.h"
#include "ui/report/report_actions.h"

#include <QAction>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QPainter>
#include <QPdfWriter>
#include <QPrinter>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace brakelab;
using namespace brakelab::core;

namespace {

QString writeRuns(const QTemporaryDir &dir, const QString &name, int runs, quint64 seed)
{
    sim::SimConfig cfg;
    cfg.rateHz = 50;
    cfg.runs = runs;
    cfg.seed = seed;
    const QByteArray bytes = formats::writeRunCsv(sim::simulate(cfg).run, true);
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        return {};
    return path;
}

InspectionForm fullForm()
{
    InspectionForm f;
    f.plate = QStringLiteral("鄂A·12345");
    f.vin = QStringLiteral("LSVAB4187E2012345");
    f.makeModel = QStringLiteral("大众 SVW7183");
    f.transmission = QStringLiteral("manual");
    f.vehicleLengthM = 4.6;
    f.vehicleWidthM = 1.8;
    f.testSite = QStringLiteral("1 号试验道");
    f.testTime = QDateTime(QDate(2026, 1, 6), QTime(15, 33));
    f.ambientTempC = 12.5;
    f.windSpeedMps = 1.2;
    f.humidityPct = 60;
    f.presetId = QStringLiteral("passenger-unladen");
    f.operatorName = QStringLiteral("张伟");
    return f;
}

bool addFile(Session &s, const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    const QByteArray bytes = f.readAll();
    auto r = formats::readLogData(bytes, path, s.readOptions(formats::LogFormat::Auto));
    if (!r)
        return false;
    SessionSource src;
    src.path = path;
    src.sha256Hex = sha256Hex(bytes);
    src.sizeBytes = bytes.size();
    src.log = std::move(r).value();
    s.addSource(std::move(src));
    return true;
}

QString tool(const char *name)
{
    return QStandardPaths::findExecutable(QString::fromLatin1(name));
}

#define REQUIRE_POPPLER()                                                                          \
    if (tool("pdftotext").isEmpty() || tool("pdffonts").isEmpty() || tool("pdfinfo").isEmpty())    \
        QSKIP("poppler-utils (pdftotext, pdffonts, pdfinfo) not installed; skipped");

QString run(const QString &program, const QStringList &args, int *exitCode = nullptr)
{
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(120000)) {
        p.kill();
        p.waitForFinished();
        if (exitCode)
            *exitCode = -1;
        return {};
    }
    if (exitCode)
        *exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    return QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
}

QString squeezed(QString s)
{
    s.remove(QRegularExpression(QStringLiteral("\\s+")));
    return s;
}

QString pdfText(const QString &pdf)
{
    return run(tool("pdftotext"),
        { QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-") });
}

int pdfPages(const QString &pdf)
{
    const QString info = run(tool("pdfinfo"), { pdf });
    const auto m = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

int cli(const QStringList &args, QString *output = nullptr)
{
    int code = -1;
    const QString o = run(QStringLiteral(BRAKELAB_CLI), args, &code);
    if (output)
        *output = o;
    return code;
}

} // namespace

class TestRecordPdf : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void tableA1Text_data();
    void tableA1Text();
    void fontsEmbedded();
    void pageCounts();
    void annexPagesAndDeviations_data();
    void annexPagesAndDeviations();
    void laneDepartureBox();
    void summaryStatistics();
    void exportsWithoutDialogs();
    void cliReportAndVerify();
    void cliReportAndVerifyWithReceiverProfile();
    void verifyRefutesEditedRecord();
    void verifyChecksTheSeal();
    void desktopSealsWithPreferencesKey();
    void verifyAcceptsGuiLoadedNmea();
    void environmentOutOfRangeRecordInvalid_data();
    void environmentOutOfRangeRecordInvalid();
    void recordNumbers();
    void amendmentAndVoidPrinted_data();
    void amendmentAndVoidPrinted();
    void chineseRecordWithoutEnglish();
    void trajectoryChartHasLegend();
    void verifyConfirmsARecordOfLayout3();
    void verifyConfirmsARecordMadeBeforeRecordNumbers();
    void realStopAtAnotherNominalSpeed_data();
    void realStopAtAnotherNominalSpeed();
    void receiverNamedInTableA1_data();
    void receiverNamedInTableA1();
    void triggerRunPrinted_data();
    void triggerRunPrinted();
    void instrumentsAndPreparationPrinted_data();
    void instrumentsAndPreparationPrinted();

private:
    QTemporaryDir m_dir;
};

void TestRecordPdf::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTest"));
    QVERIFY(m_dir.isValid());
    // brakelab-cli runs as a child: its Preferences (a station key there would seal every
    // record) and the environment's key are the test's own.
    qputenv("XDG_CONFIG_HOME", m_dir.filePath(QStringLiteral("config")).toUtf8());
    qunsetenv("BRAKELAB_STATION_KEY");
}

void TestRecordPdf::tableA1Text_data()
{
    QTest::addColumn<QString>("lang");
    QTest::addColumn<QStringList>("labels");
    // Every label of GB/T 44415-2024 Table A.1, as the standard prints it.
    QTest::newRow("zh_CN")
        << QStringLiteral("zh_CN")
        << QStringList { QStringLiteral("表 A.1 检验记录"), QStringLiteral("车辆信息"),
               QStringLiteral("号牌号码/车辆识别代号 (VIN)"), QStringLiteral("厂牌型号"),
               QStringLiteral("变速器类型"), QStringLiteral("车辆尺寸"), QStringLiteral("长:"),
               QStringLiteral("宽:"), QStringLiteral("测试条件"), QStringLiteral("试验地点"),
               QStringLiteral("日期"), QStringLiteral("2026年01月06日15时33分"),
               QStringLiteral("环境温度"), QStringLiteral("风速"), QStringLiteral("名义制动初速度"),
               QStringLiteral("车道规定宽度"), QStringLiteral("检验结果"),
               QStringLiteral("制动初速度"), QStringLiteral("制动距离"),
               QStringLiteral("制动协调时间"), QStringLiteral("充分发出的平均减速度"),
               QStringLiteral("横摆角"), QStringLiteral("侧向路径偏离"),
               QStringLiteral("车身出线量"), QStringLiteral("出线"), QStringLiteral("名义制动距离"),
               QStringLiteral("检验员"), QStringLiteral("审核员"),
               QStringLiteral("第 1 页 共 6 页"), QStringLiteral("不确定度分量"),
               QStringLiteral("判定规则") };
    QTest::newRow("en")
        << QStringLiteral("en")
        << QStringList { QStringLiteral("Table A.1 Inspection record"),
               QStringLiteral("Vehicle information"),
               QStringLiteral("Plate number / vehicle identification number (VIN)"),
               QStringLiteral("Make and model"), QStringLiteral("Transmission"),
               QStringLiteral("Vehicle dimensions"), QStringLiteral("Length:"),
               QStringLiteral("Width:"), QStringLiteral("Test conditions"),
               QStringLiteral("Test site"), QStringLiteral("Date and time"),
               QStringLiteral("2026-01-06 15:33"), QStringLiteral("Ambient temperature"),
               QStringLiteral("Wind speed"), QStringLiteral("Nominal initial braking speed"),
               QStringLiteral("Prescribed lane width"), QStringLiteral("Test results"),
               QStringLiteral("Initial braking speed"), QStringLiteral("Braking distance"),
               QStringLiteral("Brake coordination time"),
               QStringLiteral("Mean fully developed deceleration"), QStringLiteral("Yaw angle"),
               QStringLiteral("Lateral path deviation"), QStringLiteral("Body lane departure"),
               QStringLiteral("Out of lane"), QStringLiteral("Nominal braking distance"),
               QStringLiteral("Operator:"), QStringLiteral("Reviewer:"),
               QStringLiteral("Page 1 of 6"),
               QStringLiteral("Uncertainty budget (contribution of each input to u)"),
               QStringLiteral("Decision rule") };
}

void TestRecordPdf::tableA1Text()
{
    REQUIRE_POPPLER();
    QFETCH(QString, lang);
    QFETCH(QStringList, labels);
    ui::Language::set(lang);
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, writeRuns(m_dir, QStringLiteral("one_%1.csv").arg(lang), 1, 11)));
    s.evaluate();
    QCOMPARE(int(s.runs().size()), 1);
    const InspectionRecord rec = buildInspectionRecord(s,
        RecordMetadata { QStringLiteral("Station 7"), QStringLiteral("李娜") }, lang,
        QDateTime(QDate(2026, 1, 6), QTime(9, 0), Qt::UTC));
    const QString pdf = m_dir.filePath(QStringLiteral("table_%1.pdf").arg(lang));
    QString error;
    QVERIFY2(ui::RecordPainter(rec).writePdf(pdf, &error), qPrintable(error));
    const QString text = squeezed(pdfText(pdf));
    QVERIFY(!text.isEmpty());
    for (const QString &l : labels)
        QVERIFY2(text.contains(squeezed(l)), qPrintable(QStringLiteral("label missing: ") + l));

    // The core's figures at the printed precision, with their units.
    const BrakeRunResult &r = *s.run(s.runs().front());
    auto fixed = [](double v, int d) { return QString::number(v, 'f', d); };
    // Each with its expanded uncertainty, rounded up at the printed digit (GUM 7.2.6).
    auto withU = [&](double v, UncertainFigure f, int d, double scale) {
        const double U = r.uncertainty.figures[std::size_t(f)].U * scale;
        const double p = std::pow(10.0, d);
        return canonicalNumber(v, d) + QStringLiteral("±") + fixed(std::ceil(U * p - 1e-6) / p, d);
    };
    const QStringList figures { withU(r.vA0Mps * 3.6, UncertainFigure::InitialSpeed, 1, 3.6) + QStringLiteral("km/h"),
        withU(r.brakingDistanceM, UncertainFigure::BrakingDistance, 2, 1) + QStringLiteral("m"),
        withU(r.coordinationTimeS, UncertainFigure::CoordinationTime, 2, 1) + QStringLiteral("s"),
        withU(r.mfddMps2, UncertainFigure::Mfdd, 2, 1) + QStringLiteral("m/s²"),
        withU(r.yawDeg, UncertainFigure::Yaw, 1, 1) + QStringLiteral("°"),
        withU(r.lateralDeviationM, UncertainFigure::LateralDeviation, 2, 1) + QStringLiteral("m"),
        withU(r.laneDepartureM, UncertainFigure::LaneDeparture, 2, 1) + QStringLiteral("m"),
        withU(r.correctedDistanceM, UncertainFigure::CorrectedDistance, 2, 1) + QStringLiteral("m"),
        // Form values and the conditions used.
        QStringLiteral("4600mm"), QStringLiteral("1800mm"), QStringLiteral("12.5°C"),
        QStringLiteral("1.2m/s"), fixed(r.nominalSpeedMps * 3.6, 1) + QStringLiteral("km/h"),
        fixed(r.laneWidthM, 2) + QStringLiteral("m"), QStringLiteral("鄂A·12345"),
        QStringLiteral("LSVAB4187E2012345"), QStringLiteral("大众SVW7183"),
        QStringLiteral("Station7"), QStringLiteral("张伟"), QStringLiteral("李娜"),
        // Traceability: raw-log and results hashes, version.
        QString::fromLatin1(s.sources().front().sha256Hex), QString::fromLatin1(rec.resultsSha256),
        QStringLiteral("BrakeLab" BRAKELAB_VERSION) };
    for (const QString &f : figures)
        QVERIFY2(text.contains(f), qPrintable(QStringLiteral("figure missing: ") + f));
    for (double v : { r.vA0Mps, r.brakingDistanceM, r.coordinationTimeS, r.mfddMps2, r.yawDeg,
             r.lateralDeviationM, r.laneDepartureM, r.correctedDistanceM })
        QVERIFY(std::isfinite(v));
    // The processing used is printed.
    QVERIFY(text.contains(QStringLiteral("ISO15037-2")));
}

void TestRecordPdf::fontsEmbedded()
{
    REQUIRE_POPPLER();
    for (const QString &lang : { QStringLiteral("zh_CN"), QStringLiteral("en") }) {
        ui::Language::set(lang);
        Session s;
        s.form = fullForm();
        QVERIFY(addFile(s, writeRuns(m_dir, QStringLiteral("fonts_%1.csv").arg(lang), 1, 3)));
        s.evaluate();
        const InspectionRecord rec = buildInspectionRecord(s, {}, lang, {});
        const QString pdf = m_dir.filePath(QStringLiteral("fonts_%1.pdf").arg(lang));
        QVERIFY(ui::RecordPainter(rec).writePdf(pdf));
        const QStringList lines = run(tool("pdffonts"), { pdf }).split(u'\n', Qt::SkipEmptyParts);
        QVERIFY(lines.size() >= 3); // header, rule, at least one font
        bool cjk = false;
        for (qsizetype i = 2; i < lines.size(); ++i) {
            // name type... encoding emb sub uni object ID: "emb" is the 4th field from the end
            // but three fields before the object number.
            const QStringList f = lines.at(i).simplified().split(u' ');
            QVERIFY2(f.size() >= 6, qPrintable(lines.at(i)));
            QVERIFY2(f.at(f.size() - 5) == QLatin1String("yes"),
                qPrintable(QStringLiteral("font not embedded: ") + lines.at(i)));
            const QString name = f.first();
            if (name.contains(QLatin1String("WenQuanYi")) || name.contains(QLatin1String("CJK"))
                || name.contains(QLatin1String("SourceHan")))
                cjk = true;
        }
        if (ui::RecordPainter::cjkFamilies().isEmpty())
            QSKIP("no CJK font installed (fonts-wqy-microhei or fonts-noto-cjk)");
        QVERIFY2(cjk, "no embedded CJK font");
    }
}

void TestRecordPdf::pageCounts()
{
    REQUIRE_POPPLER();
    ui::Language::set(QStringLiteral("zh_CN"));
    struct Case {
        QList<int> runsPerFile;
        int pages;
    };
    // Per run: Table A.1, checks, charts, the uncertainty budget; then the instruments and
    // preparation, and the summary.
    const QList<Case> cases { { { 1 }, 6 }, { { 3 }, 14 }, { { 1, 2 }, 14 } };
    int k = 0;
    for (const Case &c : cases) {
        Session s;
        s.form = fullForm();
        for (int runs : c.runsPerFile) {
            ++k;
            QVERIFY(addFile(
                s, writeRuns(m_dir, QStringLiteral("pages_%1.csv").arg(k), runs, quint64(20 + k))));
        }
        s.evaluate();
        const InspectionRecord rec = buildInspectionRecord(s, {}, QStringLiteral("zh_CN"), {});
        const ui::RecordPainter painter(rec);
        QCOMPARE(painter.pageCount(), c.pages);
        const QString pdf = m_dir.filePath(QStringLiteral("pages_%1.pdf").arg(k));
        QVERIFY(painter.writePdf(pdf));
        QCOMPARE(pdfPages(pdf), c.pages);
        // Every page carries "第 i 页 共 N 页".
        const QStringList pages = pdfText(pdf).split(u'\f', Qt::SkipEmptyParts);
        for (int i = 1; i <= c.pages; ++i)
            QVERIFY(
                squeezed(pages.at(i - 1))
                    .contains(squeezed(QStringLiteral("第 %1 页 共 %2 页").arg(i).arg(c.pages))));
    }
}

void TestRecordPdf::laneDepartureBox()
{
    // A lane narrower than the car: Δd > 0 and the 出线 box is ticked; a wide lane: not.
    for (double lane : { 1.9, 3.5 }) {
        Session s;
        s.form = fullForm();
        s.form.laneWidthM = lane;
        QVERIFY(addFile(s, writeRuns(m_dir, QStringLiteral("lane_%1.csv").arg(lane), 1, 5)));
        s.evaluate();
        const InspectionRecord rec = buildInspectionRecord(s, {}, QStringLiteral("en"), {});
        QCOMPARE(int(rec.runs.size()), 1);
        const double dd = rec.runs.front().result->laneDepartureM;
        QVERIFY(std::isfinite(dd));
        QCOMPARE(rec.runs.front().laneDeparted, dd > 0);
        QCOMPARE(rec.runs.front().laneDeparted, lane < 2.0);
        QCOMPARE(rec.resultsJson()[QLatin1String("runs")]
                     .toArray()
                     .at(0)
                     .toObject()[QLatin1String("lane_departed")]
                     .toBool(),
            lane < 2.0);
    }
}

void TestRecordPdf::summaryStatistics()
{
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, writeRuns(m_dir, QStringLiteral("summary.csv"), 3, 9)));
    s.evaluate();
    const InspectionRecord rec = buildInspectionRecord(s, {}, QStringLiteral("en"), {});
    QCOMPARE(int(rec.runs.size()), 3);
    std::vector<double> xs;
    for (const RecordRun &r : rec.runs) {
        QVERIFY(r.result->valid);
        xs.push_back(r.result->brakingDistanceM);
    }
    const double mean = (xs[0] + xs[1] + xs[2]) / 3;
    double ss = 0;
    for (double x : xs)
        ss += (x - mean) * (x - mean);
    const RecordStatistic &st = rec.summary[std::size_t(RecordFigure::BrakingDistance)];
    QCOMPARE(st.count, 3);
    QVERIFY(std::abs(st.mean - mean) < 1e-12);
    QVERIFY(std::abs(st.stddev - std::sqrt(ss / 2)) < 1e-12);
    QCOMPARE(canonicalNumber(-0.001, 2), QStringLiteral("0.00"));
    QCOMPARE(canonicalNumber(kNaN, 2), QString());
}

void TestRecordPdf::exportsWithoutDialogs()
{
    ui::Language::set(QStringLiteral("en"));
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, writeRuns(m_dir, QStringLiteral("export.csv"), 2, 13)));
    s.evaluate();
    ui::ReportActions actions(nullptr);
    QVERIFY(actions.exportPdfAction() && !actions.exportPdfAction()->isEnabled());
    actions.setSession(&s);
    QVERIFY(actions.printAction()->isEnabled());
    QString written;
    actions.setFileNameProvider([&](const QString &, const QString &suggested, const QString &) {
        written = m_dir.filePath(suggested);
        return written;
    });
    actions.exportCsvAction()->trigger();
    QVERIFY(written.endsWith(QLatin1String(".csv")));
    QFile csv(written);
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csv.readAll().split('\n');
    QVERIFY(lines.at(1).startsWith("run,source,source_sha256"));
    QCOMPARE(lines.size(), 2 + 2 + 1); // comment, header, 2 runs, final newline
    const BrakeRunResult &r0 = *s.run(s.runs().front());
    QVERIFY(lines.at(2).contains(QByteArray::number(r0.brakingDistanceM, 'f', 2)));

    actions.exportJsonAction()->trigger();
    QFile json(written);
    QVERIFY(json.open(QIODevice::ReadOnly));
    const QJsonObject o = QJsonDocument::fromJson(json.readAll()).object();
    QCOMPARE(o[QLatin1String("record")].toObject()[QLatin1String("format")].toString(),
        QStringLiteral("brakelab-record"));
    QCOMPARE(o[QLatin1String("analysis")].toArray().size(), 1);

    actions.exportPdfAction()->trigger();
    QVERIFY(written.endsWith(QLatin1String(".pdf")));
    QFile pdf(written);
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray embedded = extractRecordJson(pdf.readAll());
    QVERIFY(!embedded.isEmpty());
    auto e = parseRecordJson(embedded);
    QVERIFY(e.ok());
    QCOMPARE(e->sources.size(), std::size_t(1));
    QCOMPARE(e->sources.front().sha256Hex, s.sources().front().sha256Hex);
    QCOMPARE(e->form, s.form);

    // Printing goes through the same painter (a PDF printer: no dialog, no device).
    QPrinter printer(QPrinter::HighResolution);
    printer.setOutputFormat(QPrinter::PdfFormat);
    printer.setOutputFileName(m_dir.filePath(QStringLiteral("printed.pdf")));
    actions.printTo(printer);
    QVERIFY(QFileInfo(printer.outputFileName()).size() > 1000);
    if (!tool("pdfinfo").isEmpty())
        QCOMPARE(pdfPages(printer.outputFileName()), 10);
}

void TestRecordPdf::cliReportAndVerify()
{
    REQUIRE_POPPLER();
    const QString a = writeRuns(m_dir, QStringLiteral("cli_a.csv"), 2, 31);
    const QString b = writeRuns(m_dir, QStringLiteral("cli_b.csv"), 1, 32);
    const QString meta = m_dir.filePath(QStringLiteral("meta.json"));
    {
        QFile f(meta);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"plate": "鄂A·12345", "vin": "LSVAB4187E2012345", "make_model": "SVW7183",
                    "transmission": "automatic", "vehicle_length_m": 4.6, "vehicle_width_m": 1.8,
                    "test_site": "Lane 1", "test_time": "2026-01-06T15:33:00",
                    "ambient_temperature_c": 12.5, "wind_speed_ms": 1.2, "preset":
                    "passenger-unladen", "operator": "Zhang", "station": "Station 7",
                    "reviewer": "Li"})");
    }
    const QString pdf = m_dir.filePath(QStringLiteral("cli.pdf"));
    QString out;
    QCOMPARE(
        cli({ QStringLiteral("report"), a, b, QStringLiteral("-o"), pdf, QStringLiteral("--meta"),
                meta, QStringLiteral("--lang"), QStringLiteral("en") },
            &out),
        0);
    QCOMPARE(pdfPages(pdf), 14);
    const QString text = squeezed(pdfText(pdf));
    QVERIFY(text.contains(QStringLiteral("Station7")));
    QVERIFY(text.contains(QStringLiteral("Summaryoftheruns(3)")));
    // Bad arguments and bad input.
    QCOMPARE(cli({ QStringLiteral("report"), a, QStringLiteral("--lang"), QStringLiteral("fr"),
                 QStringLiteral("-o"), pdf }),
        2);
    QCOMPARE(cli({ QStringLiteral("report"), m_dir.filePath(QStringLiteral("absent.csv")),
                 QStringLiteral("-o"), m_dir.filePath(QStringLiteral("x.pdf")) }),
        3);

    // Untouched: confirmed (raw logs in any order).
    QCOMPARE(cli({ QStringLiteral("verify"), pdf, b, a }, &out), 0);
    QVERIFY2(out.contains(QLatin1String("confirmed")), qPrintable(out));

    // One byte of a raw log changed: refuted, saying which file.
    QFile fa(a);
    QVERIFY(fa.open(QIODevice::ReadOnly));
    QByteArray bytes = fa.readAll();
    fa.close();
    const qsizetype pos = bytes.indexOf("\n", bytes.size() / 2) - 1;
    bytes[pos] = bytes[pos] == '1' ? '2' : '1';
    const QString changed = m_dir.filePath(QStringLiteral("cli_a_changed.csv"));
    QFile fc(changed);
    QVERIFY(fc.open(QIODevice::WriteOnly));
    fc.write(bytes);
    fc.close();
    QCOMPARE(cli({ QStringLiteral("verify"), pdf, changed, b }, &out), 1);
    QVERIFY2(out.contains(QLatin1String("refuted")) && out.contains(QLatin1String("cli_a_changed")),
        qPrintable(out));
    // A raw log missing: refuted.
    QCOMPARE(cli({ QStringLiteral("verify"), pdf, a }, &out), 1);
    QVERIFY2(out.contains(QLatin1String("not given")), qPrintable(out));
    // Not a record at all.
    QCOMPARE(cli({ QStringLiteral("verify"), a, a }, &out), 1);
}

void TestRecordPdf::cliReportAndVerifyWithReceiverProfile()
{
    REQUIRE_POPPLER();
    // A log whose pedal events are a brake box's own sentence, read through a receiver profile.
    sim::SimConfig cfg;
    cfg.rateHz = 20;
    cfg.seed = 71;
    QByteArray vendor;
    for (const QByteArray &line : sim::writeNmea(sim::simulate(cfg).run).split('\n')) {
        if (line.isEmpty())
            continue;
        if (!line.startsWith("#MARK1TIMEA")) {
            vendor += line + '\n';
            continue;
        }
        const double sow = line.mid(line.indexOf(';') + 1).split(',').at(1).toDouble();
        const double tod = std::fmod(sow - 18.0, 86400.0);
        const int hh = int(tod / 3600), mm = int((tod - hh * 3600) / 60);
        vendor += sim::nmeaSentence("PXYZ,EVT," + QByteArray::number(hh).rightJustified(2, '0')
                                    + QByteArray::number(mm).rightJustified(2, '0')
                                    + QByteArray::number(tod - hh * 3600 - mm * 60, 'f', 7)
                                          .rightJustified(10, '0'));
    }
    const QString log = m_dir.filePath(QStringLiteral("vendor.nmea"));
    const QString profile = m_dir.filePath(QStringLiteral("xyz.json"));
    for (const auto &[path, bytes] :
         {std::pair{log, vendor},
          std::pair{profile, QByteArray(R"({"name": "XYZ", "sentences": [{"tag": "$PXYZ,EVT",
                                           "time": {"field": 2, "format": "hhmmss"}}]})")}}) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bytes);
    }
    const QString pdf = m_dir.filePath(QStringLiteral("vendor.pdf"));
    QString out;
    QCOMPARE(cli({QStringLiteral("report"), log, QStringLiteral("-o"), pdf, QStringLiteral("--lang"),
                  QStringLiteral("en"), QStringLiteral("--receiver-profile"), profile},
                 &out),
             0);
    QVERIFY(squeezed(pdfText(pdf)).contains(QStringLiteral("Run1of1")));
    QCOMPARE(cli({QStringLiteral("verify"), pdf, log, QStringLiteral("--receiver-profile"), profile}, &out), 0);
    QVERIFY2(out.contains(QLatin1String("confirmed")), qPrintable(out));
    // Without the profile the log holds no pedal event: the record is refuted.
    QCOMPARE(cli({QStringLiteral("verify"), pdf, log}, &out), 1);
}

void TestRecordPdf::verifyRefutesEditedRecord()
{
    REQUIRE_POPPLER();
    ui::Language::set(QStringLiteral("zh_CN"));
    const QString raw = writeRuns(m_dir, QStringLiteral("edit.csv"), 1, 41);
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, raw));
    s.evaluate();
    const InspectionRecord rec = buildInspectionRecord(s, {}, QStringLiteral("zh_CN"), {});
    const QString good = m_dir.filePath(QStringLiteral("edit_good.pdf"));
    QVERIFY(ui::RecordPainter(rec).writePdf(good));
    QString first;
    QVERIFY2(cli({ QStringLiteral("verify"), good, raw }, &first) == 0, qPrintable(first));

    // The visible braking distance edited, the embedded record left alone.
    InspectionRecord forged = rec;
    QString &printedS = forged.runs.front().printed[std::size_t(RecordFigure::BrakingDistance)];
    printedS = canonicalNumber(
        rec.runs.front().values[std::size_t(RecordFigure::BrakingDistance)] - 0.5, 2);
    const QString visible = m_dir.filePath(QStringLiteral("edit_visible.pdf"));
    {
        QPdfWriter w(visible);
        w.setResolution(1200);
        w.setDocumentXmpMetadata(recordXmp(rec, QStringLiteral("forged")));
        ui::RecordPainter::setupPage(w);
        QPainter p(&w);
        ui::RecordPainter(forged).paint(p, w);
    }
    QString out;
    QCOMPARE(cli({ QStringLiteral("verify"), visible, raw }, &out), 1);
    QVERIFY2(out.contains(QLatin1String("visible text of page 1")), qPrintable(out));

    // The embedded figure edited consistently with its hash: the re-evaluation refutes it.
    QJsonObject j = rec.toJson();
    QJsonObject results = j[QLatin1String("results")].toObject();
    QJsonArray runs = results[QLatin1String("runs")].toArray();
    QJsonObject r0 = runs.at(0).toObject();
    QJsonObject figs = r0[QLatin1String("figures")].toObject();
    figs[QLatin1String("braking_distance_m")] = printedS;
    r0[QLatin1String("figures")] = figs;
    runs[0] = r0;
    results[QLatin1String("runs")] = runs;
    j[QLatin1String("results")] = results;
    j[QLatin1String("results_sha256")]
        = QString::fromLatin1(sha256Hex(QJsonDocument(results).toJson(QJsonDocument::Compact)));
    QFile g(good);
    QVERIFY(g.open(QIODevice::ReadOnly));
    QByteArray pdfBytes = g.readAll();
    const QByteArray oldB64 = extractRecordJson(pdfBytes).toBase64();
    QVERIFY(!oldB64.isEmpty());
    const QByteArray original = pdfBytes;
    pdfBytes.replace(oldB64, QJsonDocument(j).toJson(QJsonDocument::Compact).toBase64());
    const QString embedded = m_dir.filePath(QStringLiteral("edit_embedded.pdf"));
    QFile e(embedded);
    QVERIFY(e.open(QIODevice::WriteOnly));
    e.write(pdfBytes);
    e.close();
    // The record number covers the results: it no longer matches.
    QCOMPARE(cli({ QStringLiteral("verify"), embedded, raw }, &out), 1);
    QVERIFY2(out.contains(QLatin1String("record number")), qPrintable(out));
    // The number made again as well: the re-evaluation finds the figure.
    j[QLatin1String("record_number")] = recordNumberOf(j);
    pdfBytes = original;
    pdfBytes.replace(oldB64, QJsonDocument(j).toJson(QJsonDocument::Compact).toBase64());
    QVERIFY(e.open(QIODevice::WriteOnly | QIODevice::Truncate));
    e.write(pdfBytes);
    e.close();
    QCOMPARE(cli({ QStringLiteral("verify"), embedded, raw }, &out), 1);
    QVERIFY2(out.contains(QLatin1String("braking_distance_m")), qPrintable(out));
}

void TestRecordPdf::verifyChecksTheSeal()
{
    REQUIRE_POPPLER();
    const QString raw = writeRuns(m_dir, QStringLiteral("seal.csv"), 1, 43);
    const QString meta = m_dir.filePath(QStringLiteral("seal_meta.json"));
    {
        QFile f(meta);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"plate": "鄂A·54321", "preset": "passenger-unladen", "operator": "Zhang",
                    "station": "Station 7", "reviewer": "Li"})");
    }
    // Two station keys; keygen prints each fingerprint. Their passphrase comes from the
    // variable (every use below derives its key once: libsodium's moderate limits).
    qputenv("BRAKELAB_KEY_PASSPHRASE", "record pdf passphrase");
    QString out;
    const QString key1 = m_dir.filePath(QStringLiteral("station1.key"));
    const QString key2 = m_dir.filePath(QStringLiteral("station2.key"));
    auto fingerprintOf = [](const QString &text) {
        return QRegularExpression(QStringLiteral("SHA256(:[0-9a-f]{2}){16}")).match(text).captured(0);
    };
    QCOMPARE(cli({ QStringLiteral("keygen"), QStringLiteral("-o"), key1 }, &out), 0);
    const QString fp1 = fingerprintOf(out);
    QCOMPARE(cli({ QStringLiteral("keygen"), QStringLiteral("-o"), key2 }, &out), 0);
    const QString fp2 = fingerprintOf(out);
    QVERIFY(!fp1.isEmpty() && !fp2.isEmpty() && fp1 != fp2);

    auto report = [&](const QString &name, const QStringList &extra) {
        const QString pdf = m_dir.filePath(name);
        QString o;
        const int code = cli(QStringList { QStringLiteral("report"), raw, QStringLiteral("-o"), pdf,
                                 QStringLiteral("--meta"), meta, QStringLiteral("--lang"),
                                 QStringLiteral("en") }
                + extra,
            &o);
        return code == 0 ? pdf : QString();
    };
    const QString sealed = report(QStringLiteral("sealed.pdf"), { QStringLiteral("--key"), key1 });
    const QString plain = report(QStringLiteral("plain.pdf"), {});
    const QString other = report(QStringLiteral("other.pdf"), { QStringLiteral("--key"), key2 });
    QVERIFY(!sealed.isEmpty() && !plain.isEmpty() && !other.isEmpty());
    // The record prints the fingerprint; verify names it and the time of the record.
    QVERIFY(squeezed(pdfText(sealed)).contains(squeezed(fp1)));
    QVERIFY(!squeezed(pdfText(plain)).contains(QStringLiteral("SHA256:")));
    QCOMPARE(cli({ QStringLiteral("verify"), sealed, raw }, &out), 0);
    QVERIFY2(out.contains(QStringLiteral("sealed by ") + fp1 + QStringLiteral(" on ")), qPrintable(out));
    QCOMPARE(cli({ QStringLiteral("verify"), sealed, raw, QStringLiteral("--seal"), fp1 }, &out), 0);
    QCOMPARE(cli({ QStringLiteral("verify"), plain, raw }, &out), 0);
    QVERIFY2(out.contains(QLatin1String("not sealed")), qPrintable(out));
    // Sealed by another key, or not at all, where the station's key is expected: refuted.
    QCOMPARE(cli({ QStringLiteral("verify"), other, raw, QStringLiteral("--seal"), fp1 }, &out), 1);
    QVERIFY2(out.contains(QStringLiteral("sealed by ") + fp2), qPrintable(out));
    QCOMPARE(cli({ QStringLiteral("verify"), plain, raw, QStringLiteral("--seal"), fp1 }, &out), 1);
    QVERIFY2(out.contains(QLatin1String("not sealed")), qPrintable(out));

    // The reviewer changed in the embedded record, the results and their hash untouched, the
    // record number made again: the re-evaluation cannot see it (the unsealed record is
    // confirmed), the seal refutes it. (Without the number made again, the number refutes it.)
    auto forge = [&](const QString &from, const QString &to, bool dropSeal, bool renumber = true) {
        QFile f(from);
        if (!f.open(QIODevice::ReadOnly))
            return false;
        QByteArray bytes = f.readAll();
        const QByteArray json = extractRecordJson(bytes);
        QJsonObject j = QJsonDocument::fromJson(json).object();
        j[QLatin1String("reviewer")] = QStringLiteral("Wang");
        if (dropSeal)
            j.remove(QLatin1String("seal"));
        if (renumber)
            j[QLatin1String("record_number")] = recordNumberOf(j);
        bytes.replace(json.toBase64(), QJsonDocument(j).toJson(QJsonDocument::Compact).toBase64());
        QFile g(to);
        return !json.isEmpty() && g.open(QIODevice::WriteOnly) && g.write(bytes) == bytes.size();
    };
    const QString forgedPlain = m_dir.filePath(QStringLiteral("forged_plain.pdf"));
    QVERIFY(forge(plain, forgedPlain, false));
    QCOMPARE(cli({ QStringLiteral("verify"), forgedPlain, raw, QStringLiteral("--no-text") }, &out), 0);
    QVERIFY(forge(plain, forgedPlain, false, false));
    QCOMPARE(cli({ QStringLiteral("verify"), forgedPlain, raw, QStringLiteral("--no-text") }, &out), 1);
    QVERIFY2(out.contains(QLatin1String("record number")), qPrintable(out));
    const QString forgedSealed = m_dir.filePath(QStringLiteral("forged_sealed.pdf"));
    QVERIFY(forge(sealed, forgedSealed, false));
    QCOMPARE(cli({ QStringLiteral("verify"), forgedSealed, raw, QStringLiteral("--no-text") }, &out), 1);
    QVERIFY2(out.contains(QStringLiteral("station seal ") + fp1)
            && out.contains(QLatin1String("changed after it was sealed")),
        qPrintable(out));
    // The seal stripped with the edit: no longer the station's.
    const QString stripped = m_dir.filePath(QStringLiteral("forged_stripped.pdf"));
    QVERIFY(forge(sealed, stripped, true));
    QCOMPARE(cli({ QStringLiteral("verify"), stripped, raw, QStringLiteral("--no-text"),
                     QStringLiteral("--seal"), fp1 },
                 &out),
        1);
    QVERIFY2(out.contains(QLatin1String("not sealed")), qPrintable(out));
    // A key file others may read is refused, and no record is written with it.
    QFile::setPermissions(key1, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadOther);
    QCOMPARE(cli({ QStringLiteral("report"), raw, QStringLiteral("-o"),
                     m_dir.filePath(QStringLiteral("refused.pdf")), QStringLiteral("--key"), key1 },
                 &out),
        3);
    QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("refused.pdf"))));
}

void TestRecordPdf::desktopSealsWithPreferencesKey()
{
    REQUIRE_POPPLER();
    ui::Language::set(QStringLiteral("zh_CN"));
    const QString raw = writeRuns(m_dir, QStringLiteral("gui_seal.csv"), 1, 44);
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, raw));
    s.evaluate();
    const QString key = m_dir.filePath(QStringLiteral("gui.key"));
    qputenv("BRAKELAB_KEY_PASSPHRASE", "record pdf passphrase");
    QString out;
    QCOMPARE(cli({ QStringLiteral("keygen"), QStringLiteral("-o"), key }, &out), 0);
    const QString fp
        = QRegularExpression(QStringLiteral("SHA256(:[0-9a-f]{2}){16}")).match(out).captured(0);
    QSettings().setValue(QStringLiteral("archive/key"), key);
    ui::ReportActions actions(nullptr);
    actions.setSession(&s);
    // Export PDF… seals with the key of Preferences; the record prints its fingerprint.
    const QString pdf = m_dir.filePath(QStringLiteral("gui_sealed.pdf"));
    QString why;
    QVERIFY2(actions.exportPdf(pdf, &why), qPrintable(why));
    QVERIFY(squeezed(pdfText(pdf)).contains(squeezed(QStringLiteral("本站电子印章（Ed25519）：") + fp)));
    QCOMPARE(cli({ QStringLiteral("verify"), pdf, raw, QStringLiteral("--seal"), fp }, &out), 0);
    // A key file others may read: no record, and the operator is told why, in Chinese.
    QFile::setPermissions(key, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadOther);
    const QString refused = m_dir.filePath(QStringLiteral("gui_refused.pdf"));
    QVERIFY(!actions.exportPdf(refused, &why));
    QVERIFY2(why.contains(QStringLiteral("无法使用本站密钥")) && why.contains(key), qPrintable(why));
    QVERIFY(!QFile::exists(refused));
    QSettings().remove(QStringLiteral("archive/key"));
    QVERIFY2(actions.exportPdf(refused, &why), qPrintable(why));
    QVERIFY(!squeezed(pdfText(refused)).contains(QStringLiteral("SHA256:")));
}

void TestRecordPdf::verifyAcceptsGuiLoadedNmea()
{
    // The desktop application decodes in chunks on its worker (LoadWorker); verify decodes the
    // whole file. A record exported from the GUI must verify.
    REQUIRE_POPPLER();
    sim::SimConfig cfg;
    cfg.rateHz = 20;
    cfg.runs = 2;
    cfg.seed = 51;
    const QByteArray nmea = sim::writeNmea(sim::simulate(cfg).run);
    const QString raw = m_dir.filePath(QStringLiteral("gui.nmea"));
    {
        QFile f(raw);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(nmea);
    }
    ui::Language::set(QStringLiteral("en"));
    Session s;
    s.form = fullForm();
    s.evaluate(); // resolves the preset
    ui::LoadWorker worker;
    std::shared_ptr<ui::LoadOutcome> outcome;
    connect(&worker, &ui::LoadWorker::finished, this,
        [&](std::shared_ptr<ui::LoadOutcome> o) { outcome = std::move(o); });
    ui::LoadRequest req;
    req.ticket = 1;
    req.path = raw;
    req.options = s.readOptions(formats::LogFormat::Auto);
    req.conditions = s.conditions();
    req.preset = *s.preset();
    worker.load(req);
    QVERIFY(outcome && outcome->status == ui::LoadOutcome::Status::Ok);
    // The worker hands over the first run at once and hashes beside (docs/gui.md, "Opening a
    // large log"): the SHA-256 comes from the outcome's pending hash, as the window takes it.
    QVERIFY(outcome->pending && outcome->pending->hash);
    outcome->source.sha256Hex = outcome->pending->hash->wait();
    s.addSource(outcome->source);
    s.evaluate();
    QCOMPARE(int(s.runs().size()), 2);
    ui::ReportActions actions(nullptr);
    actions.setSession(&s);
    const QString pdf = m_dir.filePath(QStringLiteral("gui.pdf"));
    QString error;
    QVERIFY2(actions.exportPdf(pdf, &error), qPrintable(error));
    QString out;
    QVERIFY2(cli({ QStringLiteral("verify"), pdf, raw }, &out) == 0, qPrintable(out));
}

void TestRecordPdf::annexPagesAndDeviations_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    QTest::newRow("en") << QStringLiteral("en");
}

void TestRecordPdf::annexPagesAndDeviations()
{
    // ISO 15037-2 Annex A/B data through META.json and `report`: the pages are printed only when
    // filled, with the draft's labels; the deviations list (5.1), the steepest grade and the
    // distance correction are on each run's page.
    REQUIRE_POPPLER();
    QFETCH(QString, language);
    const bool zh = language == QLatin1String("zh_CN");
    const QString raw = writeRuns(m_dir, QStringLiteral("annex_%1.csv").arg(language), 1, 61);
    const QString meta = m_dir.filePath(QStringLiteral("annex_meta_%1.json").arg(language));
    {
        QFile f(meta);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"plate": "粤B12345", "preset": "passenger-unladen", "wind_speed_ms": 1.5,
                    "ambient_temperature_c": 20, "transverse_slope_percent": 2.5,
                    "antenna_forward_m": 1.5,
                    "heavy_vehicle": {"manufacturer": "东风商用车", "cog_height_m": 1.35,
                      "abs": true, "road_material": "沥青混凝土",
                      "axles": [{"track_m": 2.04, "pressure_cold_kpa": 830},
                                {"track_m": 1.86, "pressure_cold_kpa": 840}]}})");
    }
    const QString pdf = m_dir.filePath(QStringLiteral("annex_%1.pdf").arg(language));
    QString out;
    QCOMPARE(cli({ QStringLiteral("report"), raw, QStringLiteral("-o"), pdf, QStringLiteral("--meta"),
                 meta, QStringLiteral("--lang"), language, QStringLiteral("--vehicle-length"),
                 QStringLiteral("4.6"), QStringLiteral("--vehicle-width"), QStringLiteral("1.8") },
                 &out),
        0);
    // 4 run pages (with the uncertainty budget) + Annex A + Annex B + instruments + summary.
    QCOMPARE(pdfPages(pdf), 8);
    const QStringList pages = pdfText(pdf).split(u'\f', Qt::SkipEmptyParts);
    QCOMPARE(pages.size(), 8);
    const QString a = squeezed(pages.at(4)), b = squeezed(pages.at(5)), details = squeezed(pages.at(1));
    const QStringList annexA = zh
        ? QStringList { QStringLiteral("附录A"), QStringLiteral("生产商"), QStringLiteral("东风商用车"),
              QStringLiteral("重心相对于地面的高度(m)"), QStringLiteral("1.35"), QStringLiteral("ABS"),
              QStringLiteral("是"), QStringLiteral("轮距(m)"), QStringLiteral("轴1"),
              QStringLiteral("2.04"), QStringLiteral("1.86") }
        : QStringList { QStringLiteral("AnnexA"), QStringLiteral("Manufacturer"),
              QStringLiteral("东风商用车"), QStringLiteral("Heightofthecentreofgravityaboveground(m)"),
              QStringLiteral("yes"), QStringLiteral("Track(m)"), QStringLiteral("Axle1"),
              QStringLiteral("2.04"), QStringLiteral("1.86") };
    for (const QString &l : annexA)
        QVERIFY2(a.contains(squeezed(l)), qPrintable(QStringLiteral("Annex A: %1 missing").arg(l)));
    const QStringList annexB = zh
        ? QStringList { QStringLiteral("附录B"), QStringLiteral("道路材料"), QStringLiteral("沥青混凝土"),
              QStringLiteral("轮胎充气压力冷态(kPa)"), QStringLiteral("830"), QStringLiteral("840") }
        : QStringList { QStringLiteral("AnnexB"), QStringLiteral("Roadsurfacematerial"),
              QStringLiteral("沥青混凝土"), QStringLiteral("Tyrepressure,cold(kPa)"),
              QStringLiteral("830"), QStringLiteral("840") };
    for (const QString &l : annexB)
        QVERIFY2(b.contains(squeezed(l)), qPrintable(QStringLiteral("Annex B: %1 missing").arg(l)));
    // Deviations: transverse slope 2.5 % > 2.0 %, humidity not recorded, antenna off the centre.
    const QStringList dev = zh
        ? QStringList { QStringLiteral("与标准的偏离"), QStringLiteral("试验道路横向坡度不符合：2.5%，限值2.0%"),
              QStringLiteral("相对湿度未记录"), QStringLiteral("未放置在车辆中央"),
              QStringLiteral("任意50m最大纵向坡度"), QStringLiteral("制动距离修正量ΔS") }
        : QStringList { QStringLiteral("Deviationsfromthestandard"),
              QStringLiteral("Transverseslopeofthetestroadnotmet:2.5%,limit2.0%"),
              QStringLiteral("Relativehumiditynotrecorded"), QStringLiteral("notatthecentre"),
              QStringLiteral("steepestlongitudinalgradeover50m"),
              QStringLiteral("distancecorrectionΔS") };
    for (const QString &l : dev)
        QVERIFY2(details.contains(squeezed(l)), qPrintable(QStringLiteral("details: %1 missing").arg(l)));
    // The record verifies (the annex data are part of the embedded form).
    QCOMPARE(cli({ QStringLiteral("verify"), pdf, raw }, &out), 0);

    // Without heavy-vehicle data no annex page is printed.
    const QString plain = m_dir.filePath(QStringLiteral("plain_%1.pdf").arg(language));
    QCOMPARE(cli({ QStringLiteral("report"), raw, QStringLiteral("-o"), plain, QStringLiteral("--lang"),
                 language }, &out), 0);
    QCOMPARE(pdfPages(plain), 6);
    // --uncertainty none: no budget page.
    const QString bare = m_dir.filePath(QStringLiteral("bare_%1.pdf").arg(language));
    QCOMPARE(cli({ QStringLiteral("report"), raw, QStringLiteral("-o"), bare, QStringLiteral("--lang"),
                 language, QStringLiteral("--uncertainty"), QStringLiteral("none") }, &out), 0);
    QCOMPARE(pdfPages(bare), 5);
    QVERIFY(!squeezed(pdfText(bare)).contains(QStringLiteral("±")));
    QVERIFY(!pdfText(plain).contains(zh ? QStringLiteral("附录 A") : QStringLiteral("Annex A")));
}

void TestRecordPdf::environmentOutOfRangeRecordInvalid_data()
{
    QTest::addColumn<QString>("lang");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    QTest::newRow("en") << QStringLiteral("en");
}

void TestRecordPdf::environmentOutOfRangeRecordInvalid()
{
    // Wind 6.5 m/s > 3 m/s (GB/T 44415-2024 5.1.2): page 2 lists it not met, and the run is
    // invalid on page 1 and in the summary too, as `analyze --meta` says (docs R13).
    REQUIRE_POPPLER();
    QFETCH(QString, lang);
    const bool zh = lang == QLatin1String("zh_CN");
    const QString log = writeRuns(m_dir, QStringLiteral("windy_%1.csv").arg(lang), 2, 41);
    const QString meta = m_dir.filePath(QStringLiteral("windy_%1.json").arg(lang));
    {
        QFile f(meta);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"vehicle_length_m": 4.6, "vehicle_width_m": 1.8, "ambient_temperature_c": 18,
                    "wind_speed_ms": 6.5, "humidity_percent": 60, "transverse_slope_percent": 1.0,
                    "preset": "passenger-unladen"})");
    }
    const QString pdf = m_dir.filePath(QStringLiteral("windy_%1.pdf").arg(lang));
    QCOMPARE(cli({ QStringLiteral("report"), log, QStringLiteral("-o"), pdf, QStringLiteral("--meta"),
                 meta, QStringLiteral("--lang"), lang }),
        0);
    const QString text = squeezed(pdfText(pdf));
    const QString conclusion = zh ? QStringLiteral("检验结论：无效(不满足试验条件")
                                  : QStringLiteral("Conclusion:Invalid(thetestconditionswerenotmet");
    QCOMPARE(text.count(conclusion), 2);
    QVERIFY(!text.contains(zh ? QStringLiteral("检验结论：合格") : QStringLiteral("Conclusion:Pass")));
    QVERIFY(!text.contains(zh ? QStringLiteral("检验结论：不合格") : QStringLiteral("Conclusion:Fail")));
    // The summary counts no valid run.
    const QString layout = run(tool("pdftotext"), { QStringLiteral("-enc"), QStringLiteral("UTF-8"),
                                                    QStringLiteral("-layout"), pdf, QStringLiteral("-") });
    const QRegularExpression none(
        zh ? QStringLiteral("^\\s*(0\\s+){%1}有效次数").arg(kRecordFigureCount)
           : QStringLiteral("^\\s*(0\\s+){%1}Valid runs").arg(kRecordFigureCount),
        QRegularExpression::MultilineOption);
    QVERIFY2(none.match(layout).hasMatch(), qPrintable(layout.right(1500)));
    // An invalid run is not judged: its verdict rows say so, none reads pass beside "invalid".
    int laneRows = 0;
    for (const QString &line : layout.split(u'\n'))
        if (line.contains(QStringLiteral("Δd ≤ 0 m"))) {
            ++laneRows;
            QVERIFY2(line.contains(zh ? QStringLiteral("未判定") : QStringLiteral("Not judged"))
                    && !line.contains(zh ? QStringLiteral("合格") : QStringLiteral("Pass")),
                qPrintable(line));
        }
    QCOMPARE(laneRows, 2);
    QVERIFY(text.count(zh ? QStringLiteral("未判定") : QStringLiteral("Notjudged")) >= 10);
    // ... and page 1 gives no probability that an unjudged vehicle conforms.
    QVERIFY(!text.contains(zh ? QStringLiteral("·符合概率：") : QStringLiteral("·probabilityofconformance:")));
}

// ---- Records that identify themselves (ISO/IEC 17025 7.5, 7.8.8) -------------------------------

void TestRecordPdf::recordNumbers()
{
    REQUIRE_POPPLER();
    ui::Language::set(QStringLiteral("zh_CN"));
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, writeRuns(m_dir, QStringLiteral("numbers.csv"), 1, 51)));
    s.evaluate();
    const RecordMetadata meta { QStringLiteral("Station 7"), QStringLiteral("李娜") };
    const QDateTime t0(QDate(2026, 1, 6), QTime(9, 0), Qt::UTC);
    const InspectionRecord first = buildInspectionRecord(s, meta, QStringLiteral("zh_CN"), t0);
    // The same log and results with another VIN, the English print, a later print, another
    // station, an amendment: each its own number.
    Session other = s;
    other.form.vin = QStringLiteral("LFV2A21K6A3000001");
    other.evaluate();
    QCOMPARE(buildInspectionRecord(other, meta, QStringLiteral("zh_CN"), t0).resultsSha256,
             first.resultsSha256);
    InspectionRecord amended = first;
    amended.amendment = RecordAmendment { first.recordId(), t0, QStringLiteral("VIN misread") };
    const QStringList numbers {
        first.recordId(),
        buildInspectionRecord(other, meta, QStringLiteral("zh_CN"), t0).recordId(),
        buildInspectionRecord(s, meta, QStringLiteral("en"), t0).recordId(),
        buildInspectionRecord(s, meta, QStringLiteral("zh_CN"), t0.addSecs(1)).recordId(),
        buildInspectionRecord(s, { QStringLiteral("Station 8"), QStringLiteral("李娜") }, QStringLiteral("zh_CN"), t0).recordId(),
        amended.recordId(),
    };
    QCOMPARE(QSet<QString>(numbers.begin(), numbers.end()).size(), int(numbers.size()));
    // The same record built again has the same number: it is the record's, not the moment's.
    QCOMPARE(buildInspectionRecord(s, meta, QStringLiteral("zh_CN"), t0).recordId(), first.recordId());
    QCOMPARE(first.recordId().size(), 16);

    // Inside what is embedded and sealed, and checked when read back.
    const QJsonObject json = first.toJson();
    QCOMPARE(json.value(QLatin1String("record_number")).toString(), first.recordId());
    QVERIFY(first.signedBytes().contains(first.recordId().toLatin1()));
    auto back = parseRecordJson(QJsonDocument(json).toJson(QJsonDocument::Compact));
    QVERIFY(back);
    QCOMPARE(back->number, first.recordId());
    QCOMPARE(back->contentNumber, first.recordId());
    QJsonObject edited = json;
    edited[QLatin1String("station")] = QStringLiteral("Station 9");
    back = parseRecordJson(QJsonDocument(edited).toJson(QJsonDocument::Compact));
    QVERIFY(back);
    QVERIFY(back->contentNumber != back->number);
    // A record made before record numbers has none: it prints the results' first digits.
    QJsonObject old = json;
    old.remove(QLatin1String("record_number"));
    back = parseRecordJson(QJsonDocument(old).toJson(QJsonDocument::Compact));
    QVERIFY(back);
    QVERIFY(back->number.isEmpty());
    QCOMPARE(back->printedNumber(), QString::fromLatin1(first.resultsSha256.left(16)));

    // Printed on every page.
    const QString pdf = m_dir.filePath(QStringLiteral("numbers.pdf"));
    QVERIFY(ui::RecordPainter(first).writePdf(pdf));
    const QStringList pages = pdfText(pdf).split(u'\f', Qt::SkipEmptyParts);
    QCOMPARE(pages.size(), ui::RecordPainter(first).pageCount());
    for (const QString &page : pages)
        QVERIFY2(squeezed(page).contains(QStringLiteral("记录编号") + first.recordId()),
                 qPrintable(page.right(300)));
    // And `verify` names it.
    QString out;
    QCOMPARE(cli({ QStringLiteral("verify"), pdf, m_dir.filePath(QStringLiteral("numbers.csv")) }, &out), 0);
    QVERIFY2(out.contains(first.recordId()), qPrintable(out));
}

void TestRecordPdf::amendmentAndVoidPrinted_data()
{
    QTest::addColumn<QString>("lang");
    QTest::addColumn<QString>("amendedLine");
    QTest::addColumn<QString>("voidLine");
    QTest::addColumn<QString>("stamp");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN")
                           << QStringLiteral("更正：本记录替代 2026-01-06 09:00 UTC 出具的记录 %1，更正原因：车牌号码录入错误")
                           << QStringLiteral("作废：记录 %1（2026-01-07 08:00 UTC 出具）已于 2026-01-08 10:30 UTC 由 李娜 作废。作废原因：制动踏板开关松动")
                           << QStringLiteral("作废");
    QTest::newRow("en") << QStringLiteral("en")
                        << QStringLiteral("Amended: replaces record %1 of 2026-01-06 09:00 UTC, reason: 车牌号码录入错误")
                        << QStringLiteral("VOID: record %1 (issued 2026-01-07 08:00 UTC) was voided on 2026-01-08 10:30 UTC by 李娜. Reason: 制动踏板开关松动")
                        << QStringLiteral("VOID");
}

void TestRecordPdf::amendmentAndVoidPrinted()
{
    REQUIRE_POPPLER();
    QFETCH(QString, lang);
    QFETCH(QString, amendedLine);
    QFETCH(QString, voidLine);
    QFETCH(QString, stamp);
    ui::Language::set(lang);
    Session s;
    s.form = fullForm();
    const QString log = writeRuns(m_dir, QStringLiteral("amend_%1.csv").arg(lang), 1, 52);
    QVERIFY(addFile(s, log));
    s.evaluate();
    InspectionRecord rec = buildInspectionRecord(s, {}, lang, QDateTime(QDate(2026, 1, 7), QTime(8, 0), Qt::UTC));
    const QString replaced = QStringLiteral("0123456789abcdef");
    rec.amendment = RecordAmendment { replaced, QDateTime(QDate(2026, 1, 6), QTime(9, 0), Qt::UTC),
                                      QStringLiteral("车牌号码录入错误") };
    const QString pdf = m_dir.filePath(QStringLiteral("amended_%1.pdf").arg(lang));
    QVERIFY(ui::RecordPainter(rec).writePdf(pdf));
    QStringList pages = pdfText(pdf).split(u'\f', Qt::SkipEmptyParts);
    QVERIFY(squeezed(pages.value(0)).contains(squeezed(amendedLine.arg(replaced))));
    for (int i = 1; i < pages.size(); ++i)
        QVERIFY(!squeezed(pages.at(i)).contains(replaced));
    QVERIFY(!squeezed(pages.join(QString())).contains(stamp));

    // Voided: every page says so, whose record, when, who and why.
    const QString number = rec.recordId();
    rec.voided = RecordVoid { number, rec.created, QDateTime(QDate(2026, 1, 8), QTime(10, 30), Qt::UTC),
                              QStringLiteral("李娜"), QStringLiteral("制动踏板开关松动") };
    QVERIFY(rec.recordId() != number);
    const QString voidPdf = m_dir.filePath(QStringLiteral("void_%1.pdf").arg(lang));
    QVERIFY(ui::RecordPainter(rec).writePdf(voidPdf));
    pages = pdfText(voidPdf).split(u'\f', Qt::SkipEmptyParts);
    QCOMPARE(pages.size(), ui::RecordPainter(rec).pageCount());
    for (const QString &page : pages) {
        QVERIFY2(squeezed(page).contains(squeezed(voidLine.arg(number))), qPrintable(page.left(400)));
        QVERIFY(squeezed(page).contains(stamp));
    }
    // The amended, voided record is still a record verify confirms (the text compared too).
    QString out;
    QCOMPARE(cli({ QStringLiteral("verify"), voidPdf, log }, &out), 0);
    QVERIFY2(out.contains(QLatin1String("confirmed")), qPrintable(out));
}

void TestRecordPdf::chineseRecordWithoutEnglish()
{
    REQUIRE_POPPLER();
    ui::Language::set(QStringLiteral("zh_CN"));
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, writeRuns(m_dir, QStringLiteral("zh_only.csv"), 1, 53)));
    s.evaluate();
    QVERIFY(s.sources().front().log.absoluteTime);
    const InspectionRecord rec = buildInspectionRecord(s, {}, QStringLiteral("zh_CN"), {});
    const QString pdf = m_dir.filePath(QStringLiteral("zh_only.pdf"));
    QVERIFY(ui::RecordPainter(rec).writePdf(pdf));
    const QStringList pages = pdfText(pdf).split(u'\f', Qt::SkipEmptyParts);
    // Page 1: the pedal time in Chinese.
    QVERIFY2(!pages.value(0).contains(QLatin1String("GPS week")), qPrintable(pages.value(0).left(600)));
    QVERIFY(squeezed(pages.value(0)).contains(QStringLiteral("GPS周")));
    // Page 2: the decoder in Chinese, and each limit with its comparison.
    const QString details = squeezed(pages.value(1));
    QVERIFY2(!details.contains(QLatin1String("(auto)")), qPrintable(details));
    QVERIFY(details.contains(QStringLiteral("(CSV，自动识别)")));
    QVERIFY2(details.contains(QStringLiteral("≥20.0Hz")), qPrintable(details));
    QVERIFY(details.contains(QStringLiteral("≤")));
    QVERIFY(!details.contains(QStringLiteral("(auto)")));
}

void TestRecordPdf::trajectoryChartHasLegend()
{
    REQUIRE_POPPLER();
    ui::Language::set(QStringLiteral("en"));
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, writeRuns(m_dir, QStringLiteral("legend.csv"), 1, 54)));
    s.evaluate();
    const InspectionRecord rec = buildInspectionRecord(s, {}, QStringLiteral("en"), {});
    const QString pdf = m_dir.filePath(QStringLiteral("legend.pdf"));
    QVERIFY(ui::RecordPainter(rec).writePdf(pdf));
    const QString charts = pdfText(pdf).split(u'\f', Qt::SkipEmptyParts).value(2);
    // The speed chart's legend was there before; the trajectory's names its lines too.
    QVERIFY(charts.contains(QLatin1String("Speed")));
    for (const char *name : { "Path", "Baseline", "Virtual lane", "Vehicle at stop" })
        QVERIFY2(charts.contains(QLatin1String(name)), name);
}

void TestRecordPdf::verifyConfirmsARecordOfLayout3()
{
    REQUIRE_POPPLER();
    // Printed by the BrakeLab of layout 3 (tests/data/README.md), in both languages: the
    // station checks' limits as codes ("≥0天", "≤0项", an unanswered preparation as "0 items"),
    // every limit a minimum or a maximum ("≥ 100.0 %", "≤ 0.50 km/h") and pre_pedal_duration
    // named "Straight steady driving before the pedal". Painted again with its layout, its
    // visible text still compares.
    const QString dir = QStringLiteral(BRAKELAB_TEST_DATA_DIR "/record-layout-3");
    for (const char *lang : { "zh_CN", "en" }) {
        const QString pdf = dir + QStringLiteral("/record-%1.pdf").arg(QLatin1String(lang));
        QFile f(pdf);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(extractRecordJson(f.readAll())).object();
        QCOMPARE(root.value(QLatin1String("layout")).toInt(), 3);
        const QString text = squeezed(pdfText(pdf));
        QVERIFY(text.contains(lang == QByteArray("en")
                ? QStringLiteral("Straightsteadydrivingbeforethepedal")
                : QStringLiteral("踏板促动前直线稳定行驶时间")));
        QString out;
        QVERIFY2(cli({ QStringLiteral("verify"), pdf, dir + QStringLiteral("/lane1-1030.csv") },
                     &out) == 0,
                 qPrintable(out));
        QVERIFY2(out.contains(QLatin1String("confirmed")), qPrintable(out));
        QVERIFY2(!out.contains(QLatin1String("not compared")), qPrintable(out));
    }
}

void TestRecordPdf::verifyConfirmsARecordMadeBeforeRecordNumbers()
{
    REQUIRE_POPPLER();
    // Printed by the BrakeLab before record numbers (tests/data/README.md): no record_number,
    // the pedal time and the decoder in English, the check limits without their comparison.
    const QString dir = QStringLiteral(BRAKELAB_TEST_DATA_DIR "/record-before-numbers");
    QFile f(dir + QStringLiteral("/record-zh.pdf"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray json = extractRecordJson(f.readAll());
    QVERIFY(!json.isEmpty());
    QVERIFY(!QJsonDocument::fromJson(json).object().contains(QLatin1String("record_number")));
    QString out;
    QCOMPARE(cli({ QStringLiteral("verify"), dir + QStringLiteral("/record-zh.pdf"),
                   dir + QStringLiteral("/lane2-0915.csv") },
                 &out),
             0);
    QVERIFY2(out.contains(QLatin1String("confirmed")) && out.contains(QLatin1String("(record be006289e6e21ae4)")),
             qPrintable(out));
    QVERIFY2(!out.contains(QLatin1String("not compared")), qPrintable(out));
}

void TestRecordPdf::realStopAtAnotherNominalSpeed_data()
{
    QTest::addColumn<QString>("lang");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
}

void TestRecordPdf::realStopAtAnotherNominalSpeed()
{
    REQUIRE_POPPLER();
    BRAKELAB_REQUIRE_SHARED(vbo, "real/racelogic-brakestop-100hz.vbo");
    QFETCH(QString, lang);
    const bool zh = lang == QLatin1String("zh_CN");
    ui::Language::set(lang);
    // The real VBOX stop from 112 km/h on the passenger-car preset (50 km/h): Table A.1 leaves
    // the nominal braking distance empty and says why with both speeds (R14); the check table
    // gives the pedal's UTC time of day, not GPS seconds.
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, vbo));
    s.evaluate();
    const InspectionRecord rec = buildInspectionRecord(s, {}, lang, {});
    const QString pdf = m_dir.filePath(QStringLiteral("vbo-%1.pdf").arg(lang));
    QVERIFY(ui::RecordPainter(rec).writePdf(pdf));
    const QStringList pages = pdfText(pdf).split(u'\f', Qt::SkipEmptyParts);
    const QString page1 = squeezed(pages.value(0));
    const QString why = zh ? QStringLiteral("修正制动距离无法评价：制动初速度v_a0=112.14km/h与名义制动初速度v'0=50.00km/h相差超过5%")
                           : QStringLiteral("Correctedbrakingdistancenotevaluable:theinitialbrakingspeedv_a0=112.14km/hismorethan5%fromthenominalbrakingspeedv'0=50.00km/h");
    QVERIFY2(page1.contains(why), qPrintable(pages.value(0)));
    QVERIFY(!page1.contains(QStringLiteral("12.57"))); // S_norm formula (8) gave at 50 km/h
    const QString page2 = squeezed(pages.value(1));
    QVERIFY2(page2.contains(QStringLiteral("11:28:30.958UTC")), qPrintable(pages.value(1)));
    QVERIFY(!page2.contains(QStringLiteral("1381836528")));
    ui::Language::set(QStringLiteral("en"));
}

void TestRecordPdf::receiverNamedInTableA1_data()
{
    QTest::addColumn<QString>("lang");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    QTest::newRow("en") << QStringLiteral("en");
}

void TestRecordPdf::receiverNamedInTableA1()
{
    REQUIRE_POPPLER();
    BRAKELAB_REQUIRE_SHARED(vbb, "real/racelogic-brakestop-100hz.vbb");
    QFETCH(QString, lang);
    const bool zh = lang == QLatin1String("zh_CN");
    ui::Language::set(lang);
    // Table A.1's test conditions name the instrument as the .vbb header gives it (UnitType
    // 27490, SerialNumber 12411, PPC Version "00.00 build 0543", GNSS Version
    // "5.5.2+2306270006"); verify confirms the record, the row included.
    const QString pdf = m_dir.filePath(QStringLiteral("vbb-%1.pdf").arg(lang));
    QString out;
    QCOMPARE(cli({ QStringLiteral("report"), vbb, QStringLiteral("-o"), pdf, QStringLiteral("--lang"), lang },
                 &out),
             0);
    const QString page1 = squeezed(pdfText(pdf).split(u'\f', Qt::SkipEmptyParts).value(0));
    const QString row = zh
        ? QStringLiteral("检测仪器（GNSS接收机）RacelogicVBOX27490，序列号12411，固件00.00build0543/GNSS5.5.2+2306270006")
        : QStringLiteral("Testinstrument(GNSSreceiver)RacelogicVBOX27490,serialnumber12411,firmware00.00build0543/GNSS5.5.2+2306270006");
    QVERIFY2(page1.contains(row), qPrintable(page1));
    QVERIFY2(cli({ QStringLiteral("verify"), pdf, vbb }, &out) == 0, qPrintable(out));

    // A record printed before the receiver row (layout 1: no "layout" key) verifies: it is
    // painted again without the row, whose text it does not have.
    Session s;
    s.form = fullForm();
    QVERIFY(addFile(s, vbb));
    s.evaluate();
    InspectionRecord old
        = buildInspectionRecord(s, {}, lang, QDateTime::currentDateTimeUtc(), /*layout*/ 1);
    QVERIFY(!old.toJson().contains(QLatin1String("layout")));
    const QString oldPdf = m_dir.filePath(QStringLiteral("vbb-layout1-%1.pdf").arg(lang));
    QVERIFY(ui::RecordPainter(old).writePdf(oldPdf));
    QVERIFY(!squeezed(pdfText(oldPdf)).contains(QStringLiteral("VBOX27490")));
    QVERIFY2(cli({ QStringLiteral("verify"), oldPdf, vbb }, &out) == 0, qPrintable(out));
    ui::Language::set(QStringLiteral("en"));
}

void TestRecordPdf::triggerRunPrinted_data()
{
    QTest::addColumn<QString>("lang");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
}

/// The real race car log evaluated by its brake pressure: each run's page says the run was started
/// by the channel, not by the pedal switch, and its check table shows the deviation.
void TestRecordPdf::triggerRunPrinted()
{
    REQUIRE_POPPLER();
    BRAKELAB_REQUIRE_SHARED(vbo, "real/vbox-hd2-racecar-25hz.vbo");
    QFETCH(QString, lang);
    const bool zh = lang == QLatin1String("zh_CN");
    ui::Language::set(lang);
    Session s;
    s.form = fullForm();
    s.form.trigger = *parseTrigger(QStringLiteral("Brake_Pressure_Front>2"));
    QVERIFY(addFile(s, vbo));
    s.evaluate();
    QCOMPARE(int(s.runs().size()), 23);
    const InspectionRecord rec = buildInspectionRecord(s, {}, lang, {});
    const QString pdf = m_dir.filePath(QStringLiteral("trigger-%1.pdf").arg(lang));
    QVERIFY(ui::RecordPainter(rec).writePdf(pdf));
    const QString text = squeezed(pdfText(pdf));
    const QString line = zh ? QStringLiteral("通道Brake_Pressure_Front上升超过2—非制动踏板开关触发")
                            : QStringLiteral("channelBrake_Pressure_Frontrisingabove2—notthebrakepedalswitch");
    QCOMPARE(int(text.count(line)), 23);
    QVERIFY(text.contains(zh ? QStringLiteral("第23次试验(共23次)·原始数据vbox-hd2-racecar-25hz.vbo第23次制动·触发")
                             : QStringLiteral("Run23of23·rawlogvbox-hd2-racecar-25hz.vbo,braking23·trigger")));
    QVERIFY(text.contains(zh ? QStringLiteral("偏离") : QStringLiteral("Deviation")));
    ui::Language::set(QStringLiteral("en"));
}
void TestRecordPdf::instrumentsAndPreparationPrinted_data()
{
    QTest::addColumn<QString>("lang");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
}

/// Layout 3 (ISO/IEC 17025 6.4, 7.5): the page "Instruments and preparation" names the receiver
/// the raw log names (the .vbb's serial 12411) as the register holds it, with its certificate and
/// its status on the test date, the pedal switch, the five checks and the preparation answers;
/// verify evaluates again with the embedded instruments (no register given to it) and confirms.
void TestRecordPdf::instrumentsAndPreparationPrinted()
{
    REQUIRE_POPPLER();
    BRAKELAB_REQUIRE_SHARED(vbb, "real/racelogic-brakestop-100hz.vbb");
    QFETCH(QString, lang);
    const bool zh = lang == QLatin1String("zh_CN");
    ui::Language::set(lang);
    const QByteArray reg = R"({"instruments": [
        {"role": "receiver", "vendor": "Racelogic", "model": "VBOX 3i", "serial": "12411",
         "constellations": ["GPS", "BDS"], "frequencies": ["L1", "L2", "B1I"],
         "certificate": "JZ-2025-0815", "laboratory": "Hubei Metrology Institute",
         "calibrated": "2025-03-01", "valid_until": "2026-01-20",
         "mpe": {"speed_kmh": 0.1, "position_m": 0.02, "heading_deg": 0.2, "time_s": 1e-6}},
        {"role": "pedal_switch", "model": "PS-10", "serial": "P-77", "certificate": "JZ-2025-0901",
         "valid_until": "2027-02-28", "trigger_force_n": 8, "delay_ms": 3},
        {"role": "receiver", "model": "Spare", "serial": "99999", "certificate": "X",
         "valid_until": "2027-01-01"}
    ]})";
    Result<InstrumentRegister> parsed = InstrumentRegister::fromJson(reg);
    QVERIFY2(parsed.ok(), qPrintable(parsed ? QString() : parsed.error().detail));
    Session s;
    s.form = fullForm(); // tested 2026-01-06: the receiver's certificate ends in 14 days
    s.form.preparation.answers[QStringLiteral("tyres")] = PreparationAnswer::Yes;
    s.form.preparation.answers[QStringLiteral("air_reservoir")] = PreparationAnswer::NotApplicable;
    s.form.preparation.notes[QStringLiteral("tyres")] = QStringLiteral("230 kPa");
    s.instruments = *parsed;
    QVERIFY(addFile(s, vbb));
    s.evaluate();
    QCOMPARE(s.sources().front().log.receiver.serial, QStringLiteral("12411"));
    const RunInstruments &ri = s.sources().front().analysis.instruments;
    QVERIFY(ri.receiver && ri.pedalDevice);
    QCOMPARE(ri.receiver->certificate, QStringLiteral("JZ-2025-0815"));
    const InspectionRecord rec = buildInspectionRecord(s, {}, lang, QDateTime::currentDateTimeUtc());
    QCOMPARE(rec.layout, core::kRecordLayout);
    QVERIFY(rec.instruments);
    QCOMPARE(int(rec.instruments->size()), 2); // the spare receiver is not this test's
    const QString pdf = m_dir.filePath(QStringLiteral("instruments-%1.pdf").arg(lang));
    QVERIFY(ui::RecordPainter(rec).writePdf(pdf));
    const QStringList pages = pdfText(pdf).split(u'\f', Qt::SkipEmptyParts);
    QString page;
    for (const QString &p : pages)
        if (squeezed(p).contains(zh ? QStringLiteral("检验仪器与准备") : QStringLiteral("Instrumentsandpreparation")))
            page = squeezed(p);
    QVERIFY2(!page.isEmpty(), "no instruments page");
    QVERIFY2(page.contains(QStringLiteral("12411")) && page.contains(QStringLiteral("JZ-2025-0815"))
                 && page.contains(QStringLiteral("2026-01-20")) && page.contains(QStringLiteral("P-77")),
             qPrintable(page));
    QVERIFY2(!page.contains(QStringLiteral("99999")), qPrintable(page));
    // 14 days of validity left on 2026-01-06: valid, expires soon.
    QVERIFY2(page.contains(zh ? QStringLiteral("有效，即将到期") : QStringLiteral("valid,expiressoon")),
             qPrintable(page));
    QVERIFY2(page.contains(zh ? QStringLiteral("14天") : QStringLiteral("14days")), qPrintable(page));
    // Layout 4: the limits are the requirements in words, not codes such as "≥0天".
    QVERIFY2(page.contains(zh ? QStringLiteral("试验日在有效期内") : QStringLiteral("validonthetestdate")),
             qPrintable(page));
    QVERIFY2(page.contains(zh ? QStringLiteral("不超过表1") : QStringLiteral("withinTable1")),
             qPrintable(page));
    QVERIFY2(!page.contains(zh ? QStringLiteral("≥0天") : QStringLiteral("≥0days")), qPrintable(page));
    QVERIFY2(page.contains(zh ? QStringLiteral("230kPa") : QStringLiteral("230kPa")), qPrintable(page));
    QVERIFY2(page.contains(zh ? QStringLiteral("不适用") : QStringLiteral("notapplicable")), qPrintable(page));
    // The budget page names the certificates whose maximum errors it used (0.1 km/h, not
    // Table 1's 0.25 km/h).
    QVERIFY(s.sources().front().analysis.budgetFromCertificate);
    QCOMPARE(rec.runs.front().budget.speedMpeMps * 3.6, 0.1);
    QVERIFY2(squeezed(pages.join(QString())).contains(QStringLiteral("JZ-2025-0815(12411)")),
             "the budget page does not name the certificate");
    // The run's own page of checks leaves them out and points here.
    const QString text = squeezed(pages.join(QString()));
    QCOMPARE(int(text.count(zh ? QStringLiteral("列于“检验仪器与准备”页")
                               : QStringLiteral("listedonthepage“Instrumentsandpreparation”"))),
             int(rec.runs.size()));
    // The embedded record holds the instruments; verify needs no register to confirm it.
    const QJsonObject json = rec.toJson();
    QCOMPARE(json.value(QLatin1String("instruments")).toObject().value(QLatin1String("instruments"))
                 .toArray().size(), 2);
    QString out;
    QVERIFY2(cli({ QStringLiteral("verify"), pdf, vbb }, &out) == 0, qPrintable(out));
    ui::Language::set(QStringLiteral("en"));
}

QTEST_MAIN(TestRecordPdf)
#include "tst_record_pdf.moc"
