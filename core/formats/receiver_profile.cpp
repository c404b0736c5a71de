// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/receiver_profile.h"

#include "core/formats/epoch_assembler.h"
#include "core/formats/gnss_time.h"
#include "core/formats/log_reader.h"
#include "core/formats/message_handlers.h"
#include "core/message.h"

#include <QFile>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <charconv>
#include <cmath>
#include <numbers>

namespace brakelab::core::formats {

namespace {

    // ---- Where each key of the JSON text is written
    // ----------------------------------------------

    /// Lines of every key path ("sentences[0].time.format") of a JSON text, from a small scanner
    /// of its own: QJsonDocument keeps no positions.
    class KeyLines
    {
    public:
        explicit KeyLines(QByteArrayView text)
            : m_t(text)
        {
            value(QString());
        }
        int line(const QString &path) const { return m_lines.value(path, -1); }

    private:
        void ws()
        {
            while (m_p < m_t.size()
                && (m_t[m_p] == ' ' || m_t[m_p] == '\t' || m_t[m_p] == '\r' || m_t[m_p] == '\n')) {
                if (m_t[m_p] == '\n')
                    ++m_line;
                ++m_p;
            }
        }
        QString string()
        {
            QByteArray s;
            ++m_p; // opening quote
            while (m_p < m_t.size() && m_t[m_p] != '"') {
                if (m_t[m_p] == '\\' && m_p + 1 < m_t.size())
                    ++m_p;
                s.append(m_t[m_p++]);
            }
            ++m_p;
            return QString::fromUtf8(s);
        }
        void value(const QString &path)
        {
            if (++m_depth > 64)
                return;
            ws();
            if (m_p >= m_t.size())
                return;
            const char c = m_t[m_p];
            if (c == '{') {
                ++m_p;
                for (;;) {
                    ws();
                    if (m_p >= m_t.size() || m_t[m_p] == '}') {
                        ++m_p;
                        break;
                    }
                    if (m_t[m_p] == ',') {
                        ++m_p;
                        continue;
                    }
                    if (m_t[m_p] != '"')
                        return;
                    const int keyLine = m_line;
                    const QString key = string();
                    const QString child = path.isEmpty() ? key : path + QLatin1Char('.') + key;
                    m_lines.insert(child, keyLine);
                    ws();
                    if (m_p < m_t.size() && m_t[m_p] == ':')
                        ++m_p;
                    value(child);
                }
            } else if (c == '[') {
                ++m_p;
                int i = 0;
                for (;;) {
                    ws();
                    if (m_p >= m_t.size() || m_t[m_p] == ']') {
                        ++m_p;
                        break;
                    }
                    if (m_t[m_p] == ',') {
                        ++m_p;
                        continue;
                    }
                    const QString child = QStringLiteral("%1[%2]").arg(path).arg(i++);
                    m_lines.insert(child, m_line);
                    value(child);
                }
            } else if (c == '"') {
                string();
            } else {
                while (m_p < m_t.size() && m_t[m_p] != ',' && m_t[m_p] != '}' && m_t[m_p] != ']'
                    && m_t[m_p] != '\n')
                    ++m_p;
            }
            --m_depth;
        }

        QByteArrayView m_t;
        qsizetype m_p = 0;
        int m_line = 1;
        int m_depth = 0;
        QHash<QString, int> m_lines;
    };

    // ---- Reading the profile --------------------------------------------------------------------

    class Reader
    {
    public:
        explicit Reader(QByteArrayView text)
            : m_lines(text)
        {
        }

        /// The first error found, if any.
        std::optional<Error> error;

