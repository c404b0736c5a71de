// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_common.h"

#include "core/analysis/evaluation_options.h"
#include "core/archive/archive_location.h"
#include "core/formats/format_table.h"
#include "core/formats/receiver_profile.h"
#include "core/report/text_limits.h"

#include <QFile>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>

#include <termios.h>
#include <unistd.h>

namespace brakelab::app::cli {

void err(const QString &text)
{
    std::fputs(qPrintable(text + u'\n'), stderr);
}

void out(const QByteArray &bytes)
{
    std::fwrite(bytes.constData(), 1, std::size_t(bytes.size()), stdout);
    std::fflush(stdout);
}

bool parseOrFail(QCommandLineParser &p, const QStringList &args, int &exitCode)
{
    if (!p.parse(args)) {
        err(QStringLiteral("brakelab-cli: ") + p.errorText());
        exitCode = kExitUsage;
        return false;
    }
    if (p.isSet(QStringLiteral("help"))) {
        out(p.helpText().toUtf8());
        exitCode = kExitOk;
        return false;
    }
    return true;
}

bool numberOption(const QCommandLineParser &p, const QString &name, double &value, bool allowZero)
{
    if (!p.isSet(name))
        return true;
    bool ok = false;
    const double v = p.value(name).toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < 0 || (!allowZero && v == 0)) {
        err(QStringLiteral("brakelab-cli: --%1 needs a positive number, not '%2'")
                .arg(name, p.value(name)));
        return false;
    }
    value = v;
    return true;
}

void addAntennaOption(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("antenna-position"),
                 QStringLiteral("Main antenna position from the vehicle centre, m: X forward, Y left "
                                "(GB/T 44415-2024 6.2.3 puts it at the centre; default 0,0)."),
                 QStringLiteral("X,Y")});
}

void addUncertaintyOptions(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("uncertainty"),
                 QStringLiteral("Measurement uncertainty: gum (law of propagation, default), mc "
                                "(Monte Carlo) or none."),
                 QStringLiteral("METHOD"),
                 core::uncertaintyMethodKey(core::UncertaintyMethod::Gum)});
    p.addOption({QStringLiteral("budget"),
                 QStringLiteral("The receiver's certificate values and the noise (BUDGET.json, "
                                "docs/uncertainty.md); default GB/T 44415 Table 1."),
                 QStringLiteral("BUDGET.json")});
    p.addOption({QStringLiteral("trials"),
                 QStringLiteral("Monte Carlo trials (default: adaptive, GUM-S1 7.9)."),
                 QStringLiteral("N")});
    p.addOption({QStringLiteral("decision"),
                 QStringLiteral("Decision rule: simple (default, shared risk) or guarded (guard "
                                "band w = U; ILAC-G8)."),
                 QStringLiteral("RULE"), core::decisionRuleKey(core::DecisionRule::Simple)});
}

bool readAntenna(const QCommandLineParser &p, double &forwardM, double &leftM)
{
    if (!p.isSet(QStringLiteral("antenna-position")))
        return true;
    const QString text = p.value(QStringLiteral("antenna-position"));
    const std::optional<core::AntennaPosition> a = core::parseAntennaPosition(text);
    if (!a) {
        err(QStringLiteral("brakelab-cli: --antenna-position must be X,Y in metres from the "
                           "vehicle centre (X forward within 50 m, Y left within 10 m), not '%1'")
                .arg(text));
        return false;
    }
    forwardM = a->forwardM;
    leftM = a->leftM;
    return true;
}

namespace {

    /// An option whose value is one of core/analysis/evaluation_options.h's keys (it has a
    /// default: always read) into `out`; `allowed` lists the keys for the message.
    template <typename T>
    bool readKeyOption(const QCommandLineParser &p, const QString &name,
                       std::optional<T> (*parseKey)(QStringView), const QString &allowed, T &out)
    {
        const QString text = p.value(name);
        const std::optional<T> v = parseKey(text);
        if (!v) {
            err(QStringLiteral("brakelab-cli: --%1 must be %2, not '%3'").arg(name, allowed, text));
            return false;
        }
        out = *v;
        return true;
    }

    /// --trials N into options.trials when given.
    bool readTrials(const QCommandLineParser &p, core::UncertaintyOptions &u)
    {
        if (!p.isSet(QStringLiteral("trials")))
            return true;
        bool ok = false;
        const qint64 n = p.value(QStringLiteral("trials")).toLongLong(&ok);
        if (!ok || n < core::kMinMonteCarloTrials || n > core::kMaxMonteCarloTrials) {
            err(QStringLiteral("brakelab-cli: --trials must be a whole number from %1 to %2")
                    .arg(core::kMinMonteCarloTrials)
                    .arg(core::kMaxMonteCarloTrials));
            return false;
        }
        u.trials = n;
        return true;
    }

