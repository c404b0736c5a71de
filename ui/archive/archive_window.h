// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The Archive window (File > Archive…; docs/archive.md, "The desktop application"): every
// archived test, newest first; search as you type over plate, VIN, make and model, operator and
// site; filters for the test date and the verdict; the selected test's figures, files and
// history as saved; open it into the session, reprint its record, export, amend, void. Every
// query runs in the window's own ArchiveWorker thread, with its own connection: the window never
// waits for the database.

#include "core/archive/archive_types.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"

#include <QMainWindow>
#include <QTemporaryDir>

#include <functional>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;
class QTextBrowser;
class QTimer;

namespace brakelab::ui {

class ArchiveListModel;
class ArchiveWorker;

class ArchiveWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit ArchiveWindow(QWidget *parent = nullptr);
    ~ArchiveWindow() override;

    /// The archive shown (the list is queried again).
    void setFolder(const QString &folder);
    QString folder() const;
    /// Puts text into the search field (the list follows as when typed).
    void setSearchText(const QString &text);
    /// Queries the list again now.
    void refresh();
    /// The station's archive server this window's archive folder is synced to (Preferences);
    /// the Sync button shows when there is one and the archive is a folder.
    void setSyncServer(const QString &server);
    QString syncServer() const { return m_syncServer; }
    /// Uploads the archive folder's tests the server does not hold (archive sync); synced()
    /// follows, or an error through the error reporter.
    void syncNow();

    void selectTest(qint64 id);
    /// The selected row's version id, 0 for none.
    qint64 currentId() const;
    /// The selected test as last read (its details), if any.
    const std::optional<archive::ArchivedVersion> &currentVersion() const { return m_current; }

    // The actions without their dialogs (the buttons open the dialogs, then call these).
    /// Reads the selected test's logs and emits openInSession().
    void openCurrent();
    /// Writes the logs, record.pdf and results.json into `folder`; exported() follows.
    void exportCurrent(const QString &folder);
    /// Marks the selected test void; changed() follows.
    void voidCurrent(const QString &reason, const QString &operatorName);
    /// Saves a corrected version: the archived logs evaluated with `form`, a new record printed
    /// in the interface's language; changed() follows with the new version selected.
    void amendCurrent(const core::InspectionForm &form, const core::RecordMetadata &meta,
                      const QString &reason, const QString &operatorName);
    /// Prints the archived record itself (byte for byte): to `toFile` when given, else with
    /// `lp` (CUPS) on `printer` (empty: the default printer); without `lp` it opens in the
    /// desktop's PDF viewer. printed() follows. A void test is said to be void first (the
    /// question asker); its record is printed anew with VOID across every page.
    void reprintCurrent(const QString &printer, int copies, const QString &toFile = QString());

    // Parts, for tests and screenshots.
    ArchiveWorker *worker() const { return m_worker; }
    ArchiveListModel *model() const { return m_model; }
    QTableView *table() const { return m_table; }
    QLineEdit *searchEdit() const { return m_search; }
    QComboBox *verdictFilter() const { return m_verdict; }
    QCheckBox *fromCheck() const { return m_fromCheck; }
    QCheckBox *toCheck() const { return m_toCheck; }
    QDateEdit *fromEdit() const { return m_from; }
    QDateEdit *toEdit() const { return m_to; }
    QTextBrowser *details() const { return m_details; }
    QLabel *statusLabel() const { return m_status; }
    QPushButton *syncButton() const { return m_sync; }
    /// The line above the list that says the station key is locked (saves refused), with its
    /// Unlock… button; hidden while the key can seal.
    QWidget *keyBanner() const { return m_keyBanner; }
    QPushButton *unlockButton() const { return m_unlock; }
    /// Shows or hides keyBanner() for the station key set in Preferences, as it is now.
    void updateKeyBanner();
    QPushButton *closeButton() const { return m_close; }

