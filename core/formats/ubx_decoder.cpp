// SPDX-License-Identifier: GPL-3.0-or-later
// handleUbxFrame: UBX messages -> EpochParts / pedal events (contract: message_handlers.h).
#include "core/formats/ubx_decoder.h"

#include "core/formats/gnss_time.h"
#include "core/formats/message_handlers.h"
#include "core/formats/ubx_messages.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace brakelab::core::formats {

namespace {

/// A part whose iTOW could not be placed on the timeline yet (no absolute time seen so far).
struct HeldPart {
    EpochPart part;
    qint64 towNs = 0;
};

/// A TIM-TM2 edge seen before the stream's time mode was known.
struct HeldEvent {
    EventMark mark;
    qint64 gpsNs = 0; ///< absolute GPS ns
};

/// Protocol state kept between frames (DecodeContext::stateSlot).
struct UbxState {
    std::vector<HeldPart> heldParts;
    std::vector<HeldEvent> heldEvents;
    std::array<qint32, 256> lastTm2Count; ///< per EXTINT channel, -1 = none yet
    bool receiverTimeBaseWarned = false;
    bool utcLeapAssumedWarned = false;
    bool undatedWarned = false;
    // Static-base origin (NAV-RELPOSNED + the rover position of the same epoch)
    quint32 roverTowMs = 0;
    bool roverValid = false;
    bool roverHighPrecision = false;
    double roverLatDeg = 0.0;
    double roverLonDeg = 0.0;
    double roverHeightM = 0.0;
    quint32 relTowMs = 0;
    bool relValid = false;
    double relNM = 0.0;
    double relEM = 0.0;
    double relDM = 0.0;
    bool baseDerived = false;
    // GPS seconds-of-day mode (no absolute time in the whole stream)
    qint64 dayBaseNs = -1; ///< start of the first GPS day seen, as a time of week
    qint64 lastTowNs = -1;
    qint64 weekCarryNs = 0; ///< + one week per week rollover of iTOW