        void fail(MessageCode code, const QString &key, QStringList more = {})
        {
            if (error)
                return;
            QStringList args { QStringLiteral("receiver profile: ") + key };
            args += more;
            error = Error::coded(ErrorCode::Format, code, args, m_lines.line(key));
        }
        void unknownKeys(const QJsonObject &o, const QString &path, const QStringList &known)
        {
            for (auto it = o.begin(); it != o.end(); ++it)
                if (!known.contains(it.key())) {
                    const QString key
                        = path.isEmpty() ? it.key() : path + QLatin1Char('.') + it.key();
                    if (!error)
                        error = Error::coded(ErrorCode::Format, MessageCode::KeyUnknown,
                            { QStringLiteral("receiver profile: ")
                                    + (path.isEmpty() ? QStringLiteral("(top level)") : path),
                                it.key() },
                            m_lines.line(key));
                }
        }
        QString text(const QJsonObject &o, const QString &path, const QString &key, bool required,
            const QStringList &oneOf = {})
        {
            const QString full = path.isEmpty() ? key : path + QLatin1Char('.') + key;
            const QJsonValue v = o.value(key);
            if (v.isUndefined()) {
                if (required)
                    fail(MessageCode::KeyNotText, full);
                return oneOf.isEmpty() ? QString() : oneOf.first();
            }
            if (!v.isString()) {
                if (oneOf.isEmpty())
                    fail(MessageCode::KeyNotText, full);
                else
                    fail(MessageCode::KeyNotOneOf, full, oneOf);
                return {};
            }
            if (!oneOf.isEmpty() && !oneOf.contains(v.toString()))
                fail(MessageCode::KeyNotOneOf, full, oneOf);
            return v.toString();
        }
        double number(const QJsonObject &o, const QString &path, const QString &key,
            double fallback, bool whole = false)
        {
            const QString full = path + QLatin1Char('.') + key;
            const QJsonValue v = o.value(key);
            if (v.isUndefined())
                return fallback;
            if (!v.isDouble()
                || (whole && (v.toDouble() < 0 || v.toDouble() != std::floor(v.toDouble())))) {
                fail(whole ? MessageCode::KeyNotWholeNumber : MessageCode::KeyNotNumber, full);
                return fallback;
            }
            return v.toDouble();
        }
        ProfileField field(const QJsonObject &s, const QString &path, const QString &key,
            const QStringList &formats, const QStringList &units)
        {
            ProfileField f;
            const QJsonValue v = s.value(key);
            if (v.isUndefined())
                return f;
            const QString full = path + QLatin1Char('.') + key;
            if (!v.isObject()) {
                fail(MessageCode::KeyNotObject, full);
                return f;
            }
            const QJsonObject o = v.toObject();
            QStringList known { QStringLiteral("field"), QStringLiteral("scale") };
            if (!formats.isEmpty())
                known << QStringLiteral("format");
            if (!units.isEmpty())
                known << QStringLiteral("unit");
            if (key == QLatin1String("latitude") || key == QLatin1String("longitude"))
                known << QStringLiteral("hemisphere_field");
            if (key == QLatin1String("height"))
                known << QStringLiteral("reference");
            if (key == QLatin1String("heading"))
                known << QStringLiteral("source");
            if (key == QLatin1String("fix"))
                known << QStringLiteral("map");
            unknownKeys(o, full, known);
            if (!o.contains(QStringLiteral("field")))
                fail(MessageCode::KeyNotWholeNumber, full + QStringLiteral(".field"));
            f.index = int(number(o, full, QStringLiteral("field"), -1, true));
            f.scale = number(o, full, QStringLiteral("scale"), 1.0);
            f.hemisphereIndex = int(number(o, full, QStringLiteral("hemisphere_field"), -1, true));
            if (!formats.isEmpty())
                f.format = text(o, full, QStringLiteral("format"), false, formats);
            if (!units.isEmpty())
                f.unit = text(o, full, QStringLiteral("unit"), false, units);
            return f;
        }

        KeyLines m_lines;
    };

