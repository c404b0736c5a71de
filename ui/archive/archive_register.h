// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The instrument register's home is the station archive (ISO/IEC 17025 6.4; docs/archive.md,
// "The instrument register"): Preferences > Instruments shows the archive's register and saves
// what the operator changes there, as new versions of each instrument; on the station server only
// a supervisor changes it. The application keeps a copy in its settings (AppSettings::
// instrumentRegister) for the days the archive cannot be reached (a server out of reach on the
// test track): evaluations use the copy, and a change made while the archive was out of reach is
// marked pending and saved to the archive at the next chance, so that nothing the operator
// entered is lost and the archive's history holds every change.
//
// Both directions run on the archive worker's thread (ui/archive/archive_worker.h).

#include "core/archive/archive_error.h"
#include "core/model/instruments.h"

#include <QDateTime>
#include <QObject>
#include <QString>

#include <optional>

namespace brakelab::ui {

class ArchiveWorker;

/// What Preferences > Instruments says of where the register it shows comes from.
struct RegisterSource {
    enum class Kind {
        NotRead,     ///< the archive has not been asked yet
        Archive,     ///< the archive's register, which this login may change
        ArchiveOnly, ///< the station server's register, which only a supervisor changes
        Empty,       ///< the archive holds no register yet: the shown one is saved there
        Unreachable, ///< the archive could not be read: the copy on this computer
    };
    Kind kind = Kind::NotRead;
    QString location;                       ///< the archive (folder or server address)
    std::optional<archive::ArchiveError> error; ///< Unreachable: why
    bool pending = false; ///< the copy holds changes not yet in the archive

    /// Whether the page offers Add, Edit, Retire and Import.
    bool editable() const { return kind != Kind::ArchiveOnly; }
};

class ArchiveRegister : public QObject
{
    Q_OBJECT

public:
    explicit ArchiveRegister(ArchiveWorker *worker, QObject *parent = nullptr);

    /// Reads the register of the archive at `location` (a folder or a server address).
    void fetch(const QString &location);
    /// Saves `reg` to the archive at `location`: every instrument that differs from its current
    /// version becomes its next version (Archive::saveInstruments); a folder archive is created
    /// where there is none.
    void save(const QString &location, const core::InstrumentRegister &reg);

    const RegisterSource &source() const { return m_source; }
    void setPending(bool pending) { m_source.pending = pending; }
    bool busy() const { return m_busy; }

signals:
    /// The archive's register (none: it holds none, or it could not be read; source() says).
    void fetched(const std::optional<brakelab::core::InstrumentRegister> &reg);
    /// `versions` instruments were saved as a new version.
    void saved(int versions);
    void saveFailed(const brakelab::archive::ArchiveError &error);

private:
    ArchiveWorker *m_worker;
    RegisterSource m_source;
    bool m_busy = false;
};

} // namespace brakelab::ui
