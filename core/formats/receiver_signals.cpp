// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/formats/receiver_signals.h"

#include <array>

namespace brakelab::core::formats {

namespace {
constexpr std::array<const char *, int(Gnss::Count)> kGnssNames{
    "GPS", "GLO", "GAL", "BDS", "QZSS", "NavIC", "SBAS"};
constexpr std::array<const char *, int(Band::Count)> kBandNames{
    "L1", "L2", "L5", "L6", "G1", "G2", "G3", "E1", "E5a", "E5b", "E5AltBOC", "E6",
    "B1I", "B1C", "B2I", "B2a", "B2b", "B3I"};
static_assert(int(Band::Count) <= 32 && int(Gnss::Count) <= 32);
} // namespace

const char *gnssName(Gnss g) { return kGnssNames[std::size_t(g)]; }
const char *bandName(Band b) { return kBandNames[std::size_t(b)]; }

void SignalSet::addTo(ReceiverIdentity &id) const
{
    for (int i = 0; i < int(Gnss::Count); ++i) {
        const QString name = QLatin1String(kGnssNames[std::size_t(i)]);
        if ((gnss >> i & 1u) && !id.constellations.contains(name))
            id.constellations.append(name);
    }
    for (int i = 0; i < int(Band::Count); ++i) {
        const QString name = QLatin1String(kBandNames[std::size_t(i)]);
        if ((bands >> i & 1u) && !id.frequencies.contains(name))
            id.frequencies.append(name);
    }
}

std::optional<Gnss> ubxGnss(quint8 gnssId)
{
    switch (gnssId) {
    case 0: return Gnss::Gps;
    case 1: return Gnss::Sbas;
    case 2: return Gnss::Gal;
    case 3: return Gnss::Bds;
    case 5: return Gnss::Qzss;
    case 6: return Gnss::Glo;
    case 7: return Gnss::NavIc;
    default: return std::nullopt;
    }
}

std::optional<Band> ubxBand(quint8 gnssId, quint8 sigId)
{
    switch (gnssId) {
    case 0: // GPS: 0 L1C/A, 3 L2 CL, 4 L2 CM, 6 L5 I, 7 L5 Q
        if (sigId == 0) return Band::L1;
        if (sigId == 3 || sigId == 4) return Band::L2;
        if (sigId == 6 || sigId == 7) return Band::L5;
        break;
    case 1: // SBAS: 0 L1C/A
        if (sigId == 0) return Band::L1;
        break;
    case 2: // Galileo: 0 E1 C, 1 E1 B, 3 E5 aI, 4 E5 aQ, 5 E5 bI, 6 E5 bQ
        if (sigId <= 1) return Band::E1;
        if (sigId == 3 || sigId == 4) return Band::E5a;
        if (sigId == 5 || sigId == 6) return Band::E5b;
        break;
    case 3: // BeiDou: 0/1 B1I D1/D2, 2/3 B2I D1/D2, 5 B1C, 7 B2a
        if (sigId <= 1) return Band::B1I;
        if (sigId <= 3) return Band::B2I;
        if (sigId == 5) return Band::B1C;
        if (sigId == 7) return Band::B2a;
        break;
    case 5: // QZSS: 0 L1C/A, 1 L1S, 4 L2 CM, 5 L2 CL, 8 L5 I, 9 L5 Q
        if (sigId <= 1) return Band::L1;
        if (sigId == 4 || sigId == 5) return Band::L2;
        if (sigId == 8 || sigId == 9) return Band::L5;
        break;
    case 6: // GLONASS: 0 L1 OF, 2 L2 OF
        if (sigId == 0) return Band::G1;
        if (sigId == 2) return Band::G2;
        break;
    case 7: // NavIC: 0 L5 A
        if (sigId == 0) return Band::L5;
        break;
    default:
        break;
    }
    return std::nullopt;
}

bool sbfSignal(int type, Gnss &gnss, Band &band)
{
    struct Sig {
        Gnss g;
        Band b;
        bool valid;
    };
    // Signal type numbers 0..39 of the SBF reference guide.
    static constexpr Sig kSigs[40] = {
        {Gnss::Gps, Band::L1, true},    {Gnss::Gps, Band::L1, true},   // 0 L1CA, 1 L1P
        {Gnss::Gps, Band::L2, true},    {Gnss::Gps, Band::L2, true},   // 2 L2P, 3 L2C
        {Gnss::Gps, Band::L5, true},    {Gnss::Gps, Band::L1, true},   // 4 L5, 5 L1C
        {Gnss::Qzss, Band::L1, true},   {Gnss::Qzss, Band::L2, true},  // 6 L1CA, 7 L2C
        {Gnss::Glo, Band::G1, true},    {Gnss::Glo, Band::G1, true},   // 8 L1CA, 9 L1P
        {Gnss::Glo, Band::G2, true},    {Gnss::Glo, Band::G2, true},   // 10 L2P, 11 L2CA
        {Gnss::Glo, Band::G3, true},    {Gnss::Bds, Band::B1C, true},  // 12 L3, 13 B1C
        {Gnss::Bds, Band::B2a, true},   {Gnss::NavIc, Band::L5, true}, // 14 B2a, 15 NavIC L5
        {Gnss::Gps, Band::L1, false},   {Gnss::Gal, Band::E1, true},   // 16 reserved, 17 E1
        {Gnss::Gps, Band::L1, false},   {Gnss::Gal, Band::E6, true},   // 18 reserved, 19 E6
        {Gnss::Gal, Band::E5a, true},   {Gnss::Gal, Band::E5b, true},  // 20 E5a, 21 E5b
        {Gnss::Gal, Band::E5AltBoc, true}, {Gnss::Gps, Band::L1, false}, // 22 AltBOC, 23 MSS
        {Gnss::Sbas, Band::L1, true},   {Gnss::Sbas, Band::L5, true},  // 24 L1CA, 25 L5
        {Gnss::Qzss, Band::L5, true},   {Gnss::Qzss, Band::L6, true},  // 26 L5, 27 L6
        {Gnss::Bds, Band::B1I, true},   {Gnss::Bds, Band::B2I, true},  // 28 B1I, 29 B2I
        {Gnss::Bds, Band::B3I, true},   {Gnss::Gps, Band::L1, false},  // 30 B3I, 31 reserved
        {Gnss::Qzss, Band::L1, true},   {Gnss::Qzss, Band::L1, true},  // 32 L1C, 33 L1S
        {Gnss::Bds, Band::B2b, true},   {Gnss::Gps, Band::L1, false},  // 34 B2b, 35 reserved
        {Gnss::Gps, Band::L1, false},   {Gnss::Gps, Band::L1, false},  // 36, 37 reserved
        {Gnss::Qzss, Band::L1, true},   {Gnss::Qzss, Band::L5, true},  // 38 L1CB, 39 L5S
    };
    if (type < 0 || type >= 40 || !kSigs[type].valid)
        return false;
    gnss = kSigs[type].g;
    band = kSigs[type].b;
    return true;
}

void addNovatelSignalMasks(quint8 galBdsMask, quint8 gpsGloMask, SignalSet &out)
{
    // GPS and GLONASS signals used: 0x01 GPS L1, 0x02 GPS L2, 0x04 GPS L5, 0x10 GLONASS L1,
    // 0x20 GLONASS L2, 0x40 GLONASS L3.
    if (gpsGloMask & 0x01) out.add(Gnss::Gps, Band::L1);
    if (gpsGloMask & 0x02) out.add(Gnss::Gps, Band::L2);
    if (gpsGloMask & 0x04) out.add(Gnss::Gps, Band::L5);
    if (gpsGloMask & 0x10) out.add(Gnss::Glo, Band::G1);
    if (gpsGloMask & 0x20) out.add(Gnss::Glo, Band::G2);
    if (gpsGloMask & 0x40) out.add(Gnss::Glo, Band::G3);
    // Galileo and BeiDou signals used: 0x01 E1, 0x02 E5a, 0x04 E5b, 0x08 E5 AltBOC, 0x10 B1,
    // 0x20 B2, 0x40 B3, 0x80 E6.
    if (galBdsMask & 0x01) out.add(Gnss::Gal, Band::E1);
    if (galBdsMask & 0x02) out.add(Gnss::Gal, Band::E5a);
    if (galBdsMask & 0x04) out.add(Gnss::Gal, Band::E5b);
    if (galBdsMask & 0x08) out.add(Gnss::Gal, Band::E5AltBoc);
    if (galBdsMask & 0x10) out.add(Gnss::Bds, Band::B1I);
    if (galBdsMask & 0x20) out.add(Gnss::Bds, Band::B2I);
    if (galBdsMask & 0x40) out.add(Gnss::Bds, Band::B3I);
    if (galBdsMask & 0x80) out.add(Gnss::Gal, Band::E6);
}

} // namespace brakelab::core::formats
