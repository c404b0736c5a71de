// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/live/live_types.h"
#include "core/report/inspection_record.h"
#include "core/report/session.h"
#include "ui/app_settings.h"
#include "ui/evaluation_worker.h"
#include "ui/load_worker.h"
#include "ui/units.h"

#include <QMainWindow>
#include <QThread>

#include <deque>
#include <functional>
#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QSplitter;
class QTableView;
class QToolButton;

namespace brakelab::ui {

class ArchiveActions;
class ArchiveRegister;
class ChartView;
class InspectionFormWidget;
class LivePanel;
class ReportActions;
class ResultsView;
class RunListModel;
class SpeedChart;
class TrajectoryChart;

/// The operator's screen: run list with badges, speed/deceleration and trajectory charts,
/// results, and the inspection form of the session. Logs load off the GUI thread (LoadWorker)
/// with progress and cancel in the status bar; a log shows with its first run and the others
/// fill the run list as a thread of low priority evaluates them (BackgroundEvaluator); a form
/// edit re-evaluates the session off the GUI thread too (EvaluationWorker: the latest edit wins,
/// results of older ones are dropped). Errors go through an injectable reporter
/// (default: a window-modal QMessageBox opened without a nested event loop).
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    /// title, text
    using ErrorReporter = std::function<void(const QString &, const QString &)>;
    /// title, text -> yes? (default: QMessageBox::question; tests answer it themselves)
    using QuestionAsker = std::function<bool(const QString &, const QString &)>;
    /// What the operator answers when unsaved changes would be lost.
    enum class UnsavedAnswer { Save, Discard, Cancel };
    /// title, text, whether Save is offered -> the answer (default: a QMessageBox with Save,
    /// Discard and Cancel; tests answer it themselves).
    using UnsavedAsker = std::function<UnsavedAnswer(const QString &, const QString &, bool)>;

    explicit MainWindow(QWidget *parent = nullptr);
    /// `decodeAhead`: the logs about to be opened (the command line's): the first, unless it is
    /// a session, starts decoding before the widgets are built, for the openFiles() that follows
    /// (LoadWorker::decodeAhead).
    explicit MainWindow(const QStringList &decodeAhead, QWidget *parent = nullptr);
    ~MainWindow() override;

    /// Adds logs to the session (several files = several runs of one vehicle); `.brakelab`
    /// files open as sessions instead. Asynchronous: firstRunShown() follows for each log that
    /// loads, loadingFinished() once all are loaded and every run evaluated.
    void openFiles(const QStringList &paths);
    /// Replaces the session by a `.brakelab` file. Asynchronous for its logs; false (with the
    /// error reported) when the file cannot be parsed, or when the operator keeps a session with
    /// unsaved changes (mayReplaceSession()); the current session is then kept.
    bool openSession(const QString &path);
    /// Writes the session; false (reported) on failure.
    bool saveSession(const QString &path);
    /// Replaces the session by a test read from the archive (its logs embedded in `content`);
    /// asynchronous like openSession(), with the same check of the results against the saved ones.
    /// A session with unsaved changes is kept when the operator says so (mayReplaceSession()).
    /// A void test (`voided`) says so when it opens and in the title, and every record printed or
    /// exported from it carries the void mark, as its reprint from the Archive window does.
    void openArchivedTest(const core::SessionFileContent &content, qint64 testId,
                          const std::optional<core::RecordVoid> &voided = std::nullopt);
    /// Starts an empty session with the default form (File > New session asks first, this does
    /// not).
    void newSession();
    /// Before the session is replaced (New session, a session file, a test from the archive):
    /// true when it has no unsaved changes or the operator saved or discarded them; false when
    /// the operator cancelled (or the save failed).
    bool mayReplaceSession();

    /// Shows the window on its screen (docs/gui.md, "Small screens"): the geometry saved at the
    /// last close where it fits the screen's available area, else 1500 × 950 centred in it, or
    /// maximised on a screen smaller than that.
    void showOnScreen();
    /// What showOnScreen() does on a screen whose available area is `available`, with the saved
    /// normal geometry `saved` (null: none): the geometry to use, or a null rect for maximised.
    static QRect initialGeometry(const QRect &available, const QRect &saved);
    /// The File > Open filter: the format table's file patterns and sessions.
    static QString openDialogFilter();
    /// The run list and the form step aside while the live panel is open on a window narrower
    /// than kRoomyWidth (docs/gui.md, "Small screens"); true while they do.
    bool isCompactLive() const { return m_compactLive; }
    static constexpr int kRoomyWidth = 1600;

