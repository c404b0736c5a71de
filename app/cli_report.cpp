// SPDX-License-Identifier: GPL-3.0-or-later
// brakelab-cli report / verify (docs/report.md): wiring only. The record is built by
// core/report/inspection_record, painted by ui/report/RecordPainter.
#include "cli_report.h"
#include "cli_common.h"
#include "cli.h"

#include "core/analysis/limits.h"
#include "core/formats/format_table.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"
#include "ui/fonts.h"
#include "ui/language.h"
#include "ui/report/record_painter.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QProcess>
#include <QRegularExpression>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <cmath>
#include <cstdio>

namespace brakelab::app {

namespace {

    using namespace brakelab::core;

    using namespace brakelab::app::cli;

    constexpr int kExitRefuted = 1;

    void out(const QString &text)
    {
        cli::out((text + u'\n').toUtf8());
    }

    bool parse(QCommandLineParser &p, const QStringList &args, int &code)
    {
        return parseOrFail(p, args, code);
    }

    /// Reads a raw log into a session source (bytes hashed as read). False with the message
    /// printed.
    bool addSource(Session &session, const QString &path, formats::LogFormat format)
    {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly)) {
            err(QStringLiteral("brakelab-cli: cannot read %1: %2").arg(path, f.errorString()));
            return false;
        }
        const QByteArray bytes = f.readAll();
        Result<RecordedRun> r = formats::readLogData(bytes, path, session.readOptions(format));
        if (!r) {
            err(QStringLiteral("brakelab-cli: %1: %2").arg(path, r.error().toString()));
            return false;
        }
        SessionSource s;
        s.path = QFileInfo(path).absoluteFilePath();
        s.sha256Hex = sha256Hex(bytes);
        s.sizeBytes = bytes.size();
        s.format = format;
        s.log = std::move(r).value();
        session.addSource(std::move(s));
        return true;
    }

    bool writeFile(const QString &path, const QByteArray &bytes)
    {
        QSaveFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
            err(QStringLiteral("brakelab-cli: cannot write %1: %2").arg(path, f.errorString()));
            return false;
        }
        return true;
    }

    /// pdftotext of a PDF split into pages, or nullopt when poppler-utils are missing or fail.
    std::optional<QStringList> pdfPages(const QString &pdf)
    {
        const QString tool = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
        if (tool.isEmpty())
            return std::nullopt;
        QProcess proc;
        proc.start(
            tool, { QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-") });
        if (!proc.waitForFinished(60000) || proc.exitStatus() != QProcess::NormalExit
            || proc.exitCode() != 0)
            return std::nullopt;
        QStringList pages = QString::fromUtf8(proc.readAllStandardOutput()).split(u'\f');
        if (!pages.isEmpty() && pages.last().trimmed().isEmpty())
            pages.removeLast();
        return pages;
    }

    QString squeeze(QString s)
    {
        s.remove(QRegularExpression(QStringLiteral("\\s+")));
        return s;
    }

} // namespace

bool reportCommandRequested(int argc, char *argv[])
{
    return argc > 1 && (qstrcmp(argv[1], "report") == 0 || qstrcmp(argv[1], "verify") == 0);
}

int runWithGuiApplication(int argc, char *argv[])
{
    // Headless by default (a station PC over ssh, CI): the record needs fonts, not a screen.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY")
        && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("brakelab-cli"));
    QApplication::setApplicationVersion(QStringLiteral(BRAKELAB_VERSION));
    // The charts take the application font: give it the record's CJK families.
    ui::Fonts::install();
    QStringList args = QApplication::arguments();
    args.removeFirst();
    return runCli(args);
}

namespace {

