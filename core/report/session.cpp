// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/report/session.h"

#include "core/analysis/evaluation_options.h"
#include "core/analysis/result_json.h"
#include "core/formats/gnss_time.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTimeZone>
#include <algorithm>

#include <cmath>

namespace brakelab::core {

namespace {

constexpr double kKmhPerMps = 3.6;

QJsonValue num(double v, double scale = 1.0)
{
    return std::isfinite(v) ? QJsonValue(v * scale) : QJsonValue(QJsonValue::Null);
}

/// Reads a number key: null or absent = NaN; anything else but a number is an error.
bool readNum(const QJsonObject &o, const char *key, double &out, QString &bad, double scale = 1.0)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isNull() || v.isUndefined()) {
        out = kNaN;
        return true;
    }
    if (!v.isDouble()) {
        bad = QString::fromLatin1(key);
        return false;
    }
    out = v.toDouble() / scale;
    return true;
}

QString str(const QJsonObject &o, const char *key)
{
    return o.value(QLatin1String(key)).toString();
}

Error formatError(MessageCode message, QStringList args = {})
{
    return Error::coded(ErrorCode::Format, message, std::move(args));
}

// GB/T 44415-2024 5.1 environmental limits.
constexpr double kMinTempC = 0.0;
constexpr double kMaxTempC = 40.0;
constexpr double kMaxWindMps = 3.0;
constexpr double kMaxHumidityPct = 95.0;
constexpr double kMaxTransverseSlope = 0.020; // 5.2.2

} // namespace

std::vector<CheckResult> environmentChecks(const InspectionForm &form)
{
    const QString gbt = QStringLiteral("GB/T 44415-2024 ");
    std::vector<CheckResult> out;
    auto add = [&](QString id, QString clause, double measured, double limit, bool pass,
                   QString unit) {
        CheckResult c;
        c.id = std::move(id);
        c.clause = gbt + clause;
        c.measured = measured;
        c.limit = limit;
        c.unit = std::move(unit);
        if (!std::isfinite(measured)) {
            c.status = CheckStatus::NotEvaluable;
            c.reason = {NoteCode::ValueNotGiven, {kNaN, kNaN}};
            c.detail = noteText(c.reason);
        } else {
            c.status = pass ? CheckStatus::Pass : CheckStatus::Fail;
        }
        out.push_back(std::move(c));
    };
    const double t = form.ambientTempC;
    add(QStringLiteral("ambient_temperature"), QStringLiteral("5.1.1"), t,
        t < kMinTempC ? kMinTempC : kMaxTempC, t >= kMinTempC && t <= kMaxTempC,
        QStringLiteral("degC"));
    add(QStringLiteral("wind_speed"), QStringLiteral("5.1.2"), form.windSpeedMps, kMaxWindMps,
        form.windSpeedMps <= kMaxWindMps, QStringLiteral("m/s"));
    add(QStringLiteral("humidity"), QStringLiteral("5.1.3"), form.humidityPct, kMaxHumidityPct,
        form.humidityPct <= kMaxHumidityPct, QStringLiteral("%"));
    add(QStringLiteral("transverse_slope"), QStringLiteral("5.2.2"), form.transverseSlope,
        kMaxTransverseSlope, std::abs(form.transverseSlope) <= kMaxTransverseSlope,
        QStringLiteral("ratio"));
    return out;
}

bool InspectionForm::operator==(const InspectionForm &o) const
{
    auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
    return plate == o.plate && vin == o.vin && makeModel == o.makeModel
        && transmission == o.transmission && same(vehicleLengthM, o.vehicleLengthM)
        && same(vehicleWidthM, o.vehicleWidthM) && testSite == o.testSite
        && testTime == o.testTime && same(ambientTempC, o.ambientTempC)
        && same(windSpeedMps, o.windSpeedMps) && same(humidityPct, o.humidityPct)
        && same(nominalSpeedMps, o.nominalSpeedMps) && same(laneWidthM, o.laneWidthM)
        && presetId == o.presetId && brakeSystem == o.brakeSystem
        && operatorName == o.operatorName && same(transverseSlope, o.transverseSlope)
        && antennaForwardM == o.antennaForwardM && antennaLeftM == o.antennaLeftM
        && heavyVehicle == o.heavyVehicle && trigger == o.trigger
        && preparation == o.preparation;
}

