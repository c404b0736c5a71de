// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/vbo_decoder.h"

#include "core/formats/epoch_assembler.h"
#include "core/formats/gnss_time.h"
#include "core/formats/vbox_common.h"

#include <QRegularExpression>

#include <charconv>
#include <cmath>
#include <cstring>

namespace brakelab::core::formats {

namespace {

constexpr int kMaxColumns = 512;

bool isBlank(char c) { return c == ' ' || c == '\t'; }

double number(const char *b, const char *e)
{
    if (b != e && *b == '+')
        ++b;
    double v = kNaN;
    const auto r = std::from_chars(b, e, v);
    if (b == e || r.ec != std::errc() || r.ptr != e)
        return kNaN;
    return v;
}

QByteArray lowerTrimmed(QByteArrayView v) { return v.trimmed().toByteArray().toLower(); }

} // namespace

VboDecoder::VboDecoder(DecoderOptions options) : m_options(std::move(options)) {}

void VboDecoder::feed(QByteArrayView bytes)
{
    qsizetype start = 0;
    if (!m_partial.isEmpty()) {
        const qsizetype lf = bytes.indexOf('\n');
        if (lf < 0) {
            m_partial.append(bytes.data(), bytes.size());
            return;
        }
        m_partial.append(bytes.data(), lf);
        ++m_lineNo;
        line(m_partial, m_lineNo, m_offset);
        m_offset += m_partial.size() + 1;
        m_partial.clear();
        start = lf + 1;
    }
    const char *d = bytes.data();
    const qsizetype n = bytes.size();
    while (start < n) {
        const void *lfp = std::memchr(d + start, '\n', size_t(n - start));
        if (!lfp) {
            m_partial.append(d + start, n - start);
            return;
        }
        const qsizetype lf = static_cast<const char *>(lfp) - d;
        ++m_lineNo;
        line(QByteArrayView(d + start, lf - start), m_lineNo, m_offset);
        m_offset += lf - start + 1;
        start = lf + 1;
    }
}

void VboDecoder::line(QByteArrayView text, qint64 lineNo, qint64 offset)
{
    if (!text.isEmpty() && text.back() == '\r')
        text.chop(1);
    if (m_section == Section::Data && !text.isEmpty() && text.front() != '[') {
        dataLine(text, lineNo, offset);
        return;
    }
    const QByteArrayView t = text.trimmed();
    if (m_section == Section::Units && !(t.startsWith('[') && t.endsWith(']'))) {
        // One line per channel, blank for none (docs/decoding.md): blank lines count here.
        m_units.append(QString::fromUtf8(t.data(), t.size())); // "(null)": no unit
        return;
    }
    if (t.isEmpty())
        return;
    if (t.front() == '[' && t.back() == ']') {
        const QByteArray name = lowerTrimmed(t.sliced(1, t.size() - 2));
        if (name == "header")
            m_section = Section::Header;
        else if (name == "channel units")
            m_section = Section::Units;
        else if (name == "comments")
            m_section = Section::Comments;
        else if (name == "column names")
            m_section = Section::ColumnNames;
        else if (name == "data")
            m_section = Section::Data;
        else
            m_section = Section::Other;
        return;
    }
    switch (m_section) {
    case Section::Preamble:
        if (t.startsWith("File created on")) {
            // "File created on DD/MM/YYYY @ HH:MM[:SS]" (also "at")
            static const QRegularExpression re(QStringLiteral("(\\d{1,2})/(\\d{1,2})/(\\d{4})"));
            const auto m = re.match(QString::fromLatin1(t.data(), t.size()));
            if (m.hasMatch()) {
                const CalendarDate date{m.captured(3).toInt(), m.captured(2).toInt(),
                                        m.captured(1).toInt()};
                if (date.valid()) {
                    m_haveDate = true;
                    m_year = date.year;
                    m_month = date.month;
                    m_day = date.day;
                } else {
                    m_warnings.push_back(
                        Warning::coded(lineNo, offset, MessageCode::WarnVboHeaderDate));
                }
            }
            m_comments.append(QString::fromLatin1(t.data(), t.size()));
        }
        break;
    case Section::Header:
        m_headerNames.append(QString::fromLatin1(t.data(), t.size()));
        if (t.toByteArray().toLower().startsWith("velocity") && t.toByteArray().toLower().contains("knots"))
            m_velocityKnots = true;
        break;
    case Section::Comments: {
        const QString c = QString::fromLatin1(t.data(), t.size());
        m_comments.append(c);
        // VBOX firmware notes the GPS-UTC it applied: "GPS Time offset by -15 seconds".
        static const QRegularExpression re(
            QStringLiteral("GPS\\s+Time\\s+offset\\s+by\\s+([-+]?\\d+)\\s+seconds"),
            QRegularExpression::CaseInsensitiveOption);
        const auto m = re.match(c);
        if (m.hasMatch())
            m_leapSeconds = -m.captured(1).toInt();
        break;
    }
    case Section::ColumnNames:
        setColumns(t);
        break;
    case Section::Data:
    case Section::Units:
    case Section::Other:
        break;
    }
}

void VboDecoder::setColumns(QByteArrayView text)
{
    m_cSats = m_cTime = m_cLat = m_cLon = m_cVel = m_cHead = m_cHeight = m_cEvent = m_cSolution = -1;
    m_channels.clear();
    // [channel units] lists the units of the last channels of [header] (the non-standard ones,
    // Racelogic's VBO file structure), the blank line closing the section aside.
    while (!m_units.isEmpty() && m_units.back().isEmpty())
        m_units.removeLast();
    struct Unread {
        int column;
        QString name;
    };
    std::vector<Unread> unread;
    int index = 0;
    qsizetype i = 0;
    const qsizetype n = text.size();
    while (i < n) {
        while (i < n && isBlank(text[i]))
            ++i;
        if (i >= n)
            break;
        qsizetype j = i;
        while (j < n && !isBlank(text[j]))
            ++j;
        const QByteArray name = text.sliced(i, j - i).toByteArray().toLower();
        auto set = [&](int &col) {
            if (col < 0) // a duplicated column name: the first one wins
                col = index;
        };
        if (name == "sats" || name == "satellites")
            set(m_cSats);
        else if (name == "time")
            set(m_cTime);
        else if (name == "lat" || name == "latitude")
            set(m_cLat);
        else if (name == "long" || name == "longitude")
            set(m_cLon);
        else if (name == "velocity" || name == "speed")
            set(m_cVel);
        else if (name == "heading")
            set(m_cHead);
        else if (name == "height" || name == "altitude")
            set(m_cHeight);
        else if (name == "event-1" || name == "event1" || name == "event_1" || name == "event_1_time")
            set(m_cEvent);
        else if (name == "solution_type" || name == "solutiontype")
            set(m_cSolution);
        else
            unread.push_back({index, QString::fromUtf8(text.sliced(i, j - i))});
        ++index;
        i = j;
    }
    m_columnCount = index;
    // Every column not read into epochs is kept as a channel (a trigger by channel).
    const qsizetype unitBase = m_headerNames.size() - m_units.size();
    for (const Unread &u : unread) {
        const qsizetype k = u.column - unitBase;
        const bool sameCount = m_headerNames.size() == index;
        const QString unit = sameCount && k >= 0 && k < m_units.size() ? m_units[k] : QString();
        m_channels.addColumn(u.column, u.name,
                             unit == QLatin1String("(null)") ? QString() : unit);
    }
}

void VboDecoder::dataLine(QByteArrayView text, qint64 lineNo, qint64 offset)
{
    if (text.trimmed().isEmpty())
        return;
    ++m_dataRows;
    if (m_cTime < 0 || m_cLat < 0 || m_cLon < 0) {
        if (m_dataRows == 1)
            m_warnings.push_back(Warning::coded(lineNo, offset, MessageCode::WarnVboColumns));
        ++m_rejected;
        return;
    }
    // Tokenise without allocation.
    const char *tb[kMaxColumns];
    const char *te[kMaxColumns];
    int count = 0;
    const char *p = text.data();
    const char *end = p + text.size();
    while (p < end && count < kMaxColumns) {
        while (p < end && isBlank(*p))
            ++p;
        if (p >= end)
            break;
        const char *s = p;
        while (p < end && !isBlank(*p))
            ++p;
        tb[count] = s;
        te[count] = p;
        ++count;
    }
    auto col = [&](int c) { return c >= 0 && c < count ? number(tb[c], te[c]) : kNaN; };

    const qint64 tod = m_cTime < count ? parseHhmmssNs(tb[m_cTime], te[m_cTime]) : -1;
    const double latMin = col(m_cLat);
    const double lonMin = col(m_cLon);
    if (tod < 0 || !std::isfinite(latMin) || !std::isfinite(lonMin)) {
        ++m_rejected;
        if (m_warnings.size() < size_t(m_options.maxWarnings))
            m_warnings.push_back(Warning::coded(lineNo, offset, MessageCode::WarnVboRowRejected,
                                                {QString::number(count),
                                                 QString::number(m_columnCount)}));
        return;
    }
    if (m_lastTodNs >= 0 && tod < m_lastTodNs - kNsPerDay / 2)
        ++m_dayWraps;
    m_lastTodNs = tod;
    const qint64 utcNs = qint64(m_dayWraps) * kNsPerDay + tod;
    qint64 timeNs = 0;
    if (m_haveDate)
        timeNs = gpsNsFromUtc(CalendarDate{m_year, m_month, m_day}, utcNs, m_leapSeconds);
    else
        timeNs = utcNs + qint64(m_leapSeconds.value_or(kCurrentLeapSeconds)) * kNsPerS;

    GnssEpoch e;
    e.timeS = double(timeNs) * 1e-9;
    // VBO lat/long are minutes; long is positive West (receiver-formats.md section 5).
    e.latDeg = latMin / 60.0;
    e.lonDeg = -lonMin / 60.0;
    e.heightM = col(m_cHeight);
    const double vel = col(m_cVel);
    if (std::isfinite(vel))
        e.speedMps = m_velocityKnots ? vel * (1852.0 / 3600.0) : vel / 3.6;
    const double head = col(m_cHead);
    if (std::isfinite(head)) {
        e.headingDeg = head;
        e.headingSource = HeadingSource::CourseOverGround; // VBOX heading = GPS velocity direction
    }
    const double satsRaw = col(m_cSats);
    bool trigger = false;
    bool dgps = false;
    // The sats column is one byte: satellites in bits 0-5, brake trigger 64, DGPS 128. A value
    // outside it is not a sats field (and would not fit an int): the epoch has no count.
    if (std::isfinite(satsRaw) && satsRaw >= 0 && satsRaw < 256) {
        const int s = int(satsRaw);
        trigger = (s & 64) != 0;
        dgps = (s & 128) != 0;
        e.satellites = qint16(s & 63);
    }
    if (const std::optional<int> f = vbox::fixOfSolutionType(col(m_cSolution)))
        e.fixQuality = qint8(*f);
    else if (dgps)
        e.fixQuality = fix::kDifferential;
    else
        e.fixQuality = e.satellites > 0 ? fix::kAutonomous : fix::kNone;
    e.sourceLine = lineNo;
    e.sourceOffset = offset;

    if (trigger && !m_prevTrigger) {
        EventMark m;
        m.channel = 1;
        m.sourceLine = lineNo;
        m.sourceOffset = offset;
        // event-1 counts back from this sample to the trigger edge (vbox_common.h).
        const vbox::EventTime t = vbox::eventTime(e.timeS, col(m_cEvent));
        m.timeS = t.timeS;
        if (!t.fits && m_warnings.size() < size_t(m_options.maxWarnings))
            m_warnings.push_back(t.warning("VBO", lineNo, offset));
        m_events.push_back(m);
    }
    m_prevTrigger = trigger;
    m_channels.row(e.timeS, col);
    m_epochs.push_back(e);
}

std::vector<GnssEpoch> VboDecoder::takeEpochs()
{
    std::vector<GnssEpoch> out = takeSince(m_epochs, m_taken);
    toEnuLive(m_liveFrame, out, m_options.base);
    return out;
}

std::vector<EventMark> VboDecoder::takeEvents()
{
    return takeSince(m_events, m_eventsTaken);
}

Result<RecordedRun> VboDecoder::finish()
{
    if (!m_partial.isEmpty()) {
        ++m_lineNo;
        line(m_partial, m_lineNo, m_offset);
        m_offset += m_partial.size();
        m_partial.clear();
    }
    if (m_section != Section::Data && m_epochs.empty())
        return Error::coded(ErrorCode::Format, MessageCode::VboNoDataSection,
                            {QString::number(m_lineNo)}, m_lineNo);
    if (m_epochs.empty())
        return Error::coded(ErrorCode::NoData, MessageCode::VboNoDataRow,
                            {QString::number(m_rejected)}, m_lineNo);
    RecordedRun run;
    run.epochs = std::move(m_epochs);
    EpochAssembler::sortAndMergeEpochs(run.epochs);
    run.pedalEvents = std::move(m_events);
    run.absoluteTime = m_haveDate;
    run.format = formatName();
    run.comments = m_comments;
    run.receiver = vbox::identityFromVboComments(m_comments);
    run.channels = m_channels.take();
    run.warnings = std::move(m_warnings);
    run.rejectedMessages = m_rejected;
    if (!m_haveDate)
        run.warnings.push_back(
            Warning::coded(-1, -1, MessageCode::WarnFileNoDate, {QStringLiteral("VBO")}));
    applyLocalFrame(run, m_options.base);
    return run;
}

} // namespace brakelab::core::formats
