// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/report/inspection_record.h"

#include "core/analysis/result_json.h"
#include "core/analysis/station_checks.h"
#include "core/report/text_limits.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QCryptographicHash>
#include <QJsonDocument>
#include <QSet>

#include <algorithm>
#include <cmath>

namespace brakelab::core {

namespace {

    constexpr double kKmhPerMps = 3.6;

    const QString kRecordFormat = QStringLiteral("brakelab-record");
    constexpr int kRecordVersion = 1;

    QJsonValue numOrNull(const QString &canonical)
    {
        return canonical.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(canonical);
    }

    QString str(const QJsonObject &o, const char *key)
    {
        return o.value(QLatin1String(key)).toString();
    }

    Error formatError(const QString &detail)
    {
        return Error { ErrorCode::Format, -1, -1, detail };
    }

    QString verdictStatus(const BrakeRunResult &r, const QString &id)
    {
        for (const VerdictResult &v : r.verdicts)
            if (v.id == id)
                return checkStatusKey(v.status);
        return {};
    }

    /// Form and settings through the session file's own serialiser (one schema for both files).
    QJsonObject sessionHeader(const InspectionForm &form, const EvaluationSettings &settings)
    {
        Session s;
        s.form = form;
        s.settings = settings;
        return s.toJson(QString(), 0);
    }

} // namespace

const std::array<RecordFigureSpec, kRecordFigureCount> &recordFigureSpecs()
{
    static const std::array<RecordFigureSpec, kRecordFigureCount> specs { {
        { RecordFigure::InitialSpeed, "v_a0_kmh", "km/h", 1 },
        { RecordFigure::BrakingDistance, "braking_distance_m", "m", 2 },
        { RecordFigure::CoordinationTime, "coordination_time_s", "s", 2 },
        { RecordFigure::Mfdd, "mfdd_ms2", "m/s^2", 2 },
        { RecordFigure::Yaw, "yaw_deg", "deg", 1 },
        { RecordFigure::LateralDeviation, "lateral_deviation_m", "m", 2 },
        { RecordFigure::LaneDeparture, "lane_departure_m", "m", 2 },
        { RecordFigure::CorrectedDistance, "corrected_distance_m", "m", 2 },
    } };
    return specs;
}

const RecordFigureSpec &recordFigureSpec(RecordFigure f)
{
    return recordFigureSpecs()[std::size_t(f)];
}

double recordFigureValue(const BrakeRunResult &r, RecordFigure f)
{
    switch (f) {
    case RecordFigure::InitialSpeed:
        return r.vA0Mps * kKmhPerMps;
    case RecordFigure::BrakingDistance:
        return r.brakingDistanceM;
    case RecordFigure::CoordinationTime:
        return r.coordinationTimeS;
    case RecordFigure::Mfdd:
        return r.mfddMps2;
    case RecordFigure::Yaw:
        return r.yawDeg;
    case RecordFigure::LateralDeviation:
        return r.lateralDeviationM;
    case RecordFigure::LaneDeparture:
        return r.laneDepartureM;
    case RecordFigure::CorrectedDistance:
        return r.correctedDistanceM;
    }
    return kNaN;
}

UncertainFigure uncertainFigureOf(RecordFigure f)
{
    const char *key = recordFigureSpec(f).key;
    for (int i = 0; i < kUncertainFigureCount; ++i)
        if (qstrcmp(uncertainFigureKey(UncertainFigure(i)), key) == 0)
            return UncertainFigure(i);
    Q_UNREACHABLE();
}

double recordFigureU(const BrakeRunResult &r, RecordFigure f)
{
    if (r.uncertainty.method == UncertaintyMethod::None)
        return kNaN;
    const UncertainFigure uf = uncertainFigureOf(f);
    const double U = r.uncertainty.figures[std::size_t(uf)].U;
    return std::isfinite(recordFigureValue(r, f)) ? U * uncertainFigureScale(uf) : kNaN;
}

QString canonicalUncertainty(double U, int decimals)
{
    if (!std::isfinite(U))
        return {};
    const double p = std::pow(10.0, decimals);
    return QString::number(std::ceil(U * p - 1e-6) / p, 'f', decimals);
}

QString canonicalNumber(double value, int decimals)
{
    if (!std::isfinite(value))
        return {};
    QString s = QString::number(value, 'f', decimals);
    // A value that rounds to zero prints without sign: "-0.00" would read as a departure.
    if (s.startsWith(u'-')) {
        bool allZero = true;
        for (qsizetype i = 1; i < s.size(); ++i)
            if (s.at(i) != u'0' && s.at(i) != u'.')
                allZero = false;
        if (allZero)
            s.remove(0, 1);
    }
    return s;
}

// ---- Building --------------------------------------------------------------------------------

InspectionRecord buildInspectionRecord(const Session &session, const RecordMetadata &meta,
    const QString &language, const QDateTime &created, int layout)
{
    InspectionRecord rec;
    rec.layout = layout;
    rec.form = session.form;
    rec.settings = session.settings;
    if (const LimitPreset *p = session.preset())
        rec.preset = *p;
    rec.meta = meta;
    rec.language = language == QLatin1String("zh_CN") ? language : QStringLiteral("en");
    rec.softwareVersion = QStringLiteral("BrakeLab " BRAKELAB_VERSION);
    const QDateTime c = created.isValid() ? created : QDateTime::currentDateTimeUtc();
    rec.created = QDateTime::fromSecsSinceEpoch(c.toSecsSinceEpoch(), Qt::UTC);
    for (const SessionSource &s : session.sources()) {
        RecordSource rs;
        rs.name = QFileInfo(s.path).fileName();
        rs.sha256Hex = s.sha256Hex;
        rs.sizeBytes = s.sizeBytes;
        rs.format = s.format;
        rec.sources.push_back(rs);
    }
    rec.environment = environmentChecks(session.form);
    if (layout >= 3 && session.instruments) {
        std::vector<Instrument> used;
        for (const SessionSource &s : session.sources())
            for (const Instrument &i : s.analysis.instruments.all())
                if (std::none_of(used.begin(), used.end(), [&i](const Instrument &u) {
                        return u.role == i.role && u.serial == i.serial;
                    }))
                    used.push_back(i);
        std::stable_sort(used.begin(), used.end(), [](const Instrument &a, const Instrument &b) {
            return int(a.role) < int(b.role);
        });
        rec.instruments = std::move(used);
        rec.receiverSerial = session.receiverSerial;
        if (!session.sources().empty())
            rec.instrumentsDate = session.sources().front().analysis.instruments.testDate;
        rec.pedalSerial = session.pedalSerial;
    }

    int number = 0;
    for (const RunRef &ref : session.runs()) {
        const BrakeRunResult *r = session.run(ref);
        if (!r)
            continue;
        RecordRun rr;
        rr.number = ++number;
        rr.ref = ref;
        rr.result = r;
        rr.log = &session.sources()[std::size_t(ref.source)].log;
        rr.pedalTimeS = r->pedalTimeS;
        rr.absoluteTime = rr.log->absoluteTime;
        for (const RecordFigureSpec &spec : recordFigureSpecs()) {
            const double v = recordFigureValue(*r, spec.figure);
            rr.values[std::size_t(spec.figure)] = v;
            rr.printed[std::size_t(spec.figure)] = canonicalNumber(v, spec.decimals);
            rr.printedU[std::size_t(spec.figure)]
                = canonicalUncertainty(recordFigureU(*r, spec.figure), spec.decimals);
        }
        rr.laneDeparted = std::isfinite(r->laneDepartureM) && r->laneDepartureM > 0;
        rr.nominalSpeedKmh = r->nominalSpeedMps * kKmhPerMps;
        rr.laneWidthM = r->laneWidthM;
        rr.budget = session.settings.uncertainty.budget;
        const LogAnalysis &la = session.sources()[std::size_t(ref.source)].analysis;
        if (la.budgetFromCertificate) {
            budgetFromCertificate(la.instruments, rr.budget);
            for (const std::optional<Instrument> *i : {&la.instruments.receiver, &la.instruments.pedalDevice})
                if (*i && !(*i)->certificate.isEmpty())
                    rr.budgetCertificates
                        << QStringLiteral("%1 (%2)").arg((*i)->certificate, (*i)->serial);
        }
        rec.runs.push_back(std::move(rr));
    }

    // Mean and sample standard deviation over the valid runs (an invalid run is no test result,
    // GB/T 44415-2024 clauses 5 and 6), from the full-precision figures.
    for (const RecordFigureSpec &spec : recordFigureSpecs()) {
        const std::size_t i = std::size_t(spec.figure);
        std::vector<double> xs;
        for (const RecordRun &rr : rec.runs)
            if (rr.result->valid && std::isfinite(rr.values[i]))
                xs.push_back(rr.values[i]);
        RecordStatistic &st = rec.summary[i];
        st.count = int(xs.size());
        if (xs.empty())
            continue;
        double sum = 0;
        for (double x : xs)
            sum += x;
        st.mean = sum / double(xs.size());
        if (xs.size() >= 2) {
            double ss = 0;
            for (double x : xs)
                ss += (x - st.mean) * (x - st.mean);
            st.stddev = std::sqrt(ss / double(xs.size() - 1));
        }
    }
    rec.resultsSha256 = sha256Hex(QJsonDocument(rec.resultsJson()).toJson(QJsonDocument::Compact));
    return rec;
}

QJsonObject InspectionRecord::resultsJson() const
{
    QJsonArray runList;
    for (const RecordRun &rr : runs) {
        QJsonObject o;
        o[QLatin1String("number")] = rr.number;
        o[QLatin1String("source")] = rr.ref.source;
        o[QLatin1String("run")] = rr.ref.run;
        o[QLatin1String("pedal_time_s")] = numOrNull(canonicalNumber(rr.pedalTimeS, 3));
        QJsonObject figures;
        for (const RecordFigureSpec &spec : recordFigureSpecs())
            figures[QLatin1String(spec.key)] = numOrNull(rr.printed[std::size_t(spec.figure)]);
        o[QLatin1String("figures")] = figures;
        // The expanded uncertainty and the decision rule as printed (docs/uncertainty.md).
        if (rr.result->uncertainty.method != UncertaintyMethod::None) {
            QJsonObject U;
            for (const RecordFigureSpec &spec : recordFigureSpecs())
                U[QLatin1String(spec.key)] = numOrNull(rr.printedU[std::size_t(spec.figure)]);
            o[QLatin1String("expanded_uncertainty")] = U;
            o[QLatin1String("uncertainty_method")] = uncertaintyMethodKey(rr.result->uncertainty.method);
        }
        if (!rr.result->verdicts.empty()) {
            o[QLatin1String("decision_rule")] = decisionRuleKey(rr.result->verdicts.front().rule);
            QJsonObject p;
            for (const VerdictResult &v : rr.result->verdicts)
                if (std::isfinite(v.conformanceProbability))
                    p[v.id] = numOrNull(canonicalNumber(100.0 * v.conformanceProbability, 1));
            if (!p.isEmpty())
                o[QLatin1String("conformance_percent")] = p;
        }
        o[QLatin1String("lane_departed")] = rr.laneDeparted;
        o[QLatin1String("nominal_speed_kmh")]
            = numOrNull(canonicalNumber(rr.nominalSpeedKmh, RecordConditionPrecision::kSpeedKmh));
        o[QLatin1String("lane_width_m")]
            = numOrNull(canonicalNumber(rr.laneWidthM, RecordConditionPrecision::kLaneWidthM));
        o[QLatin1String("valid")] = rr.result->valid;
        o[QLatin1String("overall")] = checkStatusKey(rr.result->overall);
        QJsonObject verdicts;
        for (const VerdictResult &v : rr.result->verdicts)
            verdicts[v.id] = checkStatusKey(v.status);
        o[QLatin1String("verdicts")] = verdicts;
        QJsonObject checks;
        for (const CheckResult &c : rr.result->checks)
            if (layout >= 3 || !stationCheckIds().contains(c.id)) // before layout 3: none
                checks[c.id] = checkStatusKey(c.status);
        o[QLatin1String("checks")] = checks;
        runList.append(o);
    }
    QJsonObject summaryObj;
    for (const RecordFigureSpec &spec : recordFigureSpecs()) {
        const RecordStatistic &st = summary[std::size_t(spec.figure)];
        QJsonObject s;
        s[QLatin1String("n")] = st.count;
        s[QLatin1String("mean")] = numOrNull(canonicalNumber(st.mean, spec.decimals));
        s[QLatin1String("stddev")] = numOrNull(canonicalNumber(st.stddev, spec.decimals));
        summaryObj[QLatin1String(spec.key)] = s;
    }
    QJsonObject root;
    root[QLatin1String("runs")] = runList;
    root[QLatin1String("summary")] = summaryObj;
    return root;
}

QJsonObject InspectionRecord::toJson() const
{
    const QJsonObject header = sessionHeader(form, settings);
    QJsonObject root;
    root[QLatin1String("format")] = kRecordFormat;
    root[QLatin1String("version")] = kRecordVersion;
    if (layout >= 2) // a layout-1 record has no key (it was printed before there was one)
        root[QLatin1String("layout")] = layout;
    root[QLatin1String("software")] = softwareVersion;
    root[QLatin1String("language")] = language;
    root[QLatin1String("created_utc")] = created.toUTC().toString(Qt::ISODate);
    root[QLatin1String("form")] = header.value(QLatin1String("form"));
    root[QLatin1String("settings")] = header.value(QLatin1String("settings"));
    root[QLatin1String("station")] = meta.stationName;
    root[QLatin1String("reviewer")] = meta.reviewer;
    QJsonArray src;
    for (const RecordSource &s : sources) {
        QJsonObject o;
        o[QLatin1String("name")] = s.name;
        o[QLatin1String("sha256")] = QString::fromLatin1(s.sha256Hex);
        o[QLatin1String("size_bytes")] = double(s.sizeBytes);
        o[QLatin1String("format")] = formats::logFormatName(s.format);
        src.append(o);
    }
    root[QLatin1String("sources")] = src;
    if (layout >= 3 && instruments) {
        QJsonObject o;
        QJsonArray list;
        for (const Instrument &i : *instruments)
            list.append(i.toJson());
        o[QLatin1String("instruments")] = list;
        if (!receiverSerial.isEmpty())
            o[QLatin1String("receiver_serial")] = receiverSerial;
        if (!pedalSerial.isEmpty())
            o[QLatin1String("pedal_serial")] = pedalSerial;
        root[QLatin1String("instruments")] = o;
    }
    root[QLatin1String("results")] = resultsJson();
    root[QLatin1String("results_sha256")] = QString::fromLatin1(resultsSha256);
    if (amendment) {
        QJsonObject o;
        o[QLatin1String("replaces_record")] = amendment->replacesNumber;
        o[QLatin1String("replaces_issued_utc")] = amendment->replacesIssued.toUTC().toString(Qt::ISODate);
        o[QLatin1String("reason")] = amendment->reason;
        root[QLatin1String("amends")] = o;
    }
    if (voided) {
        QJsonObject o;
        o[QLatin1String("record")] = voided->recordNumber;
        o[QLatin1String("record_issued_utc")] = voided->recordIssued.toUTC().toString(Qt::ISODate);
        o[QLatin1String("voided_utc")] = voided->voided.toUTC().toString(Qt::ISODate);
        o[QLatin1String("by")] = voided->by;
        o[QLatin1String("reason")] = voided->reason;
        root[QLatin1String("void")] = o;
    }
    // The number covers everything above; a number read back is kept as it was.
    root[QLatin1String("record_number")] = fixedNumber.isEmpty() ? recordNumberOf(root) : fixedNumber;
    if (seal) {
        QJsonObject o;
        o[QLatin1String("algorithm")] = QStringLiteral("Ed25519");
        o[QLatin1String("public_key")] = QString::fromLatin1(seal->publicKey.toHex());
        o[QLatin1String("signature")] = QString::fromLatin1(seal->signature.toHex());
        root[QLatin1String("seal")] = o;
    }
    return root;
}

QByteArray InspectionRecord::signedBytes() const
{
    QJsonObject root = toJson();
    root.remove(QLatin1String("seal"));
    return QJsonDocument(root).toJson(QJsonDocument::Compact);
}

QString publicKeyFingerprint(const QByteArray &publicKey)
{
    const QByteArray h = QCryptographicHash::hash(publicKey, QCryptographicHash::Sha256).left(16);
    return QStringLiteral("SHA256:") + QString::fromLatin1(h.toHex(':'));
}

QString RecordSeal::fingerprint() const
{
    return publicKeyFingerprint(publicKey);
}

QString recordNumberOf(QJsonObject record)
{
    record.remove(QLatin1String("record_number"));
    record.remove(QLatin1String("seal"));
    return QString::fromLatin1(
        sha256Hex(QJsonDocument(record).toJson(QJsonDocument::Compact)).left(16));
}

QString InspectionRecord::contentNumber() const
{
    return recordNumberOf(toJson());
}

QString InspectionRecord::recordId() const
{
    return fixedNumber.isEmpty() ? contentNumber() : fixedNumber;
}

// ---- Reading back ------------------------------------------------------------------------------

Result<EmbeddedRecord> parseRecordJson(const QByteArray &json)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject())
        return formatError(QStringLiteral("the embedded record is not JSON"));
    const QJsonObject root = doc.object();
    if (str(root, "format") != kRecordFormat)
        return formatError(QStringLiteral("not a BrakeLab record (format key)"));
    if (root.value(QLatin1String("version")).toInt(-1) != kRecordVersion)
        return formatError(QStringLiteral("record version %1 is not supported")
                               .arg(root.value(QLatin1String("version")).toInt(-1)));
    const int layout = root.value(QLatin1String("layout")).toInt(1);
    if (layout < 1 || layout > kRecordLayout)
        return formatError(QStringLiteral("record layout %1 is not supported").arg(layout));
    // Form and settings go back through the session file's parser (same schema).
    QJsonObject sessionLike;
    sessionLike[QLatin1String("format")] = QStringLiteral("brakelab-session");
    sessionLike[QLatin1String("version")] = kSessionFileVersion;
    sessionLike[QLatin1String("form")] = root.value(QLatin1String("form"));
    sessionLike[QLatin1String("settings")] = root.value(QLatin1String("settings"));
    Result<SessionFileContent> content
        = parseSessionJson(QJsonDocument(sessionLike).toJson(QJsonDocument::Compact));
    if (!content)
        return content.error();
    EmbeddedRecord e;
    e.layout = layout;
    e.form = content->form;
    e.settings = content->settings;
    e.meta.stationName = str(root, "station");
    e.meta.reviewer = str(root, "reviewer");
    e.language = str(root, "language");
    e.softwareVersion = str(root, "software");
    e.created = QDateTime::fromString(str(root, "created_utc"), Qt::ISODate);
    if (!e.created.isValid())
        return formatError(QStringLiteral("record created_utc is not a date-time"));
    const QJsonArray src = root.value(QLatin1String("sources")).toArray();
    for (qsizetype i = 0; i < src.size(); ++i) {
        const QJsonObject o = src.at(i).toObject();
        RecordSource s;
        s.name = str(o, "name");
        s.sha256Hex = str(o, "sha256").toLatin1().toLower();
        s.sizeBytes = qint64(o.value(QLatin1String("size_bytes")).toDouble(-1));
        const auto fmt = formats::parseLogFormat(str(o, "format"));
        if (!fmt || s.sha256Hex.size() != 64)
            return formatError(QStringLiteral("record sources[%1] is malformed").arg(i));
        s.format = *fmt;
        e.sources.push_back(s);
    }
    e.results = root.value(QLatin1String("results")).toObject();
    e.resultsSha256 = str(root, "results_sha256").toLatin1().toLower();
    if (e.results.isEmpty() || e.resultsSha256.size() != 64)
        return formatError(QStringLiteral("record results or results_sha256 missing"));
    if (root.contains(QLatin1String("seal"))) {
        const QJsonObject o = root.value(QLatin1String("seal")).toObject();
        RecordSeal seal;
        seal.publicKey = QByteArray::fromHex(str(o, "public_key").toLatin1());
        seal.signature = QByteArray::fromHex(str(o, "signature").toLatin1());
        if (str(o, "algorithm") != QLatin1String("Ed25519") || seal.publicKey.size() != 32
            || seal.signature.size() != 64)
            return formatError(QStringLiteral("record seal is malformed"));
        e.seal = seal;
    }
    auto utc = [](const QJsonObject &o, const char *key) {
        return QDateTime::fromString(str(o, key), Qt::ISODate).toUTC();
    };
    if (root.contains(QLatin1String("amends"))) {
        const QJsonObject o = root.value(QLatin1String("amends")).toObject();
        RecordAmendment a;
        a.replacesNumber = str(o, "replaces_record");
        a.replacesIssued = utc(o, "replaces_issued_utc");
        a.reason = str(o, "reason");
        if (a.replacesNumber.isEmpty() || !a.replacesIssued.isValid())
            return formatError(QStringLiteral("record amends is malformed"));
        e.amendment = a;
    }
    if (root.contains(QLatin1String("void"))) {
        const QJsonObject o = root.value(QLatin1String("void")).toObject();
        RecordVoid v;
        v.recordNumber = str(o, "record");
        v.recordIssued = utc(o, "record_issued_utc");
        v.voided = utc(o, "voided_utc");
        v.by = str(o, "by");
        v.reason = str(o, "reason");
        if (v.recordNumber.isEmpty() || !v.voided.isValid())
            return formatError(QStringLiteral("record void is malformed"));
        e.voided = v;
    }
    if (root.contains(QLatin1String("instruments"))) {
        const QJsonObject o = root.value(QLatin1String("instruments")).toObject();
        const QByteArray list = QJsonDocument(QJsonObject{
            {QStringLiteral("instruments"), o.value(QLatin1String("instruments"))}}).toJson();
        Result<InstrumentRegister> reg = InstrumentRegister::fromJson(list);
        if (!reg)
            return formatError(QStringLiteral("record instruments: ") + reg.error().detail);
        e.instruments = std::move(*reg);
        e.receiverSerial = str(o, "receiver_serial");
        e.pedalSerial = str(o, "pedal_serial");
    }
    e.number = str(root, "record_number");
    e.contentNumber = recordNumberOf(root);
    QJsonObject unsealed = root;
    unsealed.remove(QLatin1String("seal"));
    e.signedBytes = QJsonDocument(unsealed).toJson(QJsonDocument::Compact);
    return e;
}