// ---- Session ---------------------------------------------------------------------------------

void Session::addSource(SessionSource source)
{
    m_sources.push_back(std::move(source));
}

void Session::removeSource(int index)
{
    if (index >= 0 && index < int(m_sources.size()))
        m_sources.erase(m_sources.begin() + index);
}

void Session::clear()
{
    m_sources.clear();
    form = InspectionForm();
    settings = EvaluationSettings();
    m_preset.reset();
}

void Session::updatePreset()
{
    m_preset.reset();
    const LimitTable &table = LimitTable::builtin();
    const LimitPreset *p = table.find(form.presetId);
    if (!p)
        return;
    m_preset = *p;
    // The t_r limit belongs to the brake system (GB 7258-2017 7.10.2), which the form may set
    // apart from the preset's usual one (e.g. a light vehicle with air brakes).
    if (!form.brakeSystem.isEmpty() && form.brakeSystem != p->brakeSystem) {
        const double limit = table.coordinationLimitS(form.brakeSystem);
        if (std::isfinite(limit)) {
            m_preset->brakeSystem = form.brakeSystem;
            m_preset->maxCoordinationTimeS = limit;
        }
    }
}

TestConditions Session::conditions() const
{
    TestConditions c;
    c.nominalSpeedMps = form.nominalSpeedMps;
    c.laneWidthM = form.laneWidthM;
    c.vehicleLengthM = form.vehicleLengthM;
    c.vehicleWidthM = form.vehicleWidthM;
    c.mfddSpecMps2 = settings.mfddSpecMps2;
    c.filter = settings.filter;
    c.preset = preset();
    c.antennaForwardM = form.antennaForwardM;
    c.antennaLeftM = form.antennaLeftM;
    c.trigger = form.trigger;
    c.station.instruments = instruments;
    c.station.receiverSerial = receiverSerial;
    c.station.pedalSerial = pedalSerial;
    c.station.testDate = form.testTime.isValid() ? form.testTime.date() : QDate();
    c.station.preparation = form.preparation;
    c.uncertainty = settings.uncertainty;
    c.uncertainty.budgetGiven = settings.uncertainty.budgetGiven
        || !(settings.uncertainty.budget == UncertaintyBudget{});
    // A form with no environment field filled in is "not recorded" (one deviation, as analyze
    // without a form says), not four values "not given".
    std::vector<CheckResult> env = environmentChecks(form);
    if (std::any_of(env.begin(), env.end(),
                    [](const CheckResult &e) { return e.status != CheckStatus::NotEvaluable; }))
        c.environment = std::move(env);
    return c;
}

formats::ReadOptions Session::readOptions(formats::LogFormat format) const
{
    formats::ReadOptions o;
    o.format = format;
    o.base = settings.base;
    o.receiverProfile = receiverProfile;
    return o;
}

void Session::evaluate()
{
    updatePreset();
    for (int i = 0; i < int(m_sources.size()); ++i)
        evaluateSource(i);
}

void Session::evaluateSource(int index)
{
    if (index < 0 || index >= int(m_sources.size()))
        return;
    if (!m_preset && !form.presetId.isEmpty())
        updatePreset();
    setAnalysis(index, analyzeLog(m_sources[std::size_t(index)].log, conditions()));
}

void Session::setAnalysis(int index, Result<LogAnalysis> r)
{
    if (index < 0 || index >= int(m_sources.size()))
        return;
    SessionSource &s = m_sources[std::size_t(index)];
    if (r) {
        s.analysis = std::move(r).value();
        s.analysisError.clear();
    } else {
        s.analysis = LogAnalysis();
        s.analysisError = r.error().toString();
    }
}

void Session::appendRuns(int index, std::vector<BrakeRunResult> runs)
{
    if (index < 0 || index >= int(m_sources.size()))
        return;
    std::vector<BrakeRunResult> &to = m_sources[std::size_t(index)].analysis.runs;
    to.insert(to.end(), std::make_move_iterator(runs.begin()),
              std::make_move_iterator(runs.end()));
}

