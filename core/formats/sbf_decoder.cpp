// SPDX-License-Identifier: GPL-3.0-or-later
// probeSbf and handleSbfFrame: Septentrio SBF blocks -> EpochParts / pedal events (contract:
// message_handlers.h). Field offsets are from the block start (sync = 0), as the reference
// guides list them after the 8-byte header and the TOW/WNc time stamp.
#include "core/formats/sbf_decoder.h"

#include "core/formats/frame_protocol.h"
#include "core/formats/gnss_time.h"
#include "core/formats/le_reader.h"
#include "core/formats/message_handlers.h"

#include <GeographicLib/Geocentric.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace brakelab::core::formats {

namespace {
/// CRC-16-CCITT (polynomial 0x1021, MSB first) of every byte value: one lookup per byte
/// instead of eight shifts (the bitwise loop was half of an SBF log's decoding time).
constexpr std::array<quint16, 256> kCrc16Table = [] {
    std::array<quint16, 256> t{};
    for (int b = 0; b < 256; ++b) {
        quint16 crc = quint16(b << 8);
        for (int k = 0; k < 8; ++k)
            crc = (crc & 0x8000) ? quint16((crc << 1) ^ 0x1021) : quint16(crc << 1);
        t[std::size_t(b)] = crc;
    }
    return t;
}();
} // namespace

quint16 sbfCrc16(QByteArrayView bytes)
{
    quint16 crc = 0;
    for (const char ch : bytes)
        crc = quint16((crc << 8) ^ kCrc16Table[std::size_t(((crc >> 8) ^ quint8(ch)) & 0xFF)]);
    return crc;
}

FrameStep probeSbf(const FrameProbe &in, FrameMatch &out)
{
    out.kind = FrameKind::Sbf;
    out.rej.kind = FrameKind::Sbf;
    if (in.avail < sbf::kHeaderBytes)
        return FrameStep::NeedMore;
    const LeReader r(QByteArrayView(in.p, sbf::kHeaderBytes));
    const qint64 length = r.u2(6);
    if (length < sbf::kTimeBytes || length % 4 != 0) {
        out.rej.reason = RejectReason::Malformed;
        out.rej.length = sbf::kHeaderBytes;
        return FrameStep::Reject;
    }
    if (length > sbf::kMaxBlockBytes) {
        out.rej.reason = RejectReason::TooLong;
        out.rej.length = sbf::kHeaderBytes;
        return FrameStep::Reject;
    }
    if (in.avail < length)
        return FrameStep::NeedMore;
    if (sbfCrc16(QByteArrayView(in.p + 4, length - 4)) != r.u2(2)) {
        out.rej.reason = RejectReason::BadChecksum;
        out.rej.length = length;
        return FrameStep::Reject;
    }
    out.len = length;
    out.frameBytes = length;
    return FrameStep::Frame;
}

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr quint32 kTowDoNotUse = 4294967295u;
constexpr quint16 kWncDoNotUse = 65535;
constexpr quint32 kMsPerWeek = 604800000u;
constexpr int kMaxWeek = 10000;

/// A float field that is neither the do-not-use value nor garbage.
bool usable(double v) { return std::isfinite(v) && v > -1e10; }

/// State kept between blocks (DecodeContext::stateSlot).
struct SbfState {
    bool setupSeen = false;
    bool clockBiasWarned = false;
};

SbfState &stateOf(DecodeContext &ctx)
{
    std::shared_ptr<void> &slot = ctx.stateSlot<SbfState>();
    if (!slot)
        slot = std::make_shared<SbfState>();
    return *static_cast<SbfState *>(slot.get());
}

/// GGA quality of a PVT Mode type (bits 0-3), receiver-formats.md section 0.
int fixQualityOf(int type)
{
    switch (type) {
    case 0: return fix::kNone;
    case 1: return fix::kAutonomous;
    case 2: return fix::kDifferential;
    case 3: return fix::kManual;      // fixed location (static position entered)
    case 4: return fix::kRtkFixed;
    case 5: return fix::kRtkFloat;
    case 6: return fix::kDifferential; // SBAS aided
    case 7: return fix::kRtkFixed;    // moving-base RTK fixed
    case 8: return fix::kRtkFloat;    // moving-base RTK float
    case 10: return fix::kDifferential; // PPP
    default: return fix::kAutonomous;
    }
}

