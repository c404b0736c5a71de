// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/labels.h"

#include "ui/language.h"

#include "core/analysis/clause7.h"
#include "core/analysis/run_checks.h"
#include "core/report/inspection_record.h"
#include "core/report/text_report.h"
#include "core/formats/gnss_time.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace brakelab::ui {

QString Labels::checkName(const QString &id)
{
    if (id == QLatin1String("pedal_event"))
        return tr("Pedal event inside the data");
    if (id == QLatin1String("data_rate"))
        return tr("Data update rate");
    if (id == QLatin1String("rtk_fixed"))
        return tr("RTK fixed solution");
    if (id == QLatin1String("no_gap"))
        return tr("No gap in the recording");
    if (id == QLatin1String("pre_pedal_duration"))
        return tr("Gap-free recording before the pedal");
    if (id == QLatin1String("longitudinal_accel"))
        return tr("Longitudinal acceleration before the pedal");
    if (id == QLatin1String("yaw_rate"))
        return tr("Yaw rate before the pedal");
    if (id == QLatin1String("speed_steadiness"))
        return tr("Steady speed before the pedal");
    if (id == QLatin1String("stopped"))
        return tr("Vehicle came to a stop");
    if (id == QLatin1String("ambient_temperature"))
        return tr("Ambient temperature");
    if (id == QLatin1String("wind_speed"))
        return tr("Wind speed");
    if (id == QLatin1String("humidity"))
        return tr("Relative humidity");
    if (id == QLatin1String("transverse_slope"))
        return tr("Transverse slope of the test road");
    if (id == QLatin1String("road_slope"))
        return tr("Longitudinal grade over any 50 m");
    if (id == QLatin1String("yaw_rate_stddev"))
        return tr("Yaw rate steadiness before the pedal");
    if (id == QLatin1String("speed_halves"))
        return tr("Mean speed of the two halves before the pedal");
    if (id == QLatin1String("instrument_calibration"))
        return tr("Instruments calibrated and within validity");
    if (id == QLatin1String("instrument_accuracy"))
        return tr("Receiver's certified maximum errors");
    if (id == QLatin1String("gnss_signals"))
        return tr("BeiDou and multi-frequency signals");
    if (id == QLatin1String("pedal_device"))
        return tr("Pedal switch or force meter");
    if (id == QLatin1String("preparation"))
        return tr("Preparation of the test");
    return id;
}

QString Labels::verdictName(const QString &id)
{
    if (id == QLatin1String("braking"))
        return tr("Braking performance (distance or MFDD)");
    if (id == QLatin1String("distance"))
        return tr("Corrected braking distance");
    if (id == QLatin1String("mfdd"))
        return tr("Mean fully developed deceleration");
    if (id == QLatin1String("lane"))
        return tr("Within the lane");
    if (id == QLatin1String("coordination_time"))
        return tr("Brake coordination time");
    return id;
}

QString Labels::status(core::CheckStatus s)
{
    switch (s) {
    case core::CheckStatus::Pass:
        return tr("Pass");
    case core::CheckStatus::Fail:
        return tr("Fail");
    case core::CheckStatus::ConditionalPass:
        return tr("Conditional pass");
    case core::CheckStatus::ConditionalFail:
        return tr("Conditional fail");
    case core::CheckStatus::Deviation:
        return tr("Deviation");
    case core::CheckStatus::NotRecorded:
        return tr("Not recorded");
    case core::CheckStatus::NotEvaluable:
        break;
    }
    return tr("Not evaluable");
}

namespace {

const core::VerdictResult *findVerdict(const core::BrakeRunResult &r, const QString &id)
{
    for (const core::VerdictResult &v : r.verdicts)
        if (v.id == id)
            return &v;
    return nullptr;
}

/// Values of the form in the units Table A.1 prints (wind in m/s, whatever the display speed
/// unit); grades as percentages with two decimals.
QString shownValue(const core::CheckResult &c, double v, const Units &u)
{
    if (c.id == QLatin1String("road_slope") || c.id == QLatin1String("transverse_slope"))
        return std::isfinite(v) ? u.formatNumber(v * 100.0, 2) + QStringLiteral(" %")
                                : Units::missing();
    if (c.id == QLatin1String("wind_speed"))
        return std::isfinite(v) ? u.formatNumber(v, 1) + QStringLiteral(" m/s") : Units::missing();
    return u.formatWithUnit(v, c.unit); // days, bands and items of the station checks too
}

/// A quantity the station checks name (Note::names of MpeAboveTable1, PedalDeviceOutOfLimit).
QString quantityName(const QString &key)
{
    if (key == QLatin1String("time"))
        return Labels::tr("time");
    if (key == QLatin1String("speed"))
        return Labels::tr("speed");
    if (key == QLatin1String("position"))
        return Labels::tr("position");
    if (key == QLatin1String("heading"))
        return Labels::tr("heading");
    if (key == QLatin1String("trigger_force"))
        return Labels::tr("trigger force");
    if (key == QLatin1String("delay"))
        return Labels::tr("switch delay");
    if (key == QLatin1String("force_error"))
        return Labels::tr("force error");
    return key;
}

/// Preparation items by their clause and wording in the language shown.
QString preparationItemNames(const QStringList &ids)
{
    const bool zh = Language::current() == QLatin1String("zh_CN");
    QStringList out;
    for (const QString &id : ids) {
        const core::PreparationItem *item = core::preparationItem(id);
        if (!item) {
            out << id;
            continue;
        }
        out << QStringLiteral("%1 %2").arg(QString::fromUtf8(item->clause),
                                            QString::fromUtf8(zh ? item->zh : item->en));
    }
    return out.join(Labels::tr("; "));
}

QString listOf(const QStringList &names, QString (*one)(const QString &))
{
    QStringList out;
    for (const QString &n : names)
        out << one(n);
    return out.join(Labels::tr(", "));
}

} // namespace

int Labels::laneDecimals()
{
    return core::recordFigureSpec(core::RecordFigure::LaneDeparture).decimals;
}

QString Labels::checkValue(const core::CheckResult &c, const Units &u, bool absoluteTime)
{
    // The pedal check's value is the GPS time of t_a0: shown as the UTC time of day (the run's
    // heading gives the date), not a number of seconds.
    if (c.id == QLatin1String("pedal_event"))
        return std::isfinite(c.measured) ? core::formatUtcTimeOfDay(c.measured, absoluteTime)
                                         : Units::missing();
    return shownValue(c, c.measured, u);
}

QString Labels::checkLimit(const core::CheckResult &c, const Units &u)
{
    const QString required = stationCheckRequirement(c.id);
    if (!required.isEmpty())
        return required;
    if (!std::isfinite(c.limit))
        return QString();
    if (c.id == QLatin1String("ambient_temperature"))
        return QStringLiteral("%1 … %2").arg(u.formatNumber(0.0, 1), u.formatNumber(40.0, 1))
            + QStringLiteral(" °C");
    return core::limitComparisonSign(c) + shownValue(c, c.limit, u);
}

QString Labels::stationCheckRequirement(const QString &id)
{
    // The words of core::stationCheckRequirement, translated.
    if (id == QLatin1String("instrument_calibration"))
        return tr("valid on the test date");
    if (id == QLatin1String("instrument_accuracy"))
        return tr("within Table 1");
    if (id == QLatin1String("gnss_signals"))
        return tr("BDS, ≥ 2 frequency bands");
    if (id == QLatin1String("pedal_device"))
        return tr("within 5.4.2.1-5.4.2.3");
    if (id == QLatin1String("preparation"))
        return tr("each item met or not applicable");
    return QString();
}

QString Labels::checkFailure(const core::CheckResult &c, const Units &u, bool absoluteTime)
{
    const QString value = checkValue(c, u, absoluteTime);
    const QString limit = checkLimit(c, u);
    if (c.status == core::CheckStatus::NotEvaluable)
        return tr("%1 not evaluable").arg(checkName(c.id));
    if (c.status == core::CheckStatus::NotRecorded)
        return tr("%1 not recorded").arg(checkName(c.id));
    // The instruments and the preparation: the note names the serial, quantity or item.
    if (!c.reason.isEmpty()
        && (c.id == QLatin1String("instrument_calibration")
            || c.id == QLatin1String("instrument_accuracy")
            || c.id == QLatin1String("gnss_signals") || c.id == QLatin1String("pedal_device")
            || c.id == QLatin1String("preparation")))
        return tr("%1 not met: %2").arg(checkName(c.id), note(c.reason, u, absoluteTime));
    if (c.status == core::CheckStatus::Deviation)
        return tr("Started by a trigger, not by the brake pedal switch (GB/T 44415-2024 5.4.2.4)");
    if (c.id == QLatin1String("pedal_event"))
        return tr("Pedal event outside the recorded data");
    if (c.id == QLatin1String("stopped"))
        return tr("Did not stop (lowest speed %1)").arg(value);
    if (c.id == QLatin1String("no_gap"))
        return tr("Gap of %1 in the recording (limit %2)").arg(value, limit);
    if (c.id == QLatin1String("pre_pedal_duration"))
        return tr("Only %1 recorded before the pedal (required %2)").arg(value, limit);
    if (c.id == QLatin1String("speed_steadiness"))
        return tr("Speed before the pedal varies by %1 (limit %2)").arg(value, limit);
    if (c.id == QLatin1String("speed_halves"))
        return tr("Mean speeds of the two halves before the pedal differ by %1 (limit %2)")
            .arg(value, limit);
    if (c.id == QLatin1String("rtk_fixed") || c.id == QLatin1String("data_rate"))
        return tr("%1 %2 (required %3)").arg(checkName(c.id), value, limit);
    return tr("%1 %2 (limit %3)").arg(checkName(c.id), value, limit);
}