QString firstResultsDifference(const QJsonObject &reported, const QJsonObject &recomputed)
{
    auto text = [](const QJsonValue &v) {
        if (v.isNull() || v.isUndefined())
            return QStringLiteral("null");
        if (v.isBool())
            return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
        if (v.isString())
            return v.toString();
        return QString::fromUtf8(QJsonDocument(QJsonArray { v }).toJson(QJsonDocument::Compact));
    };
    auto diffObject = [&](const QString &where, const QJsonObject &a, const QJsonObject &b,
                          auto &&self) -> QString {
        QStringList keys = a.keys();
        for (const QString &k : b.keys())
            if (!a.contains(k))
                keys << k;
        for (const QString &k : keys) {
            const QJsonValue va = a.value(k), vb = b.value(k);
            if (va.isObject() && vb.isObject()) {
                const QString d = self(where + k + u' ', va.toObject(), vb.toObject(), self);
                if (!d.isEmpty())
                    return d;
            } else if (va != vb) {
                return QStringLiteral("%1%2: %3 in the report, %4 from the raw logs")
                    .arg(where, k, text(va), text(vb));
            }
        }
        return QString();
    };
    const QJsonArray ra = reported.value(QLatin1String("runs")).toArray();
    const QJsonArray rb = recomputed.value(QLatin1String("runs")).toArray();
    if (ra.size() != rb.size())
        return QStringLiteral("the report has %1 runs, the raw logs give %2")
            .arg(ra.size())
            .arg(rb.size());
    for (qsizetype i = 0; i < ra.size(); ++i) {
        const QString d = diffObject(QStringLiteral("run %1 ").arg(i + 1), ra.at(i).toObject(),
            rb.at(i).toObject(), diffObject);
        if (!d.isEmpty())
            return d;
    }
    const QString d = diffObject(QStringLiteral("summary "),
        reported.value(QLatin1String("summary")).toObject(),
        recomputed.value(QLatin1String("summary")).toObject(), diffObject);
    if (!d.isEmpty())
        return d;
    QJsonObject a = reported, b = recomputed;
    a.remove(QLatin1String("runs"));
    b.remove(QLatin1String("runs"));
    a.remove(QLatin1String("summary"));
    b.remove(QLatin1String("summary"));
    return diffObject(QString(), a, b, diffObject);
}

