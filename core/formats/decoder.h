// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/model/recorded_run.h"
#include "core/result.h"

#include <QByteArrayView>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

/// The incremental decoder interface (STYLE 5): one class per format, the same object decodes a
/// file (one feed() with the whole content) and a live serial stream (many small feed() calls).
namespace brakelab::core::formats {

struct ReceiverProfile; // receiver_profile.h

/// Settings common to all decoders.
struct DecoderOptions {
    /// User-given ENU origin (CLI `--base lat,lon,h`); beats a base-station message and the first
    /// epoch (GB/T 44415 Table 1 note b).
    std::optional<GeodeticOrigin> base;
    /// NMEA sentences without `*hh`: false (default) rejects them like gpsd does, true accepts
    /// them with one warning (old receivers such as the HP 58534A never send a checksum).
    bool acceptNmeaWithoutChecksum = false;
    /// At most this many Warnings are stored; the rest are counted in one summary warning.
    int maxWarnings = 200;
    /// A receiver described as data (receiver_profile.h, docs/receiver-profile.md): its sentences
    /// are read beside the protocols the decoder knows; none = no profile.
    std::shared_ptr<const ReceiverProfile> receiverProfile;
};

class Decoder
{
public:
    virtual ~Decoder() = default;

    /// Decoder name as stored in RecordedRun::format ("nmea", "ubx", "novatel", "vbo", ...).
    virtual QString formatName() const = 0;

    /// Consume the next bytes of the stream; chunk boundaries may fall anywhere.
    virtual void feed(QByteArrayView bytes) = 0;

    /// Epochs finished since the last call, in time order, ENU filled about the live origin
    /// (user base, else the base station if already seen, else the first epoch with a position;
    /// fixed at first use). For live display; finish() returns every epoch again.
    virtual std::vector<GnssEpoch> takeEpochs() = 0;
    /// Pedal events found since the last call.
    virtual std::vector<EventMark> takeEvents() = 0;

    /// End of stream: flush, sort, choose the final origin, fill ENU. Error (Format/NoData with
    /// what was seen) when nothing usable was decoded; rejects are warnings in the run. Call
    /// once; the decoder is spent afterwards.
    virtual Result<RecordedRun> finish() = 0;
};

} // namespace brakelab::core::formats