void Session::setSha256(int index, QByteArray sha256Hex)
{
    if (index >= 0 && index < int(m_sources.size()))
        m_sources[std::size_t(index)].sha256Hex = std::move(sha256Hex);
}

std::vector<RunRef> Session::runs() const
{
    std::vector<RunRef> out;
    for (int s = 0; s < int(m_sources.size()); ++s)
        for (int r = 0; r < int(m_sources[std::size_t(s)].analysis.runs.size()); ++r)
            out.push_back({s, r});
    return out;
}

const BrakeRunResult *Session::run(RunRef ref) const
{
    if (ref.source < 0 || ref.source >= int(m_sources.size()))
        return nullptr;
    const auto &runs = m_sources[std::size_t(ref.source)].analysis.runs;
    if (ref.run < 0 || ref.run >= int(runs.size()))
        return nullptr;
    return &runs[std::size_t(ref.run)];
}

// ---- JSON ------------------------------------------------------------------------------------

namespace {

QJsonObject formToJson(const InspectionForm &f)
{
    QJsonObject o;
    o[QLatin1String("plate")] = f.plate;
    o[QLatin1String("vin")] = f.vin;
    o[QLatin1String("make_model")] = f.makeModel;
    o[QLatin1String("transmission")] = f.transmission;
    o[QLatin1String("vehicle_length_m")] = num(f.vehicleLengthM);
    o[QLatin1String("vehicle_width_m")] = num(f.vehicleWidthM);
    o[QLatin1String("test_site")] = f.testSite;
    o[QLatin1String("test_time")] = f.testTime.isValid()
        ? QJsonValue(f.testTime.toString(Qt::ISODate)) : QJsonValue(QJsonValue::Null);
    o[QLatin1String("ambient_temperature_c")] = num(f.ambientTempC);
    o[QLatin1String("wind_speed_ms")] = num(f.windSpeedMps);
    o[QLatin1String("humidity_percent")] = num(f.humidityPct);
    // SI for an exact round trip; readers may also give nominal_speed_kmh (docs/session-file.md).
    o[QLatin1String("nominal_speed_ms")] = num(f.nominalSpeedMps);
    o[QLatin1String("lane_width_m")] = num(f.laneWidthM);
    o[QLatin1String("preset")] = f.presetId;
    o[QLatin1String("brake_system")] = f.brakeSystem;
    o[QLatin1String("operator")] = f.operatorName;
    o[QLatin1String("transverse_slope_percent")] = num(f.transverseSlope, 100.0);
    o[QLatin1String("antenna_forward_m")] = f.antennaForwardM;
    o[QLatin1String("antenna_left_m")] = f.antennaLeftM;
    const QJsonObject heavy = f.heavyVehicle.toJson();
    if (!heavy.isEmpty())
        o[QLatin1String("heavy_vehicle")] = heavy;
    // Only when not the pedal event: files of tests made with the pedal switch stay as they were.
    if (!f.trigger.isPedalEvent())
        o[QLatin1String("trigger")] = triggerText(f.trigger);
    // GB/T 44415-2024 clause 6 and 5.2.1/5.2.3 as answered; only when something was answered, so
    // that files of sessions without it stay as they were.
    if (!f.preparation.isEmpty())
        o[QLatin1String("preparation")] = f.preparation.toJson();
    return o;
}

Result<InspectionForm> formFromJson(const QJsonObject &o)
{
    InspectionForm f;
    f.plate = str(o, "plate");
    f.vin = str(o, "vin");
    f.makeModel = str(o, "make_model");
    f.transmission = str(o, "transmission");
    f.testSite = str(o, "test_site");
    f.presetId = str(o, "preset");
    f.brakeSystem = str(o, "brake_system");
    f.operatorName = str(o, "operator");
    const QJsonValue trig = o.value(QLatin1String("trigger"));
    if (!trig.isUndefined() && !trig.isNull()) {
        if (!trig.isString())
            return formatError(MessageCode::KeyNotText, { QStringLiteral("form.trigger") });
        Result<RunTrigger> rt = parseTrigger(trig.toString());
        if (!rt)
            return formatError(rt.error().message, rt.error().args);
        f.trigger = *rt;
    }
    const QString t = str(o, "test_time");
    if (!t.isEmpty()) {
        f.testTime = QDateTime::fromString(t, Qt::ISODate);
        if (!f.testTime.isValid())
            return formatError(MessageCode::KeyNotDateTime, { QStringLiteral("form.test_time") });
    }
    QString bad;
    if (!readNum(o, "vehicle_length_m", f.vehicleLengthM, bad)
        || !readNum(o, "vehicle_width_m", f.vehicleWidthM, bad)
        || !readNum(o, "ambient_temperature_c", f.ambientTempC, bad)
        || !readNum(o, "wind_speed_ms", f.windSpeedMps, bad)
        || !readNum(o, "humidity_percent", f.humidityPct, bad)
        || !readNum(o, o.contains(QLatin1String("nominal_speed_ms")) ? "nominal_speed_ms"
                                                                     : "nominal_speed_kmh",
                    f.nominalSpeedMps, bad,
                    o.contains(QLatin1String("nominal_speed_ms")) ? 1.0 : kKmhPerMps)
        || !readNum(o, "lane_width_m", f.laneWidthM, bad)
        || !readNum(o, "transverse_slope_percent", f.transverseSlope, bad, 100.0))
        return formatError(MessageCode::KeyNotNumberOrNull, { QStringLiteral("form.") + bad });
    for (const char *key : {"antenna_forward_m", "antenna_left_m"}) {
        double v = kNaN;
        if (!readNum(o, key, v, bad))
            return formatError(MessageCode::KeyNotNumberOrNull, { QStringLiteral("form.") + bad });
        (QLatin1String(key) == QLatin1String("antenna_forward_m") ? f.antennaForwardM
                                                                  : f.antennaLeftM)
            = std::isfinite(v) ? v : 0.0;
    }
    Result<AnnexData> heavy = parseAnnexData(o.value(QLatin1String("heavy_vehicle")));
    if (!heavy) {
        // Its keys are named from the form on, as the file nests them.
        const Error &e = heavy.error();
        QStringList args = e.args;
        if (!args.isEmpty())
            args[0].prepend(QStringLiteral("form."));
        return formatError(e.message, args);
    }
    f.heavyVehicle = *heavy;
    Result<PreparationRecord> prep
        = PreparationRecord::fromJson(o.value(QLatin1String("preparation")));
    if (!prep) {
        // Named from the form on, as for the heavy-vehicle data.
        const Error &e = prep.error();
        QStringList args = e.args;
        if (!args.isEmpty())
            args[0].prepend(QStringLiteral("form."));
        return formatError(e.message, args);
    }
    f.preparation = *prep;
    return f;
}

QJsonObject settingsToJson(const EvaluationSettings &s)
{
    QJsonObject o;
    o[QLatin1String("filter")] = filterModeKey(s.filter);
    if (s.base) {
        QJsonObject b;
        b[QLatin1String("lat_deg")] = s.base->latDeg;
        b[QLatin1String("lon_deg")] = s.base->lonDeg;
        b[QLatin1String("height_m")] = s.base->heightM;
        o[QLatin1String("base")] = b;
    } else {
        o[QLatin1String("base")] = QJsonValue(QJsonValue::Null);
    }
    o[QLatin1String("mfdd_spec_ms2")] = num(s.mfddSpecMps2);
    QJsonObject u;
    const UncertaintyOptions &un = s.uncertainty;
    u[QLatin1String("method")] = uncertaintyMethodKey(un.method);
    u[QLatin1String("decision_rule")] = decisionRuleKey(un.rule);
    u[QLatin1String("trials")] = double(un.trials);
    if (un.model >= 2) // model 1 wrote no key
        u[QLatin1String("model")] = un.model;
    u[QLatin1String("budget")] = un.budget.toJson();
    if (un.budgetGiven)
        u[QLatin1String("budget_given")] = true;
    o[QLatin1String("uncertainty")] = u;
    return o;
}

Result<EvaluationSettings> settingsFromJson(const QJsonObject &o)
{
    EvaluationSettings s;
    const QString filter = str(o, "filter");
    if (const std::optional<FilterMode> mode = parseFilterMode(filter))
        s.filter = *mode;
    else if (!filter.isEmpty()) // empty or absent: the default
        return formatError(MessageCode::KeyNotOneOf,
            { QStringLiteral("settings.filter"), filterModeKey(FilterMode::Iso15037),
                filterModeKey(FilterMode::None) });
    const QJsonValue base = o.value(QLatin1String("base"));
    if (base.isObject()) {
        GeodeticOrigin g;
        QString bad;
        const QJsonObject b = base.toObject();
        if (!readNum(b, "lat_deg", g.latDeg, bad) || !readNum(b, "lon_deg", g.lonDeg, bad)
            || !readNum(b, "height_m", g.heightM, bad) || !g.valid())
            return formatError(MessageCode::KeyBaseIncomplete, { QStringLiteral("settings.base") });
        s.base = g;
    } else if (!base.isNull() && !base.isUndefined()) {
        return formatError(MessageCode::KeyNotObjectOrNull, { QStringLiteral("settings.base") });
    }
    QString bad;
    if (!readNum(o, "mfdd_spec_ms2", s.mfddSpecMps2, bad))
        return formatError(
            MessageCode::KeyNotNumberOrNull, { QStringLiteral("settings.mfdd_spec_ms2") });
    // Measurement uncertainty (absent in session files written before it: the defaults, of the
    // model of then).
    UncertaintyOptions &un = s.uncertainty;
    un.model = 1;
    const QJsonValue uv = o.value(QLatin1String("uncertainty"));
    if (uv.isObject()) {
        const QJsonObject u = uv.toObject();
        const QString method = str(u, "method");
        if (const std::optional<UncertaintyMethod> m = parseUncertaintyMethod(method))
            un.method = *m;
        else if (!method.isEmpty()) // empty or absent: the default
            return formatError(MessageCode::KeyNotOneOf,
                { QStringLiteral("settings.uncertainty.method"),
                    uncertaintyMethodKey(UncertaintyMethod::Gum),
                    uncertaintyMethodKey(UncertaintyMethod::MonteCarlo),
                    uncertaintyMethodKey(UncertaintyMethod::None) });
        const QString rule = str(u, "decision_rule");
        if (const std::optional<DecisionRule> r = parseDecisionRule(rule))
            un.rule = *r;
        else if (!rule.isEmpty()) // empty or absent: the default
            return formatError(MessageCode::KeyNotOneOf,
                { QStringLiteral("settings.uncertainty.decision_rule"),
                    decisionRuleKey(DecisionRule::Simple),
                    decisionRuleKey(DecisionRule::Guarded) });
        const double trials = u.value(QLatin1String("trials")).toDouble(0.0);
        if (!(trials >= 0) || trials > double(kMaxMonteCarloTrials) || trials != std::floor(trials)
            || !validMonteCarloTrials(qint64(trials)))
            return formatError(MessageCode::KeyNotTrials,
                { QStringLiteral("settings.uncertainty.trials"),
                    QString::number(kMinMonteCarloTrials), QString::number(kMaxMonteCarloTrials) });
        un.trials = qint64(trials);
        const QJsonValue model = u.value(QLatin1String("model"));
        if (!model.isUndefined()) {
            const double m = model.toDouble(-1);
            if (!model.isDouble() || m != std::floor(m) || m < 1 || m > kUncertaintyModel) {
                QStringList args{QStringLiteral("settings.uncertainty.model")};
                for (int k = 1; k <= kUncertaintyModel; ++k)
                    args.append(QString::number(k));
                return formatError(MessageCode::KeyNotOneOf, args);
            }
            un.model = int(m);
        }
        const QJsonValue given = u.value(QLatin1String("budget_given"));
        if (!given.isUndefined() && !given.isBool())
            return formatError(
                MessageCode::KeyNotBool, { QStringLiteral("settings.uncertainty.budget_given") });
        un.budgetGiven = given.toBool(false);
        const QJsonValue b = u.value(QLatin1String("budget"));
        if (b.isObject()) {
            Result<UncertaintyBudget> budget = UncertaintyBudget::fromJsonObject(b.toObject());
            if (!budget)
                return formatError(MessageCode::KeyBadBudget,
                    { QStringLiteral("settings.uncertainty.budget"), budget.error().detail });
            un.budget = *budget;
        } else if (!b.isNull() && !b.isUndefined()) {
            return formatError(
                MessageCode::KeyNotObject, { QStringLiteral("settings.uncertainty.budget") });
        }
    } else if (!uv.isNull() && !uv.isUndefined()) {
        return formatError(MessageCode::KeyNotObject, { QStringLiteral("settings.uncertainty") });
    }
    return s;
}

} // namespace

