// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/note.h"

#include "core/analysis/clause7.h"

#include <cmath>

namespace brakelab::core {

namespace {

QString fixed(double v, int decimals)
{
    return QString::number(v, 'f', decimals);
}

/// A limit or threshold as the standard prints it: "0.5", "20", "3" (no trailing zeros).
QString plain(double v)
{
    return QString::number(v, 'g', 6);
}

QString count(double v)
{
    return QString::number(std::llround(v));
}

} // namespace

QString noteText(const Note &note)
{
    const double a = note.values[0], b = note.values[1];
    const QString names = note.names.join(QStringLiteral(", "));
    switch (note.code) {
    case NoteCode::None:
        break;
    case NoteCode::PedalAfterLastEpoch:
        return QStringLiteral("pedal event at %1 s lies after the last epoch (%2 s)")
            .arg(fixed(a, 3), fixed(b, 3));
    case NoteCode::PedalBeforeFirstEpoch:
        return QStringLiteral("pedal event at %1 s lies before the first usable epoch (%2 s)")
            .arg(fixed(a, 3), fixed(b, 3));
    case NoteCode::PedalInGap:
        return QStringLiteral("pedal event at %1 s falls into a gap in the epochs").arg(fixed(a, 3));
    case NoteCode::NoStop:
        return QStringLiteral("the vehicle did not stop: the speed never fell below %1 km/h after "
                              "the pedal event (7.2.2)")
            .arg(plain(a * 3.6));
    case NoteCode::MfddNotEvaluable:
        return QStringLiteral("MFDD not evaluable: the speed never fell below 0.1 v_a0 (7.3)");
    case NoteCode::PrescribedMfddNotReached:
        return QStringLiteral("the deceleration never reached 75 % of the prescribed MFDD "
                              "(%1 m/s^2); t_r refers to the measured MFDD (7.4)")
            .arg(fixed(a, 2));
    case NoteCode::CoordinationTimeNotEvaluable:
        return QStringLiteral("t_r not evaluable (7.4)");
    case NoteCode::NoNominalSpeed:
        return QStringLiteral("no nominal braking speed given: corrected distance not evaluable "
                              "(7.5)");
    case NoteCode::HeadingFromCourseOverGround:
        return QStringLiteral("heading from course over ground: the heading at the stop is taken "
                              "at the last epoch above %1 km/h; the yaw angle is approximate")
            .arg(plain(a * 3.6));
    case NoteCode::NoHeading:
        return QStringLiteral("no heading at the pedal or at the stop: yaw angle not evaluable "
                              "(7.6)");
    case NoteCode::NoBaseline:
        return QStringLiteral("fewer than two epochs before the pedal: no baseline (7.7.1)");
    case NoteCode::LaneInputsMissing:
        return QStringLiteral("lane width, vehicle length or vehicle width not given: lane "
                              "departure not evaluable (7.7.2)");
    case NoteCode::DataRateBelowMinimum:
        return QStringLiteral("data update rate %1 Hz is below %2 Hz").arg(fixed(a, 1), plain(b));
    case NoteCode::NotRtkFixed:
        return QStringLiteral("%1 of %2 epochs of the run are not RTK fixed").arg(count(a), count(b));
    case NoteCode::RecordingGap:
        return QStringLiteral("the recording has a gap of %1 s").arg(fixed(a, 3));
    case NoteCode::PrePedalTooShort:
        return QStringLiteral("only %1 s recorded before the pedal event").arg(fixed(a, 2));
    case NoteCode::AccelerationBeforePedal:
        return QStringLiteral("mean longitudinal acceleration before the pedal exceeds %1 m/s^2")
            .arg(plain(a));
    case NoteCode::YawRateBeforePedal:
        return QStringLiteral("mean yaw rate before the pedal exceeds %1 deg/s").arg(plain(a));
    case NoteCode::NoHeadingBeforePedal:
        return QStringLiteral("no heading before the pedal");
    case NoteCode::SpeedNotSteady:
        return QStringLiteral("speed before the pedal varies by more than +-%1 %").arg(plain(a * 100));
    case NoteCode::NoDataBeforePedal:
        return QStringLiteral("no data before the pedal");
    case NoteCode::NotStopped:
        return QStringLiteral("the vehicle did not come to a stop");
    case NoteCode::ValueNotGiven:
        return QStringLiteral("not given");
    case NoteCode::DistanceOrMfddSuffices:
        return QStringLiteral("distance or MFDD suffices");
    case NoteCode::DistanceLimitAtOtherSpeed:
        return QStringLiteral("S_norm is corrected to %1 km/h, the distance limit holds at %2 km/h: "
                              "the distance is not judged")
            .arg(plain(a * 3.6), plain(b * 3.6));
    case NoteCode::RoadSlopeTooSteep:
        if (std::isfinite(b))
            return QStringLiteral("the longitudinal grade of the %1 m recorded exceeds %2 %")
                .arg(fixed(b, 1), plain(a * 100));
        return QStringLiteral("the longitudinal grade over 50 m exceeds %1 %").arg(plain(a * 100));
    case NoteCode::RoadSlopeShortTrack:
        return QStringLiteral("only %1 m of track recorded: the grade is judged over that length, "
                              "not over %2 m")
            .arg(fixed(a, 1), plain(b));
    case NoteCode::SteadyWindowShort:
        return QStringLiteral("judged over the %1 s recorded before the pedal, not over %2 s "
                              "(6.3.4)")
            .arg(fixed(a, 2), plain(b));
    case NoteCode::RoadSlopeNotEvaluable:
        return QStringLiteral("the vehicle hardly moved: no track to judge the grade on");
    case NoteCode::YawRateNotSteady:
        return QStringLiteral("the standard deviation of the yaw rate before the pedal exceeds "
                              "%1 deg/s")
            .arg(plain(a));
    case NoteCode::SpeedHalvesDiffer:
        return QStringLiteral("the mean speeds of the two halves of the steady window differ by "
                              "more than %1 %")
            .arg(plain(a * 100));
    case NoteCode::DeviationFilterNone:
        return QStringLiteral("evaluated without the ISO 15037-2 4.3.5 zero-phase filter "
                              "(--filter none)");
    case NoteCode::DeviationHeadingCog:
        return QStringLiteral("heading from course over ground, not from a dual antenna: the yaw "
                              "angle is approximate");
    case NoteCode::DeviationAntennaOffCentre:
        return QStringLiteral("main antenna %1 m forward and %2 m left of the vehicle centre, not "
                              "at the centre (GB/T 44415-2024 6.2.3); positions converted to the "
                              "centre")
            .arg(fixed(a, 2), fixed(b, 2));
    case NoteCode::DeviationLeverArmNoHeading:
        return QStringLiteral("the antenna lever arm could not be applied where no heading was "
                              "recorded: those positions are the antenna's");
    case NoteCode::DeviationLimitUncertain:
        return QStringLiteral("the GB 7258-2017 limit row is not confirmed against a primary copy "
                              "of the standard");
    case NoteCode::DeviationNominalSpeedFar:
        return QStringLiteral("initial braking speed %1 km/h differs from the nominal %2 km/h by "
                              "more than 5 %: the vehicle did not brake at the nominal speed "
                              "(6.3.4)")
            .arg(fixed(a * 3.6, 1), fixed(b * 3.6, 1));
    case NoteCode::DeviationEnvironmentNotRecorded:
        return QStringLiteral("no environment data recorded (temperature, wind, humidity, "
                              "transverse slope; 5.1, 5.2.2)");
    case NoteCode::CheckFailed:
        return QStringLiteral("failed");
    case NoteCode::NominalSpeedOutOfRange:
        return QStringLiteral("corrected distance not evaluable: the initial braking speed v_a0 "
                              "%1 km/h is more than 5 % from the nominal braking speed v'0 %2 km/h "
                              "(allowed %3 to %4 km/h; 6.3.4, 7.5)")
            .arg(fixed(a * 3.6, 1), fixed(b * 3.6, 1),
                 fixed(b * 3.6 * (1 - clause7::kNominalSpeedTolerance), 1),
                 fixed(b * 3.6 * (1 + clause7::kNominalSpeedTolerance), 1));
    case NoteCode::NoPrescribedMfdd:
        return QStringLiteral("no prescribed MFDD (no limit preset, no prescribed MFDD given): t_r "
                              "refers to 75 % of the measured MFDD %1 m/s^2 (7.4)")
            .arg(fixed(a, 2));
    case NoteCode::TriggerChannel:
        return QStringLiteral("run started by a logged channel rising above %1, not by the brake "
                              "pedal switch on the receiver's event input (GB/T 44415-2024 "
                              "5.4.2.4)")
            .arg(QString::number(a, 'g', 6));
    case NoteCode::TriggerDeceleration:
        return QStringLiteral("run started by the deceleration rising above %1 m/s^2, not by the "
                              "brake pedal switch on the receiver's event input (GB/T 44415-2024 "
                              "5.4.2.4): t_a0 is later than the pedal's")
            .arg(QString::number(a, 'g', 6));
    case NoteCode::InstrumentsNotRecorded:
        return QStringLiteral("no instrument register: the instruments and their calibration are "
                              "not recorded (ISO/IEC 17025 6.4)");
    case NoteCode::ReceiverNotResolved:
        return QStringLiteral("the register holds %1 receivers and neither the log nor "
                              "--receiver-serial names one of them")
            .arg(count(a));
    case NoteCode::TestDateNotKnown:
        return QStringLiteral("no test date: the certificates cannot be judged");
    case NoteCode::InstrumentNotInRegister:
        return QStringLiteral("not in the instrument register: %1").arg(names);
    case NoteCode::CertificateExpired:
        if (!std::isfinite(a))
            return QStringLiteral("calibration certificate not valid on the test date: %1")
                .arg(names);
        return QStringLiteral("calibration certificate expired %1 day(s) before the test: %2")
            .arg(count(a), names);
    case NoteCode::NoCertificate:
        return QStringLiteral("no calibration certificate valid on the test date (none with "
                              "number and validity, or issued after the test): %1")
            .arg(names);
    case NoteCode::CertificateExpiresSoon:
        return QStringLiteral("calibration certificate expires in %1 day(s): %2")
            .arg(count(a), names);
    case NoteCode::MpeNotStated:
        return QStringLiteral("the receiver's certificate states no maximum error (5.4.1.5 "
                              "Table 1)");
    case NoteCode::MpeAboveTable1:
        return QStringLiteral("certified maximum error above GB/T 44415-2024 Table 1 (%1 times "
                              "the allowed): %2")
            .arg(QString::number(a, 'g', 3), names);
    case NoteCode::SignalsNotRecorded:
        return QStringLiteral("the signals used are recorded neither in the log nor in the "
                              "register (5.4.1.1)");
    case NoteCode::NoBeidou:
        return QStringLiteral("BeiDou not used (5.4.1.1); constellations: %1")
            .arg(names.isEmpty() ? QStringLiteral("none") : names);
    case NoteCode::SingleFrequency:
        return QStringLiteral("not multi-frequency (5.4.1.1): at most %1 band(s) of one "
                              "constellation: %2")
            .arg(count(a), names);
    case NoteCode::PedalDeviceNotRecorded:
        return QStringLiteral("no pedal switch or force meter with trigger force, delay or "
                              "force error in the register (5.4.2)");
    case NoteCode::PedalDeviceOutOfLimit:
        return QStringLiteral("pedal device outside 5.4.2 (%1 times the limit): %2")
            .arg(QString::number(a, 'g', 3), names);
    case NoteCode::PreparationAnsweredNo:
        return QStringLiteral("preparation not done: %1").arg(names);
    case NoteCode::PreparationUnanswered:
        return QStringLiteral("preparation not answered: %1").arg(names);
    }
    return QString();
}

} // namespace brakelab::core
