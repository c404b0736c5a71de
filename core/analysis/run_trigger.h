// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What starts a braking run. GB/T 44415-2024 5.4.2.4 wants the brake-pedal switch on the
// receiver's event input, and that is the default; a log without one (an older log, a VBOX
// analogue or CAN brake-pressure column) can be evaluated from a logged channel crossing a
// threshold or from the deceleration, but such a run never looks conforming (check
// "pedal_event" status deviation, deviation "trigger"; docs/clause7-readings.md R15).

#include "core/model/gnss_epoch.h"
#include "core/result.h"

#include <QString>

#include <span>
#include <vector>

namespace brakelab::core {

enum class TriggerSource : quint8 {
    PedalEvent,   ///< the receiver's event input (5.4.2.4), the default
    Channel,      ///< a logged channel (RecordedRun::channels) rising above a threshold
    Deceleration, ///< the filtered deceleration of the evaluation channels rising above m/s^2
};

/// The trigger of the runs of a log. The text form (`--trigger`, the session file, the form) is
/// `pedal`, `CHANNEL>VALUE` or `decel>VALUE` (parseTrigger / triggerText).
struct RunTrigger {
    TriggerSource source = TriggerSource::PedalEvent;
    QString channel;         ///< Channel: the channel's name as the log writes it
    double threshold = kNaN; ///< Channel: in the channel's unit; Deceleration: m/s^2 (> 0)

    bool isPedalEvent() const { return source == TriggerSource::PedalEvent; }
    bool operator==(const RunTrigger &o) const
    {
        return source == o.source && channel == o.channel
            && (source == TriggerSource::PedalEvent || threshold == o.threshold);
    }
};

/// Reads `pedal` (or empty), `decel>VALUE` (m/s^2, > 0) or `CHANNEL>VALUE`; spaces around the
/// parts are ignored, "decel" is not case-sensitive. Errors: MessageCode::TriggerSyntax,
/// TriggerThreshold.
Result<RunTrigger> parseTrigger(const QString &text);

/// The text form parseTrigger reads back: "pedal", "decel>3", "Brake_Pressure_Front>2".
QString triggerText(const RunTrigger &trigger);

/// The times at which `values` (sampled at `timesS`, ascending) rises above `threshold`: the
/// crossing interpolated linearly between the last sample at or below the threshold and the first
/// above it. Re-arming: a crossing counts only after a sample at or below the threshold, so a
/// channel that starts above it gives no crossing at its start, and the channel must fall back to
/// the threshold before it can cross again. A NaN sample disarms it (no interpolation across a
/// missing sample), as does a change of `block` (gap-free blocks, empty: one block).
std::vector<double> risingCrossings(std::span<const double> timesS, std::span<const double> values,
                                    double threshold, std::span<const int> block = {});

/// The JSON key of the source: "pedal_event", "channel", "deceleration".
QString triggerSourceKey(TriggerSource source);

} // namespace brakelab::core