QString Labels::verdictLimit(const core::VerdictResult &v, const Units &u)
{
    if (!std::isfinite(v.limit))
        return QString();
    const QString cmp = v.id == QLatin1String("mfdd") ? QStringLiteral("≥ ") : QStringLiteral("≤ ");
    // The limit with the precision of its value, as the record prints it.
    if (v.id == QLatin1String("lane"))
        return cmp + u.formatDistance(v.limit, laneDecimals());
    if (v.id == QLatin1String("distance"))
        return cmp + u.formatDistance(v.limit, 2);
    return cmp + u.formatWithUnit(v.limit, v.unit);
}

QString Labels::verdictFailure(const core::BrakeRunResult &r, const core::VerdictResult &v,
                               const Units &u)
{
    if (v.id == QLatin1String("lane"))
        return tr("Leaves the lane by %1").arg(u.formatDistance(v.measured, laneDecimals()));
    if (v.id == QLatin1String("coordination_time"))
        return tr("Brake coordination time %1 (limit %2)")
            .arg(u.formatTime(v.measured, 3), verdictLimit(v, u));
    if (v.id == QLatin1String("braking")) {
        const core::VerdictResult *d = findVerdict(r, QStringLiteral("distance"));
        const core::VerdictResult *m = findVerdict(r, QStringLiteral("mfdd"));
        return tr("Braking: S_norm %1 (limit %2), MFDD %3 (limit %4)")
            .arg(d ? u.formatDistance(d->measured, 2) : Units::missing(),
                 d ? verdictLimit(*d, u) : Units::missing(),
                 m ? u.formatDecel(m->measured) : Units::missing(),
                 m ? verdictLimit(*m, u) : Units::missing());
    }
    return tr("%1 %2 (limit %3)")
        .arg(verdictName(v.id), u.formatWithUnit(v.measured, v.unit), verdictLimit(v, u));
}

QString Labels::uncertaintyInput(const QString &key)
{
    if (key == QLatin1String("position_noise"))
        return tr("Receiver position noise");
    if (key == QLatin1String("up_noise"))
        return tr("Receiver height noise");
    if (key == QLatin1String("speed_noise"))
        return tr("Receiver speed noise");
    if (key == QLatin1String("heading_noise"))
        return tr("Receiver heading noise");
    if (key == QLatin1String("pedal_delay"))
        return tr("Pedal switch delay (5.4.2.3)");
    if (key == QLatin1String("speed_mpe"))
        return tr("Speed MPE (Table 1)");
    if (key == QLatin1String("position_mpe"))
        return tr("Position MPE (Table 1)");
    if (key == QLatin1String("heading_mpe"))
        return tr("Heading MPE (Table 1)");
    if (key == QLatin1String("time_mpe"))
        return tr("Time MPE (Table 1)");
    if (key == QLatin1String("processing"))
        return tr("Processing (filter, interpolation)");
    if (key == QLatin1String("epoch_discretisation"))
        return tr("Epoch discretisation");
    return key;
}

QString Labels::uncertaintyMethod(core::UncertaintyMethod m)
{
    switch (m) {
    case core::UncertaintyMethod::Gum:
        return tr("law of propagation (GUM, JJF 1059.1-2012)");
    case core::UncertaintyMethod::MonteCarlo:
        return tr("Monte Carlo (JJF 1059.2-2012)");
    case core::UncertaintyMethod::None:
        break;
    }
    return tr("not evaluated");
}

QString Labels::decisionRule(core::DecisionRule r)
{
    return r == core::DecisionRule::Guarded
        ? tr("guard band w = U (ILAC-G8:09/2019 4.2.2)")
        : tr("simple acceptance, shared risk (ILAC-G8:09/2019 4.2.1)");
}

QString Labels::verdictStatus(const core::BrakeRunResult &r, const core::VerdictResult &v)
{
    return r.valid ? status(v.status) : tr("Not judged");
}

core::CheckStatus Labels::shownVerdictStatus(const core::BrakeRunResult &r,
                                             const core::VerdictResult &v)
{
    return r.valid ? v.status : core::CheckStatus::NotEvaluable;
}

QString Labels::runStatus(const core::BrakeRunResult &r)
{
    if (!r.valid)
        return tr("Invalid");
    switch (r.overall) {
    case core::CheckStatus::Pass:
        return tr("Pass");
    case core::CheckStatus::Fail:
        return tr("Fail");
    case core::CheckStatus::ConditionalPass:
        return tr("Conditional pass");
    case core::CheckStatus::ConditionalFail:
        return tr("Conditional fail");
    case core::CheckStatus::NotEvaluable:
    case core::CheckStatus::Deviation: // a check's status, never a run's
    case core::CheckStatus::NotRecorded:
        break;
    }
    return tr("Not judged");
}

QString Labels::errorText(core::ErrorCode code)
{
    switch (code) {
    case core::ErrorCode::Io:
        return tr("The file could not be read.");
    case core::ErrorCode::Format:
        return tr("The file is not a log BrakeLab can read, or it is damaged.");
    case core::ErrorCode::NoData:
        return tr("The file holds no usable GNSS epoch.");
    case core::ErrorCode::InvalidArgument:
        return tr("The file could not be read with these settings.");
    case core::ErrorCode::Cancelled:
        return tr("Loading was cancelled.");
    case core::ErrorCode::NotEvaluable:
        break;
    }
    return tr("No braking run could be evaluated in this file.");
}

namespace {
/// An error's or a warning's text with its place in the file (a line, else a byte offset): the
/// message code worded in the interface's language, or the core's English without a code.
template <class Finding>
QString placed(const Finding &f)
{
    const QString what = f.message == core::MessageCode::None ? f.detail
                                                               : Labels::message(f.message, f.args);
    if (f.line >= 0)
        return Labels::tr("Line %1: %2").arg(f.line).arg(what);
    if (f.offset >= 0)
        return Labels::tr("Byte offset %1: %2").arg(f.offset).arg(what);
    return what;
}
} // namespace

QString Labels::warningDetail(const core::Warning &w)
{
    return placed(w);
}

QString Labels::errorDetail(const core::Error &e)
{
    return placed(e);
}

namespace {

/// What a receiver stream held, in words (core::StreamSummary).
QString streamSummary(const core::StreamSummary &s)
{
    auto n = [](qint64 v) { return int(std::min<qint64>(v, INT_MAX)); };
    //: separator of a list ("3 NMEA messages, 1 UBX message")
    const QString sep = Labels::tr(", ");
    QStringList frames;
    for (const auto &[name, frameCount] : s.frames)
        frames << Labels::tr("%n %1 message(s)", nullptr, n(frameCount)).arg(name);
    QStringList rest{Labels::tr("%n message(s) rejected", nullptr, n(s.rejected)),
                     Labels::tr("%n byte(s) unrecognised", nullptr, n(s.unrecognisedBytes))};
    if (s.unsupportedFrames > 0)
        rest << Labels::tr("%n message(s) of a protocol this version does not decode", nullptr,
                           n(s.unsupportedFrames));
    if (s.ignoredFrames > 0)
        rest << Labels::tr("%n message(s) of other protocols ignored (format %1)", nullptr,
                           n(s.ignoredFrames))
                    .arg(s.format.toUpper());
    //: what a receiver log held: "5000 bytes: 3 NMEA messages; 1 message rejected, 4 bytes
    //: unrecognised"
    return Labels::tr("%1: %2; %3")
        .arg(Labels::tr("%n byte(s)", nullptr, n(s.bytes)),
             frames.isEmpty() ? Labels::tr("no receiver message") : frames.join(sep),
             rest.join(sep));
}

QString arg(const QStringList &args, int i)
{
    return i < args.size() ? args.at(i) : QString();
}

/// A text field of a test named by its key path ("plate", "form.plate", "heavy_vehicle.axles[1]
/// .tyre") as the form names it, where it is one of the form's fields; the path otherwise.
QString fieldName(const QString &path)
{
    QString key = path;
    if (key.startsWith(QLatin1String("form.")))
        key = key.mid(5);
    static const char *const kKeys[] = { "plate", "vin", "make_model", "operator", "test_site",
                                         "station", "reviewer" };
    const QString names[] = { Labels::tr("Plate number"), Labels::tr("Vehicle identification number"),
                              Labels::tr("Make and model"), Labels::tr("Operator"),
                              Labels::tr("Test site"), Labels::tr("Station"), Labels::tr("Reviewer") };
    for (std::size_t i = 0; i < std::size(kKeys); ++i)
        if (key == QLatin1String(kKeys[i]))
            return names[i];
    return path;
}

/// The number of a session's log file as the operator counts it (the file counts from 0).
QString sourceNumber(const QStringList &args)
{
    return QString::number(arg(args, 0).toLongLong() + 1);
}

/// "brakelab_operator or brakelab_supervisor" in the words of the interface.
QString roles(const QString &names)
{
    return names.split(QLatin1String(" or ")).join(Labels::tr(" or "));
}

/// The framer's reason for a reject (core rejectReasonName), in the words of the interface.
QString rejectReason(const QString &name)
{
    if (name == QLatin1String("bad checksum"))
        return Labels::tr("bad checksum");
    if (name == QLatin1String("no checksum"))
        return Labels::tr("no checksum");
    if (name == QLatin1String("truncated"))
        return Labels::tr("cut short");
    if (name == QLatin1String("too long"))
        return Labels::tr("too long");
    if (name == QLatin1String("malformed"))
        return Labels::tr("malformed");
    return name;
}

} // namespace