    /// The operator's name proposed for voids and amendments (remembered).
    static QString defaultOperator();

    /// title, text. Default: a window-modal message box; tests record them.
    using ErrorReporter = std::function<void(const QString &, const QString &)>;
    void setErrorReporter(ErrorReporter reporter) { m_reporter = std::move(reporter); }
    /// title, text -> yes? Asked before the void or amend dialog drops what was typed into it
    /// (Escape, Cancel, its close button) and before a void test is reprinted. Default: a
    /// message box; tests answer themselves.
    using QuestionAsker = std::function<bool(const QString &, const QString &)>;
    void setQuestionAsker(QuestionAsker asker) { m_asker = std::move(asker); }

signals:
    /// The list shows the result of the latest query.
    void listed();
    /// The details of this version are shown.
    void detailsShown(qint64 id);
    /// Open this archived test as the session (the main window loads it and names it by the
    /// test's number, in the language of the moment). `voided`: the test is void, and every
    /// record printed from the session carries this mark.
    void openInSession(const brakelab::core::SessionFileContent &content, qint64 testId,
                       const std::optional<brakelab::core::RecordVoid> &voided);
    void exported(const QString &folder);
    void printed(const QString &where);
    /// The archive changed (a void or an amendment was saved).
    void changed(qint64 id);
    /// A sync ended: what it did, in the interface's language.
    void synced(const QString &summary);

protected:
    void changeEvent(QEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void retranslateUi();
    void scheduleQuery();
    void runQuery();
    void onSelectionChanged();
    void showDetails(const archive::ArchivedVersion &v, const std::vector<archive::ArchivedVersion> &history);
    void updateButtons();
    void fail(const QString &title, const QString &text);
    /// The operator's yes to dropping what was typed into a dialog.
    bool confirmDiscard(QWidget *dialog);
    void onOpenClicked();
    void onReprintClicked();
    /// Reprinting a void test: says so and asks; true to go on (always for a valid test).
    bool confirmVoidReprint();
    void startReprint(const QString &printer, int copies, const QString &toFile);
    void deliverReprint(const QByteArray &bytes, const QString &printer, int copies,
                        const QString &toFile, qint64 id);
    void onExportClicked();
    void onAmendClicked();
    void onVoidClicked();
    QString detailsHtml(const archive::ArchivedVersion &v,
                        const std::vector<archive::ArchivedVersion> &history) const;

    ArchiveWorker *m_worker = nullptr;
    ArchiveListModel *m_model = nullptr;
    QTableView *m_table = nullptr;
    QLineEdit *m_search = nullptr;
    QCheckBox *m_fromCheck = nullptr, *m_toCheck = nullptr;
    QDateEdit *m_from = nullptr, *m_to = nullptr;
    QComboBox *m_verdict = nullptr;
    QTextBrowser *m_details = nullptr;
    QLabel *m_folderLabel = nullptr, *m_status = nullptr, *m_searchLabel = nullptr,
           *m_verdictLabel = nullptr;
    QPushButton *m_open = nullptr, *m_reprint = nullptr, *m_export = nullptr, *m_amend = nullptr,
                *m_void = nullptr, *m_refresh = nullptr, *m_sync = nullptr, *m_close = nullptr;
    QWidget *m_keyBanner = nullptr;
    QLabel *m_keyBannerText = nullptr;
    QPushButton *m_unlock = nullptr;
    QString m_syncServer;
    bool m_askingPassword = false;
    QTimer *m_typing = nullptr;
    quint64 m_querySerial = 0;
    quint64 m_detailSerial = 0;
    qint64 m_selectAfterQuery = 0;
    std::optional<archive::ArchivedVersion> m_current;
    std::vector<archive::ArchivedVersion> m_history;
    QString m_lastError;
    ErrorReporter m_reporter;
    QuestionAsker m_asker;
    QTemporaryDir m_tmp;
};

} // namespace brakelab::ui
