// SPDX-License-Identifier: GPL-3.0-or-later
// brakelab-cli archive (docs/archive.md): wiring only. The archive is core/archive; the record is
// built by core/report and painted by ui/report/RecordPainter, as `report` does.
#include "cli_archive.h"
#include "cli_common.h"
#include "cli_instruments.h"

#include "core/analysis/limits.h"
#include "core/archive/archive.h"
#include "core/archive/archive_location.h"
#include "core/archive/server_address.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"

#ifdef BRAKELAB_CLI_REPORT
#include "ui/language.h"
#include "ui/report/record_painter.h"
#endif

#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QSettings>
#include <QTemporaryDir>

#include <cmath>
#include <functional>

#ifdef Q_OS_UNIX
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace brakelab::app {

namespace {

    using namespace brakelab::core;
    using namespace brakelab::app::cli;
    using archive::Archive;
    using archive::ArchiveError;
    using archive::ArchiveErrorCode;

    constexpr int kExitProblems = 1; ///< verify: the archive is not intact

    const char *kArchiveUsage
        = "usage: brakelab-cli archive <command> [options]\n"
          "\n"
          "commands:\n"
          "  add FILE...       evaluate the logs, print the record and keep the test\n"
          "  list              the tests, newest first (--plate, --vin, --text, --from, --to,\n"
          "                    --verdict, --limit)\n"
          "  show ID           one test: meta, files, runs\n"
          "  export ID -o DIR  the raw logs, record.pdf and results.json of a test\n"
          "  reprint ID -o FILE.pdf [--lang CODE]   the record (a void test's marked VOID)\n"
          "  amend ID --meta META.json   a corrected version of a test\n"
          "  void ID --reason TEXT       mark a test void\n"
          "  verify            check the archive against its hash chain and its store\n"
          "  init              create the archive on a PostgreSQL server, with its roles\n"
          "  grant USER --role operator|supervisor|auditor   give a server login its role\n"
          "  sync --from LOCAL --db URL   upload a laptop's archive folder to the server\n"
          "\n"
          "Every command takes --db PATH (default: $BRAKELAB_ARCHIVE, the desktop application's\n"
          "Preferences, or its data folder); PATH may be a server address\n"
          "postgresql://USER@HOST[:PORT]/DBNAME (the password from ~/.pgpass or PGPASSWORD),\n"
          "with ?sslmode=verify-full&sslrootcert=CA.crt[&sslcert=C.crt&sslkey=C.key] for a\n"
          "server on another machine (docs/archive.md, \"The connection to the server\").\n"
          "Run 'brakelab-cli archive <command> --help'.\n";

    void outLine(const QString &text)
    {
        cli::out((text + u'\n').toUtf8());
    }

    void addDbOption(QCommandLineParser &p)
    {
        p.addOption({ QStringLiteral("db"),
            QStringLiteral("The archive folder, or the archive server "
                           "postgresql://USER@HOST[:PORT]/DBNAME (default: $BRAKELAB_ARCHIVE, "
                           "Preferences, or the desktop application's data folder)."),
            QStringLiteral("PATH") });
    }

    QString archiveFolder(const QCommandLineParser &p)
    {
        return archive::ArchiveLocation::resolve(p.value(QStringLiteral("db")),
                                                 archive::ArchiveLocation::desktopSetting());
    }

    int archiveFailure(const ArchiveError &e)
    {
        err(QStringLiteral("brakelab-cli: archive: ") + e.detail);
        return kExitInput;
    }

    /// Opens for writing (created when missing).
    std::unique_ptr<Archive> openForWriting(const QCommandLineParser &p, int &code)
    {
        auto a = Archive::open(archiveFolder(p), Archive::Access::ReadWrite);
        if (!a) {
            code = archiveFailure(a.error());
            return nullptr;
        }
        return std::move(*a);
    }

    /// The station key first (its passphrase; nothing is created when it cannot be opened), then
    /// the archive opened for writing with it.
    std::unique_ptr<Archive> openForSigning(const QCommandLineParser &p, int &code)
    {
        std::optional<archive::StationKey> key;
        if (!readStationKey(p, key, code))
            return nullptr;
        std::unique_ptr<Archive> a = openForWriting(p, code);
        if (a && key)
            a->setSigningKey(*key);
        return a;
    }

    /// Opens an existing archive, read-only when it cannot be written.
    std::unique_ptr<Archive> openForReading(const QCommandLineParser &p, int &code)
    {
        auto a = Archive::openExisting(archiveFolder(p));
        if (!a) {
            code = archiveFailure(a.error());
            return nullptr;
        }
        return std::move(*a);
    }

    bool readId(const QCommandLineParser &p, qint64 &id, const char *command)
    {
        const QStringList pos = p.positionalArguments();
        bool ok = false;
        id = pos.size() == 1 ? pos.first().toLongLong(&ok) : 0;
        if (!ok || id <= 0) {
            err(QStringLiteral("brakelab-cli archive %1: exactly one test ID (a positive number) "
                               "expected")
                    .arg(QLatin1String(command)));
            return false;
        }
        return true;
    }

    /// Decodes raw bytes into a session source that keeps them (the archive stores them).
    bool addSource(Session &session, const QString &path, const QByteArray &bytes,
                   formats::LogFormat format)
    {
        Result<RecordedRun> r = formats::readLogData(bytes, path, session.readOptions(format));
        if (!r) {
            err(QStringLiteral("brakelab-cli: %1: %2").arg(path, r.error().toString()));
            return false;
        }
        SessionSource s;
        s.path = path;
        s.sha256Hex = sha256Hex(bytes);
        s.sizeBytes = bytes.size();
        s.rawData = bytes;
        s.format = format;
        s.log = std::move(r).value();
        session.addSource(std::move(s));
        return true;
    }

    /// The record PDF of the session, as `report` prints it; empty (with a warning) when this
    /// brakelab-cli was built without the desktop application's painter.
    bool recordPdf(const Session &session, const RecordMetadata &meta, const QString &lang,
                   const std::optional<archive::StationKey> &key, QByteArray &pdf,
                   const std::optional<RecordAmendment> &amendment = std::nullopt,
                   const std::optional<RecordVoid> &voided = std::nullopt)
    {
#ifdef BRAKELAB_CLI_REPORT
        ui::Language::set(lang);
        InspectionRecord record
            = buildInspectionRecord(session, meta, lang, QDateTime::currentDateTimeUtc());
        record.amendment = amendment;
        record.voided = voided;
        if (key)
            archive::sealRecord(record, *key); // the record the archive holds is sealed too
        if (ui::RecordPainter::cjkFamilies().isEmpty() && lang == QLatin1String("zh_CN"))
            err(QStringLiteral("brakelab-cli: warning: no CJK font installed (install "
                               "fonts-wqy-microhei or fonts-noto-cjk); Chinese text will not "
                               "render"));
        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("record.pdf"));
        QString why;
        if (!tmp.isValid() || !ui::RecordPainter(record).writePdf(path, &why)) {
            err(QStringLiteral("brakelab-cli: cannot print the record: ") + why);
            return false;
        }
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly)) {
            err(QStringLiteral("brakelab-cli: cannot read the record: ") + f.errorString());
            return false;
        }
        pdf = f.readAll();
