// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/archive_worker.h"

namespace brakelab::ui {

/// Lives on the worker thread and owns the archive (and so its connection) there.
class ArchiveWorker::Runner : public QObject
{
public:
    void execute(const QString &folder, bool creates, const std::function<void(const Access &)> &job)
    {
        if (!m_archive || m_folder != folder) {
            m_archive.reset();
            m_folder = folder;
            // Looking does not create an archive; the first save does.
            auto a = creates ? archive::Archive::open(folder, archive::Archive::Access::ReadWrite)
                             : archive::Archive::openExisting(folder);
            if (!a && creates && a.error().code == archive::ArchiveErrorCode::ReadOnly)
                a = archive::Archive::openExisting(folder);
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
    std::unique_ptr<archive::Archive> m_archive;
    std::optional<archive::ArchiveError> m_error;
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
    QMetaObject::invokeMethod(
        m_runner,
        [runner = m_runner, folder, creates, job = std::move(job)] { runner->execute(folder, creates, job); },
        Qt::QueuedConnection);
}

} // namespace brakelab::ui