    /// Logs are being read, or the runs of one evaluated in the background (its first run is
    /// in the window): loadingFinished() follows.
    bool isLoading() const;
    /// The runs of a log being opened are still being evaluated in the background (the run list
    /// has the first of them).
    bool isEvaluatingRuns() const { return m_bg.has_value() && m_bg->runsWanted; }
    /// Files waiting for the load in progress (or its background evaluation) to end.
    int queuedLoads() const { return int(m_queue.size()); }
    /// The status bar's text (what the session holds, or how far a load is).
    QString statusText() const;
    /// A form edit (or a changed filter setting) is being evaluated: the views still show the
    /// results of the previous conditions. evaluationFinished() follows.
    bool isReevaluating() const { return m_evalDirty; }
    /// Brings the results up to date with the form now, on this thread, if they are not (before
    /// saving or printing): the runs of a log still evaluated in the background too, and its
    /// SHA-256 is waited for.
    void settleEvaluation();
    /// Cancels the running load and drops the queued ones; a log whose runs are still evaluated
    /// in the background leaves the session.
    void cancelLoading();

    void selectRun(int row);
    core::RunRef currentRun() const { return m_current; }

    void setErrorReporter(ErrorReporter reporter) { m_reporter = std::move(reporter); }
    void setQuestionAsker(QuestionAsker asker) { m_asker = std::move(asker); }
    void setUnsavedAsker(UnsavedAsker asker) { m_unsavedAsker = std::move(asker); }

    /// Live recording: adds a run the recorder completed to the session at once (its run file
    /// as the source, embedded like any log) and selects it.
    void addLiveRun(const brakelab::live::LiveRun &run);
    /// Start-up check (docs/gui.md, "Live recording"): for every unclosed journal in the
    /// recording folder (default: the live panel's), asks whether to recover it; on yes its runs
    /// load into the session (asynchronously, loadingFinished() follows) and the journal is marked
    /// recovered. Returns the number of journals queued.
    int offerJournalRecovery(const QString &folder = QString());
    /// Switches the language now and stores it in the settings.
    void setLanguage(const QString &code);

    /// What OK in Preferences does with the settings chosen there: keeps them, applies them to
    /// the session and saves a changed instrument register to the station archive.
    void applyPreferences(const AppSettings &chosen);
    const AppSettings &settings() const { return m_settings; }
    ArchiveRegister *instrumentRegisterLink() const { return m_register; }
    /// Reads the station archive's instrument register again (after the station key was
    /// unlocked: the archive opens only with its key usable).
    void refreshInstrumentRegister();

    const core::Session &session() const { return m_session; }
    QString sessionPath() const { return m_sessionPath; }
    /// Messages of the last session reopen check (results that differ, missing files).
    QStringList reopenFindings() const { return m_reopenFindings; }