#else
        Q_UNUSED(session)
        Q_UNUSED(meta)
        Q_UNUSED(lang)
        Q_UNUSED(key)
        Q_UNUSED(amendment)
        Q_UNUSED(voided)
        pdf.clear();
        err(QStringLiteral("brakelab-cli: warning: built without the desktop application: the "
                           "test is archived without its printed record"));
#endif
        return true;
    }

    bool langOption(const QCommandLineParser &p, QString &lang)
    {
        if (p.isSet(QStringLiteral("lang")))
            lang = p.value(QStringLiteral("lang"));
        if (lang != QLatin1String("zh_CN") && lang != QLatin1String("en")) {
            err(QStringLiteral("brakelab-cli archive: --lang must be zh_CN or en, not '%1'").arg(lang));
            return false;
        }
        return true;
    }

    QJsonObject savedJson(const archive::SavedVersion &s)
    {
        QJsonObject o;
        o[QLatin1String("id")] = s.id;
        o[QLatin1String("version")] = s.version;
        o[QLatin1String("sha256")] = QString::fromLatin1(s.sha256Hex);
        return o;
    }

    /// The tail of `add` and `amend`: the record of the evaluated session printed (an amended
    /// one says which record it replaces), the test made of the session, the record and the
    /// logs, kept by `keep` (Archive::add or Archive::amend), and the new version's ID printed
    /// ({"id", "version", "sha256"} with --json). Returns the exit code.
    int keepTest(const QCommandLineParser &p, const Archive &a, const Session &session,
                 const RecordMetadata &meta, const QString &lang,
                 const std::optional<RecordAmendment> &amendment,
                 const std::function<archive::ArchiveResult<archive::SavedVersion>(
                     const archive::NewTest &)> &keep)
    {
        QByteArray pdf;
        if (!recordPdf(session, meta, lang, a.signingKey(), pdf, amendment))
            return kExitInput;
        auto saved = keep(archive::newTestFromSession(session, meta, pdf, lang));
        if (!saved)
            return archiveFailure(saved.error());
        if (p.isSet(QStringLiteral("json")))
            cli::out(QJsonDocument(savedJson(*saved)).toJson(QJsonDocument::Compact) + '\n');
        else
            outLine(QString::number(saved->id));
        return kExitOk;
    }

    // ---- add -------------------------------------------------------------------------------

    int addCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Evaluate the raw logs of one vehicle test as 'report' does, print its record and "
            "keep the test in the archive: the logs and the record under their SHA-256, the "
            "form, the settings and every run's results. Prints the new test's ID."));
        p.addHelpOption();
        p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Raw logs (one vehicle)."),
                                QStringLiteral("FILE…"));
        p.addOption({ QStringLiteral("lang"),
            QStringLiteral("Language of the printed record: zh_CN or en (default zh_CN)."),
            QStringLiteral("CODE"), QStringLiteral("zh_CN") });
        p.addOption({ QStringLiteral("json"),
            QStringLiteral("Print {\"id\", \"version\", \"sha256\"}.") });
        p.addOption({ QStringLiteral("duplicate"),
            QStringLiteral("Keep a second test of logs and a form that are archived already "
                           "(refused without it: 'already archived as test N').") });
        addEvaluationOptions(p);
        addDbOption(p);
        addStationKeyOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        const QStringList files = p.positionalArguments();
        if (files.isEmpty()) {
            err(QStringLiteral("brakelab-cli archive add: FILE… expected"));
            return kExitUsage;
        }
        QString lang = QStringLiteral("zh_CN");
        if (!langOption(p, lang))
            return kExitUsage;
        Session session;
        RecordMetadata meta;
        formats::LogFormat format = formats::LogFormat::Auto;
        if (!readEvaluationOptions(p, session, meta, format, code))
            return code;
        // The archive is opened first: a read-only or full archive is reported before the work.
        std::unique_ptr<Archive> a = openForSigning(p, code);
        if (!a)
            return code;
        // register from the archive when --instruments is not given: its instruments in service
        // name the run's receiver and pedal device for the checks (ISO/IEC 17025 6.4).
        if (!session.instruments)
            session.instruments = archiveRegisterForRun(*a);
        for (const QString &file : files) {
            QFile f(file);
            if (!f.open(QIODevice::ReadOnly)) {
                err(QStringLiteral("brakelab-cli: cannot read %1: %2").arg(file, f.errorString()));
                return kExitInput;
            }
            if (!addSource(session, QFileInfo(file).absoluteFilePath(), f.readAll(), format))
                return kExitInput;
        }
        if (!evaluateSession(session, "archive"))
            return kExitInput;
        const bool duplicate = p.isSet(QStringLiteral("duplicate"));
        return keepTest(p, *a, session, meta, lang, std::nullopt,
                        [&](const archive::NewTest &test) { return a->add(test, duplicate); });
    }

    // ---- list ------------------------------------------------------------------------------

    int listCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "List the archived tests (their current versions), newest test date first."));
        p.addHelpOption();
        p.addOption({ QStringLiteral("plate"), QStringLiteral("Plate begins with P."),
            QStringLiteral("P") });
        p.addOption({ QStringLiteral("vin"), QStringLiteral("VIN contains V."), QStringLiteral("V") });
        p.addOption({ QStringLiteral("text"),
            QStringLiteral("Plate, VIN, make and model, operator or site contains T."),
            QStringLiteral("T") });
        p.addOption({ QStringLiteral("from"), QStringLiteral("Test date on or after."),
            QStringLiteral("YYYY-MM-DD") });
        p.addOption({ QStringLiteral("to"), QStringLiteral("Test date on or before."),
            QStringLiteral("YYYY-MM-DD") });
        p.addOption({ QStringLiteral("verdict"),
            QStringLiteral("pass, fail, invalid or not_judged."), QStringLiteral("V") });
        p.addOption({ QStringLiteral("limit"), QStringLiteral("At most N tests (default 100)."),
            QStringLiteral("N"), QStringLiteral("100") });
        p.addOption({ QStringLiteral("json"),
            QStringLiteral("Print {\"tests\": [{\"id\", \"version\", \"plate\", \"vin\", "
                           "\"date\", \"verdict\", \"runs\", \"voided\"}]}.") });
        addDbOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        if (!p.positionalArguments().isEmpty()) {
            err(QStringLiteral("brakelab-cli archive list: no positional argument expected"));
            return kExitUsage;
        }
        archive::ListQuery q;
        q.plate = p.value(QStringLiteral("plate"));
        q.vin = p.value(QStringLiteral("vin"));
        q.text = p.value(QStringLiteral("text"));
        for (const char *key : { "from", "to" }) {
            const QString name = QLatin1String(key);
            if (!p.isSet(name))
                continue;
            const QDate d = QDate::fromString(p.value(name), Qt::ISODate);
            if (!d.isValid() || p.value(name).size() != 10) {
                err(QStringLiteral("brakelab-cli archive list: --%1 needs a date YYYY-MM-DD, not "
                                   "'%2'")
                        .arg(name, p.value(name)));
                return kExitUsage;
            }
            (name == QLatin1String("from") ? q.from : q.to) = d;
        }
        if (p.isSet(QStringLiteral("verdict"))) {
            q.verdict = p.value(QStringLiteral("verdict"));
            static const QStringList verdicts { QStringLiteral("pass"), QStringLiteral("fail"),
                QStringLiteral("invalid"), QStringLiteral("not_judged") };
            if (!verdicts.contains(q.verdict)) {
                err(QStringLiteral("brakelab-cli archive list: --verdict must be pass, fail, "
                                   "invalid or not_judged, not '%1'")
                        .arg(q.verdict));
                return kExitUsage;
            }
        }
        bool ok = false;
        q.limit = p.value(QStringLiteral("limit")).toInt(&ok);
        if (!ok || q.limit < 1) {
            err(QStringLiteral("brakelab-cli archive list: --limit needs a positive whole number"));
            return kExitUsage;
        }
        std::unique_ptr<Archive> a = openForReading(p, code);
        if (!a)
            return code;
        auto tests = a->list(q);
        if (!tests)
            return archiveFailure(tests.error());
        if (p.isSet(QStringLiteral("json"))) {
            QJsonArray list;
            for (const archive::TestSummary &t : *tests) {
                QJsonObject o;
                o[QLatin1String("id")] = t.id;
                o[QLatin1String("version")] = t.version;
                o[QLatin1String("test")] = t.testId;
                o[QLatin1String("plate")] = t.plate;
                o[QLatin1String("vin")] = t.vin;
                o[QLatin1String("make_model")] = t.makeModel;
                o[QLatin1String("operator")] = t.operatorName;
                o[QLatin1String("site")] = t.site;
                o[QLatin1String("date")] = t.date;
                o[QLatin1String("verdict")] = t.verdict;
                o[QLatin1String("runs")] = t.runs;
                o[QLatin1String("voided")] = t.voided;
                list.append(o);
            }
            QJsonObject root;
            root[QLatin1String("tests")] = list;
            cli::out(QJsonDocument(root).toJson(QJsonDocument::Indented));
            return kExitOk;
        }
        QString text = QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                           .arg(QStringLiteral("ID"), 7)
                           .arg(QStringLiteral("VER"), 3)
                           .arg(QStringLiteral("DATE"), -16)
                           .arg(QStringLiteral("PLATE"), -12)
                           .arg(QStringLiteral("VIN"), -17)
                           .arg(QStringLiteral("VERDICT"), -10)
                           .arg(QStringLiteral("RUNS"));
        for (const archive::TestSummary &t : *tests)
            text += QStringLiteral("%1 %2 %3 %4 %5 %6 %7%8\n")
                        .arg(t.id, 7)
                        .arg(t.version, 3)
                        .arg(t.date.left(16).replace(u'T', u' '), -16)
                        .arg(t.plate, -12)
                        .arg(t.vin, -17)
                        .arg(t.verdict, -10)
                        .arg(t.runs, 4)
                        .arg(t.voided ? QStringLiteral("  VOID") : QString());
        cli::out(text.toUtf8());
        return kExitOk;
    }

    // ---- show ------------------------------------------------------------------------------

    QString figure(const QJsonObject &run, const char *key, int decimals)
    {
        const QJsonValue v = run.value(QLatin1String(key));
        return v.isDouble() ? canonicalNumber(v.toDouble(), decimals) : QStringLiteral("—");
    }

    int showCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral("Show one archived test (a version)."));
        p.addHelpOption();
        p.addPositionalArgument(QStringLiteral("ID"), QStringLiteral("Test (version) ID."));
        p.addOption({ QStringLiteral("json"),
            QStringLiteral("Print {\"id\", \"version\", \"previous\", \"created\", \"meta\", "
                           "\"files\", \"runs\"}; the runs exactly as analyze --json printed "
                           "them.") });
        addDbOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        qint64 id = 0;
        if (!readId(p, id, "show"))
            return kExitUsage;
        std::unique_ptr<Archive> a = openForReading(p, code);
        if (!a)
            return code;
        auto v = a->version(id);
        if (!v)
            return archiveFailure(v.error());
        if (p.isSet(QStringLiteral("json"))) {
            cli::out(QJsonDocument(archive::versionToJson(*v)).toJson(QJsonDocument::Indented));
            return kExitOk;
        }
        const QJsonObject m = v->meta();
        auto s = [&m](const char *k) { return m.value(QLatin1String(k)).toString(); };
        QStringList lines;
        lines << QStringLiteral("Test %1, version %2%3, saved %4 by %5")
                     .arg(v->id)
                     .arg(v->version)
                     .arg(v->previousId ? QStringLiteral(" (replaces %1)").arg(*v->previousId)
                                        : QString())
                     .arg(v->created.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss 'UTC'")),
                          v->json.value(QLatin1String("software")).toString());
        if (!v->savedBy.isEmpty())
            lines << QStringLiteral("Saved on the server by the login %1").arg(v->savedBy);
        if (v->replacedBy)
            lines << QStringLiteral("Replaced by test %1").arg(*v->replacedBy);
        if (v->voided)
            lines << QStringLiteral("VOID since %1, by %2%4: %3")
                         .arg(v->voided->created.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss 'UTC'")),
                              v->voided->operatorName, v->voided->reason,
                              v->voided->savedBy.isEmpty() || v->voided->savedBy == v->voided->operatorName
                                  ? QString()
                                  : QStringLiteral(" (login %1)").arg(v->voided->savedBy));
        lines << QStringLiteral("Plate %1, VIN %2, %3").arg(s("plate"), s("vin"), s("make_model"));
        lines << QStringLiteral("Date %1, site %2, operator %3, station %4")
                     .arg(v->json.value(QLatin1String("summary")).toObject().value(QLatin1String("test_date")).toString(),
                          s("test_site"), s("operator"), s("station"));
        lines << QStringLiteral("Preset %1, verdict %2").arg(s("preset"), v->verdict());
        int n = 0;
        for (const QJsonValue &rv : v->runs()) {
            const QJsonObject r = rv.toObject();
            lines << QStringLiteral("Run %1: v_a0 %2 km/h, S %3 m, MFDD %4 m/s^2, t_r %5 s, "
                                    "S_norm %6 m, %7")
                         .arg(++n)
                         .arg(figure(r, "v_a0_kmh", 1), figure(r, "braking_distance_m", 2),
                              figure(r, "mfdd_ms2", 2), figure(r, "coordination_time_s", 2),
                              figure(r, "corrected_distance_m", 2), archive::runStatusKey(r));
        }
        for (const archive::StoredFile &f : v->files)
            lines << QStringLiteral("File %1 (%2, %3 bytes) SHA-256 %4")
                         .arg(f.name, f.role)
                         .arg(f.sizeBytes)
                         .arg(QString::fromLatin1(f.sha256Hex));
        lines << QStringLiteral("Content SHA-256 %1").arg(QString::fromLatin1(v->sha256Hex));
        if (v->signature)
            lines << (v->signature->valid
                          ? QStringLiteral("Signed by the station key %1 on %2")
                          : QStringLiteral("SIGNATURE INVALID: the station key %1 signed it on %2, "
                                           "and it was changed since"))
                         .arg(v->signature->fingerprint, v->signature->signedUtc);
        outLine(lines.join(u'\n'));
        return kExitOk;
    }

    // ---- export ----------------------------------------------------------------------------

    int exportCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Write a test's raw logs under their names (byte-identical), its record.pdf and "
            "results.json (as show --json) into DIR."));
        p.addHelpOption();
        p.addPositionalArgument(QStringLiteral("ID"), QStringLiteral("Test (version) ID."));
        p.addOption({ { QStringLiteral("o"), QStringLiteral("output") },
            QStringLiteral("Folder to write into (created)."), QStringLiteral("DIR") });
        addDbOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        qint64 id = 0;
        if (!readId(p, id, "export"))
            return kExitUsage;
        if (!p.isSet(QStringLiteral("output"))) {
            err(QStringLiteral("brakelab-cli archive export: -o DIR expected"));
            return kExitUsage;
        }
        std::unique_ptr<Archive> a = openForReading(p, code);
        if (!a)
            return code;
        auto v = a->version(id);
        if (!v)
            return archiveFailure(v.error());
        const QString dir = p.value(QStringLiteral("output"));
        auto written = a->exportVersion(*v, dir);
        if (!written)
            return archiveFailure(written.error());
        outLine(QStringLiteral("%1: %2").arg(dir, written->join(QStringLiteral(", "))));
        return kExitOk;
    }

    /// The archived logs of `v` decoded into `session` (its form and settings already set) and
    /// evaluated, as amend and reprint need them: kExitOk, or the exit code of the first failure,
    /// said on stderr.
    int evaluateArchivedLogs(const Archive &a, const archive::ArchivedVersion &v, Session &session)
    {
        // The instruments the record was issued with, not today's register.
        if (auto issued = a.issuedRecord(v))
            archive::restoreIssuedInstruments(*issued, session);
        for (const archive::StoredFile &f : v.files) {
            if (f.role != QLatin1String("log"))
                continue;
            auto bytes = a.fileBytes(f);
            if (!bytes)
                return archiveFailure(bytes.error());
            const auto fmt = formats::parseLogFormat(f.format);
            if (!addSource(session, f.name, *bytes, fmt ? *fmt : formats::LogFormat::Auto))
                return kExitInput;
        }
        return evaluateSession(session, "archive") ? kExitOk : kExitInput;
    }

    // ---- amend -----------------------------------------------------------------------------

    /// The archived META.json with the keys of `changes` in place of its own (the others are
    /// kept); either nominal speed key replaces both of the archived ones.
    QJsonObject amendedMeta(QJsonObject archived, const QJsonObject &changes)
    {
        for (auto it = changes.begin(); it != changes.end(); ++it) {
            if (it.key().startsWith(QLatin1String("nominal_speed_"))) {
                archived.remove(QStringLiteral("nominal_speed_ms"));
                archived.remove(QStringLiteral("nominal_speed_kmh"));
            }
            archived[it.key()] = it.value();
        }
        return archived;
    }

    int amendCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Save a corrected version of a test: the keys of META.json replace the archived ones "
            "(the others are kept), the archived logs are evaluated again with the corrected "
            "form and a new record is printed. The test keeps its earlier version. Prints the "
            "new version's ID."));
        p.addHelpOption();
        p.addPositionalArgument(QStringLiteral("ID"), QStringLiteral("Test (version) ID."));
        p.addOption({ QStringLiteral("meta"), QStringLiteral("The corrected fields (docs/report.md)."),
            QStringLiteral("META.json") });
        p.addOption({ QStringLiteral("reason"), QStringLiteral("Why the test is amended."),
            QStringLiteral("TEXT") });
        p.addOption({ QStringLiteral("operator"),
            QStringLiteral("Who amends it (default: the login name)."), QStringLiteral("NAME") });
        p.addOption({ QStringLiteral("lang"),
            QStringLiteral("Language of the new record (default: that of the archived one)."),
            QStringLiteral("CODE") });
        p.addOption({ QStringLiteral("json"),
            QStringLiteral("Print {\"id\", \"version\", \"sha256\"}.") });
        addDbOption(p);
        addStationKeyOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        qint64 id = 0;
        if (!readId(p, id, "amend"))
            return kExitUsage;
        if (!p.isSet(QStringLiteral("meta"))) {
            err(QStringLiteral("brakelab-cli archive amend: --meta META.json expected"));
            return kExitUsage;
        }
        const std::optional<QByteArray> metaFile = readMetaFile(p.value(QStringLiteral("meta")));
        if (!metaFile)
            return kExitInput;
        const QByteArray metaBytes = *metaFile;
        if (auto check = parseRecordMeta(metaBytes); !check) {
            err(QStringLiteral("brakelab-cli: %1: %2")
                    .arg(p.value(QStringLiteral("meta")), check.error().toString()));
            return kExitInput;
        }
        std::unique_ptr<Archive> a = openForSigning(p, code);
        if (!a)
            return code;
        auto v = a->version(id);
        if (!v)
            return archiveFailure(v.error());
        // Refused before the logs are evaluated and a record printed (the save checks it again).
        if (v->replacedBy)
            return archiveFailure({ ArchiveErrorCode::Conflict,
                                    QStringLiteral("test %1 was replaced by %2: amend %2")
                                        .arg(id)
                                        .arg(*v->replacedBy) });
        if (v->voided)
            return archiveFailure({ ArchiveErrorCode::Conflict,
                                    QStringLiteral("test %1 is void and cannot be amended").arg(id) });
        const QJsonObject merged
            = amendedMeta(v->meta(), QJsonDocument::fromJson(metaBytes).object());
        auto form = archive::metaToForm(merged);
        auto settings = archive::settingsFromJson(v->settings());
        if (!form || !settings) {
            err(QStringLiteral("brakelab-cli: archive: test %1: %2")
                    .arg(id)
                    .arg(!form ? form.error().toString() : settings.error().toString()));
            return kExitInput;
        }
        QString lang = v->json.value(QLatin1String("record_language")).toString();
        if (lang.isEmpty())
            lang = QStringLiteral("zh_CN");
        if (!langOption(p, lang))
            return kExitUsage;
        Session session;
        session.form = form->first;
        session.settings = *settings;
        if ((code = evaluateArchivedLogs(*a, *v, session)) != kExitOk)
            return code;
        // The new record says which record it replaces, and why.
        std::optional<RecordAmendment> amendment;
        if (auto issued = a->issuedRecord(*v))
            amendment = Archive::amendmentOf(*issued, p.value(QStringLiteral("reason")));
        else if (issued.error().code != ArchiveErrorCode::NotFound)
            return archiveFailure(issued.error());
        const QString who = p.isSet(QStringLiteral("operator")) ? p.value(QStringLiteral("operator"))
                                                                : a->login();
        const QString reason = p.value(QStringLiteral("reason"));
        return keepTest(p, *a, session, form->second, lang, amendment,
                        [&](const archive::NewTest &test) {
                            return a->amend(id, test, reason, who);
                        });
    }

    // ---- reprint ---------------------------------------------------------------------------

    int reprintCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Write the record of an archived test as a PDF. A valid test's record is the "
            "archived one, byte for byte; in another language (--lang) it is printed anew from "
            "the archived logs, with a record number of its own. A void test's record is "
            "printed anew with 作废 / VOID across every page, the reason, the date and who "
            "voided it."));
        p.addHelpOption();
        p.addPositionalArgument(QStringLiteral("ID"), QStringLiteral("Test (version) ID."));
        p.addOption({ { QStringLiteral("o"), QStringLiteral("output") },
            QStringLiteral("The PDF to write."), QStringLiteral("FILE.pdf") });
        p.addOption({ QStringLiteral("lang"),
            QStringLiteral("Language: zh_CN or en (default: that of the archived record)."),
            QStringLiteral("CODE") });
        addDbOption(p);
        addStationKeyOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        qint64 id = 0;
        if (!readId(p, id, "reprint"))
            return kExitUsage;
        if (!p.isSet(QStringLiteral("output"))) {
            err(QStringLiteral("brakelab-cli archive reprint: -o FILE.pdf expected"));
            return kExitUsage;
        }
        std::unique_ptr<Archive> a = openForReading(p, code);
        if (!a)
            return code;
        std::optional<archive::StationKey> key;
        if (!readStationKey(p, key, code))
            return code;
        auto v = a->version(id);
        if (!v)
            return archiveFailure(v.error());
        auto issued = a->issuedRecord(*v);
        if (!issued && issued.error().code != ArchiveErrorCode::NotFound)
            return archiveFailure(issued.error());
        QString lang = issued ? issued->language : v->json.value(QLatin1String("record_language")).toString();
        if (lang.isEmpty())
            lang = QStringLiteral("zh_CN");
        const QString archivedLang = lang;
        if (!langOption(p, lang))
            return kExitUsage;
        const QString out = p.value(QStringLiteral("output"));
        QByteArray pdf;
        QString what;
        if (!v->voided && issued && lang == archivedLang && v->record()) {
            // The record as it was issued.
            auto bytes = a->fileBytes(*v->record());
            if (!bytes)
                return archiveFailure(bytes.error());
            pdf = *bytes;
            what = QStringLiteral("the archived record %1").arg(issued->number);
        } else {
            auto voided = a->recordVoid(*v);
            if (!voided)
                return archiveFailure(voided.error());
            auto amendment = a->recordAmendment(*v);
            if (!amendment)
                return archiveFailure(amendment.error());
            auto form = archive::metaToForm(v->meta());
            auto settings = archive::settingsFromJson(v->settings());
            if (!form || !settings) {
                err(QStringLiteral("brakelab-cli: archive: test %1: %2")
                        .arg(id)
                        .arg(!form ? form.error().toString() : settings.error().toString()));
                return kExitInput;
            }
            Session session;
            session.form = form->first;
            session.settings = *settings;
            if ((code = evaluateArchivedLogs(*a, *v, session)) != kExitOk)
                return code;
            if (!recordPdf(session, form->second, lang, key, pdf, *amendment, *voided))
                return kExitInput;
            if (pdf.isEmpty())
                return kExitInput;
            const auto rec = parseRecordJson(extractRecordJson(pdf));
            what = QStringLiteral("record %1").arg(rec ? rec->printedNumber() : QStringLiteral("—"));
            if (*voided)
                what += QStringLiteral(", VOID since %1 (%2)")
                            .arg((*voided)->voided.toString(Qt::ISODate), (*voided)->reason);
        }
        QSaveFile f(out);
        if (!f.open(QIODevice::WriteOnly) || f.write(pdf) != pdf.size() || !f.commit()) {
            err(QStringLiteral("brakelab-cli: cannot write %1: %2").arg(out, f.errorString()));
            return kExitInput;
        }
        outLine(QStringLiteral("%1: test %2, %3").arg(out).arg(id).arg(what));
        return kExitOk;
    }

    // ---- void ------------------------------------------------------------------------------

    int voidCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Mark a test void, with the reason, who and when. The test stays in the archive."));
        p.addHelpOption();
        p.addPositionalArgument(QStringLiteral("ID"), QStringLiteral("Test (current version) ID."));
        p.addOption({ QStringLiteral("reason"), QStringLiteral("Why the test is void."),
            QStringLiteral("TEXT") });
        p.addOption({ QStringLiteral("operator"),
            QStringLiteral("Who voids it (default: the login name)."), QStringLiteral("NAME") });
        addDbOption(p);
        addStationKeyOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        qint64 id = 0;
        if (!readId(p, id, "void"))
            return kExitUsage;
        if (p.value(QStringLiteral("reason")).trimmed().isEmpty()) {
            err(QStringLiteral("brakelab-cli archive void: --reason TEXT expected"));
            return kExitUsage;
        }
        std::unique_ptr<Archive> a = openForSigning(p, code);
        if (!a)
            return code;
        const QString who = p.isSet(QStringLiteral("operator")) ? p.value(QStringLiteral("operator"))
                                                                : a->login();
        auto mark = a->voidTest(id, p.value(QStringLiteral("reason")), who);
        if (!mark)
            return archiveFailure(mark.error());
        outLine(QStringLiteral("test %1 void since %2").arg(id).arg(mark->created.toString(Qt::ISODate)));
        return kExitOk;
    }

    // ---- verify ----------------------------------------------------------------------------

    /// A notice on stderr when other users of the computer may read a folder archive (its
    /// folder or its database readable by others): BrakeLab creates it 0700 / 0600, but never
    /// changes the mode of an existing one (docs/archive.md, "Rights of a folder archive").
    void noticeOpenToOthers(const Archive &a)
    {
#ifdef Q_OS_UNIX
        if (a.isServer())
            return;
        for (const QString &path : { a.folder(), a.databasePath() }) {
            struct stat st {};
            if (::stat(QFile::encodeName(path).constData(), &st) != 0 || !(st.st_mode & 0004))
                continue;
            const QString shown = QDir::toNativeSeparators(path);
            err(QStringLiteral("brakelab-cli: notice: other users of this computer may read %1 "
                               "(mode %2); `chmod %3 %4` keeps it to its owner")
                    .arg(shown, QString::number(st.st_mode & 0777, 8),
                         S_ISDIR(st.st_mode) ? QStringLiteral("700") : QStringLiteral("600"),
                         shown));
        }
#else
        Q_UNUSED(a);
#endif
    }

    int verifyArchiveCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Check the archive: SQLite's integrity check, the hash chain entry by entry, every "
            "test's content against its SHA-256 and its table rows, every stored file against "
            "its SHA-256, and the chain of every instrument of the register. Exit 0 intact; 1 "
            "and one line per problem."));
        p.addHelpOption();
        p.addOption({ QStringLiteral("json"),
            QStringLiteral("Print {\"intact\", \"entries\", \"tests\", \"voids\", \"files\", "
                           "\"head\", \"instrument_versions\", \"instruments\", \"signers\", "
                           "\"problems\": [{\"kind\", \"detail\"}]}.") });
        addDbOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        const bool json = p.isSet(QStringLiteral("json"));
        archive::VerifyReport report;
        auto a = Archive::openExisting(archiveFolder(p));
        if (!a) {
            // A database that cannot even be opened is a finding, not a usage error.
            if (a.error().code != ArchiveErrorCode::Corrupt
                && a.error().code != ArchiveErrorCode::NotAnArchive)
                return archiveFailure(a.error());
            report.problems.push_back({ QStringLiteral("integrity"),
                QStringLiteral("database corruption: ") + a.error().detail });
        } else {
            report = (*a)->verify();
            noticeOpenToOthers(**a);
        }
        if (json) {
            QJsonObject o;
            o[QLatin1String("intact")] = report.intact();
            o[QLatin1String("entries")] = report.entries;
            o[QLatin1String("tests")] = report.versions;
            o[QLatin1String("voids")] = report.voids;
            o[QLatin1String("files")] = report.files;
            o[QLatin1String("head")] = QString::fromLatin1(report.headHash);
            o[QLatin1String("instrument_versions")] = report.instrumentVersions;
            o[QLatin1String("instruments")] = report.instruments;
            QJsonArray signers;
            for (const auto &[fp, s] : report.signers) {
                QJsonObject j;
                j[QLatin1String("fingerprint")] = fp;
                j[QLatin1String("signed")] = s.count;
                j[QLatin1String("first")] = s.first;
                j[QLatin1String("last")] = s.last;
                signers.append(j);
            }
            o[QLatin1String("signers")] = signers;
            QJsonArray problems;
            for (const archive::VerifyProblem &pr : report.problems) {
                QJsonObject j;
                j[QLatin1String("kind")] = pr.kind;
                j[QLatin1String("detail")] = pr.detail;
                problems.append(j);
            }
            o[QLatin1String("problems")] = problems;
            cli::out(QJsonDocument(o).toJson(QJsonDocument::Indented));
        } else if (report.intact()) {
            outLine(QStringLiteral("intact: %1 chain entries (%2 test versions, %3 void marks), "
                                   "%4 stored files; head %5")
                        .arg(report.entries)
                        .arg(report.versions)
                        .arg(report.voids)
                        .arg(report.files)
                        .arg(QString::fromLatin1(report.headHash)));
            if (report.instrumentVersions > 0)
                outLine(QStringLiteral("register: %1 instrument versions of %2 instruments, each "
                                       "chained to the one before")
                            .arg(report.instrumentVersions)
                            .arg(report.instruments));
            for (const auto &[fp, s] : report.signers)
                outLine(QStringLiteral("signed: %1 by the station key %2, from %3 to %4")
                            .arg(s.count)
                            .arg(fp, s.first, s.last));
        } else {
            for (const archive::VerifyProblem &pr : report.problems)
                outLine(pr.kind + QStringLiteral(": ") + pr.detail);
        }
        return report.intact() ? kExitOk : kExitProblems;
    }

    // ---- init, grant (the server) -----------------------------------------------------------

    /// The server's settings that go with the archive (docs/archive.md, "The connection to the
    /// server"): TLS on with the station's certificates, and pg_hba.conf lines that take the
    /// archive's roles over TLS only (hostssl), by password (scram-sha-256) or by the client
    /// certificate the station issued (cert); no `host` line, which would take them unencrypted.
    /// ISO/IEC 17025:2017 7.11.3: the records protected against unauthorised access and change.
    QString serverSettings(const QString &database)
    {
        QStringList l;
        l << QStringLiteral("")
          << QStringLiteral("The server's settings that go with it (docs/archive.md, \"The "
                            "connection to the server\"); the file names are examples.")
          << QStringLiteral("postgresql.conf:")
          << QStringLiteral("    ssl = on")
          << QStringLiteral("    ssl_cert_file = 'server.crt'   # this server's certificate, "
                            "signed by the station's CA")
          << QStringLiteral("    ssl_key_file = 'server.key'    # its key: owner postgres, "
                            "mode 0600")
          << QStringLiteral("    ssl_ca_file = 'station-ca.crt' # the station's CA: laptops' "
                            "certificates are checked against it")
          << QStringLiteral("    ssl_crl_file = 'station-ca.crl' # optional: laptops' "
                            "certificates withdrawn")
          << QStringLiteral("    ssl_min_protocol_version = 'TLSv1.2'")
          << QStringLiteral("    password_encryption = scram-sha-256")
          << QStringLiteral("pg_hba.conf (only hostssl lines for the archive; no host lines, "
                            "which would take a login unencrypted):")
          << QStringLiteral("    # TYPE  DATABASE  USER  ADDRESS  METHOD");
        const QString db = database.contains(u' ') ? u'"' + database + u'"' : database;
        for (const QString &method : { QStringLiteral("scram-sha-256"), QStringLiteral("cert") }) {
            l << (method == QLatin1String("cert")
                      ? QStringLiteral("    # or, logging in with the certificate the station "
                                       "issued to the login (CN = login), no password:")
                      : QStringLiteral("    # logging in with a password:"));
            for (const QString &role : Archive::serverRoles())
                l << QStringLiteral("    hostssl %1 +brakelab_%2 samenet %3")
                         .arg(db, role, method);
        }
        l << QStringLiteral("Each laptop's address: postgresql://LOGIN@HOST/%1?sslmode=verify-full"
                            "&sslrootcert=station-ca.crt[&sslcert=LOGIN.crt&sslkey=LOGIN.key]")
                 .arg(database);
        return l.join(u'\n');
    }

    int initCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Create the archive in a database of a PostgreSQL server (or put its rights back): "
            "the tables, the server's guards, and the group roles brakelab_operator (save and "
            "read), brakelab_supervisor (also amend and void) and brakelab_auditor (read and "
            "verify). Run by the station's administrator, whose login may create roles "
            "(docs/archive.md)."));
        p.addHelpOption();
        p.addOption({ QStringLiteral("db"),
            QStringLiteral("The archive server, postgresql://USER@HOST[:PORT]/DBNAME."),
            QStringLiteral("URL") });
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        const QString url = archiveFolder(p);
        if (!archive::ServerAddress::isServer(url)) {
            err(QStringLiteral("brakelab-cli archive init: --db postgresql://USER@HOST[:PORT]/DBNAME "
                               "expected (a folder archive is created by its first save)"));
            return kExitUsage;
        }
        auto a = Archive::initServer(url);
        if (!a)
            return archiveFailure(a.error());
        outLine(QStringLiteral("archive ready on %1 (schema version %2); roles brakelab_operator, "
                               "brakelab_supervisor, brakelab_auditor")
                    .arg((*a)->folder())
                    .arg((*a)->schemaVersion()));
        outLine(serverSettings(archive::ServerAddress::parse(url)->database));
        return kExitOk;
    }

    int grantCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Put an existing login of the archive server into one of the archive's roles (and "
            "out of the other two): operator saves and reads, supervisor also amends and voids, "
            "auditor reads and verifies."));
        p.addHelpOption();
        p.addPositionalArgument(QStringLiteral("USER"), QStringLiteral("The server login."));
        p.addOption({ QStringLiteral("role"), QStringLiteral("operator, supervisor or auditor."),
            QStringLiteral("ROLE") });
        p.addOption({ QStringLiteral("db"),
            QStringLiteral("The archive server, postgresql://USER@HOST[:PORT]/DBNAME."),
            QStringLiteral("URL") });
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        const QStringList pos = p.positionalArguments();
        const QString role = p.value(QStringLiteral("role"));
        if (pos.size() != 1 || !Archive::serverRoles().contains(role)) {
            err(QStringLiteral("brakelab-cli archive grant: USER --role operator|supervisor|auditor "
                               "expected"));
            return kExitUsage;
        }
        const QString url = archiveFolder(p);
        if (!archive::ServerAddress::isServer(url)) {
            err(QStringLiteral("brakelab-cli archive grant: roles are held by an archive server: "
                               "--db postgresql://USER@HOST[:PORT]/DBNAME expected"));
            return kExitUsage;
        }
        std::unique_ptr<Archive> a = openForReading(p, code);
        if (!a)
            return code;
        if (auto e = a->grant(pos.first(), role))
            return archiveFailure(*e);
        outLine(QStringLiteral("%1 is now %2 (brakelab_%2) of %3").arg(pos.first(), role, a->folder()));
        return kExitOk;
    }

    int syncCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Upload to the archive server every test (and void mark) of a laptop's archive folder "
            "that the server does not hold yet, each with its logs and record, its original save "
            "time and operator and its SHA-256; mark them synced in the folder. Run it as often "
            "as you like: nothing is uploaded twice. Prints one line per test uploaded; exit 1 "
            "when the server refused some (an operator's login cannot upload amendments or "
            "voids)."));
        p.addHelpOption();
        p.addOption({ QStringLiteral("from"),
            QStringLiteral("The laptop's archive folder (default: Preferences' folder, or the "
                           "desktop application's data folder)."),
            QStringLiteral("LOCAL") });
        p.addOption({ QStringLiteral("db"),
            QStringLiteral("The archive server, postgresql://USER@HOST[:PORT]/DBNAME."),
            QStringLiteral("URL") });
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        if (!p.positionalArguments().isEmpty()) {
            err(QStringLiteral("brakelab-cli archive sync: no positional argument expected"));
            return kExitUsage;
        }
        const QString url = archiveFolder(p);
        if (!archive::ServerAddress::isServer(url)) {
            err(QStringLiteral("brakelab-cli archive sync: --db postgresql://USER@HOST[:PORT]/DBNAME "
                               "expected"));
            return kExitUsage;
        }
        QString from = p.value(QStringLiteral("from"));
        if (from.isEmpty()) {
            const QString setting = archive::ArchiveLocation::desktopSetting();
            from = archive::ServerAddress::isServer(setting) || setting.isEmpty()
                ? archive::ArchiveLocation::defaultFolder()
                : setting;
        }
        if (archive::ServerAddress::isServer(from)) {
            err(QStringLiteral("brakelab-cli archive sync: --from is the laptop's archive folder"));
            return kExitUsage;
        }
        auto local = Archive::openExisting(from);
        if (!local)
            return archiveFailure(local.error());
        auto server = Archive::openExisting(url);
        if (!server)
            return archiveFailure(server.error());
        auto report = (*local)->uploadTo(**server, [](const archive::SyncStep &s) {
            outLine(QStringLiteral("%1 %2 %3 -> %4")
                        .arg(s.uploaded ? QStringLiteral("uploaded") : QStringLiteral("found"),
                             s.kind == QLatin1String("void") ? QStringLiteral("void mark")
                                                             : QStringLiteral("test"))
                        .arg(s.localId)
                        .arg(s.serverId));
        });
        if (!report)
            return archiveFailure(report.error());
        for (const QString &r : report->refused)
            err(QStringLiteral("brakelab-cli: archive sync: ") + r);
        outLine(QStringLiteral("synced %1 with %2: %3 test versions and %4 void marks uploaded, %5 "
                               "found on the server, %6 synced before, %7 refused")
                    .arg(QDir::toNativeSeparators((*local)->folder()), (*server)->folder())
                    .arg(report->versionsUploaded)
                    .arg(report->voidsUploaded)
                    .arg(report->alreadyThere)
                    .arg(report->alreadyMarked)
                    .arg(report->refused.size()));
        return report->refused.isEmpty() ? kExitOk : kExitProblems;
    }

} // namespace

