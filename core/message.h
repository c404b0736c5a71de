// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What an Error says, as a stable code with its names and numbers (STYLE 4: core returns codes,
// the ui maps them to tr() text). The core renders the English text once (messageText), which
// Error::detail carries for the CLI, logs and JSON; the desktop application words the same code
// and arguments in the language of its interface (ui/labels.cpp, Labels::message).

#include <QString>
#include <QStringList>

namespace brakelab::core {

/// The messages of loading, decoding and evaluating a log. The arguments are listed per code
/// (args[0], args[1], ...); numbers are plain decimal text. The numbering is not stored anywhere
/// (files and JSON carry the English text); append new codes at the end.
enum class MessageCode {
    None, ///< no code: `detail` alone says what happened
    // Reading the file.
    FileNotOpened, ///< [0] path, [1] the system's words
    FileNotFound,  ///< [0] path, [1] the system's words: there is no such file
    FileNotReadable, ///< [0] path, [1] the system's words: this user may not read it
    FileNotRead,   ///< [0] path, [1] the system's words
    FileEmpty,     ///< [0] path
    // BrakeLab run CSV (csv_run.h).
    CsvVersion,         ///< [0] the version the file names
    CsvPedalLine,       ///< [0] the line as written
    CsvOriginLine,      ///< [0] the line as written
    CsvNoMagic,         ///< the first line is not "# brakelab-run 1"
    CsvMissingColumn,   ///< [0] column name
    CsvTimeBackwards,   ///< [0] time s, [1] earlier time s, [2] line of the earlier time
    CsvNoHeader,        ///< magic line, but no column header line
    CsvEmpty,           ///< nothing but blank lines
    CsvNoDataRow,       ///< a header, but no valid data row
    // Receiver streams (stream_decoder.h): a summary of what the bytes held follows the
    // code's own arguments, see StreamSummary below.
    StreamNotALog,    ///< [0..] summary
    StreamNoPosition, ///< [0] epochs, [1..] summary
    // VBOX files (vbo_decoder.h).
    VboNoDataSection, ///< [0] lines read
    VboNoDataRow,     ///< [0] rows rejected
    // Evaluation (brake_analysis.h).
    TooFewTimedEpochs,  ///< fewer than two epochs with a time
    TooFewUsableEpochs, ///< fewer than two epochs with time, position and speed
    NoPedalEvent,       ///< no brake-pedal event in the log (GB/T 44415-2024 5.4.2.4)
    // The live recorder's journal (core/live/journal.h).
    JournalFolderNotCreated, ///< [0] folder
    JournalNotClosed,        ///< [0] folder: it holds a journal that was not closed cleanly
    JournalExists,           ///< [0] folder: it holds a recording already
    JournalFileNotCreated,   ///< [0] file, [1] the system's words
    JournalNotMarked,        ///< [0] index file that could not be written
    JournalWriteFailed,      ///< [0] the system's words: the received bytes could not be written
    // Evaluation: what a log without two usable epochs lacks (analyzeLog; instead of
    // TooFewUsableEpochs where the missing quantity is known). [0] epochs with a time.
    EpochsWithoutSpeed,    ///< [1] with a position, [2] with a speed, [3] format name
    EpochsWithoutPosition, ///< [1] with a position, [2] with a speed
    NmeaWithoutGga,        ///< [1] with a horizontal position and a speed (RMC), none with a height
    EpochsWithoutHeight,   ///< [1] with a horizontal position and a speed, none with a height
};

/// Number of MessageCode values (None included), for code that walks all of them.
inline constexpr int kMessageCodeCount = int(MessageCode::EpochsWithoutHeight) + 1;

/// The layout of a stream decoder's summary inside an Error's args (from `first` on):
/// [first] bytes, [first+1] messages rejected, [first+2] bytes unrecognised, [first+3] frames of
/// a protocol this build does not decode, [first+4] frames of other protocols ignored,
/// [first+5] the format those were ignored for, then pairs of protocol name and frames.
struct StreamSummary {
    qint64 bytes = 0;
    qint64 rejected = 0;
    qint64 unrecognisedBytes = 0;
    qint64 unsupportedFrames = 0;
    qint64 ignoredFrames = 0;
    QString format;
    QList<QPair<QString, qint64>> frames; ///< protocol name ("NMEA", "UBX", ...), frames

    QStringList toArgs() const;
    static StreamSummary fromArgs(const QStringList &args, int first);
};

/// The English text of a message, as Error::detail carries it; empty for MessageCode::None.
QString messageText(MessageCode code, const QStringList &args);

} // namespace brakelab::core
