// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/formats/stream_framer.h"

#include <span>

/// The framed protocols of a receiver stream as one table (STYLE 5, GPXSee's parser list): each
/// row names a FrameKind, the bytes that may start its frame, the probe that frames it and the
/// handler that decodes it. StreamFramer dispatches on the sync byte through the table,
/// StreamDecoder calls the row's handler; nothing else switches on the kind. Adding a protocol:
/// docs/decoding.md, "Adding a format".
namespace brakelab::core::formats {

struct DecodeContext; // message_handlers.h

/// What a probe found at a sync byte.
enum class FrameStep : quint8 {
    Frame,    ///< a complete frame of `len` bytes (frameBytes without the line end)
    Reject,   ///< a candidate that failed (FrameMatch::rej filled); scanning resumes a byte later
    NeedMore, ///< the frame may be complete once more bytes arrive
    NotSync,  ///< no frame starts here
    Comment,  ///< a `#` comment line (text protocols only)
    Doubled,  ///< a doubled start character: drop this byte silently
};

/// The bytes a probe sees: [p, p + avail) from a sync byte to the end of the buffered data.
struct FrameProbe {
    const char *p = nullptr;
    qint64 avail = 0;
    bool final = false;     ///< no more bytes will come (finish())
    bool lineStart = false; ///< p follows a line end (or starts the stream)
    const FramerOptions &options;
};

/// What a probe reports. `kind` starts as the row's kind; a probe that frames several kinds
/// (NovAtel and Unicore binary share AA 44) sets the one it found.
struct FrameMatch {
    FrameKind kind = FrameKind::Nmea;
    qint64 len = 0;        ///< bytes consumed (Frame, Comment)
    qint64 frameBytes = 0; ///< the frame proper: Frame::bytes (Frame, Comment)
    bool checksumPresent = true;
    FrameReject rej; ///< Reject: kind, reason, length (offset and line are preset)
};

using FrameProbeFn = FrameStep (*)(const FrameProbe &in, FrameMatch &out);
/// Decodes one checksummed frame into the stream's context (contract: message_handlers.h).
using FrameHandlerFn = void (*)(const Frame &frame, DecodeContext &ctx);

/// One row of the protocol table.
struct FrameProtocol {
    FrameKind kind;
    const char *name;   ///< for messages and statistics ("NMEA", "UBX", ...)
    /// The run format a frame of this kind counts for when a mixed stream is named after the
    /// protocol that contributed most ("nmea", "ubx", "novatel"); "" counts for none.
    const char *family;
    /// Bytes that may start a frame. A byte belongs to one row; a second row of the same probe
    /// (Unicore binary behind NovAtel's AA) lists none.
    const char *syncBytes;
    FrameProbeFn probe;   ///< nullptr when another row's probe frames this kind
    FrameHandlerFn handle;
    bool textLine; ///< the frame ends at its first line end (line counting)
};

/// The table, indexed by FrameKind.
std::span<const FrameProtocol> frameProtocols();
inline const FrameProtocol &frameProtocol(FrameKind kind) { return frameProtocols()[int(kind)]; }

/// The row each byte starts, nullptr for none (built once from the table).
struct FrameSyncIndex {
    const FrameProtocol *bySync[256] = {};
};
const FrameSyncIndex &frameSyncIndex();

/// Probes of the protocols framed in stream_framer.cpp.
FrameStep probeNmea(const FrameProbe &in, FrameMatch &out);
FrameStep probeNovatelAscii(const FrameProbe &in, FrameMatch &out);
FrameStep probeUbx(const FrameProbe &in, FrameMatch &out);
FrameStep probeRtcm3(const FrameProbe &in, FrameMatch &out);
FrameStep probeNovatelBinary(const FrameProbe &in, FrameMatch &out);
/// Septentrio SBF block at `$@` (sbf_decoder.cpp), called by probeNmea.
FrameStep probeSbf(const FrameProbe &in, FrameMatch &out);

} // namespace brakelab::core::formats