QString Labels::message(core::MessageCode code, const QStringList &a)
{
    using core::MessageCode;
    switch (code) {
    case MessageCode::None:
        break;
    // The system's own words (args[1]) are English: the code says enough.
    case MessageCode::FileNotOpened:
        return tr("The file cannot be opened.");
    case MessageCode::FileNotFound:
        return tr("The file does not exist: it was moved, renamed or deleted.");
    case MessageCode::FileNotReadable:
        return tr("This user may not read the file: check its permissions.");
    case MessageCode::FileNotRead:
        return tr("The file could not be read to its end: the disk or the network drive may "
                  "have failed.");
    case MessageCode::FileEmpty:
        return tr("The file is empty (0 bytes).");
    case MessageCode::CsvVersion:
        return tr("The run CSV is of version %1; this version of BrakeLab reads version 1.")
            .arg(arg(a, 0));
    case MessageCode::CsvPedalLine:
        return tr("The pedal event line has no valid time: '%1'.").arg(arg(a, 0));
    case MessageCode::CsvOriginLine:
        return tr("The origin line needs latitude, longitude and height: '%1'.").arg(arg(a, 0));
    case MessageCode::CsvNoMagic:
        return tr("Not a BrakeLab run CSV: its first line must be '# brakelab-run 1'.");
    case MessageCode::CsvMissingColumn:
        return tr("The column header lacks the column '%1'.").arg(arg(a, 0));
    case MessageCode::CsvTimeBackwards:
        return tr("The time goes backwards: %1 s after %2 s (line %3).")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::CsvNoHeader:
        return tr("The run CSV has no column header line: the file is cut short.");
    case MessageCode::CsvEmpty:
        return tr("The file holds only blank lines.");
    case MessageCode::CsvNoDataRow:
        return tr("The run CSV holds no valid data row: the file is cut short or damaged.");
    case MessageCode::StreamNotALog:
        return tr("No receiver message BrakeLab can decode was found (%1).")
            .arg(streamSummary(core::StreamSummary::fromArgs(a, 0)));
    case MessageCode::StreamNoPosition:
        return tr("No epoch with a position or speed was decoded (%1 epochs; %2).")
            .arg(arg(a, 0), streamSummary(core::StreamSummary::fromArgs(a, 1)));
    case MessageCode::VboNoDataSection:
        return tr("Not a VBO file: no [data] section in its %1 lines.").arg(arg(a, 0));
    case MessageCode::VboNoDataRow:
        return tr("The VBO file has no readable data row (%1 rows rejected).").arg(arg(a, 0));
    case MessageCode::TooFewTimedEpochs:
        return tr("The log holds fewer than two epochs with a time.");
    case MessageCode::TooFewUsableEpochs:
        return tr("The log holds fewer than two epochs with time, position and speed.");
    case MessageCode::NoPedalEvent:
        if (a.isEmpty())
            return tr("The log holds no brake-pedal event: connect the pedal switch to the "
                      "receiver's event input (GB/T 44415-2024 5.4.2.4). To evaluate this log "
                      "anyway, choose a trigger under \"Start of the run\" in the inspection "
                      "form and open the log again: the deceleration above a threshold. Such "
                      "runs are listed as a deviation.");
        return tr("The log holds no brake-pedal event: connect the pedal switch to the "
                  "receiver's event input (GB/T 44415-2024 5.4.2.4). To evaluate this log "
                  "anyway, choose a trigger under \"Start of the run\" in the inspection form "
                  "and open the log again: a channel of the log above a threshold (%1) or the "
                  "deceleration. Such runs are listed as a deviation.")
            .arg(a.join(QStringLiteral(", ")));
    case MessageCode::JournalFolderNotCreated:
        return tr("The recording folder %1 cannot be created.").arg(arg(a, 0));
    case MessageCode::JournalNotClosed:
        return tr("%1 holds a recording that was not closed cleanly: recover it, or record into "
                  "another folder.")
            .arg(arg(a, 0));
    case MessageCode::JournalExists:
        return tr("%1 already holds a recording: record into another folder.").arg(arg(a, 0));
    case MessageCode::JournalFileNotCreated:
        return tr("The journal file %1 cannot be created: check that the folder can be written "
                  "and the disk is not full.")
            .arg(arg(a, 0));
    case MessageCode::JournalNotMarked:
        return tr("%1 cannot be written.").arg(arg(a, 0));
    case MessageCode::JournalWriteFailed:
        return tr("The received bytes could not be written to the journal: check that the disk "
                  "is not full.");
    case MessageCode::SessionNotJson:
        return tr("The file is not valid JSON: it is damaged or cut short.");
    case MessageCode::SessionNoObject:
        return tr("The file holds JSON, but no BrakeLab session.");
    case MessageCode::SessionFormatKey:
        return tr("The file is not a BrakeLab session: it lacks the mark of a session file.");
    case MessageCode::SessionVersion:
        return tr("The session file is of version %1; this version of BrakeLab reads session "
                  "files up to version %2.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyNotDateTime:
        return tr("%1 is not a date and time (ISO 8601, e.g. 2025-03-14T09:30:00).").arg(arg(a, 0));
    case MessageCode::KeyNotNumberOrNull:
        return tr("%1 must be a number or empty.").arg(arg(a, 0));
    case MessageCode::KeyNotNumber:
        return tr("%1 must be a number.").arg(arg(a, 0));
    case MessageCode::KeyNotWholeNumber:
        return tr("%1 must be a whole number, 0 or more.").arg(arg(a, 0));
    case MessageCode::KeyNotTrials:
        return tr("%1 must be 0 (the adaptive number of trials) or a whole number from %2 to %3.")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::KeyNotBool:
        return tr("%1 must be yes or no (true or false).").arg(arg(a, 0));
    case MessageCode::KeyNotText:
        return tr("%1 must be text.").arg(arg(a, 0));
    case MessageCode::KeyNotObject:
        return tr("%1 must be a group of values ({…}).").arg(arg(a, 0));
    case MessageCode::KeyNotObjectOrNull:
        return tr("%1 must be a group of values ({…}) or empty.").arg(arg(a, 0));
    case MessageCode::KeyNotArray:
        return tr("%1 must be a list ([…]).").arg(arg(a, 0));
    case MessageCode::KeyNotOneOf:
        return tr("%1 must be one of: %2.").arg(arg(a, 0), a.mid(1).join(tr(", ")));
    case MessageCode::KeyUnknown:
        return tr("%1 holds the unknown key '%2'.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyTooManyAxles:
        return tr("%1 lists more than %2 axles.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyBaseIncomplete:
        return tr("%1 needs a valid latitude, longitude and height of the base station.")
            .arg(arg(a, 0));
    case MessageCode::KeyBadBudget:
        return tr("%1 is not a valid measurement uncertainty budget.").arg(arg(a, 0));
    case MessageCode::SourceFormatUnknown:
        return tr("Log file %1 of the session is of an unknown format.").arg(sourceNumber(a));
    case MessageCode::SourceEncodingUnknown:
        return tr("The data embedded for log file %1 of the session are of an unknown encoding.")
            .arg(sourceNumber(a));
    case MessageCode::SourceDataCorrupt:
        return tr("The data embedded for log file %1 of the session are damaged.")
            .arg(sourceNumber(a));
    case MessageCode::SourceNoSha:
        return tr("Log file %1 of the session has no SHA-256.").arg(sourceNumber(a));
    case MessageCode::SourceShaMismatch:
        return tr("The data embedded for log file %1 of the session do not match their "
                  "SHA-256: they were changed.")
            .arg(sourceNumber(a));
    case MessageCode::SourceNoData:
        return tr("Log file %1 of the session has neither embedded data nor a path to its file.")
            .arg(sourceNumber(a));
    case MessageCode::ArchiveInitNeedsServer:
        return tr("Only an archive server is initialised "
                  "(postgresql://USER@HOST[:PORT]/DBNAME); a folder archive is created by "
                  "its first save.");
    case MessageCode::ArchiveNoRolesInFolder:
        return tr("Roles are held by an archive server; a folder archive has none.");
    case MessageCode::ArchiveUnknownRole:
        return tr("Unknown role '%1': operator, supervisor or auditor.").arg(arg(a, 0));
    case MessageCode::ArchiveNoLogin:
        return tr("The server %1 has no login '%2': its administrator creates it first.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveRoleNeeded:
        return tr("The archive server %1 does not let the login %2 do this: it needs the role %3.")
            .arg(arg(a, 0), arg(a, 1), roles(arg(a, 3)));
    case MessageCode::ArchiveIsAFile:
        return tr("%1 is a file; an archive is a folder holding %2.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveFolderNotCreated:
        return tr("The archive folder %1 cannot be created.").arg(arg(a, 0));
    case MessageCode::ArchiveFolderReadOnly:
        return tr("The archive folder %1 is read-only: tests cannot be saved there.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveNone:
        return tr("There is no archive in %1.").arg(arg(a, 0));
    case MessageCode::ArchiveNoSchemaVersion:
        return tr("%1 has no valid schema version.").arg(arg(a, 0));
    case MessageCode::ArchiveNotArchiveOrDamaged:
        return tr("%1 is not a BrakeLab archive or is damaged.").arg(arg(a, 0));
    case MessageCode::ArchiveNewerSchema:
        return tr("The archive %1 has schema version %2; this BrakeLab %4 reads up to version %3.")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::ArchiveServerNotCreated:
        return tr("The database %1 holds no BrakeLab archive yet: its administrator "
                  "creates it first.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveServerOldSchema:
        return tr("The archive %1 has schema version %2: its administrator upgrades it to "
                  "version %3.")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveFolderHoldsNone:
        return tr("%1 holds no archive (opened read-only: none can be created).").arg(arg(a, 0));
    case MessageCode::ArchiveNeedsUpgrade:
        return tr("The archive %1 has schema version %2 and must be upgraded to version "
                  "%3, which needs write access.")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveForeignDatabase:
        return tr("%1 is a database, but not a BrakeLab archive.").arg(arg(a, 0));
    case MessageCode::ArchiveFileRole:
        return tr("The file %1 has an unknown role '%2'.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveNotFileName:
        return tr("'%1' is not a file name.").arg(arg(a, 0));
    case MessageCode::ArchiveFileNoSha:
        return tr("The file %1 has no SHA-256.").arg(arg(a, 0));
    case MessageCode::ArchiveNoLog:
        return tr("A test needs at least one log file.");
    case MessageCode::ArchiveLogsResults:
        return tr("%1 log files but %2 results.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveFileNotRead:
        return tr("The file %1 cannot be read.").arg(arg(a, 0));
    case MessageCode::ArchiveFileSize:
        return tr("The file %1 has %2 bytes, but %3 were declared.")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveFileChanged:
        return tr("The file %1 changed after it was read: its SHA-256 differs.").arg(arg(a, 0));
    case MessageCode::ArchiveNoRecord:
        return tr("Test %1 holds no printed record.").arg(arg(a, 0));
    case MessageCode::ArchiveOpenReadOnly:
        return tr("The archive %1 is open read-only.").arg(arg(a, 0));
    case MessageCode::ArchiveNoTest:
        return tr("The archive has no test %1.").arg(arg(a, 0));
    case MessageCode::ArchiveReplacedAmend:
        return tr("Test %1 was replaced by test %2: amend test %2.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveVoidNotAmended:
        return tr("Test %1 is void and cannot be amended.").arg(arg(a, 0));
    case MessageCode::ArchiveVoidNeedsReason:
        return tr("A test is voided with a reason.");
    case MessageCode::ArchiveReplacedVoid:
        return tr("Test %1 was replaced by test %2: void test %2.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveVoidedOn:
        return tr("Test %1 was voided on %2 by %3.").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveContentNotJson:
        return tr("The archived content of test %1 is damaged (not JSON).").arg(arg(a, 0));
    case MessageCode::ArchiveMissingFile:
        return tr("The archive %1 does not hold the file %2 (SHA-256 %3).")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::ArchiveFileMismatch:
        return tr("The file %1 in the archive %2 does not match its SHA-256.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveNotCreated:
        return tr("The folder %1 cannot be created.").arg(arg(a, 0));
    case MessageCode::ArchiveFileNotWritten:
        return tr("The file %1 cannot be written.").arg(arg(a, 0));
    case MessageCode::ArchiveSyncDirection:
        return tr("Sync uploads a folder archive to an archive server.");
    case MessageCode::ArchiveSyncReadOnly:
        return tr("The archive %1 is read-only: its tests cannot be marked as synced.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveServerOtherContent:
        return tr("The server holds test %1 with other content.").arg(arg(a, 0));
    case MessageCode::ArchiveSyncNoPrevious:
        return tr("The version it replaces is not on the server.");
    case MessageCode::ArchiveSyncNoVoided:
        return tr("The test it voids is not on the server.");
    case MessageCode::ArchiveStoreDiskFull:
        return tr("The disk of the archive is full: %1 cannot be written; nothing was saved.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveStoreReadOnly:
        return tr("The archive's file store cannot be written (read-only): %1; nothing was saved.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveCannotWriteInto:
        return tr("Nothing can be written into %1.").arg(arg(a, 0));
    case MessageCode::ArchiveCannotMakeReadOnly:
        return tr("%1 cannot be made read-only.").arg(arg(a, 0));
    case MessageCode::ArchiveCannotStore:
        return tr("%1 cannot be stored.").arg(arg(a, 0));
    case MessageCode::ArchiveNotSha:
        return tr("'%1' is not a SHA-256.").arg(arg(a, 0));
    case MessageCode::ArchiveStoreFolderNotCreated:
        return tr("The store folder %1 cannot be created.").arg(arg(a, 0));
    case MessageCode::ArchiveStoreChanged:
        if (arg(a, 0).isEmpty())
            return tr("The data changed after they were read: their SHA-256 is no longer %1.")
                .arg(arg(a, 1));
        return tr("%1 changed after it was read: its SHA-256 is no longer %2.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveStoreMissing:
        return tr("The file %1 is missing from the store.").arg(arg(a, 0));
    case MessageCode::ArchiveStoreMismatch:
        return tr("%1 does not match its SHA-256: it was changed.").arg(arg(a, 0));
    case MessageCode::ArchiveDriverMissing:
        return tr("The database driver %1 is not installed (package %2).")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveServerPassword:
        return tr("The archive server %1 did not accept the login without its password "
                  "(put it in ~/.pgpass or PGPASSWORD).")
            .arg(arg(a, 0));
    case MessageCode::ArchiveServerRefuses:
        return tr("The archive server %1 refuses this.").arg(arg(a, 0));
    case MessageCode::ArchiveServerBusy:
        return tr("The archive server %1 stayed busy with other saves; nothing was saved.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveServerFull:
        return tr("The disk of the archive server %1 is full; nothing was saved.").arg(arg(a, 0));
    case MessageCode::ArchiveServerReadOnly:
        return tr("The archive on %1 is open read-only; nothing was saved.").arg(arg(a, 0));
    case MessageCode::ArchiveServerDamaged:
        return tr("The archive server %1 reports damaged data.").arg(arg(a, 0));
    case MessageCode::ArchiveServerNoArchive:
        return tr("%1 holds no BrakeLab archive.").arg(arg(a, 0));
    case MessageCode::ArchiveServerUnreachable:
        return tr("The archive server %1 cannot be reached: check the network and the address.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveServerError:
        return tr("The archive server %1 reported an error.").arg(arg(a, 0));
    case MessageCode::ArchiveDiskFull:
        return tr("The disk of the archive %1 is full; nothing was saved.").arg(arg(a, 0));
    case MessageCode::ArchiveReadOnly:
        return tr("The archive %1 cannot be written (read-only); nothing was saved.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveLocked:
        return tr("The archive %1 stayed locked by another program; nothing was saved.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveDamaged:
        return tr("The archive database %1 is damaged.").arg(arg(a, 0));
    case MessageCode::ArchiveNotBrakeLab:
        return tr("%1 is not a BrakeLab archive.").arg(arg(a, 0));
    case MessageCode::ArchiveDatabaseError:
        return tr("The archive database %1 reported an error.").arg(arg(a, 0));
    case MessageCode::ArchiveNoStatement:
        return tr("This version of BrakeLab has no statement for the database driver %1.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveDatabaseReadOnly:
        return tr("%1 is open read-only.").arg(arg(a, 0));
    case MessageCode::ArchiveBadAddress:
        return tr("'%1' is not an archive server address; the form is "
                  "postgresql://USER@HOST[:PORT]/DBNAME.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveAddressPassword:
        return tr("The archive server address must not hold the password: put it in "
                  "~/.pgpass (or PGPASSWORD), or let BrakeLab ask for it.");
    case MessageCode::ArchiveTlsRequired:
        return tr("The connection to the archive server %1 would not be encrypted and verified. "
                  "A server on another machine needs sslmode=verify-full and the station's CA "
                  "certificate: set them in Preferences.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveAddressParameter:
        return tr("The server address setting '%1' is not taken.").arg(arg(a, 0));
    case MessageCode::ArchiveTlsFileMissing:
        return tr("The certificate file %2 (%1) cannot be read.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveTlsKeyAccess:
        return tr("The client key %1 can be read or changed by other users: make it readable "
                  "by its owner only.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveTlsNotOffered:
        return tr("The archive server %1 offers no encrypted connection: ask the station's IT "
                  "to turn TLS on.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveTlsUntrusted:
        return tr("The archive server %1 was refused: its certificate is not signed by the "
                  "station's CA certificate %2. This may not be the station's server.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveTlsWrongHost:
        return tr("The archive server %1 was refused: its certificate is for another host name "
                  "than %2.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveTlsExpired:
        return tr("The archive server %1 was refused: its certificate has expired or is not yet "
                  "valid.")
            .arg(arg(a, 0));
    case MessageCode::ArchiveTlsClientRefused:
        return tr("The archive server %1 refused the client certificate of %2.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::ArchiveTlsClientNeeded:
        return tr("The archive server %1 asks %2 for a client certificate: set the certificate "
                  "and its key in Preferences.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::StationKeyNoSodium:
        return tr("The signing library could not be initialised.");
    case MessageCode::StationKeyExists:
        return tr("%1 exists already: a station key is never overwritten.").arg(arg(a, 0));
    case MessageCode::StationKeyPubNotWritten:
        return tr("The public key file of the station key %1 cannot be written.").arg(arg(a, 0));
    case MessageCode::StationKeyNone:
        return tr("There is no station key %1.").arg(arg(a, 0));
    case MessageCode::StationKeyOtherOwner:
        return tr("The station key %1 belongs to another user: only its owner uses it.")
            .arg(arg(a, 0));
    case MessageCode::StationKeyOthersAccess:
        return tr("The station key %1 can be read or changed by other users: make it "
                  "readable by its owner only.")
            .arg(arg(a, 0));
    case MessageCode::StationKeyNotAKey:
        return tr("%1 is not a BrakeLab station key.").arg(arg(a, 0));
    case MessageCode::StationKeyDamaged:
        return tr("The station key %1 is damaged: its parts do not match. Restore it from its "
                  "backup.")
            .arg(arg(a, 0));
    case MessageCode::StationKeyPassphraseNeeded:
        return tr("The station key %1 is protected by a passphrase, and it has not been "
                  "entered: BrakeLab asks for it after the start and after Preferences.")
            .arg(arg(a, 0));
    case MessageCode::StationKeyWrongPassphrase:
        return tr("Wrong passphrase for the station key %1.").arg(arg(a, 0));
    case MessageCode::StationKeyUnprotected:
        return tr("The station key %1 is stored without a passphrase: whoever copies the file "
                  "can seal records. Protect it with a passphrase.")
            .arg(arg(a, 0));
    case MessageCode::StationKeyPassphraseMismatch:
        return tr("The two passphrases differ.");
    case MessageCode::StationKeyPassphraseTooShort:
        return tr("The passphrase must have at least %1 characters.").arg(arg(a, 0));
    case MessageCode::StationKeyAlreadyProtected:
        return tr("The station key %1 is protected by a passphrase already.").arg(arg(a, 0));
    case MessageCode::EpochsWithoutSpeed: {
        const QString f = arg(a, 3);
        const QString source = f == QLatin1String("novatel") ? QStringLiteral("NovAtel BESTVEL")
            : f == QLatin1String("nmea")                     ? QStringLiteral("NMEA RMC / VTG")
            : f == QLatin1String("ubx")                      ? QStringLiteral("UBX NAV-PVT")
                                                             : QString();
        return (source.isEmpty()
                    ? tr("No speed: of %1 epochs with a time, %2 have a position but only %3 a "
                         "speed over ground. A braking run needs the receiver's speed at every "
                         "epoch. BrakeLab can still convert the positions to a run CSV "
                         "(brakelab-cli convert).")
                    : tr("No speed: of %1 epochs with a time, %2 have a position but only %3 a "
                         "speed over ground (%4). A braking run needs the receiver's speed at "
                         "every epoch. BrakeLab can still convert the positions to a run CSV "
                         "(brakelab-cli convert)."))
            .arg(arg(a, 0), arg(a, 1), arg(a, 2), source);
    }
    case MessageCode::EpochsWithoutPosition:
        return tr("No position: of %1 epochs with a time, only %2 have a position (%3 have a "
                  "speed). A braking run needs both at every epoch.")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::NmeaWithoutGga:
        return tr("No GGA sentence: %2 of %1 epochs have the time, position and speed of RMC, but "
                  "the fix quality (RTK fixed) and the height come from GGA, which the log does "
                  "not hold. Record GGA together with RMC. BrakeLab can still convert the "
                  "horizontal track to a run CSV (brakelab-cli convert).")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::EpochsWithoutHeight:
        return tr("No height: %2 of %1 epochs have a time, a horizontal position and a speed, but "
                  "none has a height. BrakeLab can still convert the horizontal track to a run "
                  "CSV (brakelab-cli convert).")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbNotVbb:
        return tr("This is not a VBOX .vbb file: it does not begin with “VBB”.");
    case MessageCode::VbbVersion:
        return tr("The VBB file is of format version %1, which this version does not know (it reads versions 1 and 2).").arg(arg(a, 0));
    case MessageCode::VbbRecordTooLong:
        return tr("A record of type %1 in the VBB file claims more than %2 bytes: the file is damaged here.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbUnknownGroup:
        return tr("A sample of channel group %1, which the VBB file never defines: the file is damaged here.").arg(arg(a, 0));
    case MessageCode::VbbValueTypeSize:
        return tr("The VBB header item “%1” has value type %2, whose size is not known: the file is damaged or of a newer kind.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbDumpType:
        return tr("A binary block of the VBB file has value type %1 (13 expected): the file is damaged here.").arg(arg(a, 0));
    case MessageCode::VbbRecordType:
        return tr("The VBB file holds a record of type %1, which this version does not know: the file is damaged or of a newer kind.").arg(arg(a, 0));
    case MessageCode::VbbGroupChannel:
        return tr("Channel group %1 of the VBB file names channel %2, which the file never defines.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbChannelType:
        return tr("The VBB channel “%1” has value type %2, which a sample cannot hold.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbGroupEmpty:
        return tr("Channel group %1 of the VBB file has no channels.").arg(arg(a, 0));
    case MessageCode::VbbEndsInHeader:
        return tr("The VBB file ends inside its header (%1 bytes): it was cut short.").arg(arg(a, 0));
    case MessageCode::VbbEndsInRecord:
        return tr("The VBB file ends inside a record (type %1, %2 bytes of it): it was cut short; the samples before are kept.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::VbbNoSample:
        return tr("The VBB file holds no sample with time, latitude and longitude (%1 samples of other channel groups, %2 rejected).").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnProtocolNotDecoded:
        return tr("%1 messages are not decoded by this version; they are skipped.").arg(arg(a, 0));
    case MessageCode::WarnFrameRejected:
        //: a receiver frame rejected by the framer: protocol, reason, length
        return tr("%1 frame rejected: %2 (%3 bytes).").arg(arg(a, 0), rejectReason(arg(a, 1)), arg(a, 2));
    case MessageCode::WarnBytesSkipped:
        return tr("%1 unrecognised bytes skipped.").arg(arg(a, 0));
    case MessageCode::WarnFramesIgnored:
        return tr("%1 %2 frames ignored: the log was read as %3.").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::WarnFurtherWarnings:
        return tr("%1 further warnings are not listed.").arg(arg(a, 0));
    case MessageCode::RejectTooShort:
        return tr("%1 message rejected: the %2 block has %3 bytes, at least %4 expected.").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::RejectWrongLength:
        return tr("%1 message rejected: the %2 payload has %3 bytes, %4 expected.").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::RejectSbfEventOffset:
        return tr("%1 message rejected: the ExtEvent offset of %2 s is implausible.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::RejectBlockLength:
        return tr("%1 message rejected: its length field %2 does not match the block of %3 bytes.").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectFrameLength:
        return tr("%1 message rejected: its length field %2 does not match the frame of %3 bytes.").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectTimeStamp:
        return tr("%1 message rejected: its time stamp (week %2, %3 ms) is implausible.").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectNovatelBody:
        return tr("%1 message rejected: the %4-byte body of %2 (id %3) cannot be read.").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::RejectNovatelMarkTime:
        return tr("%1 message rejected: MARK%2TIME at week %3, %4 s (offset %5 s) is implausible.").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3), arg(a, 4));
    case MessageCode::RejectMalformedHeader:
        return tr("%1 message rejected: its log header is malformed.").arg(arg(a, 0));
    case MessageCode::RejectBadCrc:
        return tr("%1 message rejected: bad CRC.").arg(arg(a, 0));
    case MessageCode::RejectTruncatedHeader:
        return tr("%1 message rejected: its log header is malformed or cut short.").arg(arg(a, 0));
    case MessageCode::RejectUbxItow:
        return tr("%1 message rejected: the %2 time of week %3 ms is beyond one week.").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectUbxRelposned:
        return tr("%1 message rejected: NAV-RELPOSNED version %2 with %3 payload bytes (version 0 with 40 or version 1 with 64 expected).").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::RejectUbxTm2Edge:
        return tr("%1 message rejected: the TIM-TM2 rising edge at week %2, %3 ms + %4 ns is implausible.").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::RejectUbxTm2TimeBase:
        return tr("%1 message rejected: TIM-TM2 with the reserved time base 3.").arg(arg(a, 0));
    case MessageCode::RejectFrameTooShort:
        return tr("%1 message rejected: a frame of %2 bytes is too short.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnSbfNoClockBias:
        return tr("SBF ExtEvent without a receiver clock bias (no PVT in the last 10 minutes): the event is taken in receiver time.");
    case MessageCode::WarnUbxEdgesMissed:
        return tr("UBX TIM-TM2 EXTINT%1: the edge count jumped from %2 to %3; %4 rising edge(s) were missed.").arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::WarnUbxTm2Utc:
        return tr("UBX TIM-TM2 in UTC before the stream gave GPS−UTC: %1 s assumed.").arg(arg(a, 0));
    case MessageCode::WarnUbxTm2ReceiverTime:
        return tr("The UBX TIM-TM2 time base is receiver time; it is taken as GPS time.");
    case MessageCode::WarnUbxNoDate:
        return tr("The UBX stream has no GPS week or UTC date: times are GPS seconds of day.");
    case MessageCode::WarnNovatelMarkFromPos:
        return tr("NovAtel event input %1: no MARK%1TIME in the stream; the events are taken from the MARK%1POS header times.").arg(arg(a, 0));
    case MessageCode::WarnNovatelMarkClock:
        return tr("NovAtel MARK%1TIME with clock status %2 (not VALID): the event time may be off by the clock offset.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnNovatelMarkTimePos:
        return tr("NovAtel MARK%1TIME and MARK%1POS differ by %2 ms.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnNovatelMarkPosTime:
        return tr("NovAtel MARK%1POS and MARK%1TIME differ by %2 ms.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnNovatelUnknownTime:
        return tr("%1 logs with time status UNKNOWN were skipped.").arg(arg(a, 0));
    case MessageCode::WarnNmeaDateJump:
        return tr("The NMEA date %1 disagrees with the date of the earlier sentences; the first date is kept.").arg(arg(a, 0));
    case MessageCode::WarnNmeaNoDate:
        return tr("The NMEA stream has no date (no valid RMC or ZDA): times are GPS seconds of day.");
    case MessageCode::WarnNmeaNoSeparation:
        return tr("NMEA altitude without the geoid separation: the ellipsoidal height is unknown; the height channel is left empty.");
    case MessageCode::WarnNmeaNoChecksum:
        return tr("NMEA sentences without a checksum were accepted.");
    case MessageCode::WarnStationMoved:
        return tr("RTCM3 %1: the base station position changed; the first one is the origin of the local frame.").arg(arg(a, 0));
    case MessageCode::WarnCsvRowInvalid:
        return tr("Row skipped: %1 is empty or invalid.").arg(arg(a, 0));
    case MessageCode::WarnCsvRowDuplicate:
        return tr("Row skipped: the time %1 s is repeated (also on line %2).").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnRowsSkipped:
        return tr("%1 rows skipped in all.").arg(arg(a, 0));
    case MessageCode::WarnVboxNoEventTime:
        return tr("%1 brake trigger without an event time: the pedal event is taken at the sample time.").arg(arg(a, 0));
    case MessageCode::WarnVboxEventTimeUnfit:
        return tr("%1 brake trigger event time %2 s does not fit (0 < t ≤ %3 s): the pedal event is taken at the sample time.").arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::WarnVboHeaderDate:
        return tr("The date in the VBO header is invalid.");
    case MessageCode::WarnVboColumns:
        return tr("The VBO [column names] lack time, latitude or longitude.");
    case MessageCode::WarnVboRowRejected:
        return tr("VBO row rejected: %1 of %2 columns; time, latitude or longitude unreadable.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnFileNoDate:
        return tr("The %1 file has no date: times are GPS seconds of day.").arg(arg(a, 0));
    case MessageCode::WarnVbbSampleRange:
        return tr("VBB sample rejected: time, latitude or longitude out of range.");
    case MessageCode::WarnPedalNoTime:
        return tr("A pedal event without a valid time was ignored.");
    case MessageCode::WarnPedalInsideRun:
        return tr("The pedal event at %1 s was ignored: it falls inside the run that started at %2 s.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::WarnEpochsSkipped:
        return tr("%1 epochs without time, position or speed, or out of time order, were not evaluated.").arg(arg(a, 0));
    case MessageCode::TriggerSyntax:
        return tr("The trigger \"%1\" is not understood: write CHANNEL>VALUE or decel>VALUE "
                  "(e.g. Brake_Pressure_Front>2, decel>3).")
            .arg(arg(a, 0));
    case MessageCode::TriggerThreshold:
        return tr("The trigger \"%1\": its threshold \"%2\" is not a number (for the "
                  "deceleration: a value in m/s² greater than 0).")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::TriggerChannelUnknown:
        if (a.size() > 1)
            return tr("The trigger channel \"%1\" is not in the log. Channels in the log: %2.")
                .arg(arg(a, 0), a.mid(1).join(QStringLiteral(", ")));
        return tr("The trigger channel \"%1\" is not in the log: it holds no further channel; "
                  "choose the deceleration as the trigger.")
            .arg(arg(a, 0));
    case MessageCode::TriggerNoCrossing:
        if (!arg(a, 1).isEmpty())
            return tr("The trigger %1 found no run: the value never rises above the threshold "
                      "after being at or below it (highest %2).")
                .arg(arg(a, 0), arg(a, 1));
        return tr("The trigger %1 found no run: the value never rises above the threshold after "
                  "being at or below it.")
            .arg(arg(a, 0));
    case MessageCode::ProfileUnfitField:
        return tr("The receiver profile does not fit this log: field %2 of the %1 sentence should "
                  "hold the %3, but it holds “%4”.")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2), arg(a, 3));
    case MessageCode::ProfileNoSentence:
        return tr("The receiver profile “%1” does not fit this log: it holds no %2 sentence.")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyNotDate:
        return tr("%1 is not a date of the form YYYY-MM-DD.").arg(arg(a, 0));
    case MessageCode::KeyMissing:
        return tr("%1 lacks the entry “%2”.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::KeyTooLong:
        return tr("%1 is longer than %2 characters.").arg(arg(a, 0), arg(a, 1));
    case MessageCode::RegisterNotJson:
        return tr("This file is not an instrument register: %1").arg(arg(a, 0));
    case MessageCode::RegisterNoList:
        return tr("This file is not an instrument register: it has no list “instruments”.");
    case MessageCode::RegisterTooMany:
        return tr("The instrument register holds more than %1 instruments.").arg(arg(a, 0));
    case MessageCode::RegisterDuplicateSerial:
        return tr("Two instruments in service have the serial number %1.").arg(arg(a, 0));
    case MessageCode::FileTooLarge:
        return tr("%1 is %3 bytes long: BrakeLab takes at most %2 bytes.")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::NotUtf8:
        return tr("%1 is not UTF-8 text without NUL characters (at byte %2).")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::FieldTooLong:
        return tr("%1 has %3 characters: BrakeLab takes at most %2.")
            .arg(fieldName(arg(a, 0)), arg(a, 1), arg(a, 2));
    }
    return QString();
}

QString Labels::transmission(const QString &key)
{
    if (key == QLatin1String("manual"))
        return tr("Manual");
    if (key == QLatin1String("automatic"))
        return tr("Automatic");
    if (key == QLatin1String("other"))
        return tr("Other");
    return tr("Not given");
}

QString Labels::brakeSystem(const QString &key)
{
    if (key == QLatin1String("hydraulic"))
        return tr("Hydraulic");
    if (key == QLatin1String("air"))
        return tr("Air");
    if (key == QLatin1String("articulated"))
        return tr("Articulated vehicle / road train");
    return key;
}

QString Labels::load(const QString &key)
{
    if (key == QLatin1String("unladen"))
        return tr("unladen");
    if (key == QLatin1String("laden"))
        return tr("laden");
    return tr("any load");
}

QString Labels::preset(const core::LimitPreset &p)
{
    const QString category
        = Language::current() == QLatin1String("zh_CN") ? p.categoryZh : p.categoryEn;
    QString text = tr("%1, %2 (%3 km/h)")
                       .arg(category, load(p.load))
                       .arg(p.initialSpeedMps * 3.6, 0, 'f', 0);
    if (p.uncertain)
        text += tr(" [unconfirmed]");
    return text;
}

QString Labels::filterMode(core::FilterMode m)
{
    return m == core::FilterMode::Iso15037 ? tr("ISO 15037-2 zero-phase low-pass")
                                           : tr("None (values as recorded)");
}

QString Labels::headingSource(core::HeadingSource s)
{
    switch (s) {
    case core::HeadingSource::DualAntenna:
        return tr("Dual antenna");
    case core::HeadingSource::CourseOverGround:
        return tr("Course over ground (approximate)");
    case core::HeadingSource::None:
        break;
    }
    return tr("None");
}

QString Labels::coordinationReference(core::CoordinationReference r)
{
    switch (r) {
    case core::CoordinationReference::Prescribed:
        return tr("75 % of the prescribed MFDD");
    case core::CoordinationReference::Measured:
        return tr("75 % of the measured MFDD");
    case core::CoordinationReference::None:
        break;
    }
    return tr("None");
}

QString Labels::clockTime(double timeS, bool absoluteTime, int decimals)
{
    if (!std::isfinite(timeS))
        return Units::missing();
    const qint64 unit = qint64(std::llround(std::pow(10.0, 9 - decimals))); // ns per last digit
    QString date;
    qint64 utcNs = 0;
    if (absoluteTime) {
        core::formats::CalendarDate d;
        core::formats::utcFromGpsNs(qint64(std::llround(timeS * 1e9 / double(unit))) * unit, d,
                                    utcNs);
        date = QStringLiteral("%1-%2-%3 ")
                   .arg(d.year)
                   .arg(d.month, 2, 10, QLatin1Char('0'))
                   .arg(d.day, 2, 10, QLatin1Char('0'));
    } else {
        // GPS seconds of day: the decoders add GPS - UTC to the receiver's UTC time of day
        // (the receiver's value, else the one in force since 2017).
        const qint64 day = core::formats::kNsPerDay;
        const qint64 gpsNs = qint64(std::llround(timeS * 1e9 / double(unit))) * unit;
        utcNs = ((gpsNs - qint64(core::formats::kCurrentLeapSeconds) * core::formats::kNsPerS)
                     % day
                 + day)
                % day;
    }
    const qint64 s = utcNs / core::formats::kNsPerS;
    const qint64 frac = (utcNs % core::formats::kNsPerS) / unit;
    QString clock = QStringLiteral("%1:%2:%3")
                        .arg(s / 3600, 2, 10, QLatin1Char('0'))
                        .arg(s / 60 % 60, 2, 10, QLatin1Char('0'))
                        .arg(s % 60, 2, 10, QLatin1Char('0'));
    if (decimals > 0)
        clock += QLatin1Char('.') + QStringLiteral("%1").arg(frac, decimals, 10, QLatin1Char('0'));
    return tr("%1 UTC", "a UTC date and time of day, or a time of day").arg(date + clock);
}

QString Labels::gpsTime(double timeS, bool absoluteTime)
{
    if (!std::isfinite(timeS))
        return Units::missing();
    if (!absoluteTime)
        return clockTime(timeS, false, 3);
    const core::GpsTimeParts t = core::gpsTimeParts(timeS);
    return tr("%1 UTC (GPS week %2, %3 s)").arg(t.utc).arg(t.week).arg(t.towS, 0, 'f', 3);
}

QString Labels::note(const core::Note &n, const Units &u, bool absoluteTime)
{
    using core::NoteCode;
    const double a = n.values[0], b = n.values[1];
    switch (n.code) {
    case NoteCode::None:
        break;
    case NoteCode::PedalAfterLastEpoch:
        return tr("Pedal event at %1 lies after the last epoch (%2).")
            .arg(gpsTime(a, absoluteTime), gpsTime(b, absoluteTime));
    case NoteCode::PedalBeforeFirstEpoch:
        return tr("Pedal event at %1 lies before the first usable epoch (%2).")
            .arg(gpsTime(a, absoluteTime), gpsTime(b, absoluteTime));
    case NoteCode::PedalInGap:
        return tr("Pedal event at %1 falls into a gap in the epochs.")
            .arg(gpsTime(a, absoluteTime));
    case NoteCode::NoStop:
        return tr("The vehicle did not stop: the speed never fell below %1 after the pedal event "
                  "(7.2.2).")
            .arg(u.formatSpeed(a));
    case NoteCode::MfddNotEvaluable:
        return tr("Mean fully developed deceleration not evaluable: the speed never fell below "
                  "0.1 v_a0 (7.3).");
    case NoteCode::PrescribedMfddNotReached:
        return tr("The deceleration never reached 75 % of the prescribed MFDD (%1); the brake "
                  "coordination time refers to the measured MFDD (7.4).")
            .arg(u.formatDecel(a));
    case NoteCode::CoordinationTimeNotEvaluable:
        return tr("Brake coordination time t_r not evaluable (7.4).");
    case NoteCode::NoNominalSpeed:
        return tr("No nominal braking speed given: corrected braking distance not evaluable "
                  "(7.5).");
    case NoteCode::HeadingFromCourseOverGround:
        return tr("Heading from course over ground: the heading at the stop is taken at the last "
                  "epoch above %1; the yaw angle is approximate (7.6).")
            .arg(u.formatSpeed(a));
    case NoteCode::NoHeading:
        return tr("No heading at the pedal or at the stop: yaw angle not evaluable (7.6).");
    case NoteCode::NoBaseline:
        return tr("Fewer than two epochs before the pedal: no braking baseline (7.7.1).");
    case NoteCode::LaneInputsMissing:
        return tr("Lane width, vehicle length or vehicle width not given: lane departure not "
                  "evaluable (7.7.2).");
    case NoteCode::DataRateBelowMinimum:
        return tr("Data update rate %1 is below %2.")
            .arg(u.formatWithUnit(a, QStringLiteral("Hz")),
                 u.formatNumber(b, 0) + QStringLiteral(" Hz"));
    case NoteCode::NotRtkFixed:
        return tr("%1 of %2 epochs of the run are not RTK fixed.")
            .arg(QString::number(std::llround(a)), QString::number(std::llround(b)));
    case NoteCode::RecordingGap:
        return tr("The recording has a gap of %1.").arg(u.formatTime(a));
    case NoteCode::PrePedalTooShort:
        return tr("Only %1 recorded before the pedal event, %2 required.")
            .arg(u.formatTime(a, 2), u.formatTime(b, 1));
    case NoteCode::AccelerationBeforePedal:
        return tr("Mean longitudinal acceleration before the pedal exceeds %1.")
            .arg(u.formatNumber(a, 1) + QStringLiteral(" ") + u.unitSymbol(QStringLiteral("m/s^2")));
    case NoteCode::YawRateBeforePedal:
        return tr("Mean yaw rate before the pedal exceeds %1.")
            .arg(u.formatNumber(a, 1) + QStringLiteral(" °/s"));
    case NoteCode::NoHeadingBeforePedal:
        return tr("No heading before the pedal.");
    case NoteCode::SpeedNotSteady:
        return tr("Speed before the pedal varies by more than ±%1.")
            .arg(u.formatNumber(a * 100.0, 0) + QStringLiteral(" %"));
    case NoteCode::NoDataBeforePedal:
        return tr("No data before the pedal.");
    case NoteCode::NotStopped:
        return tr("The vehicle did not come to a stop.");
    case NoteCode::ValueNotGiven:
        return tr("Not given");
    case NoteCode::DistanceOrMfddSuffices:
        return tr("Braking distance or MFDD: one of the two suffices (GB 7258-2017 7.10.2).");
    case NoteCode::DistanceLimitAtOtherSpeed:
        return tr("S_norm is corrected to %1, but the GB 7258 distance limit holds at %2: the "
                  "distance is not judged (set the nominal braking speed to %2, or choose the "
                  "preset of that speed).")
            .arg(u.formatSpeed(a), u.formatSpeed(b));
    case NoteCode::RoadSlopeTooSteep:
        if (std::isfinite(b))
            return tr("The longitudinal grade of the %1 recorded exceeds %2 (5.2.2).")
                .arg(u.formatDistance(b, 1), u.formatNumber(a * 100.0, 1) + QStringLiteral(" %"));
        return tr("The longitudinal grade over 50 m exceeds %1 (5.2.2).")
            .arg(u.formatNumber(a * 100.0, 1) + QStringLiteral(" %"));
    case NoteCode::RoadSlopeShortTrack:
        return tr("Only %1 of track recorded: the grade is judged over that length instead of "
                  "%2.")
            .arg(u.formatDistance(a, 1), u.formatDistance(b, 0));
    case NoteCode::SteadyWindowShort:
        return tr("Judged over the %1 recorded before the pedal instead of %2 (6.3.4).")
            .arg(u.formatTime(a, 2), u.formatTime(b, 1));
    case NoteCode::RoadSlopeNotEvaluable:
        return tr("The vehicle hardly moved: there is no track to judge the grade on.");
    case NoteCode::YawRateNotSteady:
        return tr("The yaw rate before the pedal fluctuates: its standard deviation exceeds %1 "
                  "(ISO 15037-2 6.2.2).")
            .arg(u.formatNumber(a, 1) + QStringLiteral(" °/s"));
    case NoteCode::SpeedHalvesDiffer:
        return tr("The mean speeds of the first and second half of the steady driving differ by "
                  "more than %1 (ISO 15037-2 6.2.2).")
            .arg(u.formatNumber(a * 100.0, 0) + QStringLiteral(" %"));
    case NoteCode::DeviationFilterNone:
        return tr("Evaluated without the zero-phase filter of ISO 15037-2 4.3.5 (values as "
                  "recorded).");
    case NoteCode::DeviationHeadingCog:
        return tr("Heading from course over ground instead of a dual antenna: the yaw angle is "
                  "approximate.");
    case NoteCode::DeviationAntennaOffCentre:
        return tr("Main antenna %1 ahead of and %2 left of the vehicle centre, not at the centre "
                  "(GB/T 44415-2024 6.2.3); the positions were converted to the centre.")
            .arg(u.formatDistance(a, 2), u.formatDistance(b, 2));
    case NoteCode::DeviationLeverArmNoHeading:
        return tr("Where no heading was recorded the antenna position could not be converted to "
                  "the vehicle centre.");
    case NoteCode::DeviationLimitUncertain:
        return tr("The GB 7258-2017 limit row used is not confirmed against a primary copy of the "
                  "standard.");
    case NoteCode::DeviationNominalSpeedFar:
        return tr("The initial braking speed %1 differs from the nominal %2 by more than 5 %: the "
                  "vehicle did not brake at the nominal speed (6.3.4).")
            .arg(u.formatSpeed(a), u.formatSpeed(b));
    case NoteCode::DeviationEnvironmentNotRecorded:
        return tr("No environment data recorded: temperature, wind, humidity and transverse slope "
                  "(5.1, 5.2.2).");
    case NoteCode::CheckFailed:
        return tr("failed");
    case NoteCode::NominalSpeedOutOfRange:
        return tr("Corrected braking distance not evaluable: the initial braking speed v_a0 = %1 "
                  "is more than 5 % from the nominal braking speed v'0 = %2 (allowed %3 to %4; "
                  "6.3.4, 7.5).")
            .arg(u.formatSpeed(a), u.formatSpeed(b),
                 u.formatSpeed(b * (1 - core::clause7::kNominalSpeedTolerance)),
                 u.formatSpeed(b * (1 + core::clause7::kNominalSpeedTolerance)));
    case NoteCode::NoPrescribedMfdd:
        return tr("No prescribed MFDD (no limit preset): the brake coordination time refers to "
                  "75 % of the measured MFDD %1 (7.4).")
            .arg(u.formatDecel(a));
    case NoteCode::TriggerChannel:
        return tr("Run started by a channel of the log rising above %1, not by the brake pedal "
                  "switch on the receiver's event input (GB/T 44415-2024 5.4.2.4).")
            .arg(u.formatNumber(a, 2));
    case NoteCode::TriggerDeceleration:
        return tr("Run started by the deceleration rising above %1, not by the brake pedal switch "
                  "on the receiver's event input (GB/T 44415-2024 5.4.2.4): t_a0 is later than "
                  "the pedal's.")
            .arg(u.formatDecel(a));
    case NoteCode::InstrumentsNotRecorded:
        return tr("No instrument register: the instruments and their calibration are not "
                  "recorded (ISO/IEC 17025 6.4).");
    case NoteCode::ReceiverNotResolved:
        return tr("The instrument register holds %1 receivers and neither the log nor the chosen "
                  "receiver serial number names one of them.")
            .arg(u.formatNumber(a, 0));
    case NoteCode::TestDateNotKnown:
        return tr("No test date: the calibration certificates cannot be judged.");
    case NoteCode::InstrumentNotInRegister:
        return tr("Not in the instrument register: %1.").arg(n.names.join(tr(", ")));
    case NoteCode::CertificateExpired:
        if (!std::isfinite(a))
            return tr("Calibration certificate not valid on the test date: %1.")
                .arg(n.names.join(tr(", ")));
        return tr("Calibration certificate expired %1 day(s) before the test: %2.")
            .arg(u.formatNumber(a, 0), n.names.join(tr(", ")));
    case NoteCode::NoCertificate:
        return tr("No calibration certificate valid on the test date (none with number and "
                  "validity, or one issued after the test): %1.")
            .arg(n.names.join(tr(", ")));
    case NoteCode::CertificateExpiresSoon:
        return tr("Calibration certificate expires in %1 day(s): %2.")
            .arg(u.formatNumber(a, 0), n.names.join(tr(", ")));
    case NoteCode::MpeNotStated:
        return tr("The receiver's certificate states no maximum error (GB/T 44415-2024 5.4.1.5 "
                  "Table 1).");
    case NoteCode::MpeAboveTable1:
        return tr("Certified maximum error above GB/T 44415-2024 Table 1 (%1 of the allowed): "
                  "%2.")
            .arg(u.formatWithUnit(a, QStringLiteral("ratio")), listOf(n.names, quantityName));
    case NoteCode::SignalsNotRecorded:
        return tr("The signals used are recorded neither in the log nor in the instrument "
                  "register (5.4.1.1).");
    case NoteCode::NoBeidou:
        return tr("BeiDou not used (5.4.1.1); constellations: %1.")
            .arg(n.names.isEmpty() ? tr("none") : n.names.join(tr(", ")));
    case NoteCode::SingleFrequency:
        return tr("Not multi-frequency (5.4.1.1): at most %1 band(s) of one constellation: %2.")
            .arg(u.formatNumber(a, 0), n.names.join(tr(", ")));
    case NoteCode::PedalDeviceNotRecorded:
        return tr("No pedal switch or force meter with trigger force, delay or force error in the "
                  "instrument register (5.4.2).");
    case NoteCode::PedalDeviceOutOfLimit:
        return tr("Pedal device outside GB/T 44415-2024 5.4.2 (%1 of the limit): %2.")
            .arg(u.formatWithUnit(a, QStringLiteral("ratio")), listOf(n.names, quantityName));
    case NoteCode::PreparationAnsweredNo:
        return tr("Preparation not done: %1.").arg(preparationItemNames(n.names));
    case NoteCode::PreparationUnanswered:
        return tr("Preparation not answered: %1.").arg(preparationItemNames(n.names));
    }
    return QString();
}

QString Labels::deviation(const core::Deviation &d, const Units &u, bool absoluteTime)
{
    const QString why = note(d.note, u, absoluteTime);
    if (d.code == QLatin1String("check_failed")) {
        if (d.note.code != core::NoteCode::CheckFailed)
            return tr("%1 not met: %2").arg(checkName(d.checkId), why);
        if (!std::isfinite(d.note.values[0]))
            return tr("%1: not met").arg(checkName(d.checkId));
        // The form's own values (wind in m/s as Table A.1 prints it).
        auto value = [&](double v) {
            return d.unit == QLatin1String("m/s") ? u.formatNumber(v, 1) + QStringLiteral(" m/s")
                                                  : u.formatWithUnit(v, d.unit);
        };
        return tr("%1 not met: %2, limit %3")
            .arg(checkName(d.checkId), value(d.note.values[0]), value(d.note.values[1]));
    }
    if (d.code == QLatin1String("check_not_evaluable"))
        return tr("%1 not evaluable: %2").arg(checkName(d.checkId), why);
    if (d.code == QLatin1String("not_recorded"))
        return tr("%1 not recorded: %2").arg(checkName(d.checkId), why);
    if (d.code == QLatin1String("environment_missing"))
        return tr("%1 not recorded (GB/T 44415-2024 5.1, 5.2.2).").arg(checkName(d.checkId));
    return why;
}

} // namespace brakelab::ui
