// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/ubx_messages.h"

#include "core/formats/le_reader.h"
#include "core/formats/checksums.h"
#include "core/model/gnss_epoch.h"

#include <iterator>

namespace brakelab::core::formats {

UbxChecksum ubxChecksum(QByteArrayView bytes)
{
    const quint16 ck = ubxFletcherRange(bytes.data(), bytes.data() + bytes.size());
    return UbxChecksum { quint8(ck & 0xFF), quint8(ck >> 8) };
}

bool ubxFrameValid(QByteArrayView frame)
{
    if (frame.size() < ubx::kOverheadBytes || quint8(frame[0]) != ubx::kSync1
        || quint8(frame[1]) != ubx::kSync2)
        return false;
    const LeReader r(frame);
    const qsizetype length = r.u2(4);
    if (frame.size() != length + ubx::kOverheadBytes)
        return false;
    const UbxChecksum ck = ubxChecksum(frame.sliced(2, length + 4));
    return ck.a == r.u1(length + 6) && ck.b == r.u1(length + 7);
}

double UbxNavPvt::lastCorrectionAgeS() const
{
    // Upper interval bounds of flags3 lastCorrectionAge (u-blox ZED-F9P interface description,
    // UBX-NAV-PVT): 1: 0-1 s, 2: 1-2, 3: 2-5, 4: 5-10, 5: 10-15, 6: 15-20, 7: 20-30, 8: 30-45,
    // 9: 45-60, 10: 60-90, 11: 90-120, 12+: >= 120 s.
    static constexpr double kUpperS[] = { kNaN, 1, 2, 5, 10, 15, 20, 30, 45, 60, 90, 120, 120 };
    const int code = lastCorrectionAgeCode();
    return code < int(std::size(kUpperS)) ? kUpperS[code] : 120.0;
}

int UbxNavPvt::fixQuality() const
{
    // gnssFixOK says the fix is inside the DOP/accuracy masks; without it nothing else counts.
    if (!gnssFixOk() || fixType == 0 || fixType == 5)
        return fix::kNone;
    if (fixType == 1)
        return fix::kDeadReckoning;
    switch (carrSoln()) {
    case 2:
        return fix::kRtkFixed;
    case 1:
        return fix::kRtkFloat;
    default:
        return diffSoln() ? fix::kDifferential : fix::kAutonomous;
    }
}

int UbxNavRelposned::fixQuality() const
{
    if (!gnssFixOk() || !relPosValid())
        return fix::kNone;
    switch (carrSoln()) {
    case 2:
        return fix::kRtkFixed;
    case 1:
        return fix::kRtkFloat;
    default:
        return diffSoln() ? fix::kDifferential : fix::kAutonomous;
    }
}

std::optional<double> UbxTimTm2::risingGpsTimeS(int leapSeconds) const
{
    if (!hasRisingEdge())
        return std::nullopt;
    switch (timeBase()) {
    case TimeBase::Receiver:
    case TimeBase::Gnss:
        return risingTimeS();
    case TimeBase::Utc:
        // wnR/towMsR then count UTC in GPS-style weeks; GPS = UTC + (GPS - UTC).
        return risingTimeS() + leapSeconds;
    case TimeBase::Reserved:
        break;
    }
    return std::nullopt;
}

std::optional<UbxNavPvt> parseUbxNavPvt(QByteArrayView payload)
{
    if (payload.size() != ubx::kNavPvtBytes)
        return std::nullopt;
    const LeReader r(payload);
    UbxNavPvt m;
    m.iTowMs = r.u4(0);
    m.year = r.u2(4);
    m.month = r.u1(6);
    m.day = r.u1(7);
    m.hour = r.u1(8);
    m.minute = r.u1(9);
    m.second = r.u1(10);
    m.valid = r.u1(11);
    m.tAccNs = r.u4(12);
    m.nanoNs = r.i4(16);
    m.fixType = r.u1(20);
    m.flags = r.u1(21);
    m.flags2 = r.u1(22);
    m.numSv = r.u1(23);
    m.lonDeg = r.i4(24) * 1e-7;
    m.latDeg = r.i4(28) * 1e-7;
    m.heightM = r.i4(32) * 1e-3;
    m.hMslM = r.i4(36) * 1e-3;
    m.hAccM = r.u4(40) * 1e-3;
    m.vAccM = r.u4(44) * 1e-3;
    m.velNMps = r.i4(48) * 1e-3;
    m.velEMps = r.i4(52) * 1e-3;
    m.velDMps = r.i4(56) * 1e-3;
    m.gSpeedMps = r.i4(60) * 1e-3;
    m.headMotDeg = r.i4(64) * 1e-5;
    m.sAccMps = r.u4(68) * 1e-3;
    m.headAccDeg = r.u4(72) * 1e-5;
    m.pDop = r.u2(76) * 0.01;
    m.flags3 = r.u2(78);
    m.headVehDeg = r.i4(84) * 1e-5;
    m.magDecDeg = r.i2(88) * 1e-2;
    m.magAccDeg = r.u2(90) * 1e-2;
    return m;
}

std::optional<UbxNavHpposllh> parseUbxNavHpposllh(QByteArrayView payload)
{
    if (payload.size() != ubx::kNavHpposllhBytes)
        return std::nullopt;
    const LeReader r(payload);
    UbxNavHpposllh m;
    m.version = r.u1(0);
    m.flags = r.u1(3);
    m.iTowMs = r.u4(4);
    m.lonDeg = r.i4(8) * 1e-7 + r.i1(24) * 1e-9;
    m.latDeg = r.i4(12) * 1e-7 + r.i1(25) * 1e-9;
    m.heightM = r.i4(16) * 1e-3 + r.i1(26) * 1e-4;
    m.hMslM = r.i4(20) * 1e-3 + r.i1(27) * 1e-4;
    m.hAccM = r.u4(28) * 1e-4;
    m.vAccM = r.u4(32) * 1e-4;
    return m;
}

std::optional<UbxNavRelposned> parseUbxNavRelposned(QByteArrayView payload)
{
    const LeReader r(payload);
    UbxNavRelposned m;
    m.version = r.u1(0);
    if (m.version == 0 && payload.size() == ubx::kNavRelposnedV0Bytes) {
        // M8P layout: no length/heading; HP parts at 20-22, accuracies at 24, flags at 36.
        m.refStationId = r.u2(2);
        m.iTowMs = r.u4(4);
        m.relPosNM = r.i4(8) * 1e-2 + r.i1(20) * 1e-4;
        m.relPosEM = r.i4(12) * 1e-2 + r.i1(21) * 1e-4;
        m.relPosDM = r.i4(16) * 1e-2 + r.i1(22) * 1e-4;
        m.accNM = r.u4(24) * 1e-4;
        m.accEM = r.u4(28) * 1e-4;
        m.accDM = r.u4(32) * 1e-4;
        m.flags = r.u4(36);
        return m;
    }
    if (m.version != 1 || payload.size() != ubx::kNavRelposnedV1Bytes)
        return std::nullopt;
    m.refStationId = r.u2(2);
    m.iTowMs = r.u4(4);
    m.relPosNM = r.i4(8) * 1e-2 + r.i1(32) * 1e-4;
    m.relPosEM = r.i4(12) * 1e-2 + r.i1(33) * 1e-4;
    m.relPosDM = r.i4(16) * 1e-2 + r.i1(34) * 1e-4;
    m.relPosLengthM = r.i4(20) * 1e-2 + r.i1(35) * 1e-4;
    m.accNM = r.u4(36) * 1e-4;
    m.accEM = r.u4(40) * 1e-4;
    m.accDM = r.u4(44) * 1e-4;
    m.accLengthM = r.u4(48) * 1e-4;
    m.flags = r.u4(60);
    // The ROS NavRELPOSNED9.msg comments on b8 and the accHeading unit are wrong (docs section
    // 2); per the interface description heading and its accuracy are both 1e-5 deg.
    if (m.relPosHeadingValid()) {
        m.relPosHeadingDeg = r.i4(24) * 1e-5;
        m.accHeadingDeg = r.u4(52) * 1e-5;
    }
    return m;
}

std::optional<UbxNavTimegps> parseUbxNavTimegps(QByteArrayView payload)
{
    if (payload.size() != ubx::kNavTimegpsBytes)
        return std::nullopt;
    const LeReader r(payload);
    UbxNavTimegps m;
    m.iTowMs = r.u4(0);
    m.fTowNs = r.i4(4);
    m.week = r.i2(8);
    m.leapS = r.i1(10);
    m.valid = r.u1(11);
    m.tAccNs = r.u4(12);
    return m;
}

std::optional<UbxNavTimels> parseUbxNavTimels(QByteArrayView payload)
{
    if (payload.size() != ubx::kNavTimelsBytes)
        return std::nullopt;
    const LeReader r(payload);
    UbxNavTimels m;
    m.iTowMs = r.u4(0);
    m.version = r.u1(4);
    m.srcOfCurrLs = r.u1(8);
    m.currLs = r.i1(9);
    m.srcOfLsChange = r.u1(10);
    m.lsChange = r.i1(11);
    m.timeToLsEventS = r.i4(12);
    m.dateOfLsGpsWn = r.u2(16);
    m.dateOfLsGpsDn = r.u2(18);
    m.valid = r.u1(23);
    return m;
}

std::optional<UbxTimTm2> parseUbxTimTm2(QByteArrayView payload)
{
    if (payload.size() != ubx::kTimTm2Bytes)
        return std::nullopt;
    const LeReader r(payload);
    UbxTimTm2 m;
    m.channel = r.u1(0);
    m.flags = r.u1(1);
    m.count = r.u2(2);
    m.wnR = r.u2(4);
    m.wnF = r.u2(6);
    m.towMsR = r.u4(8);
    m.towSubMsR = r.u4(12);
    m.towMsF = r.u4(16);
    m.towSubMsF = r.u4(20);
    m.accEstNs = r.u4(24);
    return m;
}

qsizetype ubxExpectedPayloadBytes(quint8 msgClass, quint8 msgId)
{
    if (msgClass == ubx::kClassNav) {
        switch (msgId) {
        case ubx::kIdNavPvt:
            return ubx::kNavPvtBytes;
        case ubx::kIdNavHpposllh:
            return ubx::kNavHpposllhBytes;
        case ubx::kIdNavRelposned:
            return ubx::kNavRelposnedV1Bytes;
        case ubx::kIdNavTimegps:
            return ubx::kNavTimegpsBytes;
        case ubx::kIdNavTimels:
            return ubx::kNavTimelsBytes;
        default:
            return -1;
        }
    }
    if (msgClass == ubx::kClassTim && msgId == ubx::kIdTimTm2)
        return ubx::kTimTm2Bytes;
    return -1;
}

const char *ubxMessageName(quint8 msgClass, quint8 msgId)
{
    if (msgClass == ubx::kClassNav) {
        switch (msgId) {
        case ubx::kIdNavPvt:
            return "NAV-PVT";
        case ubx::kIdNavHpposllh:
            return "NAV-HPPOSLLH";
        case ubx::kIdNavRelposned:
            return "NAV-RELPOSNED";
        case ubx::kIdNavTimegps:
            return "NAV-TIMEGPS";
        case ubx::kIdNavTimels:
            return "NAV-TIMELS";
        default:
            return nullptr;
        }
    }
    if (msgClass == ubx::kClassTim && msgId == ubx::kIdTimTm2)
        return "TIM-TM2";
    return nullptr;
}

namespace {
/// A NUL-padded char[size] field.
QString ubxText(QByteArrayView payload, qsizetype at, qsizetype size)
{
    QByteArrayView f = payload.sliced(at, size);
    const qsizetype nul = f.indexOf('\0');
    if (nul >= 0)
        f = f.first(nul);
    return QString::fromLatin1(f).trimmed();
}
} // namespace

std::optional<UbxMonVer> parseUbxMonVer(QByteArrayView payload)
{
    if (payload.size() < 40 || (payload.size() - 40) % 30 != 0)
        return std::nullopt;
    UbxMonVer m;
    m.swVersion = ubxText(payload, 0, 30);
    m.hwVersion = ubxText(payload, 30, 10);
    for (qsizetype at = 40; at < payload.size(); at += 30) {
        const QString e = ubxText(payload, at, 30);
        if (!e.isEmpty())
            m.extensions.append(e);
    }
    return m;
}

QString UbxMonVer::extension(QLatin1StringView key) const
{
    for (const QString &e : extensions)
        if (e.size() > key.size() && e.startsWith(key) && e.at(key.size()) == QLatin1Char('='))
            return e.mid(key.size() + 1).trimmed();
    return {};
}

} // namespace brakelab::core::formats