Result<std::pair<InspectionForm, RecordMetadata>> parseRecordMeta(const QByteArray &json)
{
    // UTF-8 or nothing: Qt's parser would turn a stray byte into U+FFFD (docs/archive.md,
    // "Limits").
    if (const qsizetype bad = firstInvalidUtf8(json); bad >= 0)
        return Error::coded(ErrorCode::Format, MessageCode::NotUtf8,
            { QStringLiteral("META.json"), QString::number(bad) });
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError)
        return Error { ErrorCode::Format, -1, pe.offset,
            QStringLiteral("not JSON: %1").arg(pe.errorString()) };
    if (!doc.isObject())
        return formatError(QStringLiteral("META.json must hold one JSON object"));
    QJsonObject o = doc.object();
    static const QSet<QString> known { QStringLiteral("plate"), QStringLiteral("vin"),
        QStringLiteral("make_model"), QStringLiteral("transmission"),
        QStringLiteral("vehicle_length_m"), QStringLiteral("vehicle_width_m"),
        QStringLiteral("test_site"), QStringLiteral("test_time"),
        QStringLiteral("ambient_temperature_c"), QStringLiteral("wind_speed_ms"),
        QStringLiteral("humidity_percent"), QStringLiteral("nominal_speed_kmh"),
        QStringLiteral("nominal_speed_ms"), QStringLiteral("lane_width_m"),
        QStringLiteral("preset"), QStringLiteral("brake_system"), QStringLiteral("operator"),
        QStringLiteral("station"), QStringLiteral("reviewer"),
        QStringLiteral("transverse_slope_percent"), QStringLiteral("antenna_forward_m"),
        QStringLiteral("antenna_left_m"), QStringLiteral("heavy_vehicle"),
        QStringLiteral("preparation") };
    for (const QString &k : o.keys())
        if (!known.contains(k))
            return formatError(QStringLiteral("unknown key '%1'").arg(k));
    if (auto e = checkTextFields(o))
        return *e;
    for (const char *k : { "transmission", "brake_system" }) {
        const QString v = str(o, k);
        const QStringList allowed = QLatin1String(k) == QLatin1String("transmission")
            ? QStringList { QString(), QStringLiteral("manual"), QStringLiteral("automatic"),
                  QStringLiteral("other") }
            : QStringList { QString(), QStringLiteral("hydraulic"), QStringLiteral("air"),
                  QStringLiteral("articulated") };
        if (!allowed.contains(v))
            return formatError(QStringLiteral("%1 must be one of %2, not '%3'")
                                   .arg(QLatin1String(k), allowed.mid(1).join(u'/'), v));
    }
    RecordMetadata meta;
    meta.stationName = str(o, "station");
    meta.reviewer = str(o, "reviewer");
    o.remove(QLatin1String("station"));
    o.remove(QLatin1String("reviewer"));
    QJsonObject sessionLike;
    sessionLike[QLatin1String("format")] = QStringLiteral("brakelab-session");
    sessionLike[QLatin1String("version")] = kSessionFileVersion;
    sessionLike[QLatin1String("form")] = o;
    Result<SessionFileContent> content
        = parseSessionJson(QJsonDocument(sessionLike).toJson(QJsonDocument::Compact));
    if (!content)
        return content.error();
    if (!content->form.presetId.isEmpty() && !LimitTable::builtin().find(content->form.presetId))
        return formatError(QStringLiteral("unknown preset '%1'").arg(content->form.presetId));
    return std::make_pair(content->form, meta);
}

