// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/archive/archive_error.h"
#include "core/archive/archive_types.h"

#include <QCoreApplication>
#include <QString>

namespace brakelab::ui {

/// What an archive error means for the operator (STYLE 4: the core gives codes, the UI words),
/// in the language of the interface, followed by its technical line (the file, the id): the core's
/// English one in an English interface, the words of its code (Labels::message) in another.
class ArchiveMessages
{
    Q_DECLARE_TR_FUNCTIONS(ArchiveMessages)

public:
    static QString errorText(const archive::ArchiveError &error);
    /// The technical line alone (the file, the id): the core's English in an English interface,
    /// the words of its code in another; empty where there is none to show.
    static QString detailText(const archive::ArchiveError &error);
    /// Why the server did not take a test of a sync, one line.
    static QString refusalText(const archive::SyncRefusal &refusal);
};

} // namespace brakelab::ui