    const QStringList kTimeFormats { QStringLiteral("hhmmss"), QStringLiteral("gps_sow"),
        QStringLiteral("unix") };
    const QStringList kAngleFormats { QStringLiteral("deg"), QStringLiteral("ddmm"),
        QStringLiteral("rad") };

} // namespace

const ProfileSentence *ReceiverProfile::match(QByteArrayView line) const
{
    for (const ProfileSentence &s : sentences) {
        const QByteArray &tag = s.tagBytes;
        if (line.startsWith(tag)
            && (line.size() == tag.size() || line[tag.size()] == s.delimiter
                || line[tag.size()] == '*'))
            return &s;
    }
    return nullptr;
}

Result<ReceiverProfile> parseReceiverProfile(QByteArrayView json)
{
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json.toByteArray(), &pe);
    if (pe.error != QJsonParseError::NoError) {
        const qint64 line = 1 + json.first(std::min<qsizetype>(pe.offset, json.size())).count('\n');
        return Error::coded(
            ErrorCode::Format, MessageCode::SessionNotJson, { pe.errorString() }, line, pe.offset);
    }
    if (!doc.isObject())
        return Error::coded(ErrorCode::Format, MessageCode::SessionNoObject, {}, 1);
    Reader r(json);
    const QJsonObject root = doc.object();
    r.unknownKeys(root, QString(),
        { QStringLiteral("brakelab_receiver_profile"), QStringLiteral("name"),
            QStringLiteral("vendor"), QStringLiteral("model"), QStringLiteral("sentences") });
    ReceiverProfile p;
    if (r.number(root, QStringLiteral("(top level)"), QStringLiteral("brakelab_receiver_profile"),
            1, true)
        != 1)
        r.fail(MessageCode::KeyNotOneOf, QStringLiteral("brakelab_receiver_profile"),
            { QStringLiteral("1") });
    p.name = r.text(root, QString(), QStringLiteral("name"), true);
    p.vendor = r.text(root, QString(), QStringLiteral("vendor"), false);
    p.model = r.text(root, QString(), QStringLiteral("model"), false);
    const QJsonValue sv = root.value(QStringLiteral("sentences"));
    if (!sv.isArray() || sv.toArray().isEmpty())
        r.fail(MessageCode::KeyNotArray, QStringLiteral("sentences"));
    const QJsonArray list = sv.toArray();
    for (int i = 0; i < list.size() && !r.error; ++i) {
        const QString path = QStringLiteral("sentences[%1]").arg(i);
        if (!list[i].isObject()) {
            r.fail(MessageCode::KeyNotObject, path);
            break;
        }
        const QJsonObject o = list[i].toObject();
        r.unknownKeys(o, path,
            { QStringLiteral("tag"), QStringLiteral("delimiter"), QStringLiteral("checksum"),
                QStringLiteral("kind"), QStringLiteral("channel"), QStringLiteral("time"),
                QStringLiteral("week"), QStringLiteral("latitude"), QStringLiteral("longitude"),
                QStringLiteral("height"), QStringLiteral("speed"), QStringLiteral("heading"),
                QStringLiteral("fix") });
        ProfileSentence s;
        s.tag = r.text(o, path, QStringLiteral("tag"), true);
        s.tagBytes = s.tag.toLatin1();
        if (!r.error
            && (s.tag.size() < 2 || (s.tag[0] != u'$' && s.tag[0] != u'#')
                || s.tag.toLatin1() != s.tag.toUtf8()))
            r.fail(MessageCode::KeyNotOneOf, path + QStringLiteral(".tag"),
                { QStringLiteral("\"$...\""), QStringLiteral("\"#...\"") });
        const QString delim = r.text(o, path, QStringLiteral("delimiter"), false);
        if (!delim.isNull()) {
            if (delim.size() != 1 || delim[0].unicode() > 0x7E || delim[0] == u'*')
                r.fail(MessageCode::KeyNotText, path + QStringLiteral(".delimiter"));
            else
                s.delimiter = char(delim[0].unicode());
        }
        s.checksum = r.text(o, path, QStringLiteral("checksum"), false,
                         { QStringLiteral("nmea"), QStringLiteral("none") })
                == QLatin1String("none")
            ? ProfileSentence::Checksum::None
            : ProfileSentence::Checksum::Nmea;
        s.kind = r.text(o, path, QStringLiteral("kind"), false,
                     { QStringLiteral("event"), QStringLiteral("epoch") })
                == QLatin1String("epoch")
            ? ProfileSentence::Kind::Epoch
            : ProfileSentence::Kind::Event;
        s.channel = int(r.number(o, path, QStringLiteral("channel"), 1, true));
        if (!o.contains(QStringLiteral("time")))
            r.fail(MessageCode::KeyNotObject, path + QStringLiteral(".time"));
        s.time = r.field(o, path, QStringLiteral("time"), kTimeFormats, {});
        s.week = r.field(o, path, QStringLiteral("week"), {}, {});
        s.latitude = r.field(o, path, QStringLiteral("latitude"), kAngleFormats, {});
        s.longitude = r.field(o, path, QStringLiteral("longitude"), kAngleFormats, {});
        s.height = r.field(
            o, path, QStringLiteral("height"), {}, { QStringLiteral("m"), QStringLiteral("ft") });
        s.speed = r.field(o, path, QStringLiteral("speed"), {},
            { QStringLiteral("m/s"), QStringLiteral("km/h"), QStringLiteral("knots"),
                QStringLiteral("mph") });
        s.heading = r.field(o, path, QStringLiteral("heading"), {},
            { QStringLiteral("deg"), QStringLiteral("rad") });
        s.fix = r.field(o, path, QStringLiteral("fix"), {}, {});
        const QJsonObject h = o.value(QStringLiteral("height")).toObject();
        s.heightAboveMsl = r.text(h, path + QStringLiteral(".height"), QStringLiteral("reference"),
                               false, { QStringLiteral("ellipsoid"), QStringLiteral("msl") })
            == QLatin1String("msl");
        const QJsonObject hd = o.value(QStringLiteral("heading")).toObject();
        s.headingDualAntenna
            = r.text(hd, path + QStringLiteral(".heading"), QStringLiteral("source"), false,
                  { QStringLiteral("course"), QStringLiteral("dual_antenna") })
            == QLatin1String("dual_antenna");
        const QJsonValue map
            = o.value(QStringLiteral("fix")).toObject().value(QStringLiteral("map"));
        if (!map.isUndefined()) {
            if (!map.isObject())
                r.fail(MessageCode::KeyNotObject, path + QStringLiteral(".fix.map"));
            const QJsonObject m = map.toObject();
            for (auto it = m.begin(); it != m.end(); ++it) {
                const double q = it.value().toDouble(-1);
                if (!it.value().isDouble() || q < 0 || q > 8 || q != std::floor(q))
                    r.fail(MessageCode::KeyNotWholeNumber,
                        path + QStringLiteral(".fix.map.") + it.key());
                s.fixMap[it.key()] = int(q);
            }
        }
        const bool needsSow = s.time.format == QLatin1String("gps_sow");
        Q_UNUSED(needsSow)
        if (s.kind == ProfileSentence::Kind::Epoch && !r.error
            && !(s.latitude.valid() && s.longitude.valid()) && !s.speed.valid())
            r.fail(MessageCode::KeyNotObject, path + QStringLiteral(".latitude"));
        p.sentences.push_back(s);
    }
    if (r.error)
        return *r.error;
    return p;
}

