// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/vbb_decoder.h"

#include "core/formats/epoch_assembler.h"
#include "core/formats/gnss_time.h"
#include "core/formats/vbox_common.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>

namespace brakelab::core::formats {

namespace {

// Record types (Racelogic's readers: RecordType).
constexpr quint8 kGroupName = 5;
constexpr quint8 kDictionaryItem = 6;
constexpr quint8 kChannelDefinition = 7;
constexpr quint8 kChannelGroup = 8;
constexpr quint8 kSample = 9;
constexpr quint8 kBinaryDump = 13;

// Value types (Racelogic's readers: ValueType).
enum ValueType : quint8 {
    kNone = 0, kU8 = 1, kU16 = 2, kI16 = 3, kU32 = 4, kI32 = 5, kU64 = 6, kI64 = 7,
    kF32 = 8, kF64 = 9, kTime = 10, kDateTime = 11, kString = 12, kByteArray = 13,
};

/// Bytes of a fixed-size value type; 0 for the variable ones and those of unknown size.
int fixedSize(quint8 type)
{
    switch (type) {
    case kU8: return 1;
    case kU16: case kI16: return 2;
    case kU32: case kI32: case kF32: return 4;
    case kU64: case kI64: case kF64: return 8;
    default: return 0;
    }
}

/// No record or string in a VBOX file comes near this (the largest, an ADAS lane dump, is
/// 128 KiB): a longer length is damage, not data.
constexpr qint64 kMaxBlockBytes = qint64(16) << 20;

/// Reads fields at a position of the buffered bytes; every read checks the length and sets
/// `shortOfBytes` instead of reading past the end.
class Cursor
{
public:
    Cursor(const QByteArray &buf, qsizetype pos, bool bigEndian)
        : m_p(buf.constData()), m_size(buf.size()), m_pos(pos), m_big(bigEndian)
    {
    }
    qsizetype pos() const { return m_pos; }
    bool shortOfBytes() const { return m_short; }
    bool has(qint64 n) const { return n >= 0 && m_pos + n <= m_size; }
    const char *take(qint64 n)
    {
        if (m_short || !has(n)) {
            m_short = true;
            return nullptr;
        }
        const char *p = m_p + m_pos;
        m_pos += qsizetype(n);
        return p;
    }
    quint64 uint(int n)
    {
        const char *p = take(n);
        return p ? fieldValue(p, n, m_big) : 0;
    }
    /// A 7-bit encoded length (Racelogic's readers: big-endian files most significant group
    /// first, little-endian files least significant first); -1 when over 5 bytes.
    qint64 length()
    {
        quint64 v = 0;
        for (int i = 0; i < 5; ++i) {
            const char *p = take(1);
            if (!p)
                return 0;
            const quint8 b = quint8(*p);
            if (m_big)
                v = (v << 7) | (b & 0x7F);
            else
                v |= quint64(b & 0x7F) << (7 * i);
            if (!(b & 0x80))
                return qint64(v);
        }
        return -1;
    }
    /// A length-prefixed block (string, byte array); nullopt when short or implausible
    /// (`bad` then says so).
    std::optional<QByteArrayView> block(bool &bad)
    {
        const qint64 n = length();
        if (m_short)
            return std::nullopt;
        if (n < 0 || n > kMaxBlockBytes) {
            bad = true;
            return std::nullopt;
        }
        const char *p = take(n);
        if (!p)
            return std::nullopt;
        return QByteArrayView(p, n);
    }

