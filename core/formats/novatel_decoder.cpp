// SPDX-License-Identifier: GPL-3.0-or-later
// handleNovatelAsciiFrame / handleNovatelBinaryFrame: NovAtel OEM7 and Unicore logs ->
// EpochParts / pedal events (contract: message_handlers.h).
#include "core/formats/novatel_decoder.h"

#include "core/formats/gnss_time.h"
#include "core/formats/message_handlers.h"
#include "core/formats/novatel_messages.h"
#include "core/formats/unicore_messages.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace brakelab::core::formats {

namespace {

inline constexpr int kMarkInputs = 4;
/// MARKxTIME and MARKxPOS of one mark must agree to this (both are the same leading edge).
inline constexpr qint64 kMarkCrossCheckNs = 1 * kNsPerMs;
/// A MARKxPOS this close to a MARKxTIME belongs to the same mark.
inline constexpr qint64 kMarkPairWindowNs = 1 * kNsPerS;

struct MarkInput {
    qint64 lastTimeNs = -1; ///< last MARKxTIME event, GPS ns
    bool timePaired = false;
    qint64 lastPosNs = -1; ///< last MARKxPOS header time
    bool posPaired = false;
    bool anyMarkTime = false;
    std::vector<EventMark> posEvents; ///< MARKxPOS times, used only without any MARKxTIME
};

/// Protocol state kept between frames (DecodeContext::stateSlot).
struct NovatelState {
    std::array<MarkInput, kMarkInputs + 1> marks; ///< index = input 1..4
};

NovatelState &stateOf(DecodeContext &ctx)
{
    std::shared_ptr<void> &slot = ctx.stateSlot<NovatelState>();
    if (!slot) {
        slot = std::make_shared<NovatelState>();
        ctx.finishHooks.push_back([](DecodeContext &c) {
            auto *s = c.stateIf<NovatelState>();
            if (!s)
                return;
            for (int ch = 1; ch <= kMarkInputs; ++ch) {
                MarkInput &in = s->marks[ch];
                if (in.anyMarkTime || in.posEvents.empty())
                    continue;
                c.warn(in.posEvents.front().sourceLine, in.posEvents.front().sourceOffset,
                       MessageCode::WarnNovatelMarkFromPos, {QString::number(ch)});
                for (const EventMark &m : in.posEvents)
                    c.assembler.event(m);
                in.posEvents.clear();
            }
        });
    }
    return *static_cast<NovatelState *>(slot.get());
}

/// Header time on the GPS timeline, ns (headers carry whole milliseconds).
qint64 headerGpsNs(const NovatelHeader &h)
{
    qint64 week = qint64(h.week);
    if (h.timeRef == NovatelTimeRef::Bds && week < novatel::kBdsWeekOffset)
        week += novatel::kBdsWeekOffset; // a BDT week number (see NovatelHeader::gpsTimeS)
    const qint64 ns = week * kNsPerWeek + std::llround(h.towS * 1000.0) * kNsPerMs;
    return h.timeRef == NovatelTimeRef::Bds ? gpsNsFromBdsNs(ns) : ns;
}

const char *kindText(const Frame &frame)
{
    switch (frame.kind) {
    case FrameKind::UnicoreBinary:
        return "Unicore binary";
    case FrameKind::NovatelBinary:
        return "NovAtel binary";
    default:
        return "NovAtel ASCII";
    }
}

/// One log: its header and body, ASCII text or binary bytes.
struct Log {
    const Frame &frame;
    const NovatelHeader &header;
    QByteArrayView body;
    bool binary = false;
};

EpochPart basePart(const Log &log, qint64 timeNs)
{
    EpochPart part;
    part.timeNs = timeNs;
    part.sourceLine = log.frame.line;
    part.sourceOffset = log.frame.offset;
    return part;
}

void rejectBody(const Log &log, DecodeContext &ctx, const char *what)
{
    // DecodeContext::reject prefixes the frame kind.
    ctx.reject(log.frame, MessageCode::RejectNovatelBody,
               {QLatin1String(what), QString::number(log.header.messageId),
                QString::number(log.body.size())});
}

/// Position part of BESTPOS / BESTNAV.
void addBestPos(const Log &log, DecodeContext &ctx, qint64 timeNs, const NovatelBestPos &m)
{
    EpochPart part = basePart(log, timeNs);
    part.fixQuality = m.fixQuality();
    part.fixRank = rank::kFixBinary;
    if (m.solStatus == novatel::kSolComputed && m.posType != novatel::kPosNone) {
        part.latDeg = m.latDeg;
        part.lonDeg = m.lonDeg;
        part.heightM = m.ellipsoidHeightM(); // hgt is above MSL (docs section 3)
        part.positionRank = rank::kOrdinary;
        part.satellites = m.numSolnSv;
        if (std::isfinite(m.latSigmaM) && std::isfinite(m.lonSigmaM))
            part.hAccM = float(std::hypot(m.latSigmaM, m.lonSigmaM));
        if (std::isfinite(m.hgtSigmaM))
            part.vAccM = float(m.hgtSigmaM);
        if (std::isfinite(m.diffAgeS) && m.diffAgeS > 0.0)
            part.correctionAgeS = float(m.diffAgeS);
    }
    ctx.assembler.add(part);
}

/// Velocity part of BESTVEL / BESTNAV; false when the velocity is not usable.
bool addBestVel(const Log &log, DecodeContext &ctx, qint64 timeNs, const NovatelBestVel &m)
{
    if (m.solStatus != novatel::kSolComputed || !std::isfinite(m.latencyS)
        || std::abs(m.latencyS) > 10.0)
        return false;
    // The velocity is valid `latency` seconds before the header time (BESTVEL log reference).
    EpochPart part = basePart(log, timeNs - std::llround(m.latencyS * double(kNsPerS)));
    part.speedMps = m.horSpeedMps;
    part.speedRank = rank::kSpeedBinary;
    part.courseDeg = m.trkGndDeg;
    ctx.assembler.add(part);
    return true;
}

void handleBestPos(const Log &log, DecodeContext &ctx, qint64 timeNs)
{
    const auto m
        = log.binary ? parseNovatelBestPosBinary(log.body) : parseNovatelBestPosAscii(log.body);
    if (!m)
        return rejectBody(log, ctx, "BESTPOS");
    if (log.header.dialect == NovatelDialect::NovAtel && m->solStatus == novatel::kSolComputed)
        addNovatelSignalMasks(m->galBdsSigMask, m->gpsGloSigMask, ctx.signalsUsed);
    ctx.noteAbsoluteGpsTime(timeNs);
    addBestPos(log, ctx, timeNs, *m);
    ctx.used(log.frame);
}

void handleBestVel(const Log &log, DecodeContext &ctx, qint64 timeNs)
{
    const auto m
        = log.binary ? parseNovatelBestVelBinary(log.body) : parseNovatelBestVelAscii(log.body);
    if (!m)
        return rejectBody(log, ctx, "BESTVEL");
    ctx.noteAbsoluteGpsTime(timeNs);
    if (!addBestVel(log, ctx, timeNs, *m)) {
        ++ctx.ignoredMessages;
        return;
    }
    ctx.used(log.frame);
}

void handleBestNav(const Log &log, DecodeContext &ctx, qint64 timeNs)
{
    const auto m
        = log.binary ? parseUnicoreBestNavBinary(log.body) : parseUnicoreBestNavAscii(log.body);
    if (!m)
        return rejectBody(log, ctx, "BESTNAV");
    ctx.noteAbsoluteGpsTime(timeNs);
    addBestPos(log, ctx, timeNs, m->pos);
    addBestVel(log, ctx, timeNs, m->vel);
    ctx.used(log.frame);
}

void handleHeading(const Log &log, DecodeContext &ctx, qint64 timeNs, bool twoStationIds)
{
    const auto m = log.binary ? parseNovatelHeadingBinary(log.body, twoStationIds)
                              : parseNovatelHeadingAscii(log.body, twoStationIds);
    if (!m)
        return rejectBody(log, ctx, twoStationIds ? "HEADING2" : "HEADING");
    ctx.noteAbsoluteGpsTime(timeNs);
    if (!m->valid() || !std::isfinite(m->headingDeg)) {
        ++ctx.ignoredMessages;
        return;
    }
    EpochPart part = basePart(log, timeNs);
    part.trueHeadingDeg = std::fmod(m->headingDeg + 360.0, 360.0);
    ctx.assembler.add(part);
    ctx.used(log.frame);
}

void handleMarkTime(const Log &log, DecodeContext &ctx, NovatelState &st)
{
    const auto m
        = log.binary ? parseNovatelMarkTimeBinary(log.body) : parseNovatelMarkTimeAscii(log.body);
    if (!m)
        return rejectBody(log, ctx, "MARKxTIME");
    const int ch = novatelMarkChannel(log.header.messageId);
    if (m->week == 0 || m->week >= 10000 || !(m->secondsS >= 0.0 && m->secondsS <= 604801.0)
        || !(std::abs(m->offsetS) < 1000.0)) {
        ctx.reject(log.frame, MessageCode::RejectNovatelMarkTime,
                   {QString::number(ch), QString::number(m->week), argNumber(m->secondsS),
                    argNumber(m->offsetS)});
        return;
    }
    // GPS = receiver seconds - receiver clock offset (MARKxTIME log reference).
    const qint64 ns
        = qint64(m->week) * kNsPerWeek + std::llround((m->secondsS - m->offsetS) * double(kNsPerS));
    if (m->clockStatus != novatel::kClockValid)
        ctx.warn(log.frame.line, log.frame.offset, MessageCode::WarnNovatelMarkClock,
                 {QString::number(ch), QString::number(m->clockStatus)});
    EventMark mark;
    mark.timeS = double(ns) / double(kNsPerS);
    mark.channel = ch;
    mark.sourceLine = log.frame.line;
    mark.sourceOffset = log.frame.offset;
    ctx.assembler.event(mark);

    MarkInput &in = st.marks[ch];
    in.anyMarkTime = true;
    in.lastTimeNs = ns;
    in.timePaired = false;
    if (in.lastPosNs >= 0 && !in.posPaired && std::llabs(in.lastPosNs - ns) < kMarkPairWindowNs) {
        in.posPaired = in.timePaired = true;
        if (std::llabs(in.lastPosNs - ns) > kMarkCrossCheckNs)
            ctx.warn(log.frame.line, log.frame.offset, MessageCode::WarnNovatelMarkTimePos,
                     {QString::number(ch),
                      QString::number(double(ns - in.lastPosNs) / double(kNsPerMs), 'f', 3)});
    }
    ctx.used(log.frame);
}

void handleMarkPos(const Log &log, DecodeContext &ctx, NovatelState &st, qint64 timeNs)
{
    const auto m
        = log.binary ? parseNovatelBestPosBinary(log.body) : parseNovatelBestPosAscii(log.body);
    if (!m)
        return rejectBody(log, ctx, "MARKxPOS");
    ctx.cutSensitive = true; // MARKxPOS pairs with a MARKxTIME that may be in another piece
    const int ch = novatelMarkChannel(log.header.messageId);
    MarkInput &in = st.marks[ch];
    in.lastPosNs = timeNs;
    in.posPaired = false;
    if (in.lastTimeNs >= 0 && !in.timePaired
        && std::llabs(in.lastTimeNs - timeNs) < kMarkPairWindowNs) {
        in.posPaired = in.timePaired = true;
        if (std::llabs(in.lastTimeNs - timeNs) > kMarkCrossCheckNs)
            ctx.warn(log.frame.line, log.frame.offset, MessageCode::WarnNovatelMarkPosTime,
                     {QString::number(ch),
                      QString::number(double(timeNs - in.lastTimeNs) / double(kNsPerMs), 'f', 3)});
    }
    if (!in.anyMarkTime) {
        EventMark mark;
        mark.timeS = double(timeNs) / double(kNsPerS);
        mark.channel = ch;
        mark.sourceLine = log.frame.line;
        mark.sourceOffset = log.frame.offset;
        in.posEvents.push_back(mark);
    }
    ctx.used(log.frame);
}

/// Unicore VERSION: vendor, model, firmware and serial number (PSN) of the receiver.
void handleUnicoreVersion(const Log &log, DecodeContext &ctx)
{
    const auto v = log.binary ? parseUnicoreVersionBinary(log.body)
                              : parseUnicoreVersionAscii(log.body);
    if (!v)
        return rejectBody(log, ctx, "VERSION");
    ReceiverIdentity id;
    id.vendor = QStringLiteral("Unicore");
    id.model = v->model;
    id.firmware = v->firmware;
    id.serial = v->serial;
    // The first VERSION names the receiver; a later one of another receiver is not mixed in.
    ctx.receiver.merge(id);
    ++ctx.ignoredMessages; // identity only: no epoch from it
}

void handleTime(const Log &log, DecodeContext &ctx)
{
    const auto m = log.binary ? parseNovatelTimeBinary(log.body) : parseNovatelTimeAscii(log.body);
    if (!m)
        return rejectBody(log, ctx, "TIME");
    // utc offset = UTC - GPS (about -18 s); utc status 1 = VALID.
    if (m->utcStatus == 1 && std::isfinite(m->utcOffsetS) && std::abs(m->utcOffsetS) < 100.0)
        ctx.leapSeconds = int(-std::lround(m->utcOffsetS));
    ctx.used(log.frame);
}

/// NovAtel VERSION: the receiver card's model (after its hardware platform), serial number and
/// firmware. The time tag does not matter (VERSION is often logged before the time is known).
void handleVersion(const Log &log, DecodeContext &ctx)
{
    const auto v
        = log.binary ? parseNovatelVersionBinary(log.body) : parseNovatelVersionAscii(log.body);
    if (!v)
        return rejectBody(log, ctx, "VERSION");
    ReceiverIdentity id;
    id.vendor = QStringLiteral("NovAtel");
    // hw version is "platform-revision" ("OEMV3G-4.00-X2T"); the platform names the card.
    const QString platform = v->hwVersion.section(QLatin1Char('-'), 0, 0);
    id.model = platform.isEmpty() ? v->model
        : v->model.isEmpty()      ? platform
                                  : QStringLiteral("%1 %2").arg(platform, v->model);
    id.serial = v->serial;
    id.firmware = v->swVersion;
    ctx.receiver.merge(id);
    ++ctx.ignoredMessages; // read for the receiver; contributes no epoch
}

void handleLog(const Log &log, DecodeContext &ctx)
{
    NovatelState &st = stateOf(ctx);
    const NovatelHeader &h = log.header;
    if (h.leapSeconds && *h.leapSeconds > 0 && *h.leapSeconds < 100)
        ctx.leapSeconds = *h.leapSeconds; // Unicore header leap-second field

    const quint16 id = h.messageId;
    if (novatelIsMarkTime(id))
        return handleMarkTime(log, ctx, st); // own week/seconds, independent of the header
    if (id == novatel::kIdTime)
        return handleTime(log, ctx);
    if (unicoreIsVersion(h))
        return handleUnicoreVersion(log, ctx);
    if (id == novatel::kIdVersion && h.dialect == NovatelDialect::NovAtel)
        return handleVersion(log, ctx);
    if (id == 0 || id == novatel::kIdVersion) {
        ++ctx.ignoredMessages; // RANGE, RXSTATUS, ...: valid but not needed
        return;
    }
    if (!h.timeUsable()) {
        ++ctx.ignoredMessages;
        if (ctx.firstTime(OnceTag::NovatelUnknownTime))
            ctx.warn(log.frame.line, log.frame.offset, MessageCode::WarnNovatelUnknownTime,
                     {QLatin1String(kindText(log.frame))}, OnceTag::NovatelUnknownTime);
        return;
    }
    const qint64 timeNs = headerGpsNs(h);
    switch (id) {
    case novatel::kIdBestPos:
        return handleBestPos(log, ctx, timeNs);
    case novatel::kIdBestVel:
        return handleBestVel(log, ctx, timeNs);
    case novatel::kIdBestNav:
        return handleBestNav(log, ctx, timeNs);
    case novatel::kIdHeading:
    case novatel::kIdUniHeading:
        return handleHeading(log, ctx, timeNs, false);
    case novatel::kIdHeading2:
        return handleHeading(log, ctx, timeNs, true);
    default:
        break;
    }
    if (novatelIsMarkPos(id))
        return handleMarkPos(log, ctx, st, timeNs);
    ++ctx.ignoredMessages;
}

} // namespace

void handleNovatelAsciiFrame(const Frame &frame, DecodeContext &ctx)
{
    const auto log = parseNovatelAsciiLog(frame.bytes);
    if (!log) {
        ctx.reject(frame, MessageCode::RejectMalformedHeader);
        return;
    }
    if (!log->crcValid) {
        // The framer verified the CRC already; this only guards a caller that did not.
        ctx.reject(frame, MessageCode::RejectBadCrc);
        return;
    }
    handleLog(Log { frame, log->header, log->body, false }, ctx);
}

void handleNovatelBinaryFrame(const Frame &frame, DecodeContext &ctx)
{
    ctx.cutSensitive = true;
    const auto header = parseNovatelBinaryHeader(frame.bytes);
    if (!header) {
        ctx.reject(frame, MessageCode::RejectTruncatedHeader);
        return;
    }
    handleLog(
        Log { frame, *header, frame.bytes.sliced(header->bodyOffset, header->bodyBytes), true },
        ctx);
}

} // namespace brakelab::core::formats
