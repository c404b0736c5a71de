// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/model/recorded_run.h"

#include <QtGlobal>

#include <optional>

/// The constellations and frequency bands a log says its receiver used, gathered as bits while
/// decoding (cheap per message) and written into ReceiverIdentity in one canonical order at the
/// end (docs/decoding.md "What the log says about the receiver").
namespace brakelab::core::formats {

/// Constellations, in the order ReceiverIdentity::constellations lists them.
enum class Gnss : quint8 { Gps, Glo, Gal, Bds, Qzss, NavIc, Sbas, Count };

/// Frequency bands, in the order ReceiverIdentity::frequencies lists them. GPS, QZSS and SBAS
/// share the names L1/L2/L5/L6 (one band, one name); GLONASS bands are G1/G2/G3.
enum class Band : quint8 {
    L1, L2, L5, L6, G1, G2, G3, E1, E5a, E5b, E5AltBoc, E6, B1I, B1C, B2I, B2a, B2b, B3I, Count
};

/// Canonical names: "GPS", "GLO", "GAL", "BDS", "QZSS", "NavIC", "SBAS".
const char *gnssName(Gnss g);
/// Band names: "L1", "L2", "L5", "L6", "G1", ... "B3I".
const char *bandName(Band b);

/// A set of constellations and bands.
struct SignalSet {
    quint32 gnss = 0;
    quint32 bands = 0;

    void add(Gnss g) { gnss |= quint32(1) << int(g); }
    void add(Band b) { bands |= quint32(1) << int(b); }
    void add(Gnss g, Band b)
    {
        add(g);
        add(b);
    }
    void add(const SignalSet &o)
    {
        gnss |= o.gnss;
        bands |= o.bands;
    }
    bool isEmpty() const { return gnss == 0 && bands == 0; }
    /// Appends the names not yet in `id`, in canonical order.
    void addTo(ReceiverIdentity &id) const;
};

/// u-blox gnssId (UBX NAV-SAT, NAV-SIG, RXM-RAWX): 0 GPS, 1 SBAS, 2 Galileo, 3 BeiDou, 5 QZSS,
/// 6 GLONASS, 7 NavIC; nullopt for IMES (4) and unknown ids.
std::optional<Gnss> ubxGnss(quint8 gnssId);
/// u-blox (gnssId, sigId) of NAV-SIG / RXM-RAWX (u-blox F9 interface description, signal
/// identifiers): the band, nullopt for an unknown pair.
std::optional<Band> ubxBand(quint8 gnssId, quint8 sigId);
/// Septentrio signal type number 0..39 (SBF reference guide, "signal type"): its constellation
/// and band; false for reserved numbers and the MSS L-band.
bool sbfSignal(int type, Gnss &gnss, Band &band);
/// NovAtel BESTPOS "GPS and GLONASS signals used" and "Galileo and BeiDou signals used" masks
/// (OEM7 logs reference, BESTPOS tables) into `out`.
void addNovatelSignalMasks(quint8 galBdsMask, quint8 gpsGloMask, SignalSet &out);

} // namespace brakelab::core::formats
