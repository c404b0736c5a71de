// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/archive_types.h"

#include "core/analysis/result_json.h"

#include <QFileInfo>
#include <QJsonDocument>

#include <cmath>

namespace brakelab::archive {

namespace {

    const QLatin1String kStation("station");
    const QLatin1String kReviewer("reviewer");

    /// Form and settings back through the session file's parser (one schema for both).
    core::Result<core::SessionFileContent> parseHeader(const QJsonObject &form,
                                                       const QJsonObject &settings)
    {
        QJsonObject s;
        s[QLatin1String("format")] = QStringLiteral("brakelab-session");
        s[QLatin1String("version")] = core::kSessionFileVersion;
        s[QLatin1String("form")] = form;
        s[QLatin1String("settings")] = settings;
        return core::parseSessionJson(QJsonDocument(s).toJson(QJsonDocument::Compact));
    }

    QJsonValue num(double v)
    {
        return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
    }

} // namespace

QJsonValue limitsJson(const core::LimitPreset *p)
{
    if (!p)
        return QJsonValue(QJsonValue::Null);
    QJsonObject o;
    o[QLatin1String("id")] = p->id;
    o[QLatin1String("category_en")] = p->categoryEn;
    o[QLatin1String("category_zh")] = p->categoryZh;
    o[QLatin1String("load")] = p->load;
    o[QLatin1String("initial_speed_kmh")] = num(p->initialSpeedMps * 3.6);
    o[QLatin1String("max_distance_m")] = num(p->maxDistanceM);
    o[QLatin1String("min_mfdd_ms2")] = num(p->minMfddMps2);
    o[QLatin1String("lane_width_m")] = num(p->laneWidthM);
    o[QLatin1String("brake_system")] = p->brakeSystem;
    o[QLatin1String("max_coordination_time_s")] = num(p->maxCoordinationTimeS);
    o[QLatin1String("uncertain")] = p->uncertain;
    return o;
}

void restoreIssuedInstruments(const IssuedRecord &issued, core::Session &session)
{
    if (issued.json.isEmpty())
        return;
    const auto rec = core::parseRecordJson(issued.json);
    if (!rec || !rec->instruments)
        return;
    session.instruments = rec->instruments;
    session.receiverSerial = rec->receiverSerial;
    session.pedalSerial = rec->pedalSerial;
}

NewTest newTestFromSession(const core::Session &session, const core::RecordMetadata &meta,
                           const QByteArray &recordPdf, const QString &recordLanguage)
{
    NewTest t;
    const QJsonObject header = session.toJson(QString(), 0);
    t.meta = header.value(QLatin1String("form")).toObject();
    t.meta[kStation] = meta.stationName;
    t.meta[kReviewer] = meta.reviewer;
    t.settings = header.value(QLatin1String("settings")).toObject();
    t.settings[QLatin1String("limits")] = limitsJson(session.preset());
    t.software = QStringLiteral("BrakeLab " BRAKELAB_VERSION);
    t.recordLanguage = recordLanguage;
    for (const core::SessionSource &s : session.sources()) {
        NewFile f;
        f.name = QFileInfo(s.path).fileName();
        f.role = QStringLiteral("log");
        f.format = core::formats::logFormatName(s.format);
        f.sha256Hex = s.sha256Hex;
        f.sizeBytes = s.sizeBytes;
        if (!s.rawData.isEmpty())
            f.bytes = s.rawData;
        else
            f.path = s.path;
        t.files.push_back(std::move(f));
        // Exactly what `analyze --json` prints for this log, with the file name as its source.
        QJsonObject a = core::analysisToJson(s.analysis);
        a[QLatin1String("source")] = QFileInfo(s.path).fileName();
        a[QLatin1String("format")] = s.log.format;
        a[QLatin1String("rejected_messages")] = double(s.log.rejectedMessages);
        if (!s.analysisError.isEmpty())
            a[QLatin1String("error")] = s.analysisError;
        t.analysis.append(a);
    }
    if (!recordPdf.isEmpty()) {
        NewFile r;
        r.name = QStringLiteral("record.pdf");
        r.role = QStringLiteral("record");
        r.format = QStringLiteral("pdf");
        r.sha256Hex = core::sha256Hex(recordPdf);
        if (auto rec = core::parseRecordJson(core::extractRecordJson(recordPdf)))
            t.recordNumber = rec->printedNumber();
        r.sizeBytes = recordPdf.size();
        r.bytes = recordPdf;
        t.files.push_back(std::move(r));
    }
    return t;
}

QString runStatusKey(const QJsonObject &run)
{
    if (!run.value(QLatin1String("valid")).toBool())
        return QStringLiteral("invalid");
    const QString overall = run.value(QLatin1String("overall")).toString();
    if (overall == QLatin1String("pass") || overall == QLatin1String("fail"))
        return overall;
    // A conditional pass or fail of the guarded decision rule (docs/uncertainty.md) is neither:
    // the archive lists it as not judged, never as a plain pass.
    return QStringLiteral("not_judged");
}

QJsonArray flattenRuns(const QJsonArray &analysis)
{
    QJsonArray out;
    for (const QJsonValue &a : analysis)
        for (const QJsonValue &r : a.toObject().value(QLatin1String("runs")).toArray())
            out.append(r);
    return out;
}

QString testVerdict(const QJsonArray &analysis)
{
    int valid = 0, pass = 0, fail = 0;
    for (const QJsonValue &v : flattenRuns(analysis)) {
        const QString key = runStatusKey(v.toObject());
        if (key == QLatin1String("invalid"))
            continue;
        ++valid;
        if (key == QLatin1String("pass"))
            ++pass;
        else if (key == QLatin1String("fail"))
            ++fail;
    }
    if (valid == 0)
        return QStringLiteral("invalid");
    if (fail > 0)
        return QStringLiteral("fail");
    if (pass == valid)
        return QStringLiteral("pass");
    return QStringLiteral("not_judged");
}

core::Result<std::pair<core::InspectionForm, core::RecordMetadata>>
metaToForm(const QJsonObject &meta)
{
    QJsonObject form = meta;
    form.remove(kStation);
    form.remove(kReviewer);
    core::Result<core::SessionFileContent> c = parseHeader(form, QJsonObject());
    if (!c)
        return c.error();
    core::RecordMetadata m;
    m.stationName = meta.value(kStation).toString();
    m.reviewer = meta.value(kReviewer).toString();
    return std::make_pair(c->form, m);
}

core::Result<core::EvaluationSettings> settingsFromJson(const QJsonObject &settings)
{
    core::Result<core::SessionFileContent> c = parseHeader(QJsonObject(), settings);
    if (!c)
        return c.error();
    return c->settings;
}

QByteArray inputsSha256(const QJsonObject &meta, const QJsonObject &settings,
                        const QByteArrayList &logSha256)
{
    QJsonObject o;
    o[QLatin1String("meta")] = meta;
    o[QLatin1String("settings")] = settings;
    QJsonArray logs;
    for (const QByteArray &s : logSha256)
        logs.append(QString::fromLatin1(s));
    o[QLatin1String("logs")] = logs;
    return core::sha256Hex(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

QByteArray inputsSha256(const NewTest &test)
{
    QByteArrayList logs;
    for (const NewFile &f : test.files)
        if (f.role == QLatin1String("log"))
            logs << f.sha256Hex;
    return inputsSha256(test.meta, test.settings, logs);
}

QString plateKey(const QString &plate)
{
    QString k;
    k.reserve(plate.size());
    for (QChar c : plate) {
        if (c == u' ' || c == u'\t' || c == u'\u00b7' || c == u'-' || c == u'.')
            continue;
        k.append(c.unicode() < 128 ? c.toUpper() : c);
    }
    return k;
}

QString vinKey(const QString &vin)
{
    QString k;
    k.reserve(vin.size());
    for (QChar c : vin) {
        if (c == u' ' || c == u'\t')
            continue;
        k.append(c.unicode() < 128 ? c.toUpper() : c);
    }
    return k;
}

QJsonObject versionToJson(const ArchivedVersion &v)
{
    QJsonObject o;
    o[QLatin1String("id")] = v.id;
    o[QLatin1String("version")] = v.version;
    o[QLatin1String("test")] = v.testId;
    o[QLatin1String("previous")] = v.previousId ? QJsonValue(*v.previousId) : QJsonValue();
    o[QLatin1String("replaced_by")] = v.replacedBy ? QJsonValue(*v.replacedBy) : QJsonValue();
    o[QLatin1String("created")] = v.created.toString(Qt::ISODateWithMs);
    o[QLatin1String("sha256")] = QString::fromLatin1(v.sha256Hex);
    o[QLatin1String("software")] = v.json.value(QLatin1String("software"));
    o[QLatin1String("meta")] = v.meta();
    o[QLatin1String("settings")] = v.settings();
    o[QLatin1String("verdict")] = v.verdict();
    o[QLatin1String("amendment")] = v.json.value(QLatin1String("amendment"));
    // The printed record's number (记录编号); null when archived without one.
    o[QLatin1String("record_number")] = v.recordNumber().isEmpty() ? QJsonValue() : QJsonValue(v.recordNumber());
    // On a server: the login that saved it, as the server recorded it.
    if (!v.savedBy.isEmpty())
        o[QLatin1String("saved_by")] = v.savedBy;
    QJsonArray files;
    for (const StoredFile &f : v.files) {
        QJsonObject j;
        j[QLatin1String("name")] = f.name;
        j[QLatin1String("sha256")] = QString::fromLatin1(f.sha256Hex);
        j[QLatin1String("role")] = f.role;
        j[QLatin1String("size_bytes")] = double(f.sizeBytes);
        files.append(j);
    }
    o[QLatin1String("files")] = files;
    // Exactly as analyze --json printed them when the test was saved.
    o[QLatin1String("runs")] = v.runs();
    o[QLatin1String("analysis")] = v.analysis();
    if (v.voided) {
        QJsonObject j;
        j[QLatin1String("reason")] = v.voided->reason;
        j[QLatin1String("operator")] = v.voided->operatorName;
        j[QLatin1String("time")] = v.voided->created.toString(Qt::ISODateWithMs);
        if (!v.voided->savedBy.isEmpty())
            j[QLatin1String("saved_by")] = v.voided->savedBy;
        o[QLatin1String("voided")] = j;
    } else {
        o[QLatin1String("voided")] = QJsonValue(QJsonValue::Null);
    }
    return o;
}

QString ArchivedVersion::verdict() const
{
    return json.value(QLatin1String("summary")).toObject().value(QLatin1String("verdict")).toString();
}

const StoredFile *ArchivedVersion::record() const
{
    for (const StoredFile &f : files)
        if (f.role == QLatin1String("record"))
            return &f;
    return nullptr;
}

} // namespace brakelab::archive