QJsonObject Session::toJson(const QString &sessionDir, qint64 embedLimitBytes) const
{
    QJsonObject root;
    root[QLatin1String("format")] = QStringLiteral("brakelab-session");
    root[QLatin1String("version")] = kSessionFileVersion;
    root[QLatin1String("created_by")] = QStringLiteral("BrakeLab " BRAKELAB_VERSION);
    root[QLatin1String("form")] = formToJson(form);
    root[QLatin1String("settings")] = settingsToJson(settings);
    QJsonArray sources;
    const QDir dir(sessionDir);
    for (const SessionSource &s : m_sources) {
        QJsonObject o;
        o[QLatin1String("path")] = s.path;
        o[QLatin1String("relative_path")] = sessionDir.isEmpty() ? QString()
                                                                 : dir.relativeFilePath(s.path);
        o[QLatin1String("size_bytes")] = double(s.sizeBytes);
        o[QLatin1String("sha256")] = QString::fromLatin1(s.sha256Hex);
        o[QLatin1String("format")] = formats::logFormatName(s.format);
        if (!s.rawData.isEmpty() && s.rawData.size() <= embedLimitBytes) {
            QJsonObject d;
            d[QLatin1String("encoding")] = QStringLiteral("zlib-base64");
            d[QLatin1String("bytes")] = QString::fromLatin1(qCompress(s.rawData, 9).toBase64());
            o[QLatin1String("data")] = d;
        }
        QJsonObject results = analysisToJson(s.analysis);
        if (!s.analysisError.isEmpty())
            results[QLatin1String("error")] = s.analysisError;
        o[QLatin1String("results")] = results;
        // For readers of the file; a reopened session reads the receiver again from the log.
        o[QLatin1String("receiver")] = receiverToJson(s.log.receiver);
        sources.append(o);
    }
    root[QLatin1String("sources")] = sources;
    return root;
}