    /// The options of `report`: the logs, the PDF and its language, META.json, the results
    /// files, the creation time, the station key and the evaluation options of `analyze`.
    void addReportOptions(QCommandLineParser &p)
    {
        p.setApplicationDescription(QStringLiteral(
            "Write the inspection record (GB/T 44415-2024 Annex A Table A.1) of every braking run "
            "of the logs as a PDF: one record per run, a summary and the traceability data."));
        p.addHelpOption();
        p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Raw logs (one vehicle)."),
            QStringLiteral("FILE…"));
        p.addOption({ { QStringLiteral("o"), QStringLiteral("output") },
            QStringLiteral("Output PDF."), QStringLiteral("OUT.pdf") });
        p.addOption({ QStringLiteral("lang"),
            QStringLiteral("Language of the record: zh_CN or en (default zh_CN)."),
            QStringLiteral("CODE"), QStringLiteral("zh_CN") });
        p.addOption({ QStringLiteral("csv"), QStringLiteral("Also write the results as CSV."),
            QStringLiteral("OUT.csv") });
        p.addOption({ QStringLiteral("json"), QStringLiteral("Also write the results as JSON."),
            QStringLiteral("OUT.json") });
        p.addOption({ QStringLiteral("created"),
            QStringLiteral("Creation time printed (ISO 8601; default now). For reproducible "
                           "records."),
            QStringLiteral("TIME") });
        // The options of `analyze` (they override META.json).
        addEvaluationOptions(p);
        addStationKeyOption(p);
    }

    /// FILE… and -o OUT.pdf given, --lang zh_CN or en into lang; false (message printed) when
    /// not.
    bool readReportTarget(const QCommandLineParser &p, QString &lang)
    {
        if (p.positionalArguments().isEmpty() || !p.isSet(QStringLiteral("output"))) {
            err(QStringLiteral("brakelab-cli report: FILE… and -o OUT.pdf expected"));
            return false;
        }
        lang = p.value(QStringLiteral("lang"));
        if (lang != QLatin1String("zh_CN") && lang != QLatin1String("en")) {
            err(QStringLiteral("brakelab-cli report: --lang must be zh_CN or en, not '%1'")
                    .arg(lang));
            return false;
        }
        return true;
    }

    /// --created TIME into created (unchanged when absent); false (message printed) when it is
    /// no ISO 8601 date-time.
    bool readCreated(const QCommandLineParser &p, QDateTime &created)
    {
        if (!p.isSet(QStringLiteral("created")))
            return true;
        created = QDateTime::fromString(p.value(QStringLiteral("created")), Qt::ISODate);
        if (!created.isValid()) {
            err(QStringLiteral("brakelab-cli: --created needs an ISO 8601 date-time"));
            return false;
        }
        return true;
    }

    /// The logs read into the session and evaluated (evaluateSession). kExitOk, else the exit
    /// code with the reason printed (a log unreadable or without a braking run).
    int evaluateLogs(Session &session, const QStringList &files, formats::LogFormat format)
    {
        for (const QString &file : files)
            if (!addSource(session, file, format))
                return kExitInput;
        return evaluateSession(session, "report") ? kExitOk : kExitInput;
    }

    /// The record of the evaluated session, sealed with the station key when there is one.
    InspectionRecord issueRecord(const Session &session, const RecordMetadata &meta,
        const QString &lang, const QDateTime &created,
        const std::optional<archive::StationKey> &key)
    {
        ui::Language::set(lang);
        InspectionRecord record = buildInspectionRecord(session, meta, lang, created);
        if (key)
            archive::sealRecord(record, *key);
        if (ui::RecordPainter::cjkFamilies().isEmpty() && lang == QLatin1String("zh_CN"))
            err(QStringLiteral("brakelab-cli: warning: no CJK font installed (install "
                               "fonts-wqy-microhei or fonts-noto-cjk); Chinese text will not "
                               "render"));
        return record;
    }

    /// The record's PDF (-o), its results as CSV and JSON when asked, and the summary line.
    int writeRecord(const QCommandLineParser &p, const InspectionRecord &record,
        const Session &session)
    {
        const ui::RecordPainter painter(record);
        QString why;
        if (!painter.writePdf(p.value(QStringLiteral("output")), &why)) {
            err(QStringLiteral("brakelab-cli: ") + why);
            return kExitInput;
        }
        if (p.isSet(QStringLiteral("csv"))
            && !writeFile(p.value(QStringLiteral("csv")), recordResultsCsv(record)))
            return kExitInput;
        if (p.isSet(QStringLiteral("json"))
            && !writeFile(p.value(QStringLiteral("json")),
                QJsonDocument(recordResultsJson(record, session)).toJson()))
            return kExitInput;
        const auto count = [](qsizetype n, const char *one, const char *many) {
            return QString::number(n) + u' ' + QLatin1String(n == 1 ? one : many);
        };
        out(QStringLiteral("%1: record %6, %2, %3, results SHA-256 %4%5")
                .arg(p.value(QStringLiteral("output")))
                .arg(count(record.runs.size(), "run", "runs"))
                .arg(count(painter.pageCount(), "page", "pages"))
                .arg(QString::fromLatin1(record.resultsSha256),
                    record.seal ? QStringLiteral(", sealed by ") + record.seal->fingerprint()
                                : QString(),
                    record.recordId()));
        return kExitOk;
    }

} // namespace