Result<ReceiverProfile> readReceiverProfile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return openError(path, f.errorString());
    return parseReceiverProfile(f.readAll());
}

// ---- Decoding -------------------------------------------------------------------------------

namespace {

    /// Counts of the decode, for the verdict (DecodeContext::stateSlot).
    struct ProfileState {
        qint64 matched = 0;
        qint64 fitted = 0;
        std::optional<Error> firstUnfit;
    };

    ProfileState &stateOf(DecodeContext &ctx)
    {
        std::shared_ptr<void> &slot = ctx.stateSlot<ProfileState>();
        if (!slot)
            slot = std::make_shared<ProfileState>();
        return *static_cast<ProfileState *>(slot.get());
    }

    std::optional<double> toNumber(QByteArrayView f)
    {
        f = f.trimmed();
        if (!f.isEmpty() && f[0] == '+')
            f = f.sliced(1);
        if (f.isEmpty())
            return std::nullopt;
        double v = 0;
        const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
        if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v))
            return std::nullopt;
        return v;
    }

    struct Unfit {
        int index;
        const char *role;
    };

} // namespace

void handleProfileFrame(const Frame &frame, const ProfileSentence &s, DecodeContext &ctx)
{
    ProfileState &st = stateOf(ctx);
    ++st.matched;
    ctx.cutSensitive = true; // a time of day is dated by the frames before it
    QByteArrayView line = frame.bytes;
    while (!line.isEmpty() && (line.back() == '\n' || line.back() == '\r'))
        line.chop(1);
    const qsizetype star = line.lastIndexOf('*');
    if (s.checksum == ProfileSentence::Checksum::Nmea) {
        quint8 x = 0;
        bool ok = star > 0 && star + 3 == line.size();
        for (qsizetype i = 1; ok && i < star; ++i)
            x ^= quint8(line[i]);
        ok = ok
            && QByteArray::number(x, 16).rightJustified(2, '0').toUpper()
                == line.sliced(star + 1).toByteArray().toUpper();
        if (!ok) {
            const Error e = Error::coded(ErrorCode::Format, MessageCode::ProfileUnfitField,
                { s.tag, QStringLiteral("*"), QStringLiteral("NMEA checksum"),
                    QString::fromLatin1(star > 0 ? line.sliced(star) : QByteArrayView()) },
                frame.line, frame.offset);
            ++ctx.rejected;
            ctx.warn(Warning{frame.line, frame.offset, e.detail, e.message, e.args});
            if (!st.firstUnfit)
                st.firstUnfit = e;
            return;
        }
        line = line.first(star);
    } else if (star > 0 && star + 3 == line.size()) {
        line = line.first(star);
    }
    // Fields: 0 = the first token.
    std::vector<QByteArrayView> f;
    qsizetype start = 0;
    for (qsizetype i = 0; i <= line.size(); ++i)
        if (i == line.size() || line[i] == s.delimiter) {
            f.push_back(line.sliced(start, i - start));
            start = i + 1;
        }
    auto fieldText = [&](const ProfileField &pf) -> QByteArrayView {
        return pf.index >= 0 && std::size_t(pf.index) < f.size()
            ? f[std::size_t(pf.index)].trimmed()
            : QByteArrayView();
    };
    std::optional<Unfit> unfit;
    auto bad = [&](const ProfileField &pf, const char *role) {
        if (!unfit)
            unfit = Unfit { pf.index, role };
    };

    // Time on the GPS timeline, ns.
    qint64 timeNs = -1;
    const QByteArrayView tt = fieldText(s.time);
    const auto tv = toNumber(tt);
    if (!tv) {
        bad(s.time, "time");
    } else if (s.time.format == QLatin1String("gps_sow")) {
        const double sow = *tv * s.time.scale;
        if (!(sow >= 0 && sow <= 604800.0)) {
            bad(s.time, "time");
        } else {
            const qint64 towNs = std::llround(sow * double(kNsPerS));
            const auto week = s.week.valid() ? toNumber(fieldText(s.week)) : std::nullopt;
            if (s.week.valid() && !(week && *week > 0 && *week < 10000))
                bad(s.week, "week");
            else if (week)
                timeNs = gpsNsFromWeekTow(int(*week), towNs);
            else if (ctx.lastAbsoluteGpsNs >= 0)
                timeNs = resolveTowNear(towNs, ctx.lastAbsoluteGpsNs);
            else
                bad(s.time, "time (no GPS week in the log before it)");
            if (timeNs >= 0)
                ctx.noteAbsoluteGpsTime(timeNs);
        }
    } else if (s.time.format == QLatin1String("unix")) {
        const double u = *tv * s.time.scale;
        const qint64 days = qint64(std::floor(u / 86400.0));
        const CalendarDate d = civilFromDays(days);
        if (!(u > 315964800.0) || !d.valid()) {
            bad(s.time, "time");
        } else {
            const qint64 nsOfDay = std::llround((u - double(days) * 86400.0) * double(kNsPerS));
            timeNs = gpsNsFromUtc(d, nsOfDay, ctx.leapSeconds);
            ctx.noteAbsoluteGpsTime(timeNs);
        }
    } else { // hhmmss[.sss] UTC time of day
        const double v = *tv;
        const int hh = int(v / 10000), mm = int(std::fmod(v, 10000) / 100);
        const double ss = std::fmod(v, 100);
        if (!(v >= 0) || hh > 23 || mm > 59 || ss >= 61) {
            bad(s.time, "time (hhmmss.ss)");
        } else {
            const qint64 tod = qint64(hh * 3600 + mm * 60) * kNsPerS + std::llround(ss * 1e9);
            const qint64 leapNs = qint64(ctx.leapSeconds.value_or(kCurrentLeapSeconds)) * kNsPerS;
            if (ctx.timeMode == TimeMode::Absolute && ctx.lastAbsoluteGpsNs >= 0) {
                // The day that puts it nearest the stream's latest absolute time.
                CalendarDate hd;
                qint64 hintTod = 0;
                utcFromGpsNs(ctx.lastAbsoluteGpsNs, hd, hintTod, ctx.leapSeconds);
                qint64 best = -1, bestDiff = -1;
                for (int dd = -1; dd <= 1; ++dd) {
                    const qint64 diff = std::llabs(dd * kNsPerDay + tod - hintTod);
                    if (bestDiff < 0 || diff < bestDiff) {
                        bestDiff = diff;
                        best = dd;
                    }
                }
                const qint64 day = daysFromCivil(hd.year, hd.month, hd.day) + best;
                timeNs = gpsNsFromUtc(civilFromDays(day), tod, ctx.leapSeconds);
            } else {
                if (ctx.timeMode == TimeMode::Unknown)
                    ctx.timeMode = TimeMode::SecondsOfDay;
                timeNs = tod + leapNs;
            }
        }
    }

    EpochPart part;
    part.timeNs = timeNs;
    part.sourceLine = frame.line;
    part.sourceOffset = frame.offset;
    auto angle = [&](const ProfileField &pf, const char *role, double limit) -> double {
        const auto v = toNumber(fieldText(pf));
        if (!v) {
            bad(pf, role);
            return kNaN;
        }
        double deg = *v * pf.scale;
        if (pf.format == QLatin1String("ddmm")) {
            const double a = std::abs(deg);
            deg = std::copysign(std::floor(a / 100.0) + std::fmod(a, 100.0) / 60.0, deg);
        } else if (pf.format == QLatin1String("rad")) {
            deg *= 180.0 / std::numbers::pi;
        }
        if (pf.hemisphereIndex >= 0) {
            const QByteArrayView h = pf.hemisphereIndex < int(f.size())
                ? f[pf.hemisphereIndex].trimmed()
                : QByteArrayView();
            if (h == "S" || h == "W")
                deg = -deg;
            else if (h != "N" && h != "E") {
                ProfileField hf;
                hf.index = pf.hemisphereIndex;
                bad(hf, "hemisphere (N/S/E/W)");
                return kNaN;
            }
        }
        if (!(std::abs(deg) <= limit)) {
            bad(pf, role);
            return kNaN;
        }
        return deg;
    };
    if (s.latitude.valid() && s.longitude.valid()) {
        part.latDeg = angle(s.latitude, "latitude", 90.0);
        part.lonDeg = angle(s.longitude, "longitude", 180.0);
        part.positionRank = rank::kOrdinary;
    }
    if (s.height.valid()) {
        const auto v = toNumber(fieldText(s.height));
        if (!v)
            bad(s.height, "height");
        else
            part.heightM
                = *v * s.height.scale * (s.height.unit == QLatin1String("ft") ? 0.3048 : 1.0);
    }
    if (s.speed.valid()) {
        const auto v = toNumber(fieldText(s.speed));
        const double k = s.speed.unit == QLatin1String("km/h") ? 1 / 3.6
            : s.speed.unit == QLatin1String("knots")           ? 1852.0 / 3600.0
            : s.speed.unit == QLatin1String("mph")             ? 0.44704
                                                               : 1.0;
        if (!v || *v * s.speed.scale < 0)
            bad(s.speed, "speed");
        else {
            part.speedMps = *v * s.speed.scale * k;
            part.speedRank = rank::kSpeedBinary;
        }
    }
    if (s.heading.valid()) {
        const auto v = toNumber(fieldText(s.heading));
        if (!v) {
            bad(s.heading, "heading");
        } else {
            double deg = *v * s.heading.scale;
            if (s.heading.unit == QLatin1String("rad"))
                deg *= 180.0 / std::numbers::pi;
            deg = std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0);
            (s.headingDualAntenna ? part.trueHeadingDeg : part.courseDeg) = deg;
        }
    }
    if (s.fix.valid()) {
        const QString key = QString::fromLatin1(fieldText(s.fix));
        const auto it = s.fixMap.find(key);
        if (it != s.fixMap.end()) {
            part.fixQuality = it->second;
        } else if (s.fixMap.empty()) {
            const auto v = toNumber(fieldText(s.fix));
            if (v && *v >= 0 && *v <= 8)
                part.fixQuality = int(*v);
            else
                bad(s.fix, "fix quality");
        } else {
            bad(s.fix, "fix quality (not in the profile's map)");
        }
        part.fixRank = rank::kFixBinary;
    }

    if (unfit || timeNs < 0) {
        const Unfit u = unfit.value_or(Unfit { s.time.index, "time" });
        const QString text = u.index >= 0 && std::size_t(u.index) < f.size()
            ? QString::fromLatin1(f[std::size_t(u.index)])
            : QString();
        const Error e = Error::coded(ErrorCode::Format, MessageCode::ProfileUnfitField,
            { s.tag, QString::number(u.index), QLatin1String(u.role), text }, frame.line,
            frame.offset);
        ++ctx.rejected;
        ctx.warn(Warning{frame.line, frame.offset, e.detail, e.message, e.args});
        if (!st.firstUnfit)
            st.firstUnfit = e;
        return;
    }
    ++st.fitted;
    if (s.kind == ProfileSentence::Kind::Event) {
        EventMark m;
        m.timeS = double(timeNs) / double(kNsPerS);
        m.channel = s.channel;
        m.sourceLine = frame.line;
        m.sourceOffset = frame.offset;
        ctx.assembler.event(m);
    } else {
        ctx.assembler.add(part);
    }
}