    UbxState() { lastTm2Count.fill(-1); }
};

/// iTOW (ns of week) -> GPS ns of day of the first day, growing monotonically.
qint64 secondsOfDayNs(UbxState &st, qint64 towNs)
{
    if (st.dayBaseNs < 0)
        st.dayBaseNs = (towNs / kNsPerDay) * kNsPerDay;
    if (st.lastTowNs >= 0 && towNs < st.lastTowNs - kNsPerWeek / 2)
        st.weekCarryNs += kNsPerWeek;
    else if (st.lastTowNs >= 0 && towNs > st.lastTowNs + kNsPerWeek / 2 && st.weekCarryNs > 0)
        st.weekCarryNs -= kNsPerWeek;
    st.lastTowNs = towNs;
    return towNs + st.weekCarryNs - st.dayBaseNs;
}

/// Timeline position of an iTOW, or nullopt while the stream's time mode is unknown.
std::optional<qint64> placeTow(DecodeContext &ctx, UbxState &st, qint64 towNs)
{
    if (ctx.timeMode == TimeMode::Absolute && ctx.lastAbsoluteGpsNs >= 0)
        return resolveTowNear(towNs, ctx.lastAbsoluteGpsNs);
    if (ctx.timeMode == TimeMode::SecondsOfDay)
        return secondsOfDayNs(st, towNs);
    return std::nullopt;
}

void addEvent(DecodeContext &ctx, UbxState &st, EventMark mark, qint64 gpsNs)
{
    if (ctx.timeMode == TimeMode::SecondsOfDay)
        gpsNs = secondsOfDayNs(st, ((gpsNs % kNsPerWeek) + kNsPerWeek) % kNsPerWeek);
    mark.timeS = double(gpsNs) / double(kNsPerS);
    ctx.assembler.event(mark);
}

/// Place everything held back, once the time mode is known.
void releaseHeld(DecodeContext &ctx, UbxState &st)
{
    if (ctx.timeMode == TimeMode::Unknown)
        return;
    for (HeldPart &h : st.heldParts) {
        if (const auto t = placeTow(ctx, st, h.towNs)) {
            h.part.timeNs = *t;
            ctx.assembler.add(h.part);
        }
    }
    st.heldParts.clear();
    for (HeldEvent &e : st.heldEvents)
        addEvent(ctx, st, e.mark, e.gpsNs);
    st.heldEvents.clear();
}

/// No absolute time in sight: put the stream on GPS seconds of day (iTOW modulo one day).
void fallBackToSecondsOfDay(DecodeContext &ctx, UbxState &st, qint64 line, qint64 offset)
{
    if (ctx.timeMode == TimeMode::Unknown) {
        ctx.timeMode = TimeMode::SecondsOfDay;
        if (!st.undatedWarned) {
            st.undatedWarned = true;
            ctx.warn(line, offset, MessageCode::WarnUbxNoDate);
        }
    }
    releaseHeld(ctx, st);
}

void emitPart(DecodeContext &ctx, UbxState &st, EpochPart part, quint32 iTowMs)
{
    const qint64 towNs = qint64(iTowMs) * kNsPerMs;
    if (const auto t = placeTow(ctx, st, towNs)) {
        part.timeNs = *t;
        ctx.assembler.add(part);
        return;
    }
    st.heldParts.push_back(HeldPart { part, towNs });
    if (qsizetype(st.heldParts.size()) > kMaxUndatedUbxParts)
        fallBackToSecondsOfDay(ctx, st, part.sourceLine, part.sourceOffset);
}

void noteAbsolute(DecodeContext &ctx, UbxState &st, qint64 gpsNs)
{
    ctx.noteAbsoluteGpsTime(gpsNs);
    if (!st.heldParts.empty() || !st.heldEvents.empty())
        releaseHeld(ctx, st);
}

UbxState &stateOf(DecodeContext &ctx)
{
    std::shared_ptr<void> &slot = ctx.stateSlot<UbxState>();
    if (!slot) {
        slot = std::make_shared<UbxState>();
        ctx.finishHooks.push_back([](DecodeContext &c) {
            auto *s = c.stateIf<UbxState>();
            if (s && (!s->heldParts.empty() || !s->heldEvents.empty()))
                fallBackToSecondsOfDay(c, *s, -1, -1);
        });
    }
    return *static_cast<UbxState *>(slot.get());
}

/// The base station from a rover position and the base -> rover vector (NED, m): the vector is
/// ENU about the base (docs section 2), so the base is found in the rover's frame and refined
/// twice in its own frame (the two frames differ by baseline / earth radius).
GeodeticOrigin baseFromRelPos(
    double latDeg, double lonDeg, double heightM, double nM, double eM, double dM)
{
    GeodeticOrigin base;
    const GeographicLib::LocalCartesian atRover(latDeg, lonDeg, heightM);
    atRover.Reverse(-eM, -nM, dM, base.latDeg, base.lonDeg, base.heightM);
    for (int i = 0; i < 2; ++i) {
        const GeographicLib::LocalCartesian atBase(base.latDeg, base.lonDeg, base.heightM);
        double x = 0, y = 0, z = 0;
        atBase.Forward(latDeg, lonDeg, heightM, x, y, z);
        atBase.Reverse(x - eM, y - nM, z + dM, base.latDeg, base.lonDeg, base.heightM);
    }
    return base;
}

/// Once per stream: a fixed static-base RELPOSNED and the rover position of the same iTOW give
/// the base-station origin (GB/T 44415 Table 1 note b), unless a base message gave one already.
void tryStationOrigin(DecodeContext &ctx, UbxState &st)
{
    if (st.baseDerived || ctx.stationOrigin || !st.roverValid || !st.relValid
        || st.roverTowMs != st.relTowMs)
        return;
    const GeodeticOrigin base = baseFromRelPos(
        st.roverLatDeg, st.roverLonDeg, st.roverHeightM, st.relNM, st.relEM, st.relDM);
    if (!base.valid())
        return;
    st.baseDerived = true;
    ctx.stationOrigin = base;
}

void noteRover(DecodeContext &ctx, UbxState &st, quint32 iTowMs, double latDeg, double lonDeg,
    double heightM, bool highPrecision)
{
    if (st.roverValid && st.roverTowMs == iTowMs && st.roverHighPrecision && !highPrecision)
        return; // keep NAV-HPPOSLLH over NAV-PVT of the same epoch
    st.roverTowMs = iTowMs;
    st.roverValid = true;
    st.roverHighPrecision = highPrecision;
    st.roverLatDeg = latDeg;
    st.roverLonDeg = lonDeg;
    st.roverHeightM = heightM;
    tryStationOrigin(ctx, st);
}

/// Plausible GPS week numbers (week 10000 is in 2171); guards the ns arithmetic against garbage.
constexpr int kMaxWeek = 10000;
constexpr quint32 kMsPerWeek = 604800000u;

bool rejectBadTow(const Frame &frame, DecodeContext &ctx, const char *name, quint32 iTowMs)
{
    if (iTowMs < kMsPerWeek)
        return false;
    ctx.reject(frame, MessageCode::RejectUbxItow, {QLatin1String(name), QString::number(iTowMs)});
    return true;
}

EpochPart basePart(const Frame &frame)
{
    EpochPart part;
    part.sourceLine = frame.line;
    part.sourceOffset = frame.offset;
    return part;
}

/// The arguments of MessageCode::RejectWrongLength after the protocol.
QStringList wrongLength(const char *name, qsizetype got, qsizetype expected)
{
    return {QLatin1String(name), QString::number(got), QString::number(expected)};
}

void handleNavPvt(const Frame &frame, QByteArrayView payload, DecodeContext &ctx, UbxState &st)
{
    const auto m = parseUbxNavPvt(payload);
    if (!m) {
        ctx.reject(frame, MessageCode::RejectWrongLength, wrongLength("NAV-PVT", payload.size(), ubx::kNavPvtBytes));
        return;
    }
    if (rejectBadTow(frame, ctx, "NAV-PVT", m->iTowMs))
        return;
    if (m->validDate() && m->validTime()) {
        const CalendarDate date { m->year, m->month, m->day };
        if (date.valid() && m->year >= 1980 && m->year < 2200 && m->hour < 24 && m->minute < 60
            && m->second <= 60) {
            const qint64 utcNs
                = ((qint64(m->hour) * 60 + m->minute) * 60 + m->second) * kNsPerS + m->nanoNs;
            const qint64 approx = gpsNsFromUtc(date, utcNs, ctx.leapSeconds);
            // iTOW is the epoch's exact GPS time of week; the UTC date only picks the week.
            noteAbsolute(ctx, st, resolveTowNear(qint64(m->iTowMs) * kNsPerMs, approx));
        }
    }
    EpochPart part = basePart(frame);
    part.fixQuality = m->fixQuality();
    part.fixRank = rank::kFixBinary;
    part.satellites = m->numSv;
    if (part.fixQuality != fix::kNone && !m->invalidLlh()) {
        part.latDeg = m->latDeg;
        part.lonDeg = m->lonDeg;
        part.heightM = m->heightM;
        part.positionRank = rank::kOrdinary;
        part.hAccM = float(m->hAccM);
        part.vAccM = float(m->vAccM);
        if (part.fixQuality == fix::kRtkFixed)
            noteRover(ctx, st, m->iTowMs, m->latDeg, m->lonDeg, m->heightM, false);
        const double age = m->lastCorrectionAgeS();
        if (std::isfinite(age) && (m->diffSoln() || m->carrSoln() > 0))
            part.correctionAgeS = float(age);
    }
    if (part.fixQuality != fix::kNone) {
        part.speedMps = m->gSpeedMps;
        part.speedRank = rank::kSpeedBinary;
        part.courseDeg = m->headMotDeg;
    }
    emitPart(ctx, st, part, m->iTowMs);
    ctx.used(frame);
}

void handleNavHpposllh(const Frame &frame, QByteArrayView payload, DecodeContext &ctx, UbxState &st)
{
    const auto m = parseUbxNavHpposllh(payload);
    if (!m) {
        ctx.reject(frame, MessageCode::RejectWrongLength, wrongLength("NAV-HPPOSLLH", payload.size(), ubx::kNavHpposllhBytes));
        return;
    }
    if (rejectBadTow(frame, ctx, "NAV-HPPOSLLH", m->iTowMs))
        return;
    if (m->invalidLlh()) {
        ++ctx.ignoredMessages;
        return;
    }
    noteRover(ctx, st, m->iTowMs, m->latDeg, m->lonDeg, m->heightM, true);
    EpochPart part = basePart(frame);
    part.latDeg = m->latDeg;
    part.lonDeg = m->lonDeg;
    part.heightM = m->heightM;
    part.positionRank = rank::kHighPrecision;
    part.hAccM = float(m->hAccM);
    part.vAccM = float(m->vAccM);
    emitPart(ctx, st, part, m->iTowMs);
    ctx.used(frame);
}

void handleNavRelposned(
    const Frame &frame, QByteArrayView payload, DecodeContext &ctx, UbxState &st)
{
    const auto m = parseUbxNavRelposned(payload);
    if (!m) {
        ctx.reject(frame, MessageCode::RejectUbxRelposned,
                   {QString::number(payload.isEmpty() ? -1 : int(quint8(payload[0]))),
                    QString::number(payload.size())});
        return;
    }
    if (rejectBadTow(frame, ctx, "NAV-RELPOSNED", m->iTowMs))
        return;
    if (!m->isMoving() && m->gnssFixOk() && m->relPosValid() && m->carrSoln() == 2) {
        st.relTowMs = m->iTowMs;
        st.relValid = true;
        st.relNM = m->relPosNM;
        st.relEM = m->relPosEM;
        st.relDM = m->relPosDM;
        tryStationOrigin(ctx, st);
    }
    // Heading only in moving-base mode: with a static base, relPosHeading is the bearing from
    // the base station to the rover, not the vehicle's azimuth (docs section 2).
    if (!m->relPosHeadingValid() || !m->isMoving() || !m->gnssFixOk()) {
        ++ctx.ignoredMessages;
        return;
    }
    EpochPart part = basePart(frame);
    part.trueHeadingDeg = std::fmod(m->relPosHeadingDeg + 360.0, 360.0);
    emitPart(ctx, st, part, m->iTowMs);
    ctx.used(frame);
}

void handleNavTimegps(const Frame &frame, QByteArrayView payload, DecodeContext &ctx, UbxState &st)
{
    const auto m = parseUbxNavTimegps(payload);
    if (!m) {
        ctx.reject(frame, MessageCode::RejectWrongLength, wrongLength("NAV-TIMEGPS", payload.size(), ubx::kNavTimegpsBytes));
        return;
    }
    if (m->leapSValid())
        ctx.leapSeconds = m->leapS;
    if (rejectBadTow(frame, ctx, "NAV-TIMEGPS", m->iTowMs))
        return;
    if (m->towValid() && m->weekValid() && m->week > 0 && m->week < kMaxWeek)
        noteAbsolute(ctx, st, gpsNsFromWeekTowMs(m->week, m->iTowMs));
    ctx.used(frame);
}

void handleNavTimels(const Frame &frame, QByteArrayView payload, DecodeContext &ctx)
{
    const auto m = parseUbxNavTimels(payload);
    if (!m) {
        ctx.reject(frame, MessageCode::RejectWrongLength, wrongLength("NAV-TIMELS", payload.size(), ubx::kNavTimelsBytes));
        return;
    }
    // srcOfCurrLs 0 is the firmware default, possibly outdated: only use it as a last resort.
    if (m->validCurrLs() && (m->srcOfCurrLs != 0 || !ctx.leapSeconds))
        ctx.leapSeconds = m->currLs;
    ctx.used(frame);
}

void handleTimTm2(const Frame &frame, QByteArrayView payload, DecodeContext &ctx, UbxState &st)
{
    const auto m = parseUbxTimTm2(payload);
    if (!m) {
        ctx.reject(frame, MessageCode::RejectWrongLength, wrongLength("TIM-TM2", payload.size(), ubx::kTimTm2Bytes));
        return;
    }
    if (!m->hasRisingEdge()) {
        ++ctx.ignoredMessages; // falling edge only, or time not valid yet
        return;
    }
    if (m->wnR >= kMaxWeek || m->towMsR >= kMsPerWeek || m->towSubMsR >= 1000000u) {
        ctx.reject(frame, MessageCode::RejectUbxTm2Edge,
                   {QString::number(m->wnR), QString::number(m->towMsR),
                    QString::number(m->towSubMsR)});
        return;
    }
    qint32 &last = st.lastTm2Count[m->channel];
    if (last >= 0) {
        const int step = (int(m->count) - last + 65536) % 65536;
        if (step == 0) {
            ++ctx.ignoredMessages; // the same edge reported again
            return;
        }
        if (step > 1)
            ctx.warn(frame.line, frame.offset, MessageCode::WarnUbxEdgesMissed,
                     {QString::number(m->channel), QString::number(last),
                      QString::number(m->count), QString::number(step - 1)});
    }
    last = m->count;

    qint64 ns = qint64(m->wnR) * kNsPerWeek + qint64(m->towMsR) * kNsPerMs + qint64(m->towSubMsR);
    switch (m->timeBase()) {
    case UbxTimTm2::TimeBase::Gnss:
        break;
    case UbxTimTm2::TimeBase::Utc:
        if (!ctx.leapSeconds && !st.utcLeapAssumedWarned) {
            st.utcLeapAssumedWarned = true;
            ctx.warn(frame.line, frame.offset, MessageCode::WarnUbxTm2Utc,
                     {QString::number(kCurrentLeapSeconds)});
        }
        ns += qint64(ctx.leapSeconds.value_or(kCurrentLeapSeconds)) * kNsPerS;
        break;
    case UbxTimTm2::TimeBase::Receiver:
        if (!st.receiverTimeBaseWarned) {
            st.receiverTimeBaseWarned = true;
            ctx.warn(frame.line, frame.offset, MessageCode::WarnUbxTm2ReceiverTime);
        }
        break;
    case UbxTimTm2::TimeBase::Reserved:
        ctx.reject(frame, MessageCode::RejectUbxTm2TimeBase);
        return;
    }
    EventMark mark;
    mark.channel = m->channel + 1; // EXTINT0 is event input 1, as NovAtel MARK1 (EventMark)
    mark.sourceLine = frame.line;
    mark.sourceOffset = frame.offset;
    if (ctx.timeMode == TimeMode::Unknown)
        st.heldEvents.push_back(HeldEvent { mark, ns });
    else
        addEvent(ctx, st, mark, ns);
    ctx.used(frame);
}

/// MON-VER: vendor u-blox, model from "MOD=", firmware from "FWVER=" (else the software
/// version), the hardware version when no module name is given.
void handleMonVer(const Frame &frame, QByteArrayView payload, DecodeContext &ctx)
{
    const std::optional<UbxMonVer> m = parseUbxMonVer(payload);
    if (!m) {
        ctx.reject(frame, MessageCode::RejectWrongLength,
                   {QStringLiteral("MON-VER"), QString::number(payload.size()), QStringLiteral("40 + 30 N")});
        return;
    }
    ReceiverIdentity id;
    id.vendor = QStringLiteral("u-blox");
    id.model = m->extension(QLatin1StringView("MOD"));
    if (id.model.isEmpty() && !m->hwVersion.isEmpty())
        id.model = m->hwVersion; // the hardware version: a name in every language
    id.firmware = m->extension(QLatin1StringView("FWVER"));
    if (id.firmware.isEmpty())
        id.firmware = m->swVersion;
    ctx.receiver.merge(id);
    ++ctx.ignoredMessages; // read for the receiver; contributes no epoch
}

/// SEC-UNIQID: the chip's unique id (5 bytes, 6 from version 2) as the serial number, in hex.
void handleSecUniqid(const Frame &frame, QByteArrayView payload, DecodeContext &ctx)
{
    const qsizetype idBytes = payload.size() - 4;
    if (payload.size() < 1 || (idBytes != 5 && idBytes != 6)) {
        ctx.reject(frame, MessageCode::RejectWrongLength,
                   {QStringLiteral("SEC-UNIQID"), QString::number(payload.size()), QStringLiteral("9 / 10")});
        return;
    }
    if (ctx.receiver.serial.isEmpty())
        ctx.receiver.serial = QString::fromLatin1(payload.sliced(4).toByteArray().toHex().toUpper());
    ++ctx.ignoredMessages; // read for the receiver; contributes no epoch
}

/// NAV-SAT (12 bytes per satellite, flags bit 3 svUsed) and NAV-SIG (16 bytes per signal,
/// sigFlags bit 3..5 pseudorange/carrier/Doppler used): what the solution used.
void handleNavSatSig(const Frame &frame, QByteArrayView payload, DecodeContext &ctx, bool sig)
{
    const qsizetype each = sig ? 16 : 12;
    if (payload.size() < 8 || payload.size() != 8 + each * quint8(payload[5])) {
        ctx.reject(frame, MessageCode::RejectWrongLength,
                   {QLatin1String(sig ? "NAV-SIG" : "NAV-SAT"), QString::number(payload.size()),
                    QString::number(8 + each * (payload.size() >= 6 ? quint8(payload[5]) : 0))});
        return;
    }
    const auto *p = reinterpret_cast<const quint8 *>(payload.data());
    for (qsizetype at = 8; at + each <= payload.size(); at += each) {
        const quint8 gnssId = p[at];
        if (sig) {
            const quint16 flags = quint16(p[at + 10] | (p[at + 11] << 8));
            if (!(flags & 0x38))
                continue;
            if (const auto g = ubxGnss(gnssId))
                ctx.signalsUsed.add(*g);
            if (const auto b = ubxBand(gnssId, p[at + 2]))
                ctx.signalsUsed.add(*b);
        } else {
            const quint32 flags = quint32(p[at + 8]) | (quint32(p[at + 9]) << 8);
            if (!(flags & 0x08))
                continue;
            if (const auto g = ubxGnss(gnssId))
                ctx.signalsUsed.add(*g);
        }
    }
    ++ctx.ignoredMessages; // read for the receiver; contributes no epoch
}

} // namespace

