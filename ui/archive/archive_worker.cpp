// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/archive_worker.h"

#include "core/archive/archive_location.h"
#include "core/archive/server_address.h"
#include "core/archive/station_key.h"
#include "ui/archive/station_key_store.h"

#include <QHash>
#include <QInputDialog>
#include <QLineEdit>
#include <QMutex>
#include <QSettings>

namespace brakelab::ui {

/// Lives on the worker thread and owns the archive (and so its connection) there.
class ArchiveWorker::Runner : public QObject
{
public:
    void execute(const QString &folder, const QString &password, bool creates,
                 const std::function<void(const Access &)> &job)
    {
        const QString keyPath = QSettings().value(archive::ArchiveLocation::keySettingsKey()).toString().trimmed();
        // Opened while the station key could not be used: opened again once it is unlocked.
        const bool keyNowUsable = m_keyRefused && StationKeyStore::isUnlocked(keyPath);
        if (!m_archive || m_folder != folder || m_password != password || keyNowUsable
            || keyPath != m_keyPath) {
            m_archive.reset();
            m_keyRefused = false;
            m_keyPath = keyPath;
            m_folder = folder;
            m_password = password;
            // Looking does not create an archive; the first save does.
            auto a = creates ? archive::Archive::open(folder, archive::Archive::Access::ReadWrite, password)
                             : archive::Archive::openExisting(folder, password);
            if (!a && creates && a.error().code == archive::ArchiveErrorCode::ReadOnly)
                a = archive::Archive::openExisting(folder, password);
            // The station key of Preferences signs what this archive saves; a key that cannot
            // be used (its passphrase not entered, a damaged file) stops the saves, never
            // silently unsigned, while the archive is still read (lists, search, the register).
            if (a && !keyPath.isEmpty()) {
                // The key unlocked after the start (a protected one is never read here
                // without its passphrase).
                auto key = StationKeyStore::forSealing(keyPath);
                if (key) {
                    (*a)->setSigningKey(*key);
                } else {
                    (*a)->refuseSaves(key.error());
                    m_keyRefused = true;
                }
            }
            if (a) {
                m_archive = std::move(*a);
                m_error.reset();
            } else {
                m_error = a.error();
            }
        }
        if (m_archive) {
            job(Access(m_archive.get()));
        } else {
            job(Access(*m_error));
            m_folder.clear(); // try again next time (the folder may have been fixed)
        }
    }

private:
    QString m_folder;
    QString m_password;
    std::unique_ptr<archive::Archive> m_archive;
    std::optional<archive::ArchiveError> m_error;
    bool m_keyRefused = false; ///< m_archive refuses saves: the station key was not usable
    QString m_keyPath;         ///< the station key m_archive was opened with (Preferences)
};

ArchiveWorker::ArchiveWorker(QObject *parent)
    : QObject(parent)
{
    m_runner = new Runner;
    m_runner->moveToThread(&m_thread);
    // Deleted on its own thread: the archive's connection closes where it was opened.
    connect(&m_thread, &QThread::finished, m_runner, &QObject::deleteLater);
    m_thread.setObjectName(QStringLiteral("brakelab-archive"));
    m_thread.start();
}

ArchiveWorker::~ArchiveWorker()
{
    m_thread.quit(); // the job running now ends first
    m_thread.wait();
}

void ArchiveWorker::setFolder(const QString &folder)
{
    m_folder = folder;
}

void ArchiveWorker::run(bool creates, std::function<void(const Access &)> job)
{
    const QString folder = m_folder;
    const QString password = ArchiveWorker::password(folder);
    QMetaObject::invokeMethod(
        m_runner,
        [runner = m_runner, folder, password, creates, job = std::move(job)] {
            runner->execute(folder, password, creates, job);
        },
        Qt::QueuedConnection);
}

namespace {
    QMutex g_passwordsLock;
    QHash<QString, QString> g_passwords;
    ArchiveWorker::PasswordAsker g_asker;
} // namespace

void ArchiveWorker::setPassword(const QString &server, const QString &password)
{
    QMutexLocker lock(&g_passwordsLock);
    g_passwords.insert(server.trimmed(), password);
}

QString ArchiveWorker::password(const QString &server)
{
    QMutexLocker lock(&g_passwordsLock);
    return g_passwords.value(server.trimmed());
}

void ArchiveWorker::setPasswordAsker(PasswordAsker asker)
{
    g_asker = std::move(asker);
}

bool ArchiveWorker::askPassword(QWidget *parent, const QString &server)
{
    QString typed;
    bool ok = false;
    if (g_asker) {
        typed = g_asker(server);
        ok = !typed.isEmpty();
    } else {
        auto address = archive::ServerAddress::parse(server);
        typed = QInputDialog::getText(
            parent, tr("Password of the archive server"),
            tr("The archive server %1 asks for the password of the login %2. BrakeLab keeps it "
               "until it is closed and never saves it.")
                .arg(address ? address->host : server, address ? address->user : QString()),
            QLineEdit::Password, QString(), &ok);
        ok = ok && !typed.isEmpty();
    }
    if (ok)
        setPassword(server, typed);
    return ok;
}

} // namespace brakelab::ui