    // Parts, for tests and the screenshot.
    SpeedChart *speedChart() const { return m_speedChart; }
    TrajectoryChart *trajectoryChart() const { return m_trajectoryChart; }
    ChartView *speedView() const { return m_speedView; }
    ChartView *trajectoryView() const { return m_trajectoryView; }
    ResultsView *resultsView() const { return m_results; }
    InspectionFormWidget *formWidget() const { return m_form; }
    RunListModel *runModel() const { return m_runModel; }
    QTableView *runView() const { return m_runView; }
    QProgressBar *progressBar() const { return m_progress; }
    LoadWorker *loadWorker() const { return m_worker; }
    BackgroundEvaluator *backgroundEvaluator() const { return m_background; }
    LivePanel *livePanel() const { return m_live; }
    ArchiveActions *archiveActions() const { return m_archive; }
    QDockWidget *liveDock() const { return m_liveDock; }

signals:
    /// A log was read and its first run evaluated and shown (selected when it is the first of
    /// the files just opened); its other runs are evaluated in the background.
    void firstRunShown();
    /// Every queued load is done (or cancelled), every run of the logs evaluated; the run list is
    /// complete.
    void loadingFinished();
    /// The request to the worker thread (queued connection).
    void loadRequested(const brakelab::ui::LoadRequest &request);
    /// A log to decode before its load is asked for (queued connection).
    void decodeAheadRequested(const brakelab::ui::LoadRequest &request);
    /// The results of the current form are in the views (after isReevaluating()).
    void evaluationFinished();
    /// The request to the evaluation thread (queued connection).
    void evaluationRequested(const brakelab::ui::EvaluationJob &job);
    /// The rest of a log to the background thread (queued connection).
    void backgroundRequested(const std::shared_ptr<brakelab::ui::PendingEvaluation> &pending);

protected:
    void changeEvent(QEvent *event) override;
    void closeEvent(QCloseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    struct Pending {
        LoadRequest request;
        QString displayName;
        QJsonObject savedResults; ///< session reopen: the results saved with the source
        bool fromSession = false;
        QString recoverJournalDir; ///< an unclosed journal being recovered: mark it when loaded
    };

    void createActions();
    void createLayout();
    void retranslateUi();
    void updateRecentMenu();
    void applySettings();

    /// Loads a parsed session (file or archive) in place of the current one.
    void loadSessionContent(const core::SessionFileContent &content, const QString &dir);
    /// The session reads logs with the station's base and receiver profiles (Preferences): a
    /// new session, and the log decoded before the window exists.
    void readAsPreferencesSay();
    void enqueue(Pending pending);
    void startNext();
    void onProgress(int ticket, int percent, int stage);
    void onLoadFinished(std::shared_ptr<LoadOutcome> outcome);
    void onBackgroundRuns(int ticket, std::shared_ptr<std::vector<core::BrakeRunResult>> runs,
                          int done, int total);
    void onBackgroundFinished(int ticket, QByteArray sha256Hex, bool cancelled);
    /// What a load does once every run of its log is in: the reopen check of a session's log,
    /// the recovered journal's mark. `runs`: the log's runs.
    void finishLoad(const Pending &done, int index, int runs, bool sameConditions);
    /// The runs still to come are not wanted (a re-evaluation or settleEvaluation() brings them
    /// all); the background only finishes the hash.
    void stopBackgroundRuns();
    /// Cancels the background evaluation; its log leaves the session.
    void dropBackground();
    void showBackgroundStatus();
    LoadRequest makeRequest(const QString &path) const;

    void onConditionsChanged();
    void onFormChanged();
    /// The evaluation inputs changed: evaluate off the GUI thread (latest request wins).
    void reevaluate();
    /// The uncertainty settings of the preferences into a session's settings.
    void applyUncertaintySettings(core::EvaluationSettings &s) const;
    void startEvaluation();
    void onEvaluationFinished(std::shared_ptr<EvaluationOutcome> outcome);
    /// Every change of the session's list of logs goes through here (EvaluationWorker).
    void changeSources(const std::function<void()> &change);
    void refreshViews();
    void showRun(core::RunRef ref);
    void onRunRowChanged();
    void setModified(bool modified);
    void updateTitle();
    /// The status bar's note of the session (its runs, or how to open a log) unless loading.
    void showSessionStatus();
    /// "3 runs in the session", and how many messages reading the logs gave, if any.
    QString sessionSummary() const;
    void updateLiveLayout();
    void reportError(const QString &title, const QString &text);
    /// Asks through the unsaved asker (or a message box).
    UnsavedAnswer askUnsaved(const QString &title, const QString &text, bool canSave);
    QString presetName() const;

    void actionOpen();
    void actionSave();
    void actionSaveAs();
    void actionSettings();
    void actionAbout();

    core::Session m_session;
    AppSettings m_settings;
    Units m_units;
    QString m_sessionPath;
    bool m_modified = false;
    core::RunRef m_current;
    QStringList m_reopenFindings;

    // Loading
    QThread m_thread;
    LoadWorker *m_worker = nullptr;
    std::deque<Pending> m_queue;
    std::optional<Pending> m_running;
    int m_nextTicket = 1;
    /// The log decoding ahead (the command line's first), whose ticket openFiles() gives it.
    QString m_aheadPath;
    int m_aheadTicket = 0;
    /// The station's receiver profiles (Preferences), parsed once: every request reads with the
    /// same one, so that LoadRequest::sameReading() holds for a log decoded ahead.
    std::shared_ptr<const core::formats::ReceiverProfile> m_receiverProfile;
    int m_batchTotal = 0, m_batchDone = 0;
    quint64 m_conditionsGeneration = 0;
    quint64 m_runningGeneration = 0;
    QStringList m_loadNotices; ///< what the loads of a batch found besides runs (cut runs)
    QStringList m_batchErrors;
    bool m_batchSelected = false; ///< a run of this batch's files was selected

    // The runs of the log loaded last, evaluated in the background (docs/gui.md, "Opening a
    // large log"). The next queued load starts when it is done.
    struct Background {
        Pending done;          ///< the load it finishes
        int ticket = 0;
        int source = -1;       ///< in the session; -1: the log left the session (cancelled)
        int delivered = 0;     ///< runs in the session
        int total = 0;         ///< runs of the log
        bool runsWanted = true;
        quint64 generation = 0; ///< m_conditionsGeneration of its evaluation
        std::shared_ptr<PendingEvaluation> pending;
    };
    QThread m_bgThread;
    BackgroundEvaluator *m_background = nullptr;
    std::optional<Background> m_bg;

    // Re-evaluation (docs/gui.md, "Form edits")
    QThread m_evalThread;
    EvaluationWorker *m_evaluator = nullptr;
    quint64 m_evalSerial = 0;   ///< bumped by every change of the evaluation inputs
    bool m_evalDirty = false;   ///< the session's analyses are not those of the current inputs
    bool m_evalInFlight = false;

    ErrorReporter m_reporter;
    QuestionAsker m_asker;
    UnsavedAsker m_unsavedAsker;

    // Widgets
    RunListModel *m_runModel = nullptr;
    QTableView *m_runView = nullptr;
    InspectionFormWidget *m_form = nullptr;
    SpeedChart *m_speedChart = nullptr;
    TrajectoryChart *m_trajectoryChart = nullptr;
    ChartView *m_speedView = nullptr;
    ChartView *m_trajectoryView = nullptr;
    ResultsView *m_results = nullptr;
    QWidget *m_left = nullptr; ///< run list and form
    bool m_compactLive = false;
    QLabel *m_runsTitle = nullptr;
    QLabel *m_formTitle = nullptr;
    QProgressBar *m_progress = nullptr;
    QToolButton *m_cancel = nullptr;
    QLabel *m_status = nullptr;
    QLabel *m_evalLabel = nullptr;
    QProgressBar *m_evalProgress = nullptr; ///< Monte Carlo progress
    QToolButton *m_evalCancel = nullptr;
    LivePanel *m_live = nullptr;
    ReportActions *m_report = nullptr;
    ArchiveActions *m_archive = nullptr;
    /// The instrument register of the station archive (ui/archive/archive_register.h).
    ArchiveRegister *m_register = nullptr;
    void registerFetched(const std::optional<core::InstrumentRegister> &reg);
    void saveRegisterToArchive();
    /// Takes `reg` as the register the sessions are evaluated with (the open one again).
    void adoptRegister(const QByteArray &json);
    qint64 m_archivedTest = 0; ///< the session is this archived test (window title); 0: not
    bool m_archivedVoid = false; ///< ... and that test is void
    QDockWidget *m_liveDock = nullptr;

    QMenu *m_fileMenu = nullptr, *m_recentMenu = nullptr, *m_viewMenu = nullptr,
          *m_settingsMenu = nullptr, *m_languageMenu = nullptr, *m_helpMenu = nullptr;
    QAction *m_openAct = nullptr, *m_saveAct = nullptr, *m_saveAsAct = nullptr,
            *m_newAct = nullptr, *m_quitAct = nullptr, *m_wholeLogAct = nullptr,
            *m_resetViewAct = nullptr, *m_settingsAct = nullptr, *m_aboutAct = nullptr,
            *m_langEnAct = nullptr, *m_langZhAct = nullptr, *m_removeAct = nullptr;
};

} // namespace brakelab::ui