int reportCommand(const QStringList &args)
{
    QCommandLineParser p;
    addReportOptions(p);
    int code = kExitOk;
    if (!parse(p, args, code))
        return code;
    std::optional<archive::StationKey> key;
    if (!readStationKey(p, key, code))
        return code;
    QString lang;
    if (!readReportTarget(p, lang))
        return kExitUsage;
    Session session;
    RecordMetadata meta;
    formats::LogFormat format = formats::LogFormat::Auto;
    if (!readEvaluationOptions(p, session, meta, format, code))
        return code;
    QDateTime created = QDateTime::currentDateTimeUtc();
    if (!readCreated(p, created))
        return kExitUsage;
    if ((code = evaluateLogs(session, p.positionalArguments(), format)) != kExitOk)
        return code;
    const InspectionRecord record = issueRecord(session, meta, lang, created, key);
    return writeRecord(p, record, session);
}

int verifyCommand(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Re-evaluate the raw logs of an inspection record and confirm (exit 0) or refute (exit 1, "
        "one line why) that the report's figures and hashes match them."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("REPORT"), QStringLiteral("The record PDF."));
    p.addPositionalArgument(
        QStringLiteral("RAW"), QStringLiteral("Its raw logs."), QStringLiteral("RAW…"));
    p.addOption({ QStringLiteral("no-text"),
        QStringLiteral("Do not compare the visible text (pdftotext) with the record.") });
    p.addOption({ QStringLiteral("seal"),
        QStringLiteral("Refute unless the record is sealed by the station key of this fingerprint "
                       "(SHA256:…, as brakelab-cli keygen and the record print it)."),
        QStringLiteral("FINGERPRINT") });
    addReceiverProfileOption(p); // the profile the record's logs were read with
    int code = kExitOk;
    if (!parse(p, args, code))
        return code;
    const QStringList pos = p.positionalArguments();
    if (pos.size() < 2) {
        err(QStringLiteral("brakelab-cli verify: REPORT.pdf and at least one RAW log expected"));
        return kExitUsage;
    }
    const QString reportPath = pos.first();
    auto refute = [](const QString &why) {
        out(QStringLiteral("refuted: ") + why);
        return kExitRefuted;
    };

    QFile pdf(reportPath);
    if (!pdf.open(QIODevice::ReadOnly)) {
        err(QStringLiteral("brakelab-cli: cannot read %1: %2").arg(reportPath, pdf.errorString()));
        return kExitInput;
    }
    const QByteArray recordJson = extractRecordJson(pdf.readAll());
    if (recordJson.isEmpty())
        return refute(
            QStringLiteral("%1 holds no (or more than one) BrakeLab record").arg(reportPath));
    Result<EmbeddedRecord> embedded = parseRecordJson(recordJson);
    if (!embedded)
        return refute(
            QStringLiteral("the embedded record is malformed: ") + embedded.error().toString());
    const EmbeddedRecord &e = *embedded;
    if (sha256Hex(QJsonDocument(e.results).toJson(QJsonDocument::Compact)) != e.resultsSha256)
        return refute(QStringLiteral("the embedded results do not match their SHA-256"));
    // The record number covers the whole record: one changed key and it is another record's.
    // (A record made before record numbers has none: it prints the results' first digits.)
    if (!e.number.isEmpty() && e.number != e.contentNumber)
        return refute(QStringLiteral("the record number %1 does not match the record's content "
                                     "(%2): it was changed after it was issued")
                          .arg(e.number, e.contentNumber));
    // The station's seal: a signature over the whole embedded record, so that a record changed
    // and re-hashed after sealing is refuted even where the re-evaluation cannot see it (the
    // station, the reviewer, the form).
    if (e.seal && !archive::sealVerifies(e))
        return refute(QStringLiteral("the station seal %1 does not match the record: it was "
                                     "changed after it was sealed")
                          .arg(e.seal->fingerprint()));
    const QString wantSeal = p.value(QStringLiteral("seal")).trimmed();
    if (!wantSeal.isEmpty() && (!e.seal || e.seal->fingerprint().compare(wantSeal, Qt::CaseInsensitive) != 0))
        return refute(e.seal ? QStringLiteral("sealed by %1, not by %2").arg(e.seal->fingerprint(), wantSeal)
                             : QStringLiteral("the record is not sealed (%1 expected)").arg(wantSeal));

    // Match the raw logs to the record's sources by SHA-256.
    std::vector<QString> matched(e.sources.size());
    for (int i = 1; i < pos.size(); ++i) {
        QFile f(pos.at(i));
        if (!f.open(QIODevice::ReadOnly)) {
            err(QStringLiteral("brakelab-cli: cannot read %1: %2").arg(pos.at(i), f.errorString()));
            return kExitInput;
        }
        const QByteArray sha = sha256Hex(f.readAll());
        bool found = false;
        for (std::size_t s = 0; s < e.sources.size(); ++s)
            if (e.sources[s].sha256Hex == sha && matched[s].isEmpty()) {
                matched[s] = pos.at(i);
                found = true;
                break;
            }
        if (!found)
            return refute(
                QStringLiteral("%1: SHA-256 %2 matches no raw log of the report (the file "
                               "changed or does not belong to it)")
                    .arg(pos.at(i), QString::fromLatin1(sha)));
    }
    for (std::size_t s = 0; s < e.sources.size(); ++s)
        if (matched[s].isEmpty())
            return refute(QStringLiteral("raw log %1 of the report (%2, SHA-256 %3) was not given")
                              .arg(s + 1)
                              .arg(e.sources[s].name, QString::fromLatin1(e.sources[s].sha256Hex)));

    // Re-evaluate with the recorded form and settings.
    Session session;
    session.form = e.form;
    session.settings = e.settings;
    // The instruments as the record names them (layout 3), not today's register.
    session.instruments = e.instruments;
    session.receiverSerial = e.receiverSerial;
    session.pedalSerial = e.pedalSerial;
    if (!readReceiverProfileOption(p, session.receiverProfile))
        return kExitUsage;
    for (std::size_t s = 0; s < e.sources.size(); ++s)
        if (!addSource(session, matched[s], e.sources[s].format))
            return kExitInput;
    session.evaluate();
    ui::Language::set(e.language);
    InspectionRecord record
        = buildInspectionRecord(session, e.meta, e.language, e.created, e.layout);
    const QString diff = firstResultsDifference(e.results, record.resultsJson());
    if (!diff.isEmpty())
        return refute(diff);
    if (record.resultsSha256 != e.resultsSha256)
        return refute(QStringLiteral("the results SHA-256 differs from the re-evaluation"));

    // The visible text must be the record's: render it again and compare page by page.
    QString textNote;
    if (!p.isSet(QStringLiteral("no-text"))) {
        for (std::size_t s = 0; s < e.sources.size(); ++s)
            record.sources[s].name = e.sources[s].name;
        record.softwareVersion = e.softwareVersion;
        record.seal = e.seal; // its fingerprint is printed: compared with the rest
        record.amendment = e.amendment;
        record.voided = e.voided;
        record.fixedNumber = e.printedNumber();
        record.legacyLayout = e.number.isEmpty(); // made before record numbers
        record.layout = e.layout;                  // before the receiver row: without it
        QTemporaryDir tmp;
        const QString again = tmp.filePath(QStringLiteral("expected.pdf"));
        QString why;
        ui::RecordPainter expectedPainter(record);
        expectedPainter.setChartsEnabled(false);
        if (!tmp.isValid() || !expectedPainter.writePdf(again, &why)) {
            err(QStringLiteral("brakelab-cli: cannot render the comparison record: ") + why);
            return kExitInput;
        }
        const auto shown = pdfPages(reportPath);
        const auto expected = pdfPages(again);
        if (!shown || !expected) {
            textNote = QStringLiteral(" (visible text not compared: pdftotext of poppler-utils "
                                      "not available)");
            err(QStringLiteral("brakelab-cli: warning:") + textNote);
        } else {
            if (shown->size() != expected->size())
                return refute(QStringLiteral("the report has %1 pages, the record %2")
                                  .arg(shown->size())
                                  .arg(expected->size()));
            // Every line of the record (charts aside) must appear on its page, in order.
            for (qsizetype i = 0; i < shown->size(); ++i) {
                const QString page = squeeze(shown->at(i));
                qsizetype from = 0;
                for (const QString &line : expected->at(i).split(u'\n')) {
                    const QString want = squeeze(line);
                    if (want.isEmpty())
                        continue;
                    const qsizetype at = page.indexOf(want, from);
                    if (at < 0)
                        return refute(QStringLiteral("the visible text of page %1 differs from "
                                                     "the embedded record (edited): '%2' missing")
                                          .arg(i + 1)
                                          .arg(line.trimmed()));
                    from = at + want.size();
                }
            }
        }
    }
    const QString versionNote = e.softwareVersion == QStringLiteral("BrakeLab " BRAKELAB_VERSION)
        ? QString()
        : QStringLiteral(" (made by %1, checked by BrakeLab " BRAKELAB_VERSION ")")
              .arg(e.softwareVersion);
    const QString sealNote = e.seal
        ? QStringLiteral("; sealed by %1 on %2 UTC")
              .arg(e.seal->fingerprint(),
                   e.created.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")))
        : QStringLiteral("; not sealed");
    out(QStringLiteral("confirmed: %1 (record %8) matches %2 raw logs, %3 runs, results SHA-256 "
                       "%4%5%6%7")
            .arg(reportPath)
            .arg(e.sources.size())
            .arg(record.runs.size())
            .arg(QString::fromLatin1(record.resultsSha256), sealNote, versionNote, textNote,
                 e.printedNumber()));
    return kExitOk;
}

} // namespace brakelab::app