namespace {
    /// A new passphrase: $`variable`, else asked twice on the terminal (the two must agree),
    /// at least StationKey::kMinPassphraseChars characters. None, message written, otherwise.
    std::optional<QByteArray> newPassphrase(const char *variable, const QString &what)
    {
        const bool fromVariable = qEnvironmentVariableIsSet(variable);
        std::optional<QByteArray> first = passphrase(
            variable, QStringLiteral("New passphrase of %1 (at least %2 characters): ")
                          .arg(what)
                          .arg(archive::StationKey::kMinPassphraseChars));
        if (!first) {
            err(QStringLiteral("brakelab-cli keygen: the passphrase is asked on a terminal, and "
                               "standard input is none: set %1 (docs/archive.md, \"The station "
                               "key at rest\")")
                    .arg(QLatin1String(variable)));
            return std::nullopt;
        }
        std::optional<QByteArray> second = fromVariable
            ? first
            : passphrase(variable, QStringLiteral("The same passphrase again: "));
        auto problem = archive::StationKey::checkNewPassphrase(*first, second.value_or(QByteArray()));
        if (second && second != first)
            wipe(*second);
        if (problem) {
            wipe(*first);
            err(QStringLiteral("brakelab-cli keygen: ") + problem->detail);
            return std::nullopt;
        }
        return first;
    }
} // namespace