/// The arguments of MessageCode::RejectTooShort after the protocol.
QStringList tooShort(const char *name, qsizetype got, qsizetype need)
{
    return {QLatin1String(name), QString::number(got), QString::number(need)};
}

EpochPart basePart(const Frame &frame, qint64 timeNs)
{
    EpochPart part;
    part.timeNs = timeNs;
    part.sourceLine = frame.line;
    part.sourceOffset = frame.offset;
    return part;
}

/// The position and horizontal velocity of a PVT block: PVTGeodetic gives them as latitude,
/// longitude, height (rad, rad, m) and north/east velocity; PVTCartesian as WGS-84 ECEF X, Y, Z
/// and ECEF velocity (m, m/s), turned here to geodetic and to east/north at the position. Both
/// blocks have the same layout apart from that (Septentrio reference guides: the fields at 16-55).
struct PvtGeometry {
    double latDeg = kNaN, lonDeg = kNaN, heightM = kNaN;
    double vnMps = kNaN, veMps = kNaN;
};

PvtGeometry geodeticGeometry(const LeReader &r)
{
    PvtGeometry g;
    const double lat = r.f8(16), lon = r.f8(24), h = r.f8(32);
    if (usable(lat) && usable(lon) && std::abs(lat) <= std::numbers::pi / 2
        && std::abs(lon) <= 2 * std::numbers::pi) {
        g.latDeg = lat * kRadToDeg;
        g.lonDeg = lon * kRadToDeg;
        g.heightM = usable(h) ? h : kNaN;
    }
    if (const double vn = r.f4(44), ve = r.f4(48); usable(vn) && usable(ve)) {
        g.vnMps = vn;
        g.veMps = ve;
    }
    return g;
}

PvtGeometry cartesianGeometry(const LeReader &r)
{
    PvtGeometry g;
    const double x = r.f8(16), y = r.f8(24), z = r.f8(32);
    const double radius = std::sqrt(x * x + y * y + z * z);
    // Do-not-use is -2e10; a position off the Earth's surface by more than 100 km is garbage.
    if (!usable(x) || !usable(y) || !usable(z) || radius < 6.25e6 || radius > 6.5e6)
        return g;
    double lat = 0, lon = 0, h = 0;
    GeographicLib::Geocentric::WGS84().Reverse(x, y, z, lat, lon, h);
    g.latDeg = lat;
    g.lonDeg = lon;
    g.heightM = h;
    if (const double vx = r.f4(44), vy = r.f4(48), vz = r.f4(52);
        usable(vx) && usable(vy) && usable(vz)) {
        const double phi = lat / kRadToDeg, lambda = lon / kRadToDeg;
        g.veMps = -std::sin(lambda) * vx + std::cos(lambda) * vy;
        g.vnMps = -std::sin(phi) * std::cos(lambda) * vx - std::sin(phi) * std::sin(lambda) * vy
            + std::cos(phi) * vz;
    }
    return g;
}

void handlePvt(const Frame &frame, const LeReader &r, DecodeContext &ctx, qint64 timeNs,
               bool cartesian)
{
    constexpr qsizetype kMinBytes = 85; // revision 0: up to AlertFlag
    if (frame.bytes.size() < kMinBytes) {
        ctx.reject(frame, MessageCode::RejectTooShort,
                   tooShort(cartesian ? "PVTCartesian" : "PVTGeodetic", frame.bytes.size(), kMinBytes));
        return;
    }
    const int type = r.u1(14) & 0x0F;
    const bool error = r.u1(15) != 0;
    EpochPart part = basePart(frame, timeNs);
    part.fixQuality = error ? fix::kNone : fixQualityOf(type);
    part.fixRank = rank::kFixBinary;
    if (const quint8 nrSv = r.u1(74); nrSv != 255)
        part.satellites = nrSv;
    if (part.fixQuality != fix::kNone) {
        const PvtGeometry g = cartesian ? cartesianGeometry(r) : geodeticGeometry(r);
        if (std::isfinite(g.latDeg)) {
            part.latDeg = g.latDeg;
            part.lonDeg = g.lonDeg;
            part.heightM = g.heightM;
            part.positionRank = rank::kOrdinary;
        }
        if (std::isfinite(g.vnMps)) {
            part.speedMps = std::hypot(g.vnMps, g.veMps);
            part.speedRank = rank::kSpeedBinary;
        }
        if (const double cog = r.f4(56); usable(cog))
            part.courseDeg = cog;
        // SignalInfo @80: bit i set = signal type i used in this solution.
        if (const quint32 used = r.u4(80); used != 0xFFFFFFFFu)
            for (int sig = 0; sig < 32; ++sig) {
                Gnss gnss;
                Band band;
                if ((used >> sig & 1u) && sbfSignal(sig, gnss, band))
                    ctx.signalsUsed.add(gnss, band);
            }
        if (const quint16 age = r.u2(78);
            age != 65535 && part.fixQuality >= fix::kDifferential && part.fixQuality <= fix::kRtkFloat)
            part.correctionAgeS = float(age * 0.01);
        if (frame.bytes.size() >= 94) { // revision 2: HAccuracy, VAccuracy (cm)
            if (const quint16 ha = r.u2(90); ha != 65535)
                part.hAccM = float(ha * 0.01);
            if (const quint16 va = r.u2(92); va != 65535)
                part.vAccM = float(va * 0.01);
        }
    }
    ctx.assembler.add(part);
    ctx.used(frame);
}

