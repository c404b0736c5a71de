// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/archive_register.h"

#include "ui/archive/archive_worker.h"

namespace brakelab::ui {

namespace {
    struct Fetched {
        RegisterSource::Kind kind = RegisterSource::Kind::NotRead;
        std::optional<core::InstrumentRegister> reg;
        std::optional<archive::ArchiveError> error;
    };
    struct Saved {
        int versions = 0;
        std::optional<archive::ArchiveError> error;
    };
} // namespace

ArchiveRegister::ArchiveRegister(ArchiveWorker *worker, QObject *parent)
    : QObject(parent)
    , m_worker(worker)
{
}

void ArchiveRegister::fetch(const QString &location)
{
    m_busy = true;
    m_worker->setFolder(location);
    m_worker->post<Fetched>(
        this,
        [](const ArchiveWorker::Access &a) {
            Fetched f;
            if (!a) {
                // A folder where no archive was made yet holds no register: the first save
                // makes the archive. Anything else (a server out of reach, a password) leaves
                // the copy on this computer in use.
                if (a.error().code == archive::ArchiveErrorCode::NotFound) {
                    f.kind = RegisterSource::Kind::Empty;
                } else {
                    f.kind = RegisterSource::Kind::Unreachable;
                    f.error = a.error();
                }
                return f;
            }
            archive::Archive *ar = *a;
            auto has = ar->hasInstrumentRegister();
            if (!has) {
                f.kind = RegisterSource::Kind::Unreachable;
                f.error = has.error();
                return f;
            }
            // On the station server only brakelab_supervisor adds versions (docs/archive.md).
            bool mayChange = true;
            if (ar->isServer()) {
                auto roles = ar->rolesOf(ar->login());
                mayChange = roles && roles->contains(QStringLiteral("supervisor"));
            }
            if (!*has) {
                f.kind = mayChange ? RegisterSource::Kind::Empty : RegisterSource::Kind::ArchiveOnly;
                return f;
            }
            auto reg = ar->instrumentRegister();
            if (!reg) {
                f.kind = RegisterSource::Kind::Unreachable;
                f.error = reg.error();
                return f;
            }
            f.reg = std::move(*reg);
            f.kind = mayChange ? RegisterSource::Kind::Archive : RegisterSource::Kind::ArchiveOnly;
            return f;
        },
        [this, location](Fetched f) {
            m_busy = false;
            m_source.kind = f.kind;
            m_source.location = location;
            m_source.error = f.error;
            emit fetched(f.reg);
        });
}

void ArchiveRegister::save(const QString &location, const core::InstrumentRegister &reg)
{
    m_busy = true;
    m_worker->setFolder(location);
    m_worker->post<Saved>(
        this,
        [reg](const ArchiveWorker::Access &a) {
            Saved s;
            if (!a) {
                s.error = a.error();
                return s;
            }
            auto r = (*a)->saveInstruments(reg);
            if (!r)
                s.error = r.error();
            else
                s.versions = int(r->size());
            return s;
        },
        [this, location](Saved s) {
            m_busy = false;
            m_source.location = location;
            if (s.error) {
                if (s.error->code == archive::ArchiveErrorCode::PermissionDenied)
                    m_source.kind = RegisterSource::Kind::ArchiveOnly;
                else if (m_source.kind == RegisterSource::Kind::NotRead)
                    m_source.kind = RegisterSource::Kind::Unreachable;
                m_source.error = s.error;
                emit saveFailed(*s.error);
                return;
            }
            m_source.kind = RegisterSource::Kind::Archive;
            m_source.error.reset();
            m_source.pending = false;
            emit saved(s.versions);
        },
        true);
}

} // namespace brakelab::ui
