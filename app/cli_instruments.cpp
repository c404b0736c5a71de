// SPDX-License-Identifier: GPL-3.0-or-later
// brakelab-cli instruments (docs/cli.md; docs/archive.md, "The instrument register"): the
// station's instruments (ISO/IEC 17025 6.4: identified, calibrated, their history kept), wiring
// only. The register is core/archive (Archive::instrumentRegister and the versions of each
// instrument); the instrument and its calibration status are core/model/instruments.h.
#include "cli_instruments.h"
#include "cli_common.h"

#include "core/archive/archive.h"
#include "core/archive/archive_location.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace brakelab::app {

namespace {

    using namespace brakelab::core;
    using namespace brakelab::app::cli;
    using archive::Archive;
    using archive::ArchiveError;
    using archive::InstrumentVersion;

    const char *kInstrumentsUsage
        = "usage: brakelab-cli instruments <command> [options]\n"
          "\n"
          "The station's instrument register, kept in the archive (ISO/IEC 17025 6.4):\n"
          "every instrument a chain of versions, never edited in place.\n"
          "\n"
          "commands:\n"
          "  list                 the instruments, in service and retired, with their\n"
          "                       calibration status today (--date YYYY-MM-DD: on that day)\n"
          "  show SERIAL          one instrument and its history: every version, when, by\n"
          "                       whom, what changed\n"
          "  add FILE             a register file {\"instruments\": [...]} or one instrument:\n"
          "                       new instruments and new versions of changed ones\n"
          "  retire SERIAL [--date YYYY-MM-DD]   retire an instrument (default today)\n"
          "\n"
          "Every command takes --db PATH and --json; the archive is found as by the archive\n"
          "commands (--db, $BRAKELAB_ARCHIVE, Preferences, the desktop application's data\n"
          "folder). On an archive server only a login in brakelab_supervisor adds or retires.\n"
          "Run 'brakelab-cli instruments <command> --help'.\n";

    void outLine(const QString &text)
    {
        cli::out((text + u'\n').toUtf8());
    }

    void addCommonOptions(QCommandLineParser &p, const QString &json)
    {
        p.addHelpOption();
        p.addOption({ QStringLiteral("db"),
            QStringLiteral("The archive folder, or the archive server "
                           "postgresql://USER@HOST[:PORT]/DBNAME (default: $BRAKELAB_ARCHIVE, "
                           "Preferences, or the desktop application's data folder)."),
            QStringLiteral("PATH") });
        p.addOption({ QStringLiteral("json"), json });
    }

    QString archiveFolder(const QCommandLineParser &p)
    {
        return archive::ArchiveLocation::resolve(
            p.value(QStringLiteral("db")), archive::ArchiveLocation::desktopSetting());
    }

    int archiveFailure(const ArchiveError &e)
    {
        err(QStringLiteral("brakelab-cli: instruments: ") + e.detail);
        return kExitInput;
    }

    std::unique_ptr<Archive> openArchive(const QCommandLineParser &p, bool write, int &code)
    {
        auto a = write ? Archive::open(archiveFolder(p), Archive::Access::ReadWrite)
                       : Archive::openExisting(archiveFolder(p));
        if (!a) {
            code = archiveFailure(a.error());
            return nullptr;
        }
        return std::move(*a);
    }

    /// --date YYYY-MM-DD, else today; false (message printed) when malformed.
    bool dateOption(const QCommandLineParser &p, const char *command, QDate &date)
    {
        date = QDate::currentDate();
        if (!p.isSet(QStringLiteral("date")))
            return true;
        const QString v = p.value(QStringLiteral("date"));
        date = QDate::fromString(v, Qt::ISODate);
        if (!date.isValid() || v.size() != 10) {
            err(QStringLiteral("brakelab-cli instruments %1: --date needs a date YYYY-MM-DD, not "
                               "'%2'")
                    .arg(QLatin1String(command), v));
            return false;
        }
        return true;
    }

    /// "valid", "expires_soon", "expired", "no_certificate" on `date`, or "retired".
    QString statusOf(const Instrument &i, const QDate &date)
    {
        if (i.retired.isValid() && i.retired <= date)
            return QStringLiteral("retired");
        return calibrationStatusKey(calibrationStatus(i, date));
    }

    QString statusText(const Instrument &i, const QDate &date)
    {
        const QString s = statusOf(i, date);
        if (s == QLatin1String("retired"))
            return QStringLiteral("retired %1").arg(i.retired.toString(Qt::ISODate));
        if (s == QLatin1String("expires_soon"))
            return QStringLiteral("expires in %1 days").arg(date.daysTo(i.validUntil));
        if (s == QLatin1String("no_certificate"))
            return QStringLiteral("no certificate");
        return s;
    }