void handleAttEuler(const Frame &frame, const LeReader &r, DecodeContext &ctx, qint64 timeNs)
{
    constexpr qsizetype kMinBytes = 24; // up to Heading
    if (frame.bytes.size() < kMinBytes) {
        ctx.reject(frame, MessageCode::RejectTooShort, tooShort("AttEuler", frame.bytes.size(), kMinBytes));
        return;
    }
    const double heading = r.f4(20);
    if (r.u1(15) != 0 || r.u2(16) == 0 || !usable(heading) || heading < -360.0 || heading > 720.0) {
        ++ctx.ignoredMessages; // no attitude this epoch
        return;
    }
    EpochPart part = basePart(frame, timeNs);
    part.trueHeadingDeg = std::fmod(heading + 360.0, 360.0);
    ctx.assembler.add(part);
    ctx.used(frame);
}

void handleExtEvent(const Frame &frame, const LeReader &r, DecodeContext &ctx, SbfState &st,
                    qint64 timeNs)
{
    constexpr qsizetype kMinBytes = 28; // up to RxClkBias
    if (frame.bytes.size() < kMinBytes) {
        ctx.reject(frame, MessageCode::RejectTooShort, tooShort("ExtEvent", frame.bytes.size(), kMinBytes));
        return;
    }
    const quint8 source = r.u1(14);
    const double offsetS = r.f4(16);
    double biasS = r.f8(20);
    if (!std::isfinite(offsetS) || std::abs(offsetS) > 1.0) {
        ctx.reject(frame, MessageCode::RejectSbfEventOffset, {argNumber(offsetS)});
        return;
    }
    if (!usable(biasS) || std::abs(biasS) > 1.0) {
        if (!st.clockBiasWarned) {
            st.clockBiasWarned = true;
            ctx.warn(-1, frame.offset, // binary: the offset names it, not a line
                     MessageCode::WarnSbfNoClockBias);
        }
        biasS = 0.0;
    }
    EventMark mark;
    mark.channel = source == 2 ? 2 : 1; // EventA is input 1, EventB input 2
    mark.sourceLine = frame.line;
    mark.sourceOffset = frame.offset;
    // Reference guide, ExtEvent: t_ext,GNSS = TOW / 1000 + Offset - RxClkBias. Offset and bias
    // are applied in ns so the whole-ms TOW keeps its exact value.
    const qint64 ns = timeNs + std::llround((offsetS - biasS) * 1e9);
    mark.timeS = double(ns) / double(kNsPerS);
    ctx.assembler.event(mark);
    ctx.used(frame);
}

/// A fixed-size character field without its trailing NULs and blanks.
QString textField(QByteArrayView block, qsizetype at, qsizetype size)
{
    if (at + size > block.size())
        return {};
    QByteArrayView f = block.sliced(at, size);
    const qsizetype nul = f.indexOf('\0');
    if (nul >= 0)
        f = f.first(nul);
    return QString::fromLatin1(f).trimmed();
}

