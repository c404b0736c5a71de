// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The station's instrument register (ISO/IEC 17025 6.4: identified, calibrated instruments) and
// the preparation steps of GB/T 44415-2024 clause 6 and the site of 5.2.1/5.2.3 (7.5: the
// technical record names them). The register file and the answers are described in
// docs/report.md ("Instruments and preparation"); the archive keeps the register's history
// (docs/archive.md).

#include "core/model/recorded_run.h"
#include "core/result.h"

#include <QDate>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <map>
#include <optional>
#include <vector>

namespace brakelab::core {

/// What an instrument is for in a braking test (GB/T 44415-2024 5.4).
enum class InstrumentRole {
    Receiver,    ///< the RTK receiver on the vehicle, 5.4.1
    PedalSwitch, ///< pedal trigger switch, 5.4.2.1 / 5.4.2.2
    ForceMeter,  ///< pedal force meter, 5.4.2.1 / 5.4.2.3
    BaseStation, ///< the local base station of 6.2.1 / 6.2.2
};
QString instrumentRoleKey(InstrumentRole r); ///< "receiver", "pedal_switch", ...
std::optional<InstrumentRole> instrumentRoleFromKey(const QString &key);

/// The maximum permissible errors a certificate states (NaN: not stated), SI.
struct InstrumentMpe {
    double timeS = kNaN;      ///< "time_s": PPS against UTC (Table 1 note a)
    double speedMps = kNaN;   ///< "speed_kmh" in the file
    double positionM = kNaN;  ///< "position_m"
    double headingDeg = kNaN; ///< "heading_deg"
    double forceN = kNaN;     ///< "force_n": a force meter's error (5.4.2.3)
    bool isEmpty() const;
    bool operator==(const InstrumentMpe &o) const;
};

/// One instrument of the register.
struct Instrument {
    InstrumentRole role = InstrumentRole::Receiver;
    QString vendor, model, serial, firmware;
    QStringList constellations; ///< as ReceiverIdentity: "GPS", "BDS", ...
    QStringList frequencies;    ///< "L1", "B1I", ...
    QString certificate;        ///< the calibration certificate's number
    QString laboratory;         ///< who calibrated it
    QDate calibrated;           ///< invalid: not given
    QDate validUntil;           ///< last day the certificate is valid; invalid: no certificate
    InstrumentMpe mpe;
    double triggerForceN = kNaN; ///< a pedal device's trigger force (5.4.2.2)
    double delayS = kNaN;        ///< a pedal device's switch delay (5.4.2.3), "delay_ms" in the file
    QString notes;
    QDate retired;               ///< valid: retired on that day (kept in the history)

    bool isPedalDevice() const
    {
        return role == InstrumentRole::PedalSwitch || role == InstrumentRole::ForceMeter;
    }
    /// The register file's object of this instrument (keys of docs/report.md; empty ones left
    /// out).
    QJsonObject toJson() const;
    /// One instrument object; `where` names it in errors ("instruments[2]"). Unknown keys, wrong
    /// types, a date that is not YYYY-MM-DD and a missing role or serial are errors naming the
    /// key.
    static Result<Instrument> fromJson(const QJsonValue &json, const QString &where);
    bool operator==(const Instrument &o) const { return toJson() == o.toJson(); }
};

/// The longest text of an instrument field (a serial, a certificate number, a note), characters.
inline constexpr int kMaxInstrumentTextLength = 500;
/// The most instruments a register file holds.
inline constexpr int kMaxInstruments = 1000;

/// The station's instruments: {"instruments": [ ... ]}.
struct InstrumentRegister {
    std::vector<Instrument> instruments;

    /// Parses a register file. Error (Format) naming the bad key.
    static Result<InstrumentRegister> fromJson(const QByteArray &json);
    QJsonObject toJson() const;
    QByteArray toJsonBytes() const; ///< indented, for a file
    /// The instrument in service (not retired) with this serial, or nullptr.
    const Instrument *inService(const QString &serial) const;
    /// Those in service with this role.
    std::vector<const Instrument *> inService(InstrumentRole role) const;
    bool isEmpty() const { return instruments.empty(); }
};

/// How a certificate stands on a date (ISO/IEC 17025 6.4.13).
enum class CalibrationStatus { Valid, ExpiresSoon, Expired, NoCertificate };
QString calibrationStatusKey(CalibrationStatus s); ///< "valid", "expires_soon", ...
/// A certificate "expires soon" within this many days of the test date.
inline constexpr int kExpiresSoonDays = 30;
/// No certificate number or no validity, or calibrated after the date: NoCertificate;
/// valid_until before the date: Expired; within kExpiresSoonDays of it: ExpiresSoon.
CalibrationStatus calibrationStatus(const Instrument &i, const QDate &onDate);

/// The instruments a run was measured with, as resolved from the register, and why one could
/// not be named.
struct RunInstruments {
    bool registerGiven = false; ///< a register (file or archive) was there, even an empty one
    QDate testDate;             ///< the date the certificates are judged on
    std::optional<Instrument> receiver;
    std::optional<Instrument> pedalDevice;
    std::optional<Instrument> baseStation;
    /// A serial the log or the option names that the register does not hold (the receiver's or
    /// the pedal device's): the run was measured with an instrument the register does not know.
    QString unknownReceiverSerial, unknownPedalSerial;
    /// The instruments in the order the record lists them.
    std::vector<Instrument> all() const;
};

/// Which instruments of `reg` measured a run (docs/report.md): the receiver whose serial the log
/// names (`recorded.serial`), else the one `receiverSerial` names, else the only receiver in
/// service; the pedal device by `pedalSerial` or the only one; the only base station. A serial
/// the log or an option names that the register does not hold is kept in unknown*Serial.
RunInstruments resolveRunInstruments(const InstrumentRegister &reg,
                                     const ReceiverIdentity &recorded,
                                     const QString &receiverSerial, const QString &pedalSerial,
                                     const QDate &testDate);

// ---- Preparation (GB/T 44415-2024 clause 6, 5.2.1, 5.2.3) -------------------------------------

enum class PreparationAnswer { Unanswered, Yes, No, NotApplicable };
QString preparationAnswerKey(PreparationAnswer a); ///< "", "yes", "no", "na"

/// One preparation item: its id (META.json "preparation"), clause and wording.
struct PreparationItem {
    const char *id;
    const char *clause; ///< "6.1.1", ...
    const char *en;     ///< the item as asked, English
    const char *zh;     ///< and in Chinese (the standard's words, shortened)
    bool mayBeNotApplicable; ///< only for some vehicles or set-ups (air brakes, a local base, ...)
};
/// The items in the order the form asks them.
const std::vector<PreparationItem> &preparationItems();
const PreparationItem *preparationItem(const QString &id);

/// The answers of one test: item id -> answer and an optional note.
struct PreparationRecord {
    std::map<QString, PreparationAnswer> answers;
    std::map<QString, QString> notes;

    bool isEmpty() const { return answers.empty() && notes.empty(); }
    PreparationAnswer answer(const QString &id) const;
    /// {"ITEM": "yes"|"no"|"na", ...}; with notes {"ITEM": {"answer": …, "note": …}}.
    QJsonObject toJson() const;
    /// The "preparation" object of META.json or of the session file. Unknown items, answers
    /// other than yes/no/na and notes longer than kMaxInstrumentTextLength are errors naming the
    /// key.
    static Result<PreparationRecord> fromJson(const QJsonValue &json);
    bool operator==(const PreparationRecord &o) const { return toJson() == o.toJson(); }
};

} // namespace brakelab::core