// ---- PDF embedding ---------------------------------------------------------------------------

namespace {
    const QByteArray kRecordOpen = "<brakelab:record>";
    const QByteArray kRecordClose = "</brakelab:record>";
} // namespace

QByteArray recordXmp(const InspectionRecord &record, const QString &title)
{
    const QByteArray b64 = QJsonDocument(record.toJson()).toJson(QJsonDocument::Compact).toBase64();
    QString t = title.toHtmlEscaped();
    QByteArray x;
    x += "<?xpacket begin=\"\xEF\xBB\xBF\" id=\"W5M0MpCehiHzreSzNTczkc9d\"?>\n"
         "<x:xmpmeta xmlns:x=\"adobe:ns:meta/\">\n"
         "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">\n"
         "<rdf:Description rdf:about=\"\" xmlns:dc=\"http://purl.org/dc/elements/1.1/\"\n"
         "  xmlns:pdf=\"http://ns.adobe.com/pdf/1.3/\"\n"
         "  xmlns:brakelab=\"https://brakelab.example/ns/record/1/\">\n"
         "<dc:title><rdf:Alt><rdf:li xml:lang=\"x-default\">";
    x += t.toUtf8();
    x += "</rdf:li></rdf:Alt></dc:title>\n<pdf:Producer>";
    x += record.softwareVersion.toHtmlEscaped().toUtf8();
    x += "</pdf:Producer>\n<brakelab:resultsSha256>" + record.resultsSha256
        + "</brakelab:resultsSha256>\n";
    x += kRecordOpen + b64 + kRecordClose + "\n";
    x += "</rdf:Description>\n</rdf:RDF>\n</x:xmpmeta>\n<?xpacket end=\"r\"?>";
    return x;
}