Result<SessionFileContent> parseSessionJson(const QByteArray &json)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError)
        return Error::coded(
            ErrorCode::Format, MessageCode::SessionNotJson, { pe.errorString() }, -1, pe.offset);
    if (!doc.isObject())
        return formatError(MessageCode::SessionNoObject);
    const QJsonObject root = doc.object();
    if (str(root, "format") != QLatin1String("brakelab-session"))
        return formatError(MessageCode::SessionFormatKey);
    const int version = root.value(QLatin1String("version")).toInt(-1);
    if (version < 1 || version > kSessionFileVersion)
        return formatError(MessageCode::SessionVersion,
            { QString::number(version), QString::number(kSessionFileVersion) });
    SessionFileContent c;
    Result<InspectionForm> f = formFromJson(root.value(QLatin1String("form")).toObject());
    if (!f)
        return f.error();
    c.form = *f;
    Result<EvaluationSettings> s = settingsFromJson(root.value(QLatin1String("settings")).toObject());
    if (!s)
        return s.error();
    c.settings = *s;
    const QJsonArray sources = root.value(QLatin1String("sources")).toArray();
    for (qsizetype i = 0; i < sources.size(); ++i) {
        const QJsonObject o = sources.at(i).toObject();
        SessionSourceRef r;
        r.path = str(o, "path");
        r.relativePath = str(o, "relative_path");
        r.sha256Hex = str(o, "sha256").toLatin1().toLower();
        r.sizeBytes = qint64(o.value(QLatin1String("size_bytes")).toDouble(-1));
        const auto fmt = formats::parseLogFormat(str(o, "format"));
        if (!fmt)
            return formatError(MessageCode::SourceFormatUnknown, { QString::number(i) });
        r.format = *fmt;
        r.savedResults = o.value(QLatin1String("results")).toObject();
        const QJsonValue data = o.value(QLatin1String("data"));
        if (data.isObject()) {
            const QJsonObject d = data.toObject();
            if (str(d, "encoding") != QLatin1String("zlib-base64"))
                return formatError(MessageCode::SourceEncodingUnknown, { QString::number(i) });
            r.embeddedData = qUncompress(QByteArray::fromBase64(str(d, "bytes").toLatin1()));
            r.embedded = true;
            if (r.embeddedData.isEmpty())
                return formatError(MessageCode::SourceDataCorrupt, { QString::number(i) });
        }
        if (r.sha256Hex.size() != 64)
            return formatError(MessageCode::SourceNoSha, { QString::number(i) });
        if (r.embedded && sha256Hex(r.embeddedData) != r.sha256Hex)
            return formatError(MessageCode::SourceShaMismatch, { QString::number(i) });
        if (!r.embedded && r.path.isEmpty() && r.relativePath.isEmpty())
            return formatError(MessageCode::SourceNoData, { QString::number(i) });
        c.sources.push_back(std::move(r));
    }
    return c;
}