    /// --budget BUDGET.json into options.budget when given: a budget given replaces the
    /// certificates' maximum errors (docs/uncertainty.md).
    bool readBudget(const QCommandLineParser &p, core::UncertaintyOptions &u)
    {
        if (!p.isSet(QStringLiteral("budget")))
            return true;
        const QString path = p.value(QStringLiteral("budget"));
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly)) {
            err(QStringLiteral("brakelab-cli: %1: %2").arg(path, f.errorString()));
            return false;
        }
        const core::Result<core::UncertaintyBudget> b
            = core::UncertaintyBudget::fromJson(f.readAll());
        if (!b) {
            err(QStringLiteral("brakelab-cli: %1: %2").arg(path, b.error().toString()));
            return false;
        }
        u.budget = *b;
        u.budgetGiven = true;
        return true;
    }

} // namespace

bool readUncertainty(const QCommandLineParser &p, core::UncertaintyOptions &u)
{
    return readKeyOption(p, QStringLiteral("uncertainty"), core::parseUncertaintyMethod,
                         QStringLiteral("gum, mc or none"), u.method)
        && readKeyOption(p, QStringLiteral("decision"), core::parseDecisionRule,
                         QStringLiteral("simple or guarded"), u.rule)
        && readTrials(p, u) && readBudget(p, u);
}

void addTriggerOption(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("trigger"),
                 QStringLiteral("What starts a run: pedal (the pedal event, default; GB/T 44415 "
                                "5.4.2.4), CHANNEL>VALUE (a logged channel rising above VALUE, "
                                "e.g. Brake_Pressure_Front>2) or decel>VALUE (the filtered "
                                "deceleration rising above VALUE m/s^2). A run started by a "
                                "trigger is listed as a deviation."),
                 QStringLiteral("TRIGGER")});
}

bool readTrigger(const QCommandLineParser &p, core::RunTrigger &trigger)
{
    if (!p.isSet(QStringLiteral("trigger")))
        return true;
    const core::Result<core::RunTrigger> t = core::parseTrigger(p.value(QStringLiteral("trigger")));
    if (!t) {
        err(QStringLiteral("brakelab-cli: --trigger: %1").arg(t.error().detail));
        return false;
    }
    trigger = *t;
    return true;
}

void addConditionOptions(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("nominal-speed"),
                 QStringLiteral("Nominal braking speed v'0 for the corrected distance, km/h."),
                 QStringLiteral("KMH")});
    p.addOption({QStringLiteral("lane-width"), QStringLiteral("Virtual lane width Wx, m."),
                 QStringLiteral("M")});
    p.addOption({QStringLiteral("vehicle-length"), QStringLiteral("Vehicle length L, m."),
                 QStringLiteral("M")});
    p.addOption({QStringLiteral("vehicle-width"), QStringLiteral("Vehicle width W, m."),
                 QStringLiteral("M")});
    p.addOption({QStringLiteral("mfdd-spec"),
                 QStringLiteral("Prescribed MFDD for the coordination time (7.4), m/s^2."),
                 QStringLiteral("MS2")});
    p.addOption({QStringLiteral("preset"),
                 QStringLiteral("GB 7258-2017 limit preset (see 'brakelab-cli presets')."),
                 QStringLiteral("ID")});
    addAntennaOption(p);
    addUncertaintyOptions(p);
    addTriggerOption(p);
    p.addOption({QStringLiteral("filter"),
                 QStringLiteral("iso15037 (zero-phase low-pass, default) or none (recorded values "
                                "as printed)."),
                 QStringLiteral("MODE"), core::filterModeKey(core::FilterMode::Iso15037)});
}

namespace {

    /// --nominal-speed (km/h), --lane-width, --vehicle-length, --vehicle-width into the form,
    /// --mfdd-spec into the settings, SI.
    bool readVehicleAndLane(const QCommandLineParser &p, core::Session &session)
    {
        core::InspectionForm &form = session.form;
        double nominalKmh = core::kNaN;
        if (!numberOption(p, QStringLiteral("nominal-speed"), nominalKmh)
            || !numberOption(p, QStringLiteral("lane-width"), form.laneWidthM)
            || !numberOption(p, QStringLiteral("vehicle-length"), form.vehicleLengthM)
            || !numberOption(p, QStringLiteral("vehicle-width"), form.vehicleWidthM)
            || !numberOption(p, QStringLiteral("mfdd-spec"), session.settings.mfddSpecMps2))
            return false;
        if (std::isfinite(nominalKmh))
            form.nominalSpeedMps = nominalKmh / 3.6;
        return true;
    }

