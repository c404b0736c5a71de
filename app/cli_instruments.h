// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/model/instruments.h"

#include <QStringList>

#include <optional>

namespace brakelab::archive {
class Archive;
}

namespace brakelab::app {

/// `brakelab-cli instruments list|show SERIAL|add FILE|retire SERIAL …`: the station's
/// instrument register kept in the archive (docs/archive.md, "The instrument register";
/// docs/cli.md).
int instrumentsCommand(const QStringList &args);

/// The archive's register for a run's checks: its instruments in service; none when the archive
/// holds no register (the checks are then "not recorded"). A register that cannot be read is
/// reported on standard error and treated as none.
std::optional<core::InstrumentRegister> archiveRegisterForRun(archive::Archive &archive);

} // namespace brakelab::app
