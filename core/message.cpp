// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/message.h"

namespace brakelab::core {

namespace {

QString arg(const QStringList &args, int i)
{
    return i < args.size() ? args.at(i) : QString();
}

QString summaryText(const StreamSummary &s)
{
    QStringList parts;
    for (const auto &[name, n] : s.frames)
        parts << QStringLiteral("%1 %2").arg(n).arg(name);
    QString t = QStringLiteral("%1 bytes: ").arg(s.bytes);
    t += parts.isEmpty() ? QStringLiteral("no receiver messages") : parts.join(QStringLiteral(", "));
    t += QStringLiteral("; %1 rejected, %2 bytes unrecognised").arg(s.rejected).arg(s.unrecognisedBytes);
    if (s.unsupportedFrames > 0)
        t += QStringLiteral(", %1 frames of an undecoded protocol").arg(s.unsupportedFrames);
    if (s.ignoredFrames > 0)
        t += QStringLiteral(", %1 frames of other protocols ignored (format %2)")
                 .arg(s.ignoredFrames)
                 .arg(s.format);
    return t;
}

} // namespace

QStringList StreamSummary::toArgs() const
{
    QStringList a{QString::number(bytes),
                  QString::number(rejected),
                  QString::number(unrecognisedBytes),
                  QString::number(unsupportedFrames),
                  QString::number(ignoredFrames),
                  format};
    for (const auto &[name, n] : frames)
        a << name << QString::number(n);
    return a;
}

StreamSummary StreamSummary::fromArgs(const QStringList &args, int first)
{
    StreamSummary s;
    s.bytes = arg(args, first).toLongLong();
    s.rejected = arg(args, first + 1).toLongLong();
    s.unrecognisedBytes = arg(args, first + 2).toLongLong();
    s.unsupportedFrames = arg(args, first + 3).toLongLong();
    s.ignoredFrames = arg(args, first + 4).toLongLong();
    s.format = arg(args, first + 5);
    for (int i = first + 6; i + 1 < args.size(); i += 2)
        s.frames.append({args.at(i), args.at(i + 1).toLongLong()});
    return s;
}

QString messageText(MessageCode code, const QStringList &a)
{
    switch (code) {
    case MessageCode::None:
        break;
    case MessageCode::FileNotOpened:
    case MessageCode::FileNotFound:
    case MessageCode::FileNotReadable:
        return QStringLiteral("cannot open %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::FileNotRead:
        return QStringLiteral("cannot read %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::FileEmpty:
        return QStringLiteral("%1 is empty").arg(arg(a, 0));
    case MessageCode::CsvVersion:
        return QStringLiteral("unsupported run CSV version '%1' (this BrakeLab reads version 1)")
            .arg(arg(a, 0));
    case MessageCode::CsvPedalLine:
        return QStringLiteral("pedal event line without a valid time: '%1'").arg(arg(a, 0));
    case MessageCode::CsvOriginLine:
        return QStringLiteral("origin line needs LAT,LON,HEIGHT: '%1'").arg(arg(a, 0));
    case MessageCode::CsvNoMagic:
        return QStringLiteral("not a BrakeLab run CSV: the first line must be '# brakelab-run 1'");
    case MessageCode::CsvMissingColumn:
        return QStringLiteral("the header lacks the column '%1'").arg(arg(a, 0));
    case MessageCode::CsvTimeBackwards:
        return QStringLiteral("time goes backwards: %1 s after %2 s (line %3)")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::CsvNoHeader:
        return QStringLiteral("the run CSV has no column header line");
    case MessageCode::CsvEmpty:
        return QStringLiteral("not a BrakeLab run CSV (empty file)");
    case MessageCode::CsvNoDataRow:
        return QStringLiteral("the run CSV holds no valid data row");
    case MessageCode::StreamNotALog:
        return QStringLiteral("not a receiver log BrakeLab understands (%1)")
            .arg(summaryText(StreamSummary::fromArgs(a, 0)));
    case MessageCode::StreamNoPosition:
        return QStringLiteral("no epoch with a position or speed (%1 epochs; %2)")
            .arg(arg(a, 0), summaryText(StreamSummary::fromArgs(a, 1)));
    case MessageCode::VboNoDataSection:
        return QStringLiteral("not a VBO file: no [data] section in %1 lines").arg(arg(a, 0));
    case MessageCode::VboNoDataRow:
        return QStringLiteral("VBO file has no readable data row (%1 rows rejected)").arg(arg(a, 0));
    case MessageCode::TooFewTimedEpochs:
        return QStringLiteral("the log holds fewer than two epochs with a time");
    case MessageCode::TooFewUsableEpochs:
        return QStringLiteral("the log holds fewer than two epochs with time, position and speed");
    case MessageCode::NoPedalEvent:
        return QStringLiteral("the log holds no brake-pedal event: connect the pedal switch to the "
                              "receiver's event input (GB/T 44415-2024 5.4.2.4)");
    case MessageCode::JournalFolderNotCreated:
        return QStringLiteral("cannot create folder %1").arg(arg(a, 0));
    case MessageCode::JournalNotClosed:
        return QStringLiteral("%1 holds a journal that was not closed cleanly; recover it "
                              "(brakelab-cli record --recover %1) or record into another folder")
            .arg(arg(a, 0));
    case MessageCode::JournalExists:
        return QStringLiteral("%1 already holds a recording; record into another folder")
            .arg(arg(a, 0));
    case MessageCode::JournalFileNotCreated:
        return QStringLiteral("cannot create %1: %2").arg(arg(a, 0), arg(a, 1));
    case MessageCode::JournalNotMarked:
        return QStringLiteral("cannot write %1").arg(arg(a, 0));
    case MessageCode::JournalWriteFailed:
        return QStringLiteral("journal write failed: %1").arg(arg(a, 0));
    case MessageCode::EpochsWithoutSpeed: {
        const QString f = arg(a, 3);
        const QString source = f == QLatin1String("novatel") ? QStringLiteral(" (NovAtel BESTVEL)")
            : f == QLatin1String("nmea")                     ? QStringLiteral(" (NMEA RMC or VTG)")
            : f == QLatin1String("ubx")                      ? QStringLiteral(" (UBX NAV-PVT)")
                                                             : QString();
        return QStringLiteral("no speed: of %1 epochs with a time, %2 have a position but only %3 "
                              "a speed over ground%4; a braking run needs the receiver's Doppler "
                              "speed at every epoch. BrakeLab can still convert the positions to "
                              "a run CSV (brakelab-cli convert)")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2), source);
    }
    case MessageCode::EpochsWithoutPosition:
        return QStringLiteral("no position: of %1 epochs with a time, only %2 have a position "
                              "(%3 have a speed); a braking run needs both at every epoch")
            .arg(arg(a, 0), arg(a, 1), arg(a, 2));
    case MessageCode::NmeaWithoutGga:
        return QStringLiteral("no GGA sentence: %2 of %1 epochs have RMC's time, position and "
                              "speed, but the fix quality (RTK fixed) and the height come from "
                              "GGA, which the log does not hold; record GGA with RMC. BrakeLab can "
                              "still convert the horizontal track to a run CSV (brakelab-cli "
                              "convert)")
            .arg(arg(a, 0), arg(a, 1));
    case MessageCode::EpochsWithoutHeight:
        return QStringLiteral("no height: %2 of %1 epochs have a time, a horizontal position and "
                              "a speed, but none has a height. BrakeLab can still convert the "
                              "horizontal track to a run CSV (brakelab-cli convert)")
            .arg(arg(a, 0), arg(a, 1));
    }
    return QString();
}

} // namespace brakelab::core
