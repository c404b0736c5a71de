// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The desktop application's way to the archive (STYLE 6, 11): every query and every save runs on
// a thread of its own, with its own database connection (core/archive opens one per thread), so
// that the window never waits for the database. A job is a function of the archive that runs on
// that thread; its result comes back to the GUI thread in a second function, unless the object
// that asked is gone.

#include "core/archive/archive.h"

#include <QObject>
#include <QPointer>
#include <QString>
#include <QThread>

class QWidget;

#include <functional>
#include <memory>

namespace brakelab::ui {

class ArchiveWorker : public QObject
{
    Q_OBJECT

public:
    explicit ArchiveWorker(QObject *parent = nullptr);
    ~ArchiveWorker() override;

    /// The archive folder the next job opens (the open archive is closed when it changes).
    void setFolder(const QString &folder);
    QString folder() const { return m_folder; }

    /// Passwords of archive servers as the operator typed them in this run of the application
    /// (memory only, never saved); none: libpq's ~/.pgpass or PGPASSWORD. Jobs open the server
    /// with the one of its address.
    static void setPassword(const QString &server, const QString &password);
    static QString password(const QString &server);
    /// Asks the operator for the password of `server` (a password field; the test's asker when
    /// set) and keeps it; false when cancelled.
    static bool askPassword(QWidget *parent, const QString &server);
    using PasswordAsker = std::function<QString(const QString &server)>;
    static void setPasswordAsker(PasswordAsker asker);

    /// The archive as a job sees it: open, or why it could not be opened.
    using Access = archive::ArchiveResult<archive::Archive *>;

    /// Runs `job` on the worker thread, then `done(result)` on the thread of `context` (the GUI
    /// thread) if `context` still exists. Jobs run one after another, in the order posted. Only
    /// a job that `creates` makes a new archive where there is none (a save); the others see
    /// NotFound there.
    template<typename R>
    void post(QObject *context, std::function<R(const Access &)> job, std::function<void(R)> done,
              bool creates = false)
    {
        auto result = std::make_shared<std::optional<R>>();
        QPointer<QObject> guard(context);
        run(creates, [job = std::move(job), done = std::move(done), result, guard](const Access &a) mutable {
            *result = job(a);
            if (!guard)
                return;
            QMetaObject::invokeMethod(
                guard.data(),
                [done, result, guard] {
                    if (guard && result->has_value())
                        done(std::move(**result));
                },
                Qt::QueuedConnection);
        });
    }

    /// Thread of the jobs (tests check that queries never run on the GUI thread).
    QThread *thread() { return &m_thread; }

private:
    class Runner;
    void run(bool creates, std::function<void(const Access &)> job);

    QThread m_thread;
    Runner *m_runner = nullptr;
    QString m_folder;
};

} // namespace brakelab::ui