    QString utcText(const QDateTime &t)
    {
        return t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss 'UTC'"));
    }

    QString number(double v)
    {
        return QString::number(v, 'g', 6);
    }

    // ---- list ------------------------------------------------------------------------------

    int listCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "List the station's instruments (their current versions, in service and retired) "
            "with the status of their calibration certificate: valid, expires_soon (within 30 "
            "days), expired, no_certificate, or retired."));
        addCommonOptions(p,
            QStringLiteral(
                "Print {\"date\", \"instruments\": [{… the register file's keys, \"version\", "
                "\"status\"}]}."));
        p.addOption(
            { QStringLiteral("date"), QStringLiteral("The status on this day (default today)."),
                QStringLiteral("YYYY-MM-DD") });
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        if (!p.positionalArguments().isEmpty()) {
            err(QStringLiteral("brakelab-cli instruments list: no positional argument expected"));
            return kExitUsage;
        }
        QDate date;
        if (!dateOption(p, "list", date))
            return kExitUsage;
        std::unique_ptr<Archive> a = openArchive(p, false, code);
        if (!a)
            return code;
        auto current = a->currentInstruments();
        if (!current)
            return archiveFailure(current.error());
        if (p.isSet(QStringLiteral("json"))) {
            QJsonArray list;
            for (const InstrumentVersion &v : *current) {
                QJsonObject o = v.instrumentJson;
                o[QLatin1String("version")] = v.version;
                o[QLatin1String("status")] = statusOf(v.instrument, date);
                list.append(o);
            }
            QJsonObject root;
            root[QLatin1String("date")] = date.toString(Qt::ISODate);
            root[QLatin1String("instruments")] = list;
            cli::out(QJsonDocument(root).toJson(QJsonDocument::Indented));
            return kExitOk;
        }
        if (current->empty()) {
            outLine(QStringLiteral("the archive %1 holds no instrument register (brakelab-cli "
                                   "instruments add FILE)")
                        .arg(QDir::toNativeSeparators(a->folder())));
            return kExitOk;
        }
        QString text = QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                           .arg(QStringLiteral("ROLE"), -13)
                           .arg(QStringLiteral("MODEL"), -20)
                           .arg(QStringLiteral("SERIAL"), -16)
                           .arg(QStringLiteral("CERTIFICATE"), -16)
                           .arg(QStringLiteral("VALID UNTIL"), -11)
                           .arg(QStringLiteral("STATUS"));
        for (const InstrumentVersion &v : *current) {
            const Instrument &i = v.instrument;
            text += QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                        .arg(instrumentRoleKey(i.role), -13)
                        .arg(i.model.isEmpty() ? QStringLiteral("-") : i.model, -20)
                        .arg(i.serial, -16)
                        .arg(i.certificate.isEmpty() ? QStringLiteral("-") : i.certificate, -16)
                        .arg(i.validUntil.isValid() ? i.validUntil.toString(Qt::ISODate)
                                                    : QStringLiteral("-"),
                            -11)
                        .arg(statusText(i, date));
        }
        cli::out(text.toUtf8());
        return kExitOk;
    }

    // ---- show ------------------------------------------------------------------------------

    QString describe(const Instrument &i, const QDate &date)
    {
        QStringList l;
        const QString name = QStringList { i.vendor, i.model }.join(u' ').trimmed();
        l << QStringLiteral("%1  %2%3")
                 .arg(i.serial, instrumentRoleKey(i.role),
                     name.isEmpty() ? QString() : QStringLiteral("  ") + name);
        if (!i.firmware.isEmpty())
            l << QStringLiteral("firmware: ") + i.firmware;
        if (!i.constellations.isEmpty())
            l << QStringLiteral("constellations: ") + i.constellations.join(QStringLiteral(", "));
        if (!i.frequencies.isEmpty())
            l << QStringLiteral("frequencies: ") + i.frequencies.join(QStringLiteral(", "));
        l << QStringLiteral("certificate: %1%2%3")
                 .arg(i.certificate.isEmpty() ? QStringLiteral("none") : i.certificate,
                     i.laboratory.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(i.laboratory),
                     i.calibrated.isValid()
                         ? QStringLiteral(", calibrated ") + i.calibrated.toString(Qt::ISODate)
                         : QString());
        l << QStringLiteral("valid until: %1 (%2 on %3)")
                 .arg(i.validUntil.isValid() ? i.validUntil.toString(Qt::ISODate)
                                             : QStringLiteral("-"),
                     statusText(i, date), date.toString(Qt::ISODate));
        QStringList mpe;
        if (std::isfinite(i.mpe.timeS))
            mpe << QStringLiteral("time %1 s").arg(number(i.mpe.timeS));
        if (std::isfinite(i.mpe.speedMps))
            mpe << QStringLiteral("speed %1 km/h").arg(number(i.mpe.speedMps * 3.6));
        if (std::isfinite(i.mpe.positionM))
            mpe << QStringLiteral("position %1 m").arg(number(i.mpe.positionM));
        if (std::isfinite(i.mpe.headingDeg))
            mpe << QStringLiteral("heading %1 deg").arg(number(i.mpe.headingDeg));
        if (std::isfinite(i.mpe.forceN))
            mpe << QStringLiteral("force %1 N").arg(number(i.mpe.forceN));
        if (!mpe.isEmpty())
            l << QStringLiteral("maximum errors: ") + mpe.join(QStringLiteral(", "));
        if (std::isfinite(i.triggerForceN))
            l << QStringLiteral("trigger force: %1 N").arg(number(i.triggerForceN));
        if (std::isfinite(i.delayS))
            l << QStringLiteral("delay: %1 ms").arg(number(i.delayS * 1000.0));
        if (!i.notes.isEmpty())
            l << QStringLiteral("notes: ") + i.notes;
        if (i.retired.isValid())
            l << QStringLiteral("retired: ") + i.retired.toString(Qt::ISODate);
        return l.join(u'\n');
    }

    QString changeText(const InstrumentVersion &v)
    {
        if (v.version == 1)
            return QStringLiteral("added");
        if (v.changed == QStringList { QStringLiteral("retired") } && v.retired())
            return QStringLiteral("retired on ") + v.instrument.retired.toString(Qt::ISODate);
        if (v.changed.isEmpty())
            return QStringLiteral("saved again");
        return QStringLiteral("changed ") + v.changed.join(QStringLiteral(", "));
    }

    int showCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "One instrument of the register as it is now, and its history: every version, when "
            "and by which login it was saved, what changed."));
        addCommonOptions(p,
            QStringLiteral(
                "Print {\"instrument\": {… \"version\", \"status\"}, \"history\": [{\"version\", "
                "\"created_utc\", \"login\", \"changed\", \"sha256\", \"hash\", \"signed_by\", "
                "\"instrument\"}]}."));
        p.addPositionalArgument(QStringLiteral("SERIAL"), QStringLiteral("The serial number."));
        p.addOption(
            { QStringLiteral("date"), QStringLiteral("The status on this day (default today)."),
                QStringLiteral("YYYY-MM-DD") });
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        if (p.positionalArguments().size() != 1) {
            err(QStringLiteral("brakelab-cli instruments show: exactly one SERIAL expected"));
            return kExitUsage;
        }
        QDate date;
        if (!dateOption(p, "show", date))
            return kExitUsage;
        const QString serial = p.positionalArguments().first();
        std::unique_ptr<Archive> a = openArchive(p, false, code);
        if (!a)
            return code;
        auto history = a->instrumentHistory(serial);
        if (!history)
            return archiveFailure(history.error());
        if (history->empty()) {
            err(QStringLiteral("brakelab-cli: instruments: the register of %1 holds no instrument "
                               "with the serial number %2")
                    .arg(QDir::toNativeSeparators(a->folder()), serial));
            return kExitInput;
        }
        const InstrumentVersion &now = history->back();
        if (p.isSet(QStringLiteral("json"))) {
            QJsonObject current = now.instrumentJson;
            current[QLatin1String("version")] = now.version;
            current[QLatin1String("status")] = statusOf(now.instrument, date);
            QJsonArray list;
            for (const InstrumentVersion &v : *history) {
                QJsonObject o;
                o[QLatin1String("version")] = v.version;
                o[QLatin1String("created_utc")] = v.created.toString(Qt::ISODateWithMs);
                o[QLatin1String("login")] = v.login;
                o[QLatin1String("changed")] = QJsonArray::fromStringList(v.changed);
                o[QLatin1String("sha256")] = QString::fromLatin1(v.sha256Hex);
                o[QLatin1String("hash")] = QString::fromLatin1(v.hash);
                o[QLatin1String("signed_by")] = v.signature && v.signature->valid
                    ? QJsonValue(v.signature->fingerprint)
                    : QJsonValue(QJsonValue::Null);
                o[QLatin1String("instrument")] = v.instrumentJson;
                list.append(o);
            }
            QJsonObject root;
            root[QLatin1String("date")] = date.toString(Qt::ISODate);
            root[QLatin1String("instrument")] = current;
            root[QLatin1String("history")] = list;
            cli::out(QJsonDocument(root).toJson(QJsonDocument::Indented));
            return kExitOk;
        }
        QString text = describe(now.instrument, date) + QStringLiteral("\n\nhistory:\n");
        for (const InstrumentVersion &v : *history) {
            QString sig;
            if (v.signature)
                sig = v.signature->valid
                    ? QStringLiteral("  [signed by %1]").arg(v.signature->fingerprint)
                    : QStringLiteral("  [its signature by %1 does not match]")
                          .arg(v.signature->fingerprint);
            text += QStringLiteral("  version %1  %2  by %3  %4%5\n")
                        .arg(v.version)
                        .arg(utcText(v.created), v.login, changeText(v), sig);
        }
        cli::out(text.toUtf8());
        return kExitOk;
    }

    // ---- add -------------------------------------------------------------------------------

    /// A register file, or one instrument object. False (message printed) when it cannot be
    /// read or parsed: the message names the file and the key.
    bool readRegisterFile(const QString &path, InstrumentRegister &reg)
    {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly)) {
            err(QStringLiteral("brakelab-cli: cannot read %1: %2").arg(path, f.errorString()));
            return false;
        }
        const QByteArray bytes = f.readAll();
        QJsonParseError pe;
        const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
        Result<InstrumentRegister> parsed = InstrumentRegister {};
        if (pe.error != QJsonParseError::NoError || !doc.isObject()
            || doc.object().contains(QLatin1String("instruments"))) {
            parsed = InstrumentRegister::fromJson(bytes);
        } else {
            Result<Instrument> one
                = Instrument::fromJson(doc.object(), QStringLiteral("instrument"));
            if (one) {
                InstrumentRegister r;
                r.instruments.push_back(std::move(*one));
                parsed = std::move(r);
            } else {
                parsed = one.error();
            }
        }
        if (!parsed) {
            QString why = parsed.error().toString();
            err(QStringLiteral("brakelab-cli: %1: %2").arg(path, why));
            return false;
        }
        reg = std::move(*parsed);
        return true;
    }

    int addCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Add to the register the instruments of FILE, a register file {\"instruments\": "
            "[...]} (docs/report.md, \"Instruments and preparation\") or one instrument object: "
            "an instrument not in the register is added, one whose serial it holds becomes its "
            "next version when anything changed (a new certificate), an unchanged one is left "
            "as it is. Instruments the file does not name are not touched (retire them). Prints "
            "one line per version saved."));
        addCommonOptions(p,
            QStringLiteral(
                "Print {\"saved\": [{\"serial\", \"version\", \"sha256\"}], \"unchanged\": N}."));
        p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Register file (JSON)."));
        addStationKeyOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        if (p.positionalArguments().size() != 1) {
            err(QStringLiteral("brakelab-cli instruments add: exactly one FILE expected"));
            return kExitUsage;
        }
        InstrumentRegister reg;
        if (!readRegisterFile(p.positionalArguments().first(), reg))
            return kExitInput;
        if (reg.isEmpty()) {
            err(QStringLiteral("brakelab-cli instruments add: %1 holds no instrument")
                    .arg(p.positionalArguments().first()));
            return kExitInput;
        }
        // The station key first: a refused passphrase creates no archive.
        std::optional<archive::StationKey> key;
        if (!readStationKey(p, key, code))
            return code;
        std::unique_ptr<Archive> a = openArchive(p, true, code);
        if (!a)
            return code;
        if (key)
            a->setSigningKey(*key);
        auto saved = a->saveInstruments(reg);
        if (!saved)
            return archiveFailure(saved.error());
        const int unchanged = int(reg.instruments.size()) - int(saved->size());
        if (p.isSet(QStringLiteral("json"))) {
            QJsonArray list;
            for (const InstrumentVersion &v : *saved) {
                QJsonObject o;
                o[QLatin1String("serial")] = v.serial;
                o[QLatin1String("version")] = v.version;
                o[QLatin1String("sha256")] = QString::fromLatin1(v.sha256Hex);
                list.append(o);
            }
            QJsonObject root;
            root[QLatin1String("saved")] = list;
            root[QLatin1String("unchanged")] = unchanged;
            cli::out(QJsonDocument(root).toJson(QJsonDocument::Compact) + '\n');
            return kExitOk;
        }
        for (const InstrumentVersion &v : *saved)
            outLine(QStringLiteral("%1: version %2 saved%3")
                        .arg(v.serial)
                        .arg(v.version)
                        .arg(v.version == 1 ? QStringLiteral(" (new instrument)") : QString()));
        outLine(QStringLiteral("%1 instrument versions saved, %2 unchanged")
                    .arg(saved->size())
                    .arg(unchanged));
        return kExitOk;
    }

    // ---- retire ----------------------------------------------------------------------------

    int retireCommand(const QStringList &args)
    {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Retire an instrument: its next version, with the date it left service. It stays in "
            "the register and its history; a run is no longer measured with it."));
        addCommonOptions(
            p, QStringLiteral("Print {\"serial\", \"version\", \"retired\", \"sha256\"}."));
        p.addPositionalArgument(QStringLiteral("SERIAL"), QStringLiteral("The serial number."));
        p.addOption(
            { QStringLiteral("date"), QStringLiteral("The day it was retired (default today)."),
                QStringLiteral("YYYY-MM-DD") });
        addStationKeyOption(p);
        int code = kExitOk;
        if (!parseOrFail(p, args, code))
            return code;
        if (p.positionalArguments().size() != 1) {
            err(QStringLiteral("brakelab-cli instruments retire: exactly one SERIAL expected"));
            return kExitUsage;
        }
        QDate date;
        if (!dateOption(p, "retire", date))
            return kExitUsage;
        // The station key first: a refused passphrase creates no archive.
        std::optional<archive::StationKey> key;
        if (!readStationKey(p, key, code))
            return code;
        std::unique_ptr<Archive> a = openArchive(p, false, code);
        if (!a)
            return code;
        if (key)
            a->setSigningKey(*key);
        auto v = a->retireInstrument(p.positionalArguments().first(), date);
        if (!v)
            return archiveFailure(v.error());
        if (p.isSet(QStringLiteral("json"))) {
            QJsonObject o;
            o[QLatin1String("serial")] = v->serial;
            o[QLatin1String("version")] = v->version;
            o[QLatin1String("retired")] = date.toString(Qt::ISODate);
            o[QLatin1String("sha256")] = QString::fromLatin1(v->sha256Hex);
            cli::out(QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n');
        } else {
            outLine(QStringLiteral("%1 retired on %2 (version %3)")
                        .arg(v->serial, date.toString(Qt::ISODate))
                        .arg(v->version));
        }
        return kExitOk;
    }

} // namespace