int keygenCommand(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Make the station's Ed25519 key pair: KEYFILE (readable by its owner only; BrakeLab "
        "refuses it otherwise) and KEYFILE.pub. The secret key is stored encrypted under a "
        "passphrase (Argon2id, asked twice on the terminal, or $BRAKELAB_KEY_PASSPHRASE); every "
        "use asks for it once, or takes the variable. With the key configured (--key, "
        "$BRAKELAB_STATION_KEY or Preferences), every archived test is signed; archive verify "
        "names the signer by the key's fingerprint, which this prints.\n"
        "--protect KEYFILE encrypts a key file of the earlier, unencrypted kind; "
        "--change-passphrase KEYFILE asks for the current passphrase ($BRAKELAB_KEY_PASSPHRASE) "
        "and the new one ($BRAKELAB_KEY_NEW_PASSPHRASE)."));
    p.addHelpOption();
    p.addOption({ { QStringLiteral("o"), QStringLiteral("output") },
        QStringLiteral("The key file to write (never overwritten)."), QStringLiteral("KEYFILE") });
    p.addOption({ QStringLiteral("protect"),
        QStringLiteral("Encrypt the unencrypted key file KEYFILE under a new passphrase."),
        QStringLiteral("KEYFILE") });
    p.addOption({ QStringLiteral("change-passphrase"),
        QStringLiteral("Give the protected key file KEYFILE a new passphrase."),
        QStringLiteral("KEYFILE") });
    int code = kExitOk;
    if (!parseOrFail(p, args, code))
        return code;
    const int modes = int(p.isSet(QStringLiteral("output"))) + int(p.isSet(QStringLiteral("protect")))
        + int(p.isSet(QStringLiteral("change-passphrase")));
    if (modes != 1 || !p.positionalArguments().isEmpty()) {
        err(QStringLiteral("brakelab-cli keygen: -o KEYFILE, --protect KEYFILE or "
                           "--change-passphrase KEYFILE expected"));
        return kExitUsage;
    }
    if (p.isSet(QStringLiteral("protect"))) {
        const QString path = p.value(QStringLiteral("protect"));
        auto info = archive::StationKey::inspect(path);
        if (!info)
            return archiveFailure(info.error());
        if (info->isProtected)
            return archiveFailure(archive::ArchiveError::coded(
                ArchiveErrorCode::Conflict, core::MessageCode::StationKeyAlreadyProtected,
                { path }));
        std::optional<QByteArray> phrase = newPassphrase("BRAKELAB_KEY_PASSPHRASE", path);
        if (!phrase)
            return kExitInput;
        auto e = archive::StationKey::protect(path, *phrase);
        wipe(*phrase);
        if (e)
            return archiveFailure(*e);
        outLine(QStringLiteral("station key %1 in %2 is protected by its passphrase now")
                    .arg(info->fingerprint, path));
        return kExitOk;
    }
    if (p.isSet(QStringLiteral("change-passphrase"))) {
        const QString path = p.value(QStringLiteral("change-passphrase"));
        auto info = archive::StationKey::inspect(path);
        if (!info)
            return archiveFailure(info.error());
        if (!info->isProtected) {
            err(QStringLiteral("brakelab-cli keygen: ")
                + core::messageText(core::MessageCode::StationKeyUnprotected, { path }));
            return kExitInput;
        }
        std::optional<QByteArray> old = passphrase(
            "BRAKELAB_KEY_PASSPHRASE",
            QStringLiteral("Current passphrase of %1: ").arg(path));
        if (!old)
            return archiveFailure(archive::ArchiveError::coded(
                ArchiveErrorCode::PasswordNeeded, core::MessageCode::StationKeyPassphraseNeeded,
                { path }));
        // The current one first: a wrong one is told before a new one is typed twice.
        if (auto check = archive::StationKey::load(path, *old); !check) {
            wipe(*old);
            return archiveFailure(check.error());
        }
        std::optional<QByteArray> phrase = newPassphrase("BRAKELAB_KEY_NEW_PASSPHRASE", path);
        if (!phrase) {
            wipe(*old);
            return kExitInput;
        }
        auto e = archive::StationKey::changePassphrase(path, *old, *phrase);
        wipe(*old);
        wipe(*phrase);
        if (e)
            return archiveFailure(*e);
        outLine(QStringLiteral("station key %1 in %2 has its new passphrase")
                    .arg(info->fingerprint, path));
        return kExitOk;
    }
    const QString path = p.value(QStringLiteral("output"));
    if (QFileInfo::exists(path))
        return archiveFailure(archive::ArchiveError::coded(
            ArchiveErrorCode::Conflict, core::MessageCode::StationKeyExists, { path }));
    std::optional<QByteArray> phrase = newPassphrase("BRAKELAB_KEY_PASSPHRASE", path);
    if (!phrase)
        return kExitInput;
    auto key = archive::StationKey::generate();
    if (!key) {
        wipe(*phrase);
        return archiveFailure(key.error());
    }
    auto e = key->save(path, *phrase);
    wipe(*phrase);
    if (e)
        return archiveFailure(*e);
    outLine(QStringLiteral("station key %1 written to %2 (public key: %2.pub), protected by its "
                           "passphrase")
                .arg(key->fingerprint(), path));
    return kExitOk;
}

