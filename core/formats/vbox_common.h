// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/model/gnss_epoch.h"
#include "core/model/recorded_run.h"
#include "core/result.h"

#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>

#include <optional>

/// What the two Racelogic VBOX readers (.vbo text, .vbb binary) read the same way: the solution
/// type and the brake-trigger event time.
namespace brakelab::core::formats::vbox {

/// The fix of a VBOX "Solution Type" (VBOX 3i: 0 none, 1 GNSS, 2 DGPS, 3 RTK float, 4 RTK fixed,
/// 5 fixed position, 6 IMU coast); nullopt for a value that is no solution type.
std::optional<int> fixOfSolutionType(double solutionType);

/// The longest "Event 1 time" that is still a capture delay, s. The VBOX reports a trigger's
/// capture with the sample that follows it, up to its GNSS engine's latency later (11.6 ms at
/// 100 Hz in Racelogic's ExampleBrakeStop.vbb); half a second covers a 2 Hz logger.
inline constexpr double kMaxEventTimeS = 0.5;

/// The brake-trigger time of a sample that reports a trigger. The VBOX's "Event 1 time" counts
/// back from the sample that carries it to the trigger edge (Racelogic: "the value ... between
/// the trigger event and the last GPS sample"; docs/decoding.md, "VBOX event time").
struct EventTime {
    double timeS = kNaN; ///< sample time - event time, or the sample time when it does not fit
    bool fits = false;
    /// Why it does not fit: MessageCode::WarnVboxNoEventTime or WarnVboxEventTimeUnfit.
    MessageCode why = MessageCode::None;
    QStringList args; ///< its arguments after the format's name ("VBO", "VBB")
    /// The warning of a time that does not fit, for the format `format` ("VBO", "VBB").
    Warning warning(const char *format, qint64 line, qint64 offset) const
    {
        return Warning::coded(line, offset, why, QStringList{QLatin1String(format)} + args);
    }
};
/// `eventS` NaN: the log has no event time column or the field is unreadable; 0: no capture.
EventTime eventTime(double sampleTimeS, double eventS);

/// The logger a .vbo's comment lines name: a "Racelogic" line gives the vendor; "Type : ..."
/// the model; "Serial : ..." or "Serial Number : ..." the serial (a masked "#####" is unknown);
/// "Firmware : 01.05.05.03 <date> <time>" the firmware (its first word) and a "<GNSS>" block's
/// "Engine : uBlox fw:4.040 hw:..." the GNSS engine, added to the firmware as
/// "01.05.05.03 / GNSS uBlox fw:4.040". The VBOX is the instrument, its engine a part.
ReceiverIdentity identityFromVboComments(const QStringList &comments);

/// The logger a .vbb header names: vendor Racelogic, model "unit type <UnitType>", the serial
/// number, and the firmware from "PPC Version" with "GNSS Version" as the GNSS engine
/// ("00.00 build 0543 / GNSS 5.5.2+2306270006").
ReceiverIdentity identityFromVbbHeader(const QString &unitType, const QString &serialNumber,
                                       const QList<QPair<QString, QString>> &versions);

} // namespace brakelab::core::formats::vbox