    /// --filter MODE (it has a default: always read).
    bool readFilter(const QCommandLineParser &p, core::FilterMode &mode)
    {
        return readKeyOption(p, QStringLiteral("filter"), core::parseFilterMode,
                             QStringLiteral("iso15037 or none"), mode);
    }

    /// --preset ID, a preset of the GB 7258-2017 table, into the form.
    bool readPreset(const QCommandLineParser &p, QString &presetId)
    {
        if (!p.isSet(QStringLiteral("preset")))
            return true;
        const QString id = p.value(QStringLiteral("preset"));
        if (!core::LimitTable::builtin().find(id)) {
            err(QStringLiteral("brakelab-cli: unknown --preset '%1' (see 'brakelab-cli presets')")
                    .arg(id));
            return false;
        }
        presetId = id;
        return true;
    }

} // namespace

bool readConditions(const QCommandLineParser &p, core::Session &session)
{
    core::InspectionForm &form = session.form;
    if (!readVehicleAndLane(p, session)
        || !readAntenna(p, form.antennaForwardM, form.antennaLeftM)
        || !readUncertainty(p, session.settings.uncertainty) || !readTrigger(p, form.trigger)
        || !readFilter(p, session.settings.filter) || !readPreset(p, form.presetId))
        return false;
    session.updatePreset();
    return true;
}

void addEvaluationOptions(QCommandLineParser &p)
{
    addMetaOption(p); // readEvaluationOptions reads it first: the options below override it
    addConditionOptions(p);
    addInstrumentOptions(p);
    addReadOptions(p);
}

bool readEvaluationOptions(const QCommandLineParser &p, core::Session &session,
                           core::RecordMetadata &meta, core::formats::LogFormat &format,
                           int &exitCode)
{
    if (!readMeta(p, session.form, meta, exitCode))
        return false;
    if (!readConditions(p, session) || !readInstrumentOptions(p, session)
        || !readReadOptions(p, session, format)) {
        exitCode = kExitUsage;
        return false;
    }
    return true;
}

bool evaluateSession(core::Session &session, const char *command)
{
    if (!session.form.testTime.isValid() && !session.sources().empty()) {
        const QDateTime t = core::firstEpochUtc(session.sources().front().log);
        if (t.isValid())
            session.form.testTime = t.toLocalTime();
    }
    session.evaluate();
    for (const core::SessionSource &s : session.sources())
        if (!s.analysisError.isEmpty()) {
            err(QStringLiteral("brakelab-cli: %1: %2").arg(s.path, s.analysisError));
            return false;
        }
    if (session.runs().empty()) {
        err(QStringLiteral("brakelab-cli %1: no braking run in the logs")
                .arg(QLatin1String(command)));
        return false;
    }
    return true;
}

void addInstrumentOptions(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("instruments"),
                 QStringLiteral("The station's instrument register (JSON, docs/report.md): the "
                                "receiver, pedal device and base station with their calibration "
                                "certificates (ISO/IEC 17025 6.4)."),
                 QStringLiteral("FILE")});
    p.addOption({QStringLiteral("receiver-serial"),
                 QStringLiteral("The register's receiver that made the logs, when the log names "
                                "no serial number of the register."),
                 QStringLiteral("SERIAL")});
    p.addOption({QStringLiteral("pedal-serial"),
                 QStringLiteral("The register's pedal switch or force meter, when it holds more "
                                "than one."),
                 QStringLiteral("SERIAL")});
}

bool readInstrumentOptions(const QCommandLineParser &p, core::Session &session)
{
    if (p.isSet(QStringLiteral("instruments"))) {
        const QString path = p.value(QStringLiteral("instruments"));
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly)) {
            err(QStringLiteral("brakelab-cli: cannot read %1: %2").arg(path, f.errorString()));
            return false;
        }
        core::Result<core::InstrumentRegister> reg =
            core::InstrumentRegister::fromJson(f.readAll());
        if (!reg) {
            err(QStringLiteral("brakelab-cli: %1: %2").arg(path, reg.error().toString()));
            return false;
        }
        session.instruments = std::move(reg).value();
    }
    if (p.isSet(QStringLiteral("receiver-serial")))
        session.receiverSerial = p.value(QStringLiteral("receiver-serial")).trimmed();
    if (p.isSet(QStringLiteral("pedal-serial")))
        session.pedalSerial = p.value(QStringLiteral("pedal-serial")).trimmed();
    return true;
}