bool profileFitted(DecodeContext &ctx)
{
    return stateOf(ctx).fitted > 0;
}

std::shared_ptr<const ReceiverProfile> combineProfiles(const std::vector<ReceiverProfile> &profiles)
{
    if (profiles.empty())
        return nullptr;
    auto all = std::make_shared<ReceiverProfile>();
    QStringList names;
    for (const ReceiverProfile &p : profiles) {
        names.append(p.name);
        all->sentences.insert(all->sentences.end(), p.sentences.begin(), p.sentences.end());
    }
    all->name = names.join(QStringLiteral(", "));
    if (profiles.size() == 1) {
        all->vendor = profiles.front().vendor;
        all->model = profiles.front().model;
    }
    all->required = false;
    return all;
}

std::optional<Error> profileVerdict(const ReceiverProfile &profile, DecodeContext &ctx)
{
    ProfileState &st = stateOf(ctx);
    if (st.fitted > 0)
        return std::nullopt;
    if (st.firstUnfit)
        return st.firstUnfit;
    if (!profile.required)
        return std::nullopt;
    QStringList tags;
    for (const ProfileSentence &s : profile.sentences)
        tags.append(s.tag);
    return Error::coded(ErrorCode::NoData, MessageCode::ProfileNoSentence,
        { profile.name, tags.join(QStringLiteral(", ")) });
}

} // namespace brakelab::core::formats