    static quint64 fieldValue(const char *p, int n, bool big)
    {
        quint64 v = 0;
        for (int i = 0; i < n; ++i) {
            const quint8 b = quint8(p[big ? i : n - 1 - i]);
            v = (v << 8) | b;
        }
        return v;
    }

private:
    const char *m_p;
    qsizetype m_size;
    qsizetype m_pos;
    bool m_big;
    bool m_short = false;
};

/// A fixed-size field as a number.
double numberOf(quint64 raw, quint8 type)
{
    switch (type) {
    case kU8: case kU16: case kU32: case kU64: return double(raw);
    case kI16: return double(qint16(quint16(raw)));
    case kI32: return double(qint32(quint32(raw)));
    case kI64: return double(qint64(raw));
    case kF32: return double(std::bit_cast<float>(quint32(raw)));
    case kF64: return std::bit_cast<double>(raw);
    default: return kNaN;
    }
}

/// A scale or offset written as a 32-bit float (0.0010000000474974513 for 0.001) stands for the
/// shortest decimal that float represents; Racelogic's readers round 0.001 and 3.6 the same way.
double decimalOf(double v)
{
    if (!std::isfinite(v) || v == 0.0)
        return v;
    const float f = float(v);
    if (double(f) != v)
        return v; // a true double
    char text[32];
    const auto r = std::to_chars(text, text + sizeof text, f);
    double d = v;
    std::from_chars(text, r.ptr, d);
    return d;
}

/// .NET DateTime ticks (100 ns since 0001-01-01; the top two bits the kind) -> UTC calendar date
/// of that instant as written (version 2 files).
std::optional<CalendarDate> dateOfTicks(quint64 raw)
{
    const quint64 ticks = raw & 0x3FFFFFFFFFFFFFFFull;
    constexpr qint64 kTicksPerDay = qint64(864'000'000'000);
    const qint64 days = qint64(ticks / quint64(kTicksPerDay));
    // 0001-01-01 is 719162 days before 1970-01-01 (proleptic Gregorian).
    const CalendarDate d = civilFromDays(days - 719162);
    if (!d.valid() || d.year < 1980 || d.year > 2200)
        return std::nullopt;
    return d;
}

} // namespace

/// One channel definition.
struct VbbDecoder::Channel {
    quint16 id = 0;
    QString name; ///< short name
    QString units;
    quint8 type = kNone;
    double scale = 1.0;
    double offset = 0.0;
};

/// A channel group's sample layout and what BrakeLab reads from it.
struct VbbDecoder::Group {
    bool defined = false;
    QString name;
    struct Field {
        int size = 0;
        quint8 type = kNone;
        double scale = 1.0;
        double offset = 0.0;
    };
    std::vector<quint16> channelIds; ///< as the channel group record lists them
    std::vector<Field> fields;       ///< resolved at the group's first sample
    qint64 bytes = 0; ///< sample bytes after the group id
    // Field indexes of the channels read, -1 absent.
    int sats = -1, time = -1, lat = -1, lon = -1, vel = -1, head = -1, height = -1, event = -1,
        solution = -1;
    double speedFactor = 1.0 / 3.6; ///< channel unit -> m/s
    bool epochs() const { return time >= 0 && lat >= 0 && lon >= 0; }
};

VbbDecoder::VbbDecoder(DecoderOptions options)
    : m_options(std::move(options)), m_groups(256)
{
}

VbbDecoder::~VbbDecoder() = default;

void VbbDecoder::feed(QByteArrayView bytes)
{
    if (m_failed || bytes.isEmpty())
        return;
    m_buf.append(bytes.data(), bytes.size());
    parse();
}

void VbbDecoder::fail(qint64 offset, MessageCode why, QStringList args)
{
    m_failed = true;
    m_failOffset = offset;
    m_failCode = why;
    m_failArgs = std::move(args);
}

void VbbDecoder::parse()
{
    if (!m_headerDone && parseHeader() != Step::Done)
        return;
    while (!m_failed && parseRecord() == Step::Done) {
    }
    // Keep only the unparsed tail (a whole file fed at once is compacted once).
    if (m_pos > 0) {
        m_buf.remove(0, m_pos);
        m_bufOffset += m_pos;
        m_pos = 0;
    }
}

VbbDecoder::Step VbbDecoder::parseHeader()
{
    // "VBB", version, 4 flag bytes, then two date-times (8 bytes in version 2, 7 in version 1).
    if (m_buf.size() < 8)
        return Step::NeedMore;
    if (!m_buf.startsWith("VBB")) {
        fail(0, MessageCode::VbbNotVbb);
        return Step::Failed;
    }
    m_info.formatVersion = quint8(m_buf[3]);
    if (m_info.formatVersion != 1 && m_info.formatVersion != 2) {
        fail(3, MessageCode::VbbVersion, {QString::number(m_info.formatVersion)});
        return Step::Failed;
    }
    // The flags are read big-endian; bit 0 says how the rest of the file is written.
    const quint32 flags = quint32(Cursor::fieldValue(m_buf.constData() + 4, 4, true));
    m_bigEndian = (flags & 1u) != 0;
    const int dateBytes = m_info.formatVersion == 2 ? 8 : 7;
    if (m_buf.size() < 8 + 2 * dateBytes)
        return Step::NeedMore;
    if (m_info.formatVersion == 2) {
        m_date = dateOfTicks(Cursor::fieldValue(m_buf.constData() + 8, 8, m_bigEndian));
    } else {
        const char *p = m_buf.constData() + 8;
        const CalendarDate d{int(Cursor::fieldValue(p, 2, m_bigEndian)), quint8(p[2]), quint8(p[3])};
        if (d.valid())
            m_date = d;
    }
    m_pos = 8 + 2 * dateBytes;
    m_headerDone = true;
    return Step::Done;
}

VbbDecoder::Step VbbDecoder::parseRecord()
{
    if (m_pos >= m_buf.size())
        return Step::NeedMore;
    const qint64 at = m_bufOffset + m_pos; // file offset of the record's type byte
    const quint8 type = quint8(m_buf[m_pos]);
    Cursor c(m_buf, m_pos + 1, m_bigEndian);
    bool bad = false;
    auto text = [&](const std::optional<QByteArrayView> &v) {
        return v ? QString::fromUtf8(v->data(), v->size()) : QString();
    };
    auto tooLong = [&] {
        fail(at, MessageCode::VbbRecordTooLong, {QString::number(type), QString::number(kMaxBlockBytes)});
        return Step::Failed;
    };

    switch (type) {
    case kSample: {
        if (!c.has(5))
            return Step::NeedMore;
        c.uint(4); // time stamp, 100 us: the epoch's time is read from its "time" channel
        const int id = int(c.uint(1));
        Group &g = m_groups[std::size_t(id)];
        if (!g.defined) {
            fail(at, MessageCode::VbbUnknownGroup, {QString::number(id)});
            return Step::Failed;
        }
        if (g.fields.empty() && !resolve(g, id, at))
            return Step::Failed;
        const char *p = c.take(g.bytes);
        if (!p)
            return Step::NeedMore;
        ++m_samples;
        if (g.epochs())
            sample(g, p, at);
        else
            ++m_otherSamples;
        break;
    }
    case kGroupName: {
        const int id = int(c.uint(1));
        const auto name = c.block(bad);
        if (bad)
            return tooLong();
        if (c.shortOfBytes())
            return Step::NeedMore;
        m_groups[std::size_t(id)].name = text(name);
        break;
    }
    case kDictionaryItem: {
        c.uint(1); // group
        const auto name = c.block(bad);
        const quint8 vt = quint8(c.uint(1));
        if (bad)
            return tooLong();
        if (c.shortOfBytes())
            return Step::NeedMore;
        QString value;
        std::optional<double> number;
        if (const int n = fixedSize(vt)) {
            const quint64 raw = c.uint(n);
            number = numberOf(raw, vt);
            // An integer beyond qint64 (a damaged or u64 field) is written as the double it is,
            // never cast out of range (undefined behaviour found by fuzz_vbb).
            value = vt == kF32 || vt == kF64 || !(std::abs(*number) < 9.0e18)
                ? QString::number(*number, 'g', 10)
                : QString::number(qint64(*number));
        } else if (vt == kDateTime) {
            const int bytes = m_info.formatVersion == 2 ? 8 : 7;
            const char *p = c.take(bytes);
            if (p && text(name) == QLatin1String("Date")) {
                std::optional<CalendarDate> d;
                if (bytes == 8) {
                    d = dateOfTicks(Cursor::fieldValue(p, 8, m_bigEndian));
                } else {
                    const CalendarDate v{int(Cursor::fieldValue(p, 2, m_bigEndian)), quint8(p[2]),
                                         quint8(p[3])};
                    if (v.valid())
                        d = v;
                }
                if (d && !c.shortOfBytes()) {
                    m_date = d;
                    m_dateFromDictionary = true;
                }
            }
        } else if (vt == kString || vt == kByteArray) {
            const auto v = c.block(bad);
            if (bad)
                return tooLong();
            if (vt == kString)
                value = text(v).trimmed();
        } else if (vt != kNone) {
            fail(at, MessageCode::VbbValueTypeSize, {text(name), QString::number(vt)});
            return Step::Failed;
        }
        if (c.shortOfBytes())
            return Step::NeedMore;
        dictionaryItem(text(name), value, number);
        break;
    }
    case kChannelDefinition: {
        Channel ch;
        ch.id = quint16(c.uint(2));
        c.uint(1); // group
        ch.name = text(c.block(bad));
        c.block(bad); // long name
        ch.units = text(c.block(bad));
        ch.type = quint8(c.uint(1));
        ch.scale = decimalOf(std::bit_cast<double>(c.uint(8)));
        ch.offset = decimalOf(std::bit_cast<double>(c.uint(8)));
        c.block(bad); // metadata
        if (bad)
            return tooLong();
        if (c.shortOfBytes())
            return Step::NeedMore;
        m_channels.push_back(ch);
        break;
    }
    case kChannelGroup: {
        const int id = int(c.uint(1));
        const int n = int(c.uint(2));
        if (!c.has(2 * qint64(n)))
            return Step::NeedMore;
        Group g;
        g.defined = true;
        g.name = m_groups[std::size_t(id)].name;
        g.channelIds.reserve(std::size_t(n));
        for (int i = 0; i < n; ++i)
            g.channelIds.push_back(quint16(c.uint(2)));
        if (c.shortOfBytes())
            return Step::NeedMore;
        m_groups[std::size_t(id)] = std::move(g);
        break;
    }
    case kBinaryDump: {
        c.uint(2); // block type
        c.block(bad); // name
        const quint8 vt = quint8(c.uint(1));
        if (!bad && !c.shortOfBytes() && vt != kByteArray && vt != kString) {
            fail(at, MessageCode::VbbDumpType, {QString::number(vt)});
            return Step::Failed;
        }
        c.block(bad);
        if (bad)
            return tooLong();
        if (c.shortOfBytes())
            return Step::NeedMore;
        break;
    }
    default:
        fail(at, MessageCode::VbbRecordType, {QString::number(type)});
        return Step::Failed;
    }
    ++m_records;
    m_pos = c.pos();
    return Step::Done;
}

void VbbDecoder::dictionaryItem(const QString &name, const QString &value,
                                std::optional<double> number)
{
    if (name == QLatin1String("SerialNumber")) {
        m_info.serialNumber = value;
        m_comments.append(QStringLiteral("VBOX serial number %1").arg(value));
    } else if (name == QLatin1String("UnitType")) {
        m_info.unitType = value;
        m_comments.append(QStringLiteral("VBOX unit type %1").arg(value));
    } else if (name.endsWith(QLatin1String("Version"), Qt::CaseInsensitive) && !value.isEmpty()) {
        m_info.versions.append({name, value});
        m_comments.append(QStringLiteral("%1 %2").arg(name, value));
    } else if (name == QLatin1String("GNSS Offset") && number && std::isfinite(*number)
               && std::fabs(*number) < 100) {
        m_info.gnssOffsetS = int(std::lround(*number));
    }
}

bool VbbDecoder::resolve(Group &g, int id, qint64 at)
{
    g.fields.clear();
    g.bytes = 0;
    std::vector<std::pair<int, const Channel *>> unread;
    for (std::size_t i = 0; i < g.channelIds.size(); ++i) {
        const quint16 cid = g.channelIds[i];
        const auto it = std::find_if(m_channels.begin(), m_channels.end(),
                                     [&](const Channel &ch) { return ch.id == cid; });
        if (it == m_channels.end()) {
            fail(at, MessageCode::VbbGroupChannel, {QString::number(id), QString::number(cid)});
            return false;
        }
        const int size = fixedSize(it->type);
        if (size == 0) {
            fail(at, MessageCode::VbbChannelType, {it->name, QString::number(it->type)});
            return false;
        }
        g.fields.push_back(Group::Field{size, it->type, it->scale, it->offset});
        g.bytes += size;
        const QString n = it->name.trimmed().toLower();
        const int f = int(i);
        auto set = [&](int &col) {
            if (col < 0) // a duplicated channel name: the first one wins
                col = f;
        };
        if (n == QLatin1String("satellites") || n == QLatin1String("sats"))
            set(g.sats);
        else if (n == QLatin1String("time"))
            set(g.time);
        else if (n == QLatin1String("latitude") || n == QLatin1String("lat"))
            set(g.lat);
        else if (n == QLatin1String("longitude") || n == QLatin1String("long"))
            set(g.lon);
        else if (n == QLatin1String("velocity") || n == QLatin1String("speed")) {
            if (g.vel < 0) {
                g.vel = f;
                const QString u = it->units.trimmed().toLower();
                if (u == QLatin1String("knots") || u == QLatin1String("kn") || u == QLatin1String("kts"))
                    g.speedFactor = 1852.0 / 3600.0;
                else if (u == QLatin1String("m/s"))
                    g.speedFactor = 1.0;
                else if (u == QLatin1String("mph"))
                    g.speedFactor = 0.44704;
            }
        } else if (n == QLatin1String("heading"))
            set(g.head);
        else if (n == QLatin1String("height") || n == QLatin1String("altitude"))
            set(g.height);
        else if (n == QLatin1String("event 1 time") || n == QLatin1String("event-1")
                 || n == QLatin1String("event1"))
            set(g.event);
        else if (n == QLatin1String("solution type") || n == QLatin1String("solution_type"))
            set(g.solution);
        else
            unread.push_back({f, &*it});
    }
    // The channels of the (first) group with epochs that are not read into them are kept, for a
    // trigger by channel.
    if (g.epochs() && m_loggedGroup < 0) {
        m_loggedGroup = id;
        for (const auto &[field, ch] : unread)
            m_logged.addColumn(field, ch->name.trimmed(), ch->units.trimmed());
    }
    if (g.fields.empty()) {
        fail(at, MessageCode::VbbGroupEmpty, {QString::number(id)});
        return false;
    }
    return true;
}

void VbbDecoder::sample(const Group &g, const char *p, qint64 offset)
{
    // Field values (raw * scale + offset).
    double v[512];
    const std::size_t n = std::min<std::size_t>(g.fields.size(), 512);
    const char *q = p;
    for (std::size_t i = 0; i < n; ++i) {
        const Group::Field &f = g.fields[i];
        v[i] = numberOf(Cursor::fieldValue(q, f.size, m_bigEndian), f.type) * f.scale + f.offset;
        q += f.size;
    }
    auto col = [&](int i) { return i >= 0 && std::size_t(i) < n ? v[i] : kNaN; };

    const double todS = col(g.time);
    const double latMin = col(g.lat);
    const double lonMin = col(g.lon);
    if (!(todS >= 0.0 && todS < double(kSecondsPerDay) + 1.0) || !std::isfinite(latMin)
        || !std::isfinite(lonMin) || std::fabs(latMin) > 90.0 * 60 || std::fabs(lonMin) > 180.0 * 60) {
        ++m_rejected;
        if (m_warnings.size() < size_t(m_options.maxWarnings))
            m_warnings.push_back(Warning::coded(-1, offset, MessageCode::WarnVbbSampleRange));
        return;
    }
    const qint64 tod = std::llround(todS * 1e9);
    if (m_lastTodNs >= 0 && tod < m_lastTodNs - kNsPerDay / 2)
        ++m_dayWraps;
    m_lastTodNs = tod;
    const qint64 utcNs = qint64(m_dayWraps) * kNsPerDay + tod;
    // "GNSS Offset" is UTC - GPS (-18 in 2023): the leap seconds are its negative.
    const std::optional<int> leap =
        m_info.gnssOffsetS ? std::optional<int>(-*m_info.gnssOffsetS) : std::nullopt;
    const qint64 timeNs = m_date ? gpsNsFromUtc(*m_date, utcNs, leap)
                                 : utcNs + qint64(leap.value_or(kCurrentLeapSeconds)) * kNsPerS;

    GnssEpoch e;
    e.timeS = double(timeNs) * 1e-9;
    // Minutes; .vbb longitude is positive East (the .vbo text writes it positive West).
    e.latDeg = latMin / 60.0;
    e.lonDeg = lonMin / 60.0;
    e.heightM = col(g.height);
    const double vel = col(g.vel);
    if (std::isfinite(vel))
        e.speedMps = vel * g.speedFactor;
    const double head = col(g.head);
    if (std::isfinite(head)) {
        e.headingDeg = head;
        e.headingSource = HeadingSource::CourseOverGround; // VBOX heading = GPS velocity direction
    }
    const double sats = col(g.sats);
    if (std::isfinite(sats) && sats >= 0 && sats < 1000)
        e.satellites = qint16(sats);
    if (const std::optional<int> f = vbox::fixOfSolutionType(col(g.solution)))
        e.fixQuality = qint8(*f);
    else
        e.fixQuality = e.satellites > 0 ? fix::kAutonomous : fix::kNone;
    e.sourceOffset = offset;
    if (m_loggedGroup >= 0 && &g == &m_groups[std::size_t(m_loggedGroup)])
        m_logged.row(e.timeS, col);

    // A brake trigger: "Event 1 time" is non-zero on the sample that reports its capture.
    const double ev = col(g.event);
    if (std::isfinite(ev) && ev != 0.0) {
        const vbox::EventTime t = vbox::eventTime(e.timeS, ev);
        EventMark m;
        m.channel = 1;
        m.timeS = t.timeS;
        m.sourceOffset = offset;
        if (!t.fits && m_warnings.size() < size_t(m_options.maxWarnings))
            m_warnings.push_back(t.warning("VBB", -1, offset));
        m_events.push_back(m);
    }
    m_epochs.push_back(e);
}

std::vector<GnssEpoch> VbbDecoder::takeEpochs()
{
    std::vector<GnssEpoch> out = takeSince(m_epochs, m_taken);
    toEnuLive(m_liveFrame, out, m_options.base);
    return out;
}

std::vector<EventMark> VbbDecoder::takeEvents()
{
    return takeSince(m_events, m_eventsTaken);
}

Result<RecordedRun> VbbDecoder::finish()
{
    if (!m_headerDone && !m_failed) {
        if (QByteArrayView("VBB").startsWith(QByteArrayView(m_buf).first(std::min<qsizetype>(3, m_buf.size()))) && !m_buf.isEmpty())
            fail(m_buf.size(), MessageCode::VbbEndsInHeader, {QString::number(m_buf.size())});
        else
            fail(0, MessageCode::VbbNotVbb);
    }
    if (!m_failed && m_pos < m_buf.size()) {
        const qint64 at = m_bufOffset + m_pos;
        fail(at, MessageCode::VbbEndsInRecord,
             {QString::number(quint8(m_buf[m_pos])), QString::number(m_buf.size() - m_pos)});
    }
    // The offset is the Error's or Warning's own field (printed before the text).
    // The English detail says that decoding stopped; the code names why (the application words
    // it in its language).
    Error stopped = Error::coded(ErrorCode::Format, m_failCode, m_failArgs, -1, m_failOffset);
    stopped.detail = QStringLiteral("VBB decoding stopped: %1").arg(stopped.detail);
    if (m_epochs.empty()) {
        if (m_failed)
            return stopped;
        return Error::coded(ErrorCode::NoData, MessageCode::VbbNoSample,
                            {QString::number(m_otherSamples), QString::number(m_rejected)}, -1,
                            m_bufOffset + m_pos);
    }
    RecordedRun run;
    run.epochs = std::move(m_epochs);
    EpochAssembler::sortAndMergeEpochs(run.epochs);
    run.pedalEvents = std::move(m_events);
    run.absoluteTime = m_date.has_value();
    run.format = formatName();
    run.comments = m_comments;
    run.receiver = vbox::identityFromVbbHeader(m_info.unitType, m_info.serialNumber, m_info.versions);
    run.channels = m_logged.take();
    run.warnings = std::move(m_warnings);
    run.rejectedMessages = m_rejected + (m_failed ? 1 : 0);
    if (m_failed)
        run.warnings.push_back(
            Warning{-1, m_failOffset, stopped.detail, stopped.message, stopped.args});
    if (!m_date)
        run.warnings.push_back(
            Warning::coded(-1, -1, MessageCode::WarnFileNoDate, {QStringLiteral("VBB")}));
    applyLocalFrame(run, m_options.base);
    return run;
}

} // namespace brakelab::core::formats