void addMetaOption(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("meta"),
                 QStringLiteral("Form fields and station data as JSON (docs/report.md): the "
                                "vehicle, the test conditions of GB/T 44415-2024 5.1 and 5.2.2, "
                                "the preset."),
                 QStringLiteral("META.json")});
}

bool readMeta(const QCommandLineParser &p, core::InspectionForm &form, core::RecordMetadata &meta,
              int &exitCode)
{
    if (!p.isSet(QStringLiteral("meta")))
        return true;
    const QString path = p.value(QStringLiteral("meta"));
    const std::optional<QByteArray> bytes = readMetaFile(path);
    if (!bytes) {
        exitCode = kExitInput;
        return false;
    }
    auto m = core::parseRecordMeta(*bytes);
    if (!m) {
        err(QStringLiteral("brakelab-cli: %1: %2").arg(path, m.error().toString()));
        exitCode = kExitInput;
        return false;
    }
    form = m->first;
    meta = m->second;
    return true;
}

std::optional<QByteArray> readMetaFile(const QString &path)
{
    core::Result<QByteArray> bytes = core::readTextFile(path, core::kMaxMetaJsonBytes);
    if (!bytes) {
        err(QStringLiteral("brakelab-cli: ") + bytes.error().detail);
        return std::nullopt;
    }
    return std::move(bytes).value();
}

void addReadOptions(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("format"),
                 QStringLiteral("Input format: %1 (auto, the default: detected from the bytes).")
                     .arg(core::formats::logFormatNameList()),
                 QStringLiteral("NAME"), QStringLiteral("auto")});
    p.addOption({QStringLiteral("base"),
                 QStringLiteral("ENU origin (base station): latitude, longitude in degrees, "
                                "ellipsoidal height in m."),
                 QStringLiteral("LAT,LON,HEIGHT")});
    addReceiverProfileOption(p);
}

void addReceiverProfileOption(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("receiver-profile"),
                 QStringLiteral("Read the receiver's own sentences as this receiver profile "
                                "describes them (JSON, docs/receiver-profile.md)."),
                 QStringLiteral("FILE")});
}

bool readReceiverProfileOption(const QCommandLineParser &p,
                               std::shared_ptr<const core::formats::ReceiverProfile> &profile)
{
    if (!p.isSet(QStringLiteral("receiver-profile")))
        return true;
    const QString path = p.value(QStringLiteral("receiver-profile"));
    core::Result<core::formats::ReceiverProfile> r = core::formats::readReceiverProfile(path);
    if (!r) {
        err(QStringLiteral("brakelab-cli: %1: %2").arg(path, r.error().toString()));
        return false;
    }
    profile = std::make_shared<core::formats::ReceiverProfile>(std::move(r).value());
    return true;
}

bool readReadOptions(const QCommandLineParser &p, core::formats::ReadOptions &ro)
{
    const auto fmt = core::formats::parseLogFormat(p.value(QStringLiteral("format")));
    if (!fmt) {
        err(QStringLiteral("brakelab-cli: unknown --format '%1' (%2)")
                .arg(p.value(QStringLiteral("format")), core::formats::logFormatNameList()));
        return false;
    }
    ro.format = *fmt;
    if (!readReceiverProfileOption(p, ro.receiverProfile))
        return false;
    if (p.isSet(QStringLiteral("base"))) {
        ro.base = core::formats::parseGeodeticOrigin(p.value(QStringLiteral("base")));
        if (!ro.base) {
            err(QStringLiteral("brakelab-cli: --base needs LAT,LON,HEIGHT, not '%1'")
                    .arg(p.value(QStringLiteral("base"))));
            return false;
        }
    }
    return true;
}

bool readReadOptions(const QCommandLineParser &p, core::Session &session,
                     core::formats::LogFormat &format)
{
    core::formats::ReadOptions ro;
    if (!readReadOptions(p, ro))
        return false;
    format = ro.format;
    if (ro.base)
        session.settings.base = ro.base;
    session.receiverProfile = ro.receiverProfile;
    return true;
}

void addStationKeyOption(QCommandLineParser &p)
{
    p.addOption({QStringLiteral("key"),
                 QStringLiteral("Seal with the station key KEYFILE (default: $BRAKELAB_STATION_KEY, "
                                "then the desktop application's Preferences; none: not sealed). "
                                "Its passphrase: $BRAKELAB_KEY_PASSPHRASE, else asked once."),
                 QStringLiteral("KEYFILE")});
}