void handleUbxFrame(const Frame &frame, DecodeContext &ctx)
{
    ctx.cutSensitive = true; // held parts, TIM-TM2 edge counts, iTOW dating
    UbxState &st = stateOf(ctx);
    if ((!st.heldParts.empty() || !st.heldEvents.empty()) && ctx.timeMode != TimeMode::Unknown)
        releaseHeld(ctx, st); // another protocol of a mixed stream gave the time

    const QByteArrayView bytes = frame.bytes;
    if (bytes.size() < ubx::kOverheadBytes) {
        ctx.reject(frame, MessageCode::RejectFrameTooShort, {QString::number(bytes.size())});
        return;
    }
    const quint8 cls = quint8(bytes[2]);
    const quint8 id = quint8(bytes[3]);
    const qsizetype length = qsizetype(quint8(bytes[4])) | (qsizetype(quint8(bytes[5])) << 8);
    if (bytes.size() != length + ubx::kOverheadBytes) {
        ctx.reject(frame, MessageCode::RejectFrameLength,
                   {QString::number(length), QString::number(bytes.size())});
        return;
    }
    const QByteArrayView payload = bytes.sliced(ubx::kHeaderBytes, length);

    if (cls == ubx::kClassNav) {
        switch (id) {
        case ubx::kIdNavPvt:
            return handleNavPvt(frame, payload, ctx, st);
        case ubx::kIdNavHpposllh:
            return handleNavHpposllh(frame, payload, ctx, st);
        case ubx::kIdNavRelposned:
            return handleNavRelposned(frame, payload, ctx, st);
        case ubx::kIdNavTimegps:
            return handleNavTimegps(frame, payload, ctx, st);
        case ubx::kIdNavTimels:
            return handleNavTimels(frame, payload, ctx);
        case ubx::kIdNavSat:
        case ubx::kIdNavSig:
            if (payload.isEmpty())
                break; // the host's poll
            return handleNavSatSig(frame, payload, ctx, id == ubx::kIdNavSig);
        default:
            break;
        }
    } else if (cls == ubx::kClassTim && id == ubx::kIdTimTm2) {
        return handleTimTm2(frame, payload, ctx, st);
    } else if (cls == ubx::kClassMon && id == ubx::kIdMonVer && !payload.isEmpty()) {
        return handleMonVer(frame, payload, ctx); // (an empty one is the host's poll)
    } else if (cls == ubx::kClassSec && id == ubx::kIdSecUniqid && !payload.isEmpty()) {
        return handleSecUniqid(frame, payload, ctx);
    }
    // Any other UBX message (RXM-RAWX, ACK, CFG...) is valid but not needed.
    ++ctx.ignoredMessages;
}

} // namespace brakelab::core::formats
