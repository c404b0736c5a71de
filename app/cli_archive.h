// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace brakelab::app {

/// `brakelab-cli archive add|list|show|export|amend|void|verify …` (docs/archive.md, docs/cli.md).
/// `add` and `amend` print the record with the desktop application's painter when brakelab-cli
/// is built with it (main() then creates a QApplication: archiveNeedsGui()).
int archiveCommand(const QStringList &args);
/// brakelab-cli keygen -o KEYFILE: the station's Ed25519 key pair (docs/archive.md).
int keygenCommand(const QStringList &args);

/// True for the archive commands that print a record (`add`, `amend`).
bool archiveNeedsGui(int argc, char *argv[]);

} // namespace brakelab::app