bool archiveNeedsGui(int argc, char *argv[])
{
    return argc > 2 && qstrcmp(argv[1], "archive") == 0
        && (qstrcmp(argv[2], "add") == 0 || qstrcmp(argv[2], "amend") == 0
            || qstrcmp(argv[2], "reprint") == 0);
}

int archiveCommand(const QStringList &args)
{
    // args: "brakelab-cli archive", subcommand, options…
    if (args.size() < 2 || args.at(1) == QLatin1String("--help")
        || args.at(1) == QLatin1String("-h")) {
        if (args.size() < 2) {
            err(QString::fromLatin1(kArchiveUsage));
            return kExitUsage;
        }
        cli::out(kArchiveUsage);
        return kExitOk;
    }
    const QString command = args.at(1);
    QStringList rest = args.mid(1);
    rest.first() = QStringLiteral("brakelab-cli archive ") + command;
    if (command == QLatin1String("add"))
        return addCommand(rest);
    if (command == QLatin1String("list"))
        return listCommand(rest);
    if (command == QLatin1String("show"))
        return showCommand(rest);
    if (command == QLatin1String("export"))
        return exportCommand(rest);
    if (command == QLatin1String("amend"))
        return amendCommand(rest);
    if (command == QLatin1String("reprint"))
        return reprintCommand(rest);
    if (command == QLatin1String("void"))
        return voidCommand(rest);
    if (command == QLatin1String("verify"))
        return verifyArchiveCommand(rest);
    if (command == QLatin1String("init"))
        return initCommand(rest);
    if (command == QLatin1String("grant"))
        return grantCommand(rest);
    if (command == QLatin1String("sync"))
        return syncCommand(rest);
    err(QStringLiteral("brakelab-cli archive: unknown command '%1'\n").arg(command)
        + QString::fromLatin1(kArchiveUsage));
    return kExitUsage;
}

} // namespace brakelab::app