void handleReceiverSetup(const Frame &frame, DecodeContext &ctx, SbfState &st)
{
    if (frame.bytes.size() < 216) { // up to RxVersion
        ctx.reject(frame, MessageCode::RejectTooShort, tooShort("ReceiverSetup", frame.bytes.size(), 216));
        return;
    }
    if (st.setupSeen) {
        ctx.cutSensitive = true;
        ++ctx.ignoredMessages; // the same setup repeated
        return;
    }
    st.setupSeen = true;
    ctx.cutSensitive = true; // which setup block is the first depends on where a stream is cut
    const QByteArrayView b = frame.bytes;
    // Offsets from the block start (reference guide, ReceiverSetup): MarkerName @16,
    // MarkerNumber @76, Observer @96, Agency @116, RxSerialNumber @156, RxName @176,
    // RxVersion @196, AntSerialNbr @216, AntType @236, deltaH/E/N @256, MarkerType @268
    // (revision 1), GNSSFWVersion @288 (revision 2), ProductName @328 (revision 3).
    const QString product = textField(b, 328, 40);
    const QString name = textField(b, 176, 20);
    const QString serial = textField(b, 156, 20);
    const QString firmware = textField(b, 196, 20);
    const QString gnssFirmware = textField(b, 288, 40);
    const QString marker = textField(b, 16, 60);
    const struct {
        const char *label;
        const QString &value;
    } fields[] = {
        {"product", product},        {"receiver", name},   {"serial", serial},
        {"firmware", firmware},      {"GNSS firmware", gnssFirmware}, {"marker", marker},
    };
    for (const auto &f : fields)
        if (!f.value.isEmpty())
            ctx.comments.append(QStringLiteral("Septentrio %1 %2").arg(QLatin1StringView(f.label), f.value));
    ReceiverIdentity id;
    id.vendor = QStringLiteral("Septentrio");
    id.model = product.isEmpty() ? name : product;
    id.serial = serial;
    id.firmware = firmware;
    ctx.receiver.merge(id);
    ctx.used(frame);
}

} // namespace

void handleSbfFrame(const Frame &frame, DecodeContext &ctx)
{
    SbfState &st = stateOf(ctx);
    const QByteArrayView b = frame.bytes;
    const LeReader r(b);
    if (b.size() < sbf::kTimeBytes || r.u2(6) != b.size()) {
        ctx.reject(frame, MessageCode::RejectBlockLength,
                   {QString::number(r.u2(6)), QString::number(b.size())});
        return;
    }
    const quint16 number = r.u2(4) & 0x1FFF;
    const quint32 tow = r.u4(8);
    const quint16 wnc = r.u2(12);
    if (number == sbf::kReceiverSetup)
        return handleReceiverSetup(frame, ctx, st);
    if (number != sbf::kPvtGeodetic && number != sbf::kPvtCartesian && number != sbf::kAttEuler
        && number != sbf::kExtEvent && number != sbf::kReceiverTime) {
        ++ctx.ignoredMessages; // measurements, status, navigation data ...
        return;
    }
    if (number == sbf::kReceiverTime) {
        // DeltaLS @20 (i1, s; do-not-use -128): GPS - UTC.
        if (b.size() >= 22 && r.i1(20) != -128 && r.i1(20) >= 0 && r.i1(20) < 64)
            ctx.leapSeconds = r.i1(20);
        ++ctx.ignoredMessages;
        return;
    }
    if (tow == kTowDoNotUse || wnc == kWncDoNotUse) {
        ++ctx.ignoredMessages; // not time-tagged yet (first seconds after start-up)
        return;
    }
    if (tow >= kMsPerWeek || wnc >= kMaxWeek) {
        ctx.reject(frame, MessageCode::RejectTimeStamp, {QString::number(wnc), QString::number(tow)});
        return;
    }
    const qint64 timeNs = gpsNsFromWeekTowMs(wnc, tow);
    ctx.noteAbsoluteGpsTime(timeNs);
    switch (number) {
    case sbf::kPvtGeodetic: return handlePvt(frame, r, ctx, timeNs, false);
    case sbf::kPvtCartesian: return handlePvt(frame, r, ctx, timeNs, true);
    case sbf::kAttEuler: return handleAttEuler(frame, r, ctx, timeNs);
    case sbf::kExtEvent: return handleExtEvent(frame, r, ctx, st, timeNs);
    default: break;
    }
}

} // namespace brakelab::core::formats
