// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/csv_run.h"

#include "core/formats/channel_collector.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

namespace brakelab::core::formats {

namespace {

constexpr double kKmh = 1.0 / 3.6;

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

/// Parses a finite double; false for empty, NaN, inf or garbage.
bool parseNumber(std::string_view s, double &out)
{
    s = trim(s);
    if (s.empty())
        return false;
    if (s.front() == '+')
        s.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

template<typename F>
void splitFields(std::string_view line, F &&f)
{
    std::size_t pos = 0;
    int index = 0;
    while (true) {
        const std::size_t comma = line.find(',', pos);
        f(index++, trim(line.substr(pos, comma == std::string_view::npos ? line.npos : comma - pos)));
        if (comma == std::string_view::npos)
            break;
        pos = comma + 1;
    }
}

QString q(std::string_view s)
{
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

enum Column { kTime, kEast, kNorth, kUp, kSpeed, kHeading, kFix, kLat, kLon, kHeight, kHeadingSrc,
              kSats, kColumnCount };
constexpr std::array<std::string_view, kColumnCount> kNames = {
    "time_s", "east_m", "north_m", "up_m", "speed_kmh", "heading_deg", "fix",
    "lat_deg", "lon_deg", "height_m", "heading_source", "satellites"};
constexpr int kRequired = 5; // time .. speed

} // namespace

bool looksLikeRunCsv(QByteArrayView head)
{
    return head.startsWith("# brakelab-run") || head.startsWith("\xEF\xBB\xBF# brakelab-run");
}

Result<RecordedRun> readRunCsv(QByteArrayView data, const QString &sourcePath)
{
    RecordedRun run;
    run.sourcePath = sourcePath;
    run.format = QStringLiteral("csv");
    std::string_view text(data.data(), std::size_t(data.size()));
    if (text.starts_with("\xEF\xBB\xBF"))
        text.remove_prefix(3);

    std::array<int, kColumnCount> col;
    col.fill(-1);
    bool haveHeader = false;
    bool haveMagic = false;
    qint64 lineNo = 0;
    qint64 skippedRows = 0;
    std::size_t pos = 0;
    const std::size_t size = text.size();
    std::array<std::string_view, 64> fields{};
    ChannelCollector channels; // the columns not read into epochs (docs/run-csv.md)

    while (pos < size) {
        const std::size_t nl = text.find('\n', pos);
        const std::size_t lineEnd = nl == std::string_view::npos ? size : nl;
        const qint64 offset = qint64(pos);
        std::string_view line = trim(text.substr(pos, lineEnd - pos));
        pos = lineEnd + 1;
        ++lineNo;
        if (line.empty())
            continue;
        if (line.front() == '#') {
            std::string_view body = trim(line.substr(1));
            if (body.starts_with("brakelab-run")) {
                haveMagic = true;
                const std::string_view version = trim(body.substr(12));
                if (version != "1")
                    return Error::coded(ErrorCode::Format, MessageCode::CsvVersion, {q(version)},
                                        lineNo, offset);
            } else if (body.starts_with("pedal,")) {
                double t = 0;
                if (!parseNumber(body.substr(6), t))
                    return Error::coded(ErrorCode::Format, MessageCode::CsvPedalLine, {q(line)},
                                        lineNo, offset);
                run.pedalEvents.push_back({t, 1, lineNo, offset});
            } else if (body.starts_with("origin,")) {
                double v[3] = {};
                int count = 0;
                bool bad = false;
                splitFields(body.substr(7), [&](int i, std::string_view f) {
                    if (i < 3)
                        bad = bad || !parseNumber(f, v[i]);
                    count = i + 1;
                });
                if (bad || count != 3)
                    return Error::coded(ErrorCode::Format, MessageCode::CsvOriginLine, {q(line)},
                                        lineNo, offset);
                run.origin = {v[0], v[1], v[2]};
                run.originSource = OriginSource::File;
            } else {
                run.comments << q(body);
            }
            continue;
        }
        if (!haveHeader) {
            if (!haveMagic)
                return Error::coded(ErrorCode::Format, MessageCode::CsvNoMagic, {}, lineNo,
                                    offset);
            std::vector<std::pair<int, std::string_view>> others;
            splitFields(line, [&](int i, std::string_view f) {
                bool known = false;
                for (int c = 0; c < kColumnCount; ++c)
                    if (f == kNames[std::size_t(c)]) {
                        known = true;
                        if (col[std::size_t(c)] < 0)
                            col[std::size_t(c)] = i;
                    }
                if (!known && !f.empty() && i < int(fields.size()))
                    others.push_back({i, f});
            });
            for (const auto &[i, f] : others)
                channels.addColumn(i, q(f), QString());
            for (int c = 0; c < kRequired; ++c)
                if (col[std::size_t(c)] < 0)
                    return Error::coded(ErrorCode::Format, MessageCode::CsvMissingColumn,
                                        {q(kNames[std::size_t(c)])}, lineNo, offset);
            haveHeader = true;
            continue;
        }
        int count = 0;
        splitFields(line, [&](int i, std::string_view f) {
            if (i < int(fields.size()))
                fields[std::size_t(i)] = f;
            count = i + 1;
        });
        auto field = [&](Column c) -> std::string_view {
            const int i = col[std::size_t(c)];
            return i >= 0 && i < count && i < int(fields.size()) ? fields[std::size_t(i)]
                                                                  : std::string_view();
        };
        GnssEpoch ep;
        ep.sourceLine = lineNo;
        ep.sourceOffset = offset;
        double v[kRequired];
        int bad = -1;
        for (int c = 0; c < kRequired && bad < 0; ++c)
            if (!parseNumber(field(Column(c)), v[c]))
                bad = c;
        if (bad >= 0) {
            if (skippedRows++ < 20)
                run.warnings.push_back(Warning::coded(lineNo, offset, MessageCode::WarnCsvRowInvalid,
                                                      {q(kNames[std::size_t(bad)])}));
            continue;
        }
        ep.timeS = v[kTime];
        ep.eastM = v[kEast];
        ep.northM = v[kNorth];
        ep.upM = v[kUp];
        ep.speedMps = v[kSpeed] * kKmh;
        double x = 0;
        if (parseNumber(field(kHeading), x)) {
            ep.headingDeg = x;
            ep.headingSource = field(kHeadingSrc) == "cog" ? HeadingSource::CourseOverGround
                                                           : HeadingSource::DualAntenna;
        }
        if (parseNumber(field(kFix), x))
            ep.fixQuality = qint8(x);
        if (parseNumber(field(kSats), x))
            ep.satellites = qint16(x);
        if (parseNumber(field(kLat), x))
            ep.latDeg = x;
        if (parseNumber(field(kLon), x))
            ep.lonDeg = x;
        if (parseNumber(field(kHeight), x))
            ep.heightM = x;
        if (!run.epochs.empty()) {
            const GnssEpoch &prev = run.epochs.back();
            if (ep.timeS < prev.timeS)
                return Error::coded(ErrorCode::Format, MessageCode::CsvTimeBackwards,
                                    {QString::number(ep.timeS, 'f', 4),
                                     QString::number(prev.timeS, 'f', 4),
                                     QString::number(prev.sourceLine)},
                                    lineNo, offset);
            if (ep.timeS == prev.timeS) {
                if (skippedRows++ < 20)
                    run.warnings.push_back(Warning::coded(
                        lineNo, offset, MessageCode::WarnCsvRowDuplicate,
                        {QString::number(ep.timeS, 'f', 4), QString::number(prev.sourceLine)}));
                continue;
            }
        }
        channels.row(ep.timeS, [&](int i) {
            double y = kNaN;
            return i < count && parseNumber(fields[std::size_t(i)], y) ? y : kNaN;
        });
        run.epochs.push_back(ep);
    }
    run.channels = channels.take();
    if (!haveHeader)
        return Error::coded(ErrorCode::Format,
                            haveMagic ? MessageCode::CsvNoHeader : MessageCode::CsvEmpty, {},
                            lineNo);
    if (skippedRows > 20)
        run.warnings.push_back(
            Warning::coded(-1, -1, MessageCode::WarnRowsSkipped, {QString::number(skippedRows)}));
    run.rejectedMessages = skippedRows;
    if (run.epochs.empty())
        return Error::coded(ErrorCode::NoData, MessageCode::CsvNoDataRow, {}, lineNo);
    run.absoluteTime = run.epochs.front().timeS > 2.0 * 604800.0;
    return run;
}

QByteArray writeRunCsv(const RecordedRun &run, bool geodetic)
{
    QByteArray out;
    out.reserve(qsizetype(run.epochs.size()) * (geodetic ? 110 : 70) + 256);
    out += "# brakelab-run 1\n";
    if (geodetic && run.origin.valid())
        out += QStringLiteral("# origin,%1,%2,%3\n")
                   .arg(run.origin.latDeg, 0, 'f', 9)
                   .arg(run.origin.lonDeg, 0, 'f', 9)
                   .arg(run.origin.heightM, 0, 'f', 4)
                   .toUtf8();
    for (const QString &c : run.comments)
        out += "# " + c.toUtf8() + '\n';
    for (const EventMark &ev : run.pedalEvents)
        out += "# pedal," + QByteArray::number(ev.timeS, 'f', 6) + '\n';
    out += "time_s,east_m,north_m,up_m,speed_kmh,heading_deg,fix";
    out += geodetic ? ",lat_deg,lon_deg,height_m,heading_source" : ",heading_source";
    // The further channels, at the epochs' times (a sample at another time is not written; a
    // name that is not a plain column name, or one of the columns above, neither).
    std::vector<const LoggedChannel *> channels;
    for (const LoggedChannel &ch : run.channels) {
        const std::string name = ch.name.toStdString();
        const bool plain = !ch.name.isEmpty() && !ch.name.contains(QLatin1Char(','))
            && !ch.name.startsWith(QLatin1Char('#')) && ch.name.trimmed() == ch.name
            && std::find(kNames.begin(), kNames.end(), std::string_view(name)) == kNames.end();
        if (plain && channels.size() < 32) {
            channels.push_back(&ch);
            out += ',' + ch.name.toUtf8();
        }
    }
    out += '\n';
    std::vector<std::size_t> next(channels.size(), 0);
    char buf[64];
    auto num = [&](double v, int decimals) {
        if (!std::isfinite(v))
            return;
        const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
        out.append(buf, qsizetype(r.ptr - buf));
    };
    for (const GnssEpoch &e : run.epochs) {
        num(e.timeS, 4);
        out += ',';
        num(e.eastM, 4);
        out += ',';
        num(e.northM, 4);
        out += ',';
        num(e.upM, 4);
        out += ',';
        num(e.speedMps * 3.6, 4);
        out += ',';
        num(e.headingDeg, 4);
        out += ',';
        out += QByteArray::number(e.fixQuality);
        if (geodetic) {
            out += ',';
            num(e.latDeg, 10);
            out += ',';
            num(e.lonDeg, 10);
            out += ',';
            num(e.heightM, 4);
        }
        out += ',';
        if (std::isfinite(e.headingDeg))
            out += e.headingSource == HeadingSource::CourseOverGround ? "cog" : "dual";
        for (std::size_t k = 0; k < channels.size(); ++k) {
            out += ',';
            const LoggedChannel &ch = *channels[k];
            std::size_t &i = next[k];
            while (i < ch.timeS.size() && ch.timeS[i] < e.timeS)
                ++i;
            if (i < ch.timeS.size() && ch.timeS[i] == e.timeS && i < ch.values.size()
                && std::isfinite(ch.values[i])) {
                const auto r = std::to_chars(buf, buf + sizeof buf, ch.values[i]);
                out.append(buf, qsizetype(r.ptr - buf));
            }
        }
        out += '\n';
    }
    return out;
}

} // namespace brakelab::core::formats