void wipe(QByteArray &bytes)
{
    volatile char *p = bytes.data();
    for (qsizetype i = 0; i < bytes.size(); ++i)
        p[i] = 0;
    bytes.clear();
}

namespace {
    /// The terminal's settings while a passphrase is read without echo: put back by Ctrl-C too.
    termios g_terminal {};

    extern "C" void restoreTerminal(int sig)
    {
        ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &g_terminal);
        std::signal(sig, SIG_DFL);
        std::raise(sig);
    }
} // namespace

std::optional<QByteArray> passphrase(const char *variable, const QString &prompt)
{
    if (qEnvironmentVariableIsSet(variable))
        return qgetenv(variable);
    if (!::isatty(STDIN_FILENO))
        return std::nullopt;
    std::fputs(qPrintable(prompt), stderr);
    std::fflush(stderr);
    // Not echoed (termios), as ssh-keygen does; the terminal's settings come back afterwards.
    const bool quiet = ::tcgetattr(STDIN_FILENO, &g_terminal) == 0;
    void (*oldInt)(int) = SIG_DFL;
    void (*oldTerm)(int) = SIG_DFL;
    if (quiet) {
        oldInt = std::signal(SIGINT, restoreTerminal);
        oldTerm = std::signal(SIGTERM, restoreTerminal);
        termios t = g_terminal;
        t.c_lflag &= ~tcflag_t(ECHO);
        t.c_lflag |= ECHONL;
        ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &t);
    }
    char buf[1024];
    const bool got = std::fgets(buf, sizeof buf, stdin) != nullptr;
    if (quiet) {
        ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &g_terminal);
        std::signal(SIGINT, oldInt);
        std::signal(SIGTERM, oldTerm);
    }
    if (!got)
        return std::nullopt;
    size_t n = std::strlen(buf);
    while (n > 0 && (buf[n - 1] == '\n' || buf[n - 1] == '\r'))
        --n;
    QByteArray phrase(buf, qsizetype(n));
    volatile char *v = buf;
    for (size_t i = 0; i < sizeof buf; ++i)
        v[i] = 0;
    return phrase;
}

bool readStationKey(const QCommandLineParser &p, std::optional<archive::StationKey> &key,
                    int &exitCode)
{
    key.reset();
    QString path = p.value(QStringLiteral("key"));
    if (path.isEmpty())
        path = qEnvironmentVariable("BRAKELAB_STATION_KEY");
    if (path.isEmpty())
        path = archive::ArchiveLocation::desktopKeySetting();
    if (path.isEmpty())
        return true;
    // Once per process: the key opened first serves every later use.
    static std::optional<std::pair<QString, archive::StationKey>> unlocked;
    if (unlocked && unlocked->first == path) {
        key = unlocked->second;
        return true;
    }
    auto fail = [&](const archive::ArchiveError &e) {
        err(QStringLiteral("brakelab-cli: station key: ") + e.detail);
        exitCode = kExitInput;
        return false;
    };
    auto info = archive::StationKey::inspect(path);
    if (!info)
        return fail(info.error());
    std::optional<archive::StationKey> k;
    if (!info->isProtected) {
        auto plain = archive::StationKey::load(path);
        if (!plain)
            return fail(plain.error());
        k = *plain;
        static bool told = false;
        if (!told)
            err(QStringLiteral("brakelab-cli: notice: ")
                + core::messageText(core::MessageCode::StationKeyUnprotected, { path }));
        told = true;
    } else {
        // From the variable one try; on a terminal three, as ssh does.
        const bool fromVariable = qEnvironmentVariableIsSet("BRAKELAB_KEY_PASSPHRASE");
        for (int attempt = 0; attempt < (fromVariable ? 1 : 3) && !k; ++attempt) {
            std::optional<QByteArray> phrase = passphrase(
                "BRAKELAB_KEY_PASSPHRASE",
                QStringLiteral("Passphrase of the station key %1 (%2): ")
                    .arg(path, info->fingerprint));
            if (!phrase)
                return fail(archive::ArchiveError::coded(
                    archive::ArchiveErrorCode::PasswordNeeded,
                    core::MessageCode::StationKeyPassphraseNeeded, { path }));
            auto opened = archive::StationKey::load(path, *phrase);
            wipe(*phrase);
            if (opened)
                k = *opened;
            else if (opened.error().message != core::MessageCode::StationKeyWrongPassphrase
                     || fromVariable || attempt == 2)
                return fail(opened.error());
            else
                err(QStringLiteral("brakelab-cli: ") + opened.error().detail);
        }
    }
    unlocked.emplace(path, *k);
    key = k;
    return true;
}

} // namespace brakelab::app::cli