QByteArray extractRecordJson(QByteArrayView pdf)
{
    const qsizetype a = pdf.indexOf(kRecordOpen);
    if (a < 0)
        return {};
    const qsizetype start = a + kRecordOpen.size();
    const qsizetype b = pdf.indexOf(kRecordClose, start);
    if (b < 0 || pdf.indexOf(kRecordOpen, b) >= 0)
        return {};
    return QByteArray::fromBase64(pdf.sliced(start, b - start).toByteArray());
}

// ---- Export ------------------------------------------------------------------------------------

QByteArray recordResultsCsv(const InspectionRecord &record)
{
    static const QStringList verdictIds { QStringLiteral("braking"), QStringLiteral("distance"),
        QStringLiteral("mfdd"), QStringLiteral("lane"), QStringLiteral("coordination_time") };
    auto quote = [](QString s) {
        if (s.contains(u',') || s.contains(u'"') || s.contains(u'\n'))
            s = u'"' + s.replace(QStringLiteral("\""), QStringLiteral("\"\"")) + u'"';
        return s;
    };
    QStringList header { QStringLiteral("run"), QStringLiteral("source"),
        QStringLiteral("source_sha256"), QStringLiteral("run_in_source"),
        QStringLiteral("pedal_time_s") };
    for (const RecordFigureSpec &spec : recordFigureSpecs())
        header << QString::fromLatin1(spec.key);
    // The expanded uncertainty (k = 2) of each figure, as printed (empty: not evaluated).
    for (const RecordFigureSpec &spec : recordFigureSpecs())
        header << QStringLiteral("U_") + QString::fromLatin1(spec.key);
    header << QStringLiteral("uncertainty_method") << QStringLiteral("decision_rule");
    header << QStringLiteral("lane_departed") << QStringLiteral("nominal_speed_kmh")
           << QStringLiteral("lane_width_m") << QStringLiteral("valid")
           << QStringLiteral("overall");
    for (const QString &v : verdictIds)
        header << QStringLiteral("verdict_") + v;
    for (const QString &v : verdictIds)
        header << QStringLiteral("conformance_percent_") + v;
    QByteArray out = "# brakelab-results, " + record.softwareVersion.toUtf8() + ", results_sha256 "
        + record.resultsSha256 + '\n';
    out += header.join(u',').toUtf8() + '\n';
    for (const RecordRun &rr : record.runs) {
        const RecordSource &src = record.sources[std::size_t(rr.ref.source)];
        QStringList row { QString::number(rr.number), quote(src.name),
            QString::fromLatin1(src.sha256Hex), QString::number(rr.ref.run + 1),
            canonicalNumber(rr.pedalTimeS, 3) };
        for (const QString &p : rr.printed)
            row << p;
        for (const QString &p : rr.printedU)
            row << p;
        row << uncertaintyMethodKey(rr.result->uncertainty.method)
            << (rr.result->verdicts.empty() ? QString() : decisionRuleKey(rr.result->verdicts.front().rule));
        row << (rr.laneDeparted ? QStringLiteral("1") : QStringLiteral("0"))
            << canonicalNumber(rr.nominalSpeedKmh, RecordConditionPrecision::kSpeedKmh)
            << canonicalNumber(rr.laneWidthM, RecordConditionPrecision::kLaneWidthM)
            << (rr.result->valid ? QStringLiteral("1") : QStringLiteral("0"))
            << checkStatusKey(rr.result->overall);
        for (const QString &v : verdictIds)
            row << verdictStatus(*rr.result, v);
        for (const QString &v : verdictIds) {
            double p = kNaN;
            for (const VerdictResult &vr : rr.result->verdicts)
                if (vr.id == v)
                    p = vr.conformanceProbability;
            row << canonicalNumber(100.0 * p, 1);
        }
        out += row.join(u',').toUtf8() + '\n';
    }
    return out;
}

QJsonObject recordResultsJson(const InspectionRecord &record, const Session &session)
{
    QJsonArray analysis;
    for (const SessionSource &s : session.sources()) {
        QJsonObject o = analysisToJson(s.analysis);
        o[QLatin1String("source")] = s.path;
        o[QLatin1String("sha256")] = QString::fromLatin1(s.sha256Hex);
        o[QLatin1String("format")] = s.log.format;
        if (!s.analysisError.isEmpty())
            o[QLatin1String("error")] = s.analysisError;
        analysis.append(o);
    }
    QJsonObject root;
    root[QLatin1String("record")] = record.toJson();
    root[QLatin1String("analysis")] = analysis;
    return root;
}

} // namespace brakelab::core