QByteArray sha256Hex(QByteArrayView bytes)
{
    return QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
}

QString resolveSourcePath(const SessionSourceRef &ref, const QString &sessionDir)
{
    if (!ref.relativePath.isEmpty() && !sessionDir.isEmpty()) {
        const QString rel = QDir(sessionDir).absoluteFilePath(ref.relativePath);
        if (QFileInfo::exists(rel))
            return QDir::cleanPath(rel);
    }
    return ref.path;
}

namespace {
/// Every key the saved object holds has the same value in the recomputed one (compared through
/// the serialised text); keys a newer version adds are not a difference.
bool savedSubset(const QJsonValue &saved, const QJsonValue &now)
{
    if (saved.isObject()) {
        if (!now.isObject())
            return false;
        const QJsonObject a = saved.toObject(), b = now.toObject();
        for (auto it = a.begin(); it != a.end(); ++it)
            if (!b.contains(it.key()) || !savedSubset(it.value(), b.value(it.key())))
                return false;
        return true;
    }
    if (saved.isArray()) {
        if (!now.isArray())
            return false;
        const QJsonArray a = saved.toArray(), b = now.toArray();
        // Checks are matched by id: a newer version may add some.
        const bool byId = !a.isEmpty() && a.first().isObject()
            && a.first().toObject().contains(QLatin1String("id"));
        if (byId) {
            for (const QJsonValue &x : a) {
                const QString id = x.toObject().value(QLatin1String("id")).toString();
                bool found = false;
                for (const QJsonValue &y : b)
                    if (y.toObject().value(QLatin1String("id")).toString() == id) {
                        if (!savedSubset(x, y))
                            return false;
                        found = true;
                        break;
                    }
                if (!found)
                    return false;
            }
            return true;
        }
        // Deviations: a newer version lists what an older one could not know was missing
        // ("not_recorded": the instruments, the preparation); every other one in the same order.
        const auto isNotRecorded = [](const QJsonValue &v) {
            return v.isObject()
                && v.toObject().value(QLatin1String("code")).toString()
                == QLatin1String("not_recorded");
        };
        qsizetype j = 0;
        for (qsizetype i = 0; i < a.size(); ++i, ++j) {
            while (j < b.size() && !isNotRecorded(a.at(i)) && isNotRecorded(b.at(j)))
                ++j;
            if (j >= b.size() || !savedSubset(a.at(i), b.at(j)))
                return false;
        }
        for (; j < b.size(); ++j)
            if (!isNotRecorded(b.at(j)))
                return false;
        return true;
    }
    return saved == now;
}
} // namespace

bool sameResults(const QJsonObject &saved, const LogAnalysis &recomputed)
{
    QJsonObject s = saved;
    s.remove(QLatin1String("error"));
    // Through the serialised text: the saved numbers went through it once already.
    const QJsonObject now = QJsonDocument::fromJson(
        QJsonDocument(analysisToJson(recomputed)).toJson(QJsonDocument::Compact)).object();
    return savedSubset(s, now);
}


} // namespace brakelab::core
