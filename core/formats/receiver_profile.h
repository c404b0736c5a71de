// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/result.h"

#include <QByteArrayView>
#include <QString>
#include <QStringList>

#include <map>
#include <memory>
#include <optional>
#include <vector>

/// A receiver described as data (docs/receiver-profile.md): a JSON file that names a station's
/// own ASCII sentences by their tag and says which field holds the event time (and its format)
/// and, optionally, position, speed, heading and fix quality, with units and scale. The stream
/// decoder hands every line that starts with a profile's tag to handleProfileFrame
/// (message_handlers.h) instead of the NMEA or NovAtel handler.
namespace brakelab::core::formats {

struct DecodeContext;
struct Frame;

/// One field of a profile sentence: its position (0 = the first token, the tag's first part)
/// and how its text becomes a number.
struct ProfileField {
    int index = -1; ///< -1: not in this sentence
    QString format; ///< time: hhmmss | gps_sow | unix; lat/lon: deg | ddmm | rad
    QString unit; ///< height: m | ft; speed: m/s | km/h | knots | mph; heading: deg | rad
    double scale = 1.0; ///< the value read is multiplied by this before the unit applies
    int hemisphereIndex = -1; ///< lat/lon: field holding N/S or E/W (S and W negate)
    bool valid() const { return index >= 0; }
};

/// One sentence the profile knows.
struct ProfileSentence {
    enum class Kind { Event, Epoch };
    QString tag; ///< "$PXYZ,EVT": the line starts with it, then a delimiter or the end
    QByteArray tagBytes; ///< the tag as bytes (Latin-1), for the framer's hot path
    char delimiter = ',';
    enum class Checksum { Nmea, None } checksum = Checksum::Nmea;
    Kind kind = Kind::Event;
    int channel = 1; ///< event input number of an event sentence
    ProfileField time; ///< required
    ProfileField week; ///< gps_sow: the GPS week (else the stream's week)
    ProfileField latitude, longitude, height, speed, heading, fix;
    bool heightAboveMsl = false; ///< height.reference "msl": no geoid model, taken as ellipsoidal
    bool headingDualAntenna = false; ///< heading.source "dual_antenna" (else course over ground)
    std::map<QString, int> fixMap; ///< field text -> GGA quality (0 none ... 4 RTK fixed, 5 float)
};

struct ReceiverProfile {
    QString name; ///< shown in Preferences and messages
    QString vendor; ///< written to RecordedRun::receiver when the log names no vendor
    QString model;
    std::vector<ProfileSentence> sentences;
    /// True (a profile named for this log, `--receiver-profile`): a log without any of its
    /// sentences is an error. False (the station's imported profiles, tried on every log): only
    /// lines of its sentences that do not fit are.
    bool required = true;

    /// The sentence whose tag starts `line` (`$`/`#` included), nullptr for none.
    const ProfileSentence *match(QByteArrayView line) const;
};

/// Parses a profile. A malformed one is an Error coded with the key (KeyUnknown,
/// KeyNotNumber, KeyNotText, KeyNotOneOf, ... on "sentences[0].time.format") and the line of
/// the file where that key is written; `sourceName` names the file in SessionNotJson errors.
Result<ReceiverProfile> parseReceiverProfile(QByteArrayView json);
/// Reads and parses a profile file (Io error when unreadable).
Result<ReceiverProfile> readReceiverProfile(const QString &path);
/// The station's imported profiles as one, tried on every log (required = false); nullptr when
/// there are none.
std::shared_ptr<const ReceiverProfile> combineProfiles(
    const std::vector<ReceiverProfile> &profiles);

/// Decodes one line of a profile sentence (frame.bytes: the line without its end) into an
/// event or an epoch part; a field that does not fit is a warning naming the line and field
/// (and counted for the error at the end when nothing fit, see profileFinish).
void handleProfileFrame(const Frame &frame, const ProfileSentence &sentence, DecodeContext &ctx);
/// True when at least one line of the log fit the profile.
bool profileFitted(DecodeContext &ctx);
/// The decode's verdict on the profile: an Error (ProfileNoSentence, ProfileUnfitField) when no
/// line of the log fit the profile; nullopt when at least one did.
std::optional<Error> profileVerdict(const ReceiverProfile &profile, DecodeContext &ctx);

} // namespace brakelab::core::formats