std::optional<InstrumentRegister> archiveRegisterForRun(Archive &a)
{
    auto has = a.hasInstrumentRegister();
    auto reg = has && *has ? a.instrumentRegister()
                           : archive::ArchiveResult<InstrumentRegister>(InstrumentRegister {});
    if (!has || !reg) {
        err(QStringLiteral("brakelab-cli: warning: the instrument register of the archive cannot "
                           "be read (%1): the run's instruments are not recorded")
                .arg(!has ? has.error().detail : reg.error().detail));
        return std::nullopt;
    }
    if (!*has)
        return std::nullopt;
    InstrumentRegister inService;
    for (Instrument &i : reg->instruments)
        if (!i.retired.isValid())
            inService.instruments.push_back(std::move(i));
    return inService;
}

int instrumentsCommand(const QStringList &args)
{
    // args: "brakelab-cli instruments", subcommand, options…
    if (args.size() < 2 || args.at(1) == QLatin1String("--help")
        || args.at(1) == QLatin1String("-h")) {
        if (args.size() < 2) {
            err(QString::fromLatin1(kInstrumentsUsage));
            return kExitUsage;
        }
        cli::out(kInstrumentsUsage);
        return kExitOk;
    }
    const QString command = args.at(1);
    QStringList rest = args.mid(1);
    rest.first() = QStringLiteral("brakelab-cli instruments ") + command;
    if (command == QLatin1String("list"))
        return listCommand(rest);
    if (command == QLatin1String("show"))
        return showCommand(rest);
    if (command == QLatin1String("add"))
        return addCommand(rest);
    if (command == QLatin1String("retire"))
        return retireCommand(rest);
    err(QStringLiteral("brakelab-cli instruments: unknown command '%1'\n").arg(command)
        + QString::fromLatin1(kInstrumentsUsage));
    return kExitUsage;
}

} // namespace brakelab::app
