// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/model/gnss_epoch.h"
#include "core/result.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace brakelab::core {

/// Geodetic origin of the ENU frame (GB/T 44415 Table 1 note b: the base station).
struct GeodeticOrigin {
    double latDeg = kNaN;
    double lonDeg = kNaN;
    double heightM = kNaN; ///< ellipsoidal
    bool valid() const { return std::isfinite(latDeg) && std::isfinite(lonDeg) && std::isfinite(heightM); }
};

/// Where the origin came from, for the report.
enum class OriginSource : quint8 { Unknown, FirstEpoch, BaseStationMessage, UserSetting, File };

/// Where a live recording lost its receiver (a journal's "disconnect" record,
/// docs/live-recording.md): the journal offset of the cut and the GNSS time of the last epoch
/// received before it (NaN when there was none).
struct LinkCut {
    qint64 offset = -1;
    double timeS = kNaN;
};

/// A recorded log: epochs on one GPS timeline plus the pedal events, as decoded. One log may hold
/// several braking runs (one per pedal event); the analysis segments it.
struct RecordedRun {
    std::vector<GnssEpoch> epochs; ///< sorted by time after a successful decode
    std::vector<EventMark> pedalEvents;
    GeodeticOrigin origin;
    OriginSource originSource = OriginSource::Unknown;
    bool absoluteTime = false; ///< true: timeS counts from the GPS epoch; false: GPS s of day
    QString sourcePath;
    QString format;            ///< decoder name: "csv", "nmea", "ubx", "novatel", "vbo"
    QStringList comments;      ///< free comment lines kept from the source
    std::vector<Warning> warnings; ///< non-fatal findings while decoding
    qint64 rejectedMessages = 0;   ///< checksum or malformed rejects
    /// A live journal's cuts of the receiver link, in offset order (live::readJournalCuts);
    /// empty for any other log. A run cut before its stop is not evaluated (analyzeLog).
    std::vector<LinkCut> linkCuts;
};

} // namespace brakelab::core
