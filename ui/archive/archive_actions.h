// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The archive in the main window (docs/archive.md): File > Save to archive and File > Archive…,
// the offer to archive a test when its record is printed or exported, and the note in the status
// bar when the archive holds earlier tests of the vehicle whose plate or VIN is entered, or of
// the test just saved. The main window only wires it:
//
//     m_archive = new ArchiveActions(this, this);
//     m_archive->setSession(&m_session);
//     m_archive->setReportActions(m_report);
//     m_fileMenu->addActions(m_archive->actions());
//     statusBar()->addPermanentWidget(m_archive->vehicleHint());
//
// Saving runs in a worker thread with its own connection; the Archive window has its own.

#include "core/archive/archive_types.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"

#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>

#include <QByteArrayList>
#include <QStringList>

#include <functional>
#include <optional>

class QAction;
class QLabel;
class QTimer;
class QWidget;

namespace brakelab::ui {

class ArchiveWindow;
class ArchiveWorker;
class ReportActions;

class ArchiveActions : public QObject
{
    Q_OBJECT

public:
    ArchiveActions(QWidget *dialogParent, QObject *parent = nullptr);
    ~ArchiveActions() override;

    void setSession(const core::Session *session);
    /// The record's actions: station data and the record to print, and their printed/exported
    /// signals, after which saving to the archive is offered.
    void setReportActions(ReportActions *report);
    /// Called before the session is read for saving (the main window finishes a pending
    /// re-evaluation there).
    void setBeforeSave(std::function<void()> hook) { m_beforeSave = std::move(hook); }
    /// title, text -> yes? (default QMessageBox::question; tests answer themselves).
    using QuestionAsker = std::function<bool(const QString &, const QString &)>;
    void setQuestionAsker(QuestionAsker asker) { m_asker = std::move(asker); }
    /// title, text, choices -> the index chosen, -1 for cancel (default: a message box with a
    /// button per choice). Asked when a test archived before is saved again changed.
    using ChoiceAsker = std::function<int(const QString &, const QString &, const QStringList &)>;
    void setChoiceAsker(ChoiceAsker asker) { m_chooser = std::move(asker); }
    /// title, label -> the text typed, nullopt for cancel (default: QInputDialog).
    using TextAsker = std::function<std::optional<QString>(const QString &, const QString &)>;
    void setTextAsker(TextAsker asker) { m_textAsker = std::move(asker); }

    QAction *saveAction() const { return m_save; }
    QAction *archiveAction() const { return m_open; }
    /// Save to archive, Archive… (menu order).
    QList<QAction *> actions() const;
    /// The status bar note "N earlier tests of this vehicle"; hidden when there are none.
    QLabel *vehicleHint() const { return m_hint; }

    /// Where the archive is: Preferences (QSettings archive/location) or BRAKELAB_ARCHIVE or the
    /// application's data folder (core/archive/archive_location.h).
    static QString folder();

    /// The Archive window (created at the first call), shown and raised; `search` fills its
    /// search field when given.
    ArchiveWindow *showArchive(const QString &search = QString());
    ArchiveWindow *archiveWindow() const;
    ArchiveWorker *worker() const { return m_worker; }

    /// Saves the session as a new test, with its record printed now (asynchronous: saved() or
    /// failed() follows). The same logs with the same form as an archived test are refused
    /// ("already archived as test N"); a test saved (or opened from the archive) before and
    /// changed since is offered as a new test or as the amendment of that test, whose record
    /// then says which record it replaces.
    void saveSession();
    /// The session, as it is now, was saved to the archive by the last saveSession().
    bool sessionArchived() const;
    /// After a form edit: when the plate or VIN changed, looks for earlier tests of the vehicle.
    void formEdited();
    /// The earlier tests of the note, as last found.
    int earlierTests() const { return m_earlier; }

    void updateEnabled();
    void retranslate();

signals:
    void saved(qint64 id);
    void failed(const QString &title, const QString &text);
    /// A message for the status bar.
    void message(const QString &text);
    /// The Archive window asks to open a test as the session (`voided`: it is void).
    void openInSession(const brakelab::core::SessionFileContent &content, qint64 testId,
                       const std::optional<brakelab::core::RecordVoid> &voided);
    /// The earlier tests of the vehicle were looked up (count may be 0).
    void earlierTestsLookedUp(int count);

private:
    void offerToSave();
    static QString recordLanguage();
    int askChoice(const QString &title, const QString &text, const QStringList &choices);
    std::optional<QString> askText(const QString &title, const QString &label);
    /// Prints the record and saves it: as a new test, or (amendId > 0) as the amendment of
    /// that test.
    void printAndSave(const core::RecordMetadata &meta, qint64 amendId, const QString &reason,
                      const std::optional<core::RecordAmendment> &amendment);
    void lookUpVehicle(const QString &plate, const QString &vin, qint64 excludeTestId);
    QByteArray fingerprint() const;

    QWidget *m_parent = nullptr;
    const core::Session *m_session = nullptr;
    QPointer<ReportActions> m_report;
    std::function<void()> m_beforeSave;
    QuestionAsker m_asker;
    ChoiceAsker m_chooser;
    TextAsker m_textAsker;
    qint64 m_archivedId = 0; ///< the test the session was saved as or opened from
    QByteArrayList m_archivedLogs; ///< its logs' SHA-256
    ArchiveWorker *m_worker = nullptr;
    QPointer<ArchiveWindow> m_window;
    QAction *m_save = nullptr, *m_open = nullptr;
    QLabel *m_hint = nullptr;
    QTimer *m_formTimer = nullptr;
    bool m_saving = false;
    QByteArray m_archivedFingerprint;
    QString m_lookedUpPlate, m_lookedUpVin;
    qint64 m_lookedUpExclude = -1;
    quint64 m_lookupSerial = 0;
    int m_earlier = 0;
    QString m_hintSearch;
};

} // namespace brakelab::ui
