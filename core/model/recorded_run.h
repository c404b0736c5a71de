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

/// What the recording says about the receiver that made it (UBX MON-VER, NovAtel/Unicore VERSION,
/// SBF ReceiverSetup, the VBOX header, NMEA GSA/GSV system ids, ...; docs/decoding.md). An empty
/// field is unknown; GB/T 44415 5.4.1.1 and the instrument register read it.
struct ReceiverIdentity {
    QString vendor;   ///< "u-blox", "NovAtel", "Septentrio", "Unicore", "Racelogic", ...
    QString model;
    QString serial;
    QString firmware;
    QStringList constellations; ///< used: "GPS", "GLO", "GAL", "BDS", "QZSS", "NavIC", "SBAS"
    QStringList frequencies;    ///< used signals' bands: "L1", "L2", "L5", "B1I", "B3I", "E5a", ...

    bool isEmpty() const
    {
        return vendor.isEmpty() && model.isEmpty() && serial.isEmpty() && firmware.isEmpty()
            && constellations.isEmpty() && frequencies.isEmpty();
    }
    /// Fills the unknown fields from `other` and adds its constellations and frequencies.
    void merge(const ReceiverIdentity &other)
    {
        if (vendor.isEmpty()) vendor = other.vendor;
        if (model.isEmpty()) model = other.model;
        if (serial.isEmpty()) serial = other.serial;
        if (firmware.isEmpty()) firmware = other.firmware;
        for (const QString &c : other.constellations)
            if (!constellations.contains(c)) constellations.append(c);
        for (const QString &f : other.frequencies)
            if (!frequencies.contains(f)) frequencies.append(f);
    }
};

/// A channel logged beside the GNSS epochs (a VBOX analogue or CAN column, a CSV column BrakeLab
/// does not otherwise read), kept for a trigger by channel (`--trigger NAME>VALUE`).
struct LoggedChannel {
    QString name;              ///< as the log names it, e.g. "Brake_Pressure_Front"
    QString unit;              ///< as the log gives it ("bar"), empty when it gives none
    std::vector<double> timeS; ///< on the run's timeline (RecordedRun::epochs' timeS), ascending
    std::vector<double> values; ///< NaN where the sample is missing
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
    ReceiverIdentity receiver;            ///< what the log says of its receiver
    std::vector<LoggedChannel> channels;  ///< further logged channels, by name
};

} // namespace brakelab::core
