// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/main_window.h"

#include "ui/app_icon.h"
#include "ui/archive/archive_actions.h"
#include "ui/archive/archive_messages.h"
#include "ui/archive/archive_register.h"
#include "ui/instruments_page.h"
#include "ui/inspection_form.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/live/journal_recovery.h"
#include "ui/live/live_panel.h"
#include "ui/plots/chart_view.h"
#include "ui/preparation_form.h"
#include "ui/plots/speed_chart.h"
#include "ui/plots/trajectory_chart.h"
#include "ui/report/report_actions.h"
#include "ui/results_view.h"
#include "ui/run_list_model.h"
#include "ui/settings_dialog.h"
#include "ui/archive/passphrase_dialog.h"

#include "core/formats/format_table.h"
#include "core/formats/log_reader.h"
#include "core/live/journal.h"
#include "core/report/text_limits.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSaveFile>
#include <QSettings>
#include <QScreen>
#include <QScrollArea>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace brakelab::ui {

namespace {

const QString kSessionSuffix = QStringLiteral("brakelab");

bool isSessionFile(const QString &path)
{
    return QFileInfo(path).suffix().compare(kSessionSuffix, Qt::CaseInsensitive) == 0;
}

QLabel *panelTitle(QWidget *parent)
{
    auto *l = new QLabel(parent);
    QFont f = l->font();
    f.setBold(true);
    l->setFont(f);
    l->setContentsMargins(4, 4, 4, 2);
    return l;
}

} // namespace

MainWindow::MainWindow(QWidget *parent) : MainWindow(QStringList(), parent) {}

MainWindow::MainWindow(const QStringList &decodeAhead, QWidget *parent) : QMainWindow(parent)
{
    m_settings = AppSettings::load();
    m_receiverProfile = m_settings.receiverProfile();
    m_units.speedUnit = m_settings.speedUnit;
    setAcceptDrops(true);
    setWindowIcon(AppIcon::icon());

    m_worker = new LoadWorker;
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(this, &MainWindow::loadRequested, m_worker, &LoadWorker::load, Qt::QueuedConnection);
    connect(this, &MainWindow::decodeAheadRequested, m_worker, &LoadWorker::decodeAhead,
            Qt::QueuedConnection);
    connect(m_worker, &LoadWorker::progress, this, &MainWindow::onProgress, Qt::QueuedConnection);
    connect(m_worker, &LoadWorker::finished, this, &MainWindow::onLoadFinished,
            Qt::QueuedConnection);
    m_thread.setObjectName(QStringLiteral("brakelab-load"));
    m_thread.start();
    if (!decodeAhead.isEmpty() && !isSessionFile(decodeAhead.front())) {
        // The log starts decoding now, read as newSession() will set the session to read it,
        // while this thread builds the widgets (docs/gui.md, "Opening a large log"). A reading
        // that differs when it is opened (LoadRequest::sameReading) decodes it again.
        readAsPreferencesSay();
        LoadRequest ahead = makeRequest(decodeAhead.front());
        ahead.ticket = m_aheadTicket = m_nextTicket++;
        m_aheadPath = ahead.path;
        emit decodeAheadRequested(ahead);
    }

    m_evaluator = new EvaluationWorker;
    m_evaluator->moveToThread(&m_evalThread);
    connect(&m_evalThread, &QThread::finished, m_evaluator, &QObject::deleteLater);
    connect(this, &MainWindow::evaluationRequested, m_evaluator, &EvaluationWorker::evaluate,
            Qt::QueuedConnection);
    connect(m_evaluator, &EvaluationWorker::finished, this, &MainWindow::onEvaluationFinished,
            Qt::QueuedConnection);
    connect(m_evaluator, &EvaluationWorker::monteCarloProgress, this,
            [this](int permille) {
                m_evalProgress->setValue(permille);
                m_evalProgress->show();
                m_evalCancel->show();
            },
            Qt::QueuedConnection);
    m_evalThread.setObjectName(QStringLiteral("brakelab-evaluate"));
    m_evalThread.start();

    m_background = new BackgroundEvaluator;
    m_background->moveToThread(&m_bgThread);
    connect(&m_bgThread, &QThread::finished, m_background, &QObject::deleteLater);
    connect(this, &MainWindow::backgroundRequested, m_background, &BackgroundEvaluator::evaluate,
            Qt::QueuedConnection);
    connect(m_background, &BackgroundEvaluator::runsEvaluated, this,
            &MainWindow::onBackgroundRuns, Qt::QueuedConnection);
    connect(m_background, &BackgroundEvaluator::finished, this,
            &MainWindow::onBackgroundFinished, Qt::QueuedConnection);
    m_bgThread.setObjectName(QStringLiteral("brakelab-runs"));
    m_bgThread.start(QThread::LowPriority);

    createLayout();
    createActions();
    retranslateUi();
    newSession();
    resize(1500, 950);
}

MainWindow::~MainWindow()
{
    // The recorder stops first (journal closed cleanly, thread joined), without handing runs to
    // a window that is going away.
    if (m_liveDock) {
        m_live->disconnect(this);
        m_liveDock->disconnect(this);
        delete m_liveDock;
        m_live = nullptr;
        m_liveDock = nullptr;
    }
    if (m_worker)
        m_worker->cancel();
    if (m_bg) {
        // The background evaluation stops at its next batch (Monte Carlo: within the run), the
        // hash at its next MB; nothing more is delivered.
        m_bg->pending->cancel.store(true);
        m_bg->pending->hash->cancel();
    }
    m_thread.quit();
    m_thread.wait();
    m_bgThread.quit();
    m_bgThread.wait();
    m_evalThread.quit(); // a running evaluation ends first (at most one, ~0.2 s for an hour)
    m_evalThread.wait();
    // The views own the charts' QChart objects; the chart wrappers are children of this window
    // and must go before the views delete their scenes' charts.
    delete m_speedView;
    delete m_trajectoryView;
}

// ---- Construction -----------------------------------------------------------------------------

void MainWindow::createLayout()
{
    m_runModel = new RunListModel(this);
    m_runModel->setUnits(m_units);
    m_runView = new QTableView(this);
    m_runView->setModel(m_runModel);
    m_runView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_runView->setSelectionMode(QAbstractItemView::SingleSelection);
    m_runView->verticalHeader()->hide();
    m_runView->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_runView->horizontalHeader()->setSectionResizeMode(RunListModel::ColFile,
                                                        QHeaderView::Stretch);
    // The columns fit the rows in view, not the first 1000: a one-hour log's 500 rows, arriving
    // in batches, would otherwise be measured again with every batch.
    m_runView->horizontalHeader()->setResizeContentsPrecision(0);
    m_runView->setTextElideMode(Qt::ElideMiddle);
    m_runView->setAlternatingRowColors(true);
    m_runView->setWordWrap(false);
    connect(m_runView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &MainWindow::onRunRowChanged);
    connect(m_runModel, &QAbstractItemModel::modelReset, this, [this] {
        // A reset drops the selection model's current index: restore the shown run.
        const int row = m_runModel->rowOf(m_current);
        if (row >= 0)
            m_runView->selectRow(row);
    });

    m_form = new InspectionFormWidget(this);
    connect(m_form, &InspectionFormWidget::conditionsChanged, this,
            &MainWindow::onConditionsChanged);
    connect(m_form, &InspectionFormWidget::formChanged, this, &MainWindow::onFormChanged);
    // The receiver and pedal device of the station's register that measured this session (not
    // saved with it: the record names the instruments it was issued with).
    connect(m_form->preparationForm(), &PreparationFormWidget::instrumentsChosen, this, [this] {
        m_session.receiverSerial = m_form->preparationForm()->receiverSerial();
        m_session.pedalSerial = m_form->preparationForm()->pedalSerial();
        ++m_conditionsGeneration;
        reevaluate();
    });
    auto *formScroll = new QScrollArea(this);
    formScroll->setWidget(m_form);
    formScroll->setWidgetResizable(true);
    formScroll->setFrameShape(QFrame::NoFrame);

    auto *left = new QWidget(this);
    m_left = left;
    auto *leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->setSpacing(2);
    m_runsTitle = panelTitle(left);
    m_formTitle = panelTitle(left);
    leftLayout->addWidget(m_runsTitle);
    leftLayout->addWidget(m_runView, 2);
    leftLayout->addWidget(m_formTitle);
    leftLayout->addWidget(formScroll, 5);

    m_speedChart = new SpeedChart(this);
    m_speedChart->setUnits(m_units);
    m_trajectoryChart = new TrajectoryChart(this);
    m_trajectoryChart->setUnits(m_units);
    m_speedView = new ChartView(m_speedChart->chart(), m_speedChart, this);
    m_trajectoryView = new ChartView(m_trajectoryChart->chart(), m_trajectoryChart, this);
    m_speedView->setMinimumSize(360, 260);
    m_trajectoryView->setMinimumSize(300, 260);

    m_results = new ResultsView(this);
    m_results->setUnits(m_units);

    auto *charts = new QSplitter(Qt::Horizontal, this);
    charts->addWidget(m_speedView);
    charts->addWidget(m_trajectoryView);
    charts->setStretchFactor(0, 3);
    charts->setStretchFactor(1, 2);
    auto *right = new QSplitter(Qt::Vertical, this);
    right->addWidget(charts);
    right->addWidget(m_results);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 2);
    auto *main = new QSplitter(Qt::Horizontal, this);
    main->addWidget(left);
    main->addWidget(right);
    main->setStretchFactor(0, 0);
    main->setStretchFactor(1, 1);
    main->setSizes({460, 1040});
    right->setSizes({520, 430});
    charts->setSizes({600, 440});
    setCentralWidget(main);

    m_status = new QLabel(this);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(260);
    m_progress->hide();
    m_cancel = new QToolButton(this);
    m_cancel->hide();
    connect(m_cancel, &QToolButton::clicked, this, &MainWindow::cancelLoading);
    m_evalLabel = new QLabel(this);
    m_evalLabel->hide();
    m_evalProgress = new QProgressBar(this);
    m_evalProgress->setRange(0, 1000);
    m_evalProgress->setMaximumWidth(200);
    m_evalProgress->setTextVisible(false);
    m_evalProgress->hide();
    m_evalCancel = new QToolButton(this);
    m_evalCancel->setText(tr("Cancel"));
    m_evalCancel->setToolTip(tr("Stop the Monte Carlo evaluation: the uncertainties are then "
                                "those of the law of propagation (GUM)."));
    m_evalCancel->hide();
    connect(m_evalCancel, &QToolButton::clicked, this, [this] { m_evaluator->cancelMonteCarlo(); });
    statusBar()->addWidget(m_status, 1);
    statusBar()->addPermanentWidget(m_evalLabel);
    statusBar()->addPermanentWidget(m_evalProgress);
    statusBar()->addPermanentWidget(m_evalCancel);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);

    // Live recording (docs/gui.md): a dock, hidden until the operator asks for it (View menu,
    // toolbar); its visibility is remembered.
    m_live = new LivePanel(this);
    m_live->setUnits(m_units);
    m_live->setEvaluationProvider([this] {
        LiveEvaluation e;
        e.conditions = m_session.conditions();
        if (m_session.preset())
            e.preset = *m_session.preset();
        e.base = m_session.settings.base;
        e.receiverProfile = m_session.receiverProfile;
        return e;
    });
    connect(m_live, &LivePanel::runCompleted, this, &MainWindow::addLiveRun);
    connect(m_live, &LivePanel::noticeRaised, this, [this](const live::LiveNotice &n) {
        statusBar()->showMessage(LivePanel::noticeText(n, m_units), 15000);
    });
    m_liveDock = new QDockWidget(this);
    m_liveDock->setObjectName(QStringLiteral("liveDock"));
    m_liveDock->setWidget(m_live);
    m_liveDock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
    addDockWidget(Qt::RightDockWidgetArea, m_liveDock);
    resizeDocks({m_liveDock}, {380}, Qt::Horizontal);
    m_liveDock->setVisible(QSettings().value(QStringLiteral("live/panelVisible"), false).toBool());
    connect(m_liveDock, &QDockWidget::visibilityChanged, this, [this](bool) {
        if (!isHidden())
            QSettings().setValue(QStringLiteral("live/panelVisible"), !m_liveDock->isHidden());
        updateLiveLayout();
    });
    connect(m_liveDock, &QDockWidget::topLevelChanged, this, [this] { updateLiveLayout(); });
}

void MainWindow::createActions()
{
    QStyle *st = style();
    m_openAct = new QAction(st->standardIcon(QStyle::SP_DialogOpenButton), QString(), this);
    m_openAct->setShortcut(QKeySequence::Open);
    connect(m_openAct, &QAction::triggered, this, &MainWindow::actionOpen);
    m_saveAct = new QAction(st->standardIcon(QStyle::SP_DialogSaveButton), QString(), this);
    m_saveAct->setShortcut(QKeySequence::Save);
    connect(m_saveAct, &QAction::triggered, this, &MainWindow::actionSave);
    m_saveAsAct = new QAction(this);
    m_saveAsAct->setShortcut(QKeySequence::SaveAs);
    connect(m_saveAsAct, &QAction::triggered, this, &MainWindow::actionSaveAs);
    m_newAct = new QAction(st->standardIcon(QStyle::SP_FileIcon), QString(), this);
    m_newAct->setShortcut(QKeySequence::New);
    connect(m_newAct, &QAction::triggered, this, [this] {
        if (mayReplaceSession())
            newSession();
    });
    m_removeAct = new QAction(this);
    connect(m_removeAct, &QAction::triggered, this, [this] {
        if (m_current.source < 0)
            return;
        const int index = m_current.source;
        if (m_bg && m_bg->source == index) {
            dropBackground(); // its runs are still being evaluated: they stop
        } else {
            if (m_bg && m_bg->source > index)
                --m_bg->source;
            changeSources([&] { m_session.removeSource(index); });
        }
        m_current = {};
        setModified(true);
        refreshViews();
        showSessionStatus();
    });
    m_quitAct = new QAction(this);
    m_quitAct->setShortcut(QKeySequence::Quit);
    connect(m_quitAct, &QAction::triggered, this, &QWidget::close);
    m_wholeLogAct = new QAction(st->standardIcon(QStyle::SP_FileDialogDetailedView), QString(),
                                this);
    m_wholeLogAct->setCheckable(true);
    connect(m_wholeLogAct, &QAction::toggled, this, [this] { showRun(m_current); });
    m_resetViewAct = new QAction(st->standardIcon(QStyle::SP_BrowserReload), QString(), this);
    connect(m_resetViewAct, &QAction::triggered, this, [this] {
        m_speedChart->resetView();
        m_trajectoryChart->resetView();
    });
    m_settingsAct = new QAction(this);
    m_settingsAct->setShortcut(QKeySequence::Preferences);
    connect(m_settingsAct, &QAction::triggered, this, &MainWindow::actionSettings);
    m_aboutAct = new QAction(this);
    connect(m_aboutAct, &QAction::triggered, this, &MainWindow::actionAbout);
    auto *langGroup = new QActionGroup(this);
    m_langEnAct = new QAction(QStringLiteral("English"), langGroup);
    m_langZhAct = new QAction(QStringLiteral("中文（简体）"), langGroup);
    for (QAction *a : {m_langEnAct, m_langZhAct})
        a->setCheckable(true);
    connect(m_langEnAct, &QAction::triggered, this, [this] { setLanguage(QStringLiteral("en")); });
    connect(m_langZhAct, &QAction::triggered, this,
            [this] { setLanguage(QStringLiteral("zh_CN")); });

    m_fileMenu = menuBar()->addMenu(QString());
    m_fileMenu->addAction(m_newAct);
    m_fileMenu->addAction(m_openAct);
    m_recentMenu = m_fileMenu->addMenu(QString());
    m_fileMenu->addSeparator();
    m_fileMenu->addAction(m_saveAct);
    m_fileMenu->addAction(m_saveAsAct);
    m_fileMenu->addSeparator();
    m_fileMenu->addAction(m_removeAct);
    m_fileMenu->addSeparator();
    // The inspection record (docs/report.md): print, preview, PDF, results CSV/JSON.
    m_report = new ReportActions(this, this);
    m_report->setSession(&m_session);
    m_report->setBeforeRecord([this] { settleEvaluation(); });
    connect(m_report, &ReportActions::failed, this, &MainWindow::reportError);
    connect(m_report, &ReportActions::exported, this, [this](const QString &path) {
        statusBar()->showMessage(QDir::toNativeSeparators(path), 5000);
    });
    m_fileMenu->addActions(m_report->actions());
    m_fileMenu->addSeparator();
    // The station archive (docs/archive.md): save, find, reopen, reprint, amend, void.
    m_archive = new ArchiveActions(this, this);
    m_archive->setSession(&m_session);
    m_archive->setReportActions(m_report);
    m_archive->setBeforeSave([this] { settleEvaluation(); });
    connect(m_archive, &ArchiveActions::failed, this, &MainWindow::reportError);
    connect(m_archive, &ArchiveActions::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 10000); });
    connect(m_archive, &ArchiveActions::openInSession, this, &MainWindow::openArchivedTest);
    connect(m_form, &InspectionFormWidget::formChanged, m_archive, &ArchiveActions::formEdited);
    statusBar()->insertPermanentWidget(1, m_archive->vehicleHint()); // before the progress
    m_fileMenu->addActions(m_archive->actions());
    m_fileMenu->addSeparator();
    m_fileMenu->addAction(m_quitAct);
    // The instrument register is the station archive's; the settings keep the copy in use.
    m_register = new ArchiveRegister(m_archive->worker(), this);
    connect(m_register, &ArchiveRegister::fetched, this, &MainWindow::registerFetched);
    connect(m_register, &ArchiveRegister::saved, this, [this](int versions) {
        m_settings.instrumentsPending = false;
        m_settings.recentFiles = AppSettings::load().recentFiles;
        m_settings.save();
        statusBar()->showMessage(
            versions == 0 ? tr("The instrument register is the station archive's.")
                          : tr("The instrument register was saved to the station archive (%n "
                               "instrument(s) with a new version).",
                               nullptr, versions),
            10000);
    });
    connect(m_register, &ArchiveRegister::saveFailed, this,
            [this](const archive::ArchiveError &e) {
                reportError(tr("Instrument register"),
                            tr("The instrument register is kept on this computer and used for "
                               "the evaluations, but it could not be saved to the station "
                               "archive; it is saved there at the next chance.")
                                + QStringLiteral("\n\n") + ArchiveMessages::errorText(e));
            });
    m_register->setPending(m_settings.instrumentsPending);
    QTimer::singleShot(0, this, [this] { m_register->fetch(ArchiveActions::folder()); });
    m_viewMenu = menuBar()->addMenu(QString());
    m_viewMenu->addAction(m_wholeLogAct);
    m_viewMenu->addAction(m_resetViewAct);
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(m_liveDock->toggleViewAction());
    m_settingsMenu = menuBar()->addMenu(QString());
    m_settingsMenu->addAction(m_settingsAct);
    m_languageMenu = m_settingsMenu->addMenu(QString());
    m_languageMenu->addAction(m_langEnAct);
    m_languageMenu->addAction(m_langZhAct);
    m_helpMenu = menuBar()->addMenu(QString());
    m_helpMenu->addAction(m_aboutAct);

    QToolBar *tb = addToolBar(QStringLiteral("main"));
    tb->setObjectName(QStringLiteral("mainToolBar"));
    tb->setMovable(false);
    tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tb->addAction(m_openAct);
    tb->addAction(m_saveAct);
    tb->addSeparator();
    tb->addAction(m_wholeLogAct);
    tb->addAction(m_resetViewAct);
    tb->addSeparator();
    m_liveDock->toggleViewAction()->setIcon(st->standardIcon(QStyle::SP_MediaPlay));
    tb->addAction(m_liveDock->toggleViewAction());
    updateRecentMenu();
}

void MainWindow::retranslateUi()
{
    m_fileMenu->setTitle(tr("&File"));
    m_recentMenu->setTitle(tr("Open &recent"));
    m_viewMenu->setTitle(tr("&View"));
    m_settingsMenu->setTitle(tr("&Settings"));
    m_languageMenu->setTitle(tr("&Language"));
    m_helpMenu->setTitle(tr("&Help"));
    m_openAct->setText(tr("&Open…"));
    m_openAct->setToolTip(tr("Open logs or a session (several files: several runs)"));
    m_saveAct->setText(tr("&Save session"));
    m_saveAsAct->setText(tr("Save session &as…"));
    m_newAct->setText(tr("&New session"));
    m_removeAct->setText(tr("&Remove the selected run's file"));
    m_quitAct->setText(tr("&Quit"));
    m_wholeLogAct->setText(tr("Whole log"));
    m_wholeLogAct->setToolTip(tr("Show the speed of the whole log with every pedal event"));
    m_resetViewAct->setText(tr("Reset zoom"));
    m_settingsAct->setText(tr("&Preferences…"));
    m_aboutAct->setText(tr("&About BrakeLab"));
    m_cancel->setText(tr("Cancel"));
    m_runsTitle->setText(tr("Runs (%1)").arg(m_runModel->rowCount()));
    m_formTitle->setText(tr("Inspection data (GB/T 44415-2024 Table A.1)"));
    m_liveDock->setWindowTitle(tr("Live recording"));
    m_liveDock->toggleViewAction()->setToolTip(
        tr("Record from a GNSS receiver on a serial port; runs are evaluated as they end"));
    m_langEnAct->setChecked(Language::current() != QLatin1String("zh_CN"));
    m_langZhAct->setChecked(Language::current() == QLatin1String("zh_CN"));
    m_speedChart->retranslate();
    m_trajectoryChart->retranslate();
    if (m_report)
        m_report->retranslate();
    if (m_archive)
        m_archive->retranslate();
    m_runModel->refresh();
    if (m_recentMenu)
        updateRecentMenu();
    updateTitle();
    showSessionStatus();
}

void MainWindow::showSessionStatus()
{
    if (isLoading()) {
        showBackgroundStatus(); // or the load's progress
        return;
    }
    m_status->setText(m_session.sources().empty()
                          ? tr("Open a log: File > Open, drag and drop, or the command line.")
                          : sessionSummary());
}

QString MainWindow::sessionSummary() const
{
    QString text = tr("%n run(s) in the session", nullptr, int(m_session.runs().size()));
    std::size_t warnings = 0;
    for (const core::SessionSource &s : m_session.sources())
        warnings += s.log.warnings.size();
    if (warnings > 0)
        text += QStringLiteral("  ·  ")
            + tr("%n message(s) from reading the logs, listed at the end of the results", nullptr,
                 int(warnings));
    return text;
}

void MainWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange && m_fileMenu) {
        retranslateUi();
        showRun(m_current); // preset names and chart labels
    }
    QMainWindow::changeEvent(event);
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    for (const QString &path : m_settings.recentFiles) {
        QAction *a = m_recentMenu->addAction(QDir::toNativeSeparators(path));
        connect(a, &QAction::triggered, this, [this, path] { openFiles({path}); });
    }
    m_recentMenu->setEnabled(!m_settings.recentFiles.isEmpty());
}

void MainWindow::setLanguage(const QString &code)
{
    Language::set(code);
    m_settings.language = Language::current();
    AppSettings s = AppSettings::load();
    s.language = m_settings.language;
    s.save();
}

// ---- Session ------------------------------------------------------------------------------------

void MainWindow::newSession()
{
    cancelLoading();
    changeSources([this] { m_session.clear(); });
    core::InspectionForm f;
    f.presetId = m_settings.defaultPreset;
    m_session.form = f;
    m_session.settings.filter = m_settings.filter;
    readAsPreferencesSay();
    m_session.instruments = m_settings.instruments();
    m_session.receiverSerial.clear();
    m_session.pedalSerial.clear();
    m_form->preparationForm()->setSerials(QString(), QString());
    m_form->preparationForm()->setInstruments(m_session.instruments);
    applyUncertaintySettings(m_session.settings);
    m_session.evaluate(); // no logs yet: the preset only
    m_evalDirty = false;
    m_form->setForm(m_session.form);
    m_sessionPath.clear();
    m_archivedTest = 0;
    m_archivedVoid = false;
    m_report->setVoidMark(std::nullopt);
    m_current = {};
    m_reopenFindings.clear();
    setModified(false);
    refreshViews();
    showSessionStatus();
}

void MainWindow::readAsPreferencesSay()
{
    m_session.settings.base = m_settings.base;
    m_session.receiverProfile = m_receiverProfile;
}

void MainWindow::openFiles(const QStringList &paths)
{
    for (const QString &p : paths) {
        if (isSessionFile(p)) {
            openSession(p);
            continue;
        }
        Pending pending;
        pending.request = makeRequest(p);
        if (m_aheadTicket != 0 && p == m_aheadPath) // its load takes over the decode
            pending.request.ticket = std::exchange(m_aheadTicket, 0);
        pending.displayName = QFileInfo(p).fileName();
        enqueue(std::move(pending));
        m_settings.recentFiles = AppSettings::addRecent(QFileInfo(p).absoluteFilePath());
    }
    updateRecentMenu();
}

LoadRequest MainWindow::makeRequest(const QString &path) const
{
    LoadRequest r;
    r.path = path;
    r.format = core::formats::LogFormat::Auto;
    r.options = m_session.readOptions(r.format);
    r.conditions = m_session.conditions();
    if (m_session.preset())
        r.preset = *m_session.preset();
    r.keepRawUpToBytes = qint64(m_settings.embedLimitMb) * 1024 * 1024;
    return r;
}

bool MainWindow::openSession(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        // The system's words are English: the code says it in the interface's language.
        reportError(tr("Cannot open the session"),
            tr("%1 could not be opened: %2")
                .arg(path, Labels::errorDetail(core::formats::openError(path, f.errorString()))));
        if (!isLoading())
            emit loadingFinished(); // nothing else will end this open (e.g. --screenshot waits)
        return false;
    }
    // Text the form keeps whole or not at all (docs/archive.md, "Limits"): UTF-8, and every
    // field within its limit (the form's line edits would cut a longer one silently).
    const QByteArray bytes = f.readAll();
    core::Result<core::SessionFileContent> content = core::parseSessionJson(bytes);
    if (const qsizetype bad = core::firstInvalidUtf8(bytes); bad >= 0)
        content = core::Error::coded(core::ErrorCode::Format, core::MessageCode::NotUtf8,
                                     { QFileInfo(path).fileName(), QString::number(bad) });
    else if (content)
        if (std::optional<core::Error> e
            = core::checkFormTexts(content->form, QStringLiteral("form.")))
            content = *e;
    if (!content) {
        reportError(tr("Cannot open the session"),
                    tr("%1 is not a valid BrakeLab session.\n\n%2")
                        .arg(path, Labels::errorDetail(content.error())));
        if (!isLoading())
            emit loadingFinished();
        return false;
    }
    if (!mayReplaceSession()) {
        if (!isLoading())
            emit loadingFinished();
        return false;
    }
    m_sessionPath = QFileInfo(path).absoluteFilePath();
    m_archivedTest = 0;
    m_archivedVoid = false;
    m_report->setVoidMark(std::nullopt);
    loadSessionContent(*content, QFileInfo(path).absolutePath());
    m_settings.recentFiles = AppSettings::addRecent(m_sessionPath);
    updateRecentMenu();
    return true;
}

void MainWindow::openArchivedTest(const core::SessionFileContent &content, qint64 testId,
                                  const std::optional<core::RecordVoid> &voided)
{
    if (!mayReplaceSession())
        return;
    m_sessionPath.clear();
    m_archivedTest = testId;
    m_archivedVoid = voided.has_value();
    m_report->setVoidMark(voided);
    loadSessionContent(content, QString());
    if (!voided)
        return;
    // A void test may be looked at again, but what is printed from it must not pass for a valid
    // record (ISO/IEC 17025 7.5): said now, in the title, and on every page printed.
    const QString text
        = tr("Test %1 is void since %2 (voided by %3: %4).\n\nIt is open for review. Every record "
             "printed or exported from this session is marked void on every page.")
              .arg(testId)
              .arg(voided->voided.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")), voided->by,
                   voided->reason);
    statusBar()->showMessage(tr("Test %1 is void: its records are printed marked void").arg(testId));
    auto *box = new QMessageBox(QMessageBox::Information, tr("A void test"), text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName(QStringLiteral("brakelabVoidNotice"));
    box->open();
}

void MainWindow::loadSessionContent(const core::SessionFileContent &content, const QString &dir)
{
    cancelLoading();
    changeSources([this] { m_session.clear(); });
    m_session.form = content.form;
    m_session.settings = content.settings;
    m_session.receiverSerial.clear(); // the instruments of another session: chosen again
    m_session.pedalSerial.clear();
    m_form->preparationForm()->setSerials(QString(), QString());
    m_session.evaluate(); // no logs yet: the preset only
    m_evalDirty = false;
    m_form->setForm(m_session.form);
    m_current = {};
    m_reopenFindings.clear();
    for (const core::SessionSourceRef &ref : content.sources) {
        Pending p;
        p.request = makeRequest(ref.embedded ? ref.path : core::resolveSourcePath(ref, dir));
        p.request.format = ref.format;
        p.request.options = m_session.readOptions(ref.format);
        p.request.data = ref.embeddedData;
        p.request.expectedSha256 = ref.sha256Hex;
        p.displayName = QFileInfo(ref.path).fileName();
        p.savedResults = ref.savedResults;
        p.fromSession = true;
        enqueue(std::move(p));
    }
    setModified(false);
    refreshViews();
    showSessionStatus();
    if (content.sources.empty())
        emit loadingFinished();
}

bool MainWindow::saveSession(const QString &path)
{
    settleEvaluation(); // the file carries the results of its form
    const QString dir = QFileInfo(path).absolutePath();
    const QJsonObject json
        = m_session.toJson(dir, qint64(m_settings.embedLimitMb) * 1024 * 1024);
    QSaveFile f(path);
    const QByteArray bytes = QJsonDocument(json).toJson(QJsonDocument::Indented);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        reportError(tr("Cannot save the session"),
                    tr("%1 could not be written: %2").arg(path, f.errorString()));
        return false;
    }
    m_sessionPath = QFileInfo(path).absoluteFilePath();
    setModified(false);
    statusBar()->showMessage(tr("Session saved to %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

// ---- Loading ------------------------------------------------------------------------------------

bool MainWindow::isLoading() const
{
    return m_running.has_value() || !m_queue.empty() || m_bg.has_value();
}

QString MainWindow::statusText() const
{
    return m_status->text();
}

void MainWindow::enqueue(Pending pending)
{
    if (pending.request.ticket == 0) // else the ticket of a log decoded ahead
        pending.request.ticket = m_nextTicket++;
    if (!isLoading()) {
        m_batchTotal = 0;
        m_batchDone = 0;
        m_batchErrors.clear();
        m_batchSelected = false;
    }
    ++m_batchTotal;
    m_queue.push_back(std::move(pending));
    if (!m_running && !m_bg)
        startNext(); // else when the load or the background evaluation in progress ends
}

void MainWindow::startNext()
{
    if (m_queue.empty()) {
        m_running.reset();
        m_progress->hide();
        m_cancel->hide();
        m_status->setText(sessionSummary()
            + (m_loadNotices.isEmpty() ? QString() : QStringLiteral("  ·  ") + m_loadNotices.join(u' ')));
        m_loadNotices.clear();
        if (!m_batchErrors.isEmpty()) {
            const QStringList errors = m_batchErrors;
            m_batchErrors.clear();
            reportError(tr("Some files could not be loaded"), errors.join(QStringLiteral("\n\n")));
        }
        emit loadingFinished();
        return;
    }
    m_running = std::move(m_queue.front());
    m_queue.pop_front();
    // Conditions as of now: a form edit while this loads triggers a re-evaluation on arrival.
    m_running->request.conditions = m_session.conditions();
    m_running->request.preset = m_session.preset()
        ? std::optional<core::LimitPreset>(*m_session.preset()) : std::nullopt;
    m_runningGeneration = m_conditionsGeneration;
    m_progress->setValue(0);
    m_progress->show();
    m_cancel->show();
    m_status->setText(tr("Loading %1 (%2 of %3)…")
                          .arg(m_running->displayName)
                          .arg(m_batchDone + 1)
                          .arg(m_batchTotal));
    emit loadRequested(m_running->request);
}

void MainWindow::cancelLoading()
{
    m_queue.clear();
    if (m_running) {
        m_worker->cancel();
        m_running->fromSession = false;
    }
    if (m_bg && m_bg->source >= 0)
        dropBackground();
}

void MainWindow::onProgress(int ticket, int percent, int stage)
{
    if (!m_running || ticket != m_running->request.ticket)
        return;
    m_progress->setValue(percent);
    const QString what = stage == 0 ? tr("reading") : stage == 1 ? tr("decoding")
                                                                 : tr("evaluating");
    m_progress->setFormat(QStringLiteral("%1 %p%").arg(what));
}

void MainWindow::onLoadFinished(std::shared_ptr<LoadOutcome> outcome)
{
    if (!m_running || outcome->ticket != m_running->request.ticket)
        return;
    Pending done = std::move(*m_running);
    m_running.reset();
    ++m_batchDone;
    const QString name = done.displayName;
    switch (outcome->status) {
    case LoadOutcome::Status::Ok: {
        const bool first = m_session.sources().empty();
        const bool stale = m_runningGeneration != m_conditionsGeneration;
        changeSources([&] { m_session.addSource(std::move(outcome->source)); });
        const int index = int(m_session.sources().size()) - 1;
        {
            // The channels the logs have, offered in the form for a trigger by channel.
            QStringList channels;
            for (const core::SessionSource &s : m_session.sources())
                for (const core::LoggedChannel &ch : s.log.channels)
                    if (!channels.contains(ch.name))
                        channels << ch.name;
            m_form->setTriggerChannels(channels);
        }
        // Its other runs (and its hash) are evaluated in the background from now on; the next
        // queued load waits for them.
        Background bg;
        bg.ticket = outcome->ticket;
        bg.source = index;
        bg.delivered = int(m_session.sources().back().analysis.runs.size());
        bg.total = outcome->runCount;
        bg.generation = m_runningGeneration;
        bg.pending = outcome->pending;
        bg.done = std::move(done);
        m_bg = std::move(bg);
        if (stale)
            reevaluate(); // the form changed while it loaded
        if (first && !m_session.form.testTime.isValid()) {
            const QDateTime t = core::firstEpochUtc(m_session.sources().back().log);
            if (t.isValid()) {
                // Table A.1 records the date to the minute.
                QDateTime local = t.toLocalTime();
                local.setTime(QTime(local.time().hour(), local.time().minute()));
                m_session.form.testTime = local;
                m_form->setForm(m_session.form);
            }
        }
        if (!m_bg->done.fromSession)
            setModified(true);
        // Runs a lost receiver link cut before their stop (a live journal): not in the run list,
        // not judged, said so beside the run count. By the pedal time: the list numbers its rows.
        const bool absolute = m_session.sources().back().log.absoluteTime;
        for (const core::InterruptedRun &r : m_session.sources().back().analysis.interrupted)
            m_loadNotices << tr("%1: the run braked at %2 is not judged: recording interrupted at "
                                "%3 (receiver disconnected).")
                                 .arg(name, Labels::gpsTime(r.pedalTimeS, absolute),
                                      Labels::gpsTime(r.timeS, absolute));
        // The first run of the file the operator just opened is shown (of a batch: the first
        // file's), and of a session the first run.
        const bool fromSession = m_bg->done.fromSession;
        const bool select = m_current.source < 0 || (!fromSession && !m_batchSelected);
        refreshViews();
        if (select && !m_session.sources().back().analysis.runs.empty()) {
            selectRun(m_runModel->rowOf({index, 0}));
            m_batchSelected = !fromSession;
        }
        showBackgroundStatus();
        emit firstRunShown();
        emit backgroundRequested(m_bg->pending);
        return; // onBackgroundFinished() goes on with the queue
    }
    case LoadOutcome::Status::Cancelled:
        m_queue.clear();
        statusBar()->showMessage(tr("Loading cancelled"), 5000);
        break;
    case LoadOutcome::Status::HashMismatch:
        m_batchErrors << tr("%1 changed since the session was saved (SHA-256 differs); it was "
                            "not loaded.")
                             .arg(name);
        m_reopenFindings << m_batchErrors.back();
        break;
    case LoadOutcome::Status::Failed: {
        QString text = tr("%1: %2").arg(name, Labels::errorText(outcome->error.code));
        if (!outcome->error.detail.isEmpty())
            text += u'\n' + Labels::errorDetail(outcome->error);
        m_batchErrors << text;
        if (done.fromSession)
            m_reopenFindings << text;
        // A log without a pedal event (or with another trigger channel): its channels are
        // offered for the trigger in the form, before the log is opened again.
        if (outcome->error.message == core::MessageCode::NoPedalEvent)
            m_form->setTriggerChannels(outcome->error.args);
        else if (outcome->error.message == core::MessageCode::TriggerChannelUnknown)
            m_form->setTriggerChannels(outcome->error.args.mid(1));
        break;
    }
    }
    startNext();
}

void MainWindow::onBackgroundRuns(int ticket,
                                  std::shared_ptr<std::vector<core::BrakeRunResult>> runs,
                                  int done, int total)
{
    if (!m_bg || ticket != m_bg->ticket || !m_bg->runsWanted || m_bg->source < 0)
        return; // cancelled, or superseded by a re-evaluation of every run
    // O(batch) here: the rows are inserted, the run shown stays as it is.
    const int first = m_bg->delivered;
    const int count = int(runs->size());
    m_session.appendRuns(m_bg->source, std::move(*runs));
    m_runModel->insertRuns(m_bg->source, first, count);
    m_bg->delivered = done;
    m_bg->total = total;
    m_runsTitle->setText(tr("Runs (%1)").arg(m_runModel->rowCount()));
    showBackgroundStatus();
}

void MainWindow::onBackgroundFinished(int ticket, QByteArray sha256Hex, bool cancelled)
{
    if (!m_bg || ticket != m_bg->ticket)
        return;
    Background bg = std::move(*m_bg);
    m_bg.reset();
    if (bg.source >= 0 && cancelled) {
        // Stopped from outside the window (a cancelled Monte Carlo evaluation in the thread):
        // the log is not complete, it leaves the session as a cancelled load does.
        changeSources([&] { m_session.removeSource(bg.source); });
        if (m_current.source == bg.source)
            m_current = {};
        refreshViews();
        statusBar()->showMessage(tr("Loading cancelled"), 5000);
    } else if (bg.source >= 0) {
        m_session.setSha256(bg.source, sha256Hex);
        finishLoad(bg.done, bg.source, bg.total, bg.generation == m_conditionsGeneration);
    }
    startNext();
}

void MainWindow::finishLoad(const Pending &done, int index, int runs, bool sameConditions)
{
    const core::SessionSource &src = m_session.sources()[std::size_t(index)];
    // The reopen check compares the results of the session's conditions; after a form edit
    // during the load they are another form's.
    if (sameConditions && done.fromSession && !done.savedResults.isEmpty()
        && !core::sameResults(done.savedResults, src.analysis))
        m_reopenFindings << tr("%1: the results differ from the ones saved in the session "
                               "(different BrakeLab version?)")
                                .arg(done.displayName);
    if (!done.recoverJournalDir.isEmpty()) {
        // Evaluated: now the journal may be marked recovered (docs/live-recording.md).
        QJsonObject fields;
        // The log's runs (a form edit meanwhile may still be re-evaluating some of them).
        fields[QLatin1String("runs")] = runs;
        fields[QLatin1String("epochs")] = qint64(src.log.epochs.size());
        fields[QLatin1String("program")] = QStringLiteral("brakelab");
        const core::Result<bool> marked
            = live::markJournalRecovered(done.recoverJournalDir, fields);
        if (!marked)
            m_batchErrors << tr("%1: the journal could not be marked recovered: %2")
                                 .arg(QDir::toNativeSeparators(done.recoverJournalDir),
                                      Labels::errorDetail(marked.error()));
        else
            statusBar()->showMessage(
                tr("Recording recovered: %n run(s) loaded", nullptr, runs), 10000);
    }
    if (done.fromSession && m_reopenFindings.size() > 0 && m_queue.empty())
        statusBar()->showMessage(m_reopenFindings.join(QStringLiteral("; ")), 10000);
    // The whole-log chart marks every run: now all of them.
    if (m_wholeLogAct && m_wholeLogAct->isChecked() && m_current.source == index)
        showRun(m_current);
    if (m_report)
        m_report->updateEnabled();
    if (m_archive)
        m_archive->updateEnabled();
}

void MainWindow::stopBackgroundRuns()
{
    if (!m_bg || !m_bg->runsWanted)
        return;
    m_bg->runsWanted = false;
    m_bg->pending->runsWanted.store(false);
    showBackgroundStatus();
}

void MainWindow::dropBackground()
{
    if (!m_bg || m_bg->source < 0)
        return;
    m_bg->pending->cancel.store(true);
    m_bg->pending->hash->cancel();
    const int index = m_bg->source;
    m_bg->source = -1;
    m_bg->runsWanted = false;
    changeSources([&] { m_session.removeSource(index); });
    if (m_current.source == index)
        m_current = {};
    else if (m_current.source > index)
        --m_current.source;
    refreshViews();
    statusBar()->showMessage(tr("Loading cancelled"), 5000);
}

void MainWindow::showBackgroundStatus()
{
    if (!m_bg || m_running)
        return;
    if (m_bg->runsWanted && m_bg->delivered < m_bg->total) {
        m_status->setText(tr("Evaluating runs: %1 of %2").arg(m_bg->delivered).arg(m_bg->total));
        m_progress->setValue(100 * m_bg->delivered / std::max(1, m_bg->total));
        m_progress->setFormat(QStringLiteral("%1 %p%").arg(tr("evaluating")));
        m_progress->show();
        m_cancel->show();
    } else {
        // Every run is in (or on its way from a re-evaluation); the hash finishes.
        m_status->setText(sessionSummary());
        m_progress->hide();
        m_cancel->hide();
    }
}

// ---- Evaluation and display ---------------------------------------------------------------------

void MainWindow::addLiveRun(const live::LiveRun &run)
{
    core::SessionSource src;
    QByteArray bytes;
    if (!run.csvPath.isEmpty()) {
        QFile f(run.csvPath);
        if (f.open(QIODevice::ReadOnly))
            bytes = f.readAll();
    }
    src.format = core::formats::LogFormat::Auto;
    if (!bytes.isEmpty()) {
        // The run file is the source, as if the operator had opened it: the session saves and
        // reopens it like any log, with the same results.
        src.path = QFileInfo(run.csvPath).absoluteFilePath();
        src.sha256Hex = core::sha256Hex(bytes);
        src.sizeBytes = bytes.size();
        if (src.sizeBytes <= qint64(m_settings.embedLimitMb) * 1024 * 1024)
            src.rawData = bytes;
        core::Result<core::RecordedRun> log
            = core::formats::readLogData(bytes, src.path, m_session.readOptions(src.format));
        src.log = log ? std::move(*log) : run.run;
    } else {
        // Display-only recording (no folder): the slice the recorder evaluated.
        src.path = tr("Live run %1").arg(run.index + 1);
        src.log = run.run;
    }
    changeSources([&] { m_session.addSource(std::move(src)); });
    const int index = int(m_session.sources().size()) - 1;
    m_session.evaluateSource(index); // seconds of data: at once
    setModified(true);
    refreshViews();
    if (!m_session.sources().back().analysis.runs.empty())
        selectRun(m_runModel->rowOf({index, 0}));
    if (!isLoading())
        m_status->setText(sessionSummary());
    statusBar()->showMessage(tr("Live run %1 evaluated and added to the session")
                                 .arg(run.index + 1),
                             10000);
}

int MainWindow::offerJournalRecovery(const QString &folder)
{
    const QString root = folder.isEmpty() ? m_live->recordingFolder() : folder;
    int queued = 0;
    for (const live::UnclosedJournal &u : findUnclosedJournals(root)) {
        const QString started = u.meta.value(QLatin1String("started")).toString();
        const QString title = tr("Recover recording");
        const QString text
            = tr("The recording in %1 was not closed cleanly (%2 bytes received%3). The program "
                 "or the computer stopped while recording; every byte received is in its "
                 "journal.\n\nRecover it now and load its runs into the session?")
                  .arg(QDir::toNativeSeparators(u.dir))
                  .arg(u.rawBytes)
                  .arg(started.isEmpty() ? QString() : tr(", started %1").arg(started));
        const bool yes = m_asker ? m_asker(title, text)
                                 : QMessageBox::question(this, title, text) == QMessageBox::Yes;
        if (!yes)
            continue;
        Pending p;
        p.request = makeRequest(QDir(u.dir).filePath(live::Journal::rawName()));
        p.displayName = QFileInfo(u.dir).fileName() + u'/' + live::Journal::rawName();
        p.recoverJournalDir = u.dir;
        enqueue(std::move(p));
        ++queued;
    }
    return queued;
}

void MainWindow::onConditionsChanged()
{
    ++m_conditionsGeneration;
    m_session.form = m_form->form();
    m_session.updatePreset(); // loads and live runs started from now on use the new form
    reevaluate();
}

void MainWindow::onFormChanged()
{
    m_session.form = m_form->form();
    setModified(true);
}

// ---- Form edits: evaluation off the GUI thread ---------------------------------------------------
// A one-hour 100 Hz log takes about 0.2 s to evaluate (docs/benchmarks.md), too long for the GUI
// thread. One job at a time runs in the evaluation thread; edits meanwhile only mark the session
// dirty, and when the job ends its results are taken if nothing changed since its request,
// otherwise dropped, and the latest inputs are evaluated next.

void MainWindow::reevaluate()
{
    ++m_evalSerial;
    m_evalDirty = true;
    stopBackgroundRuns(); // of the previous conditions: this evaluation brings every run
    if (!m_evalInFlight)
        startEvaluation();
}

void MainWindow::startEvaluation()
{
    EvaluationJob job;
    job.serial = m_evalSerial;
    job.logsGeneration = m_evaluator->logsGeneration();
    job.conditions = m_session.conditions();
    if (m_session.preset())
        job.preset = *m_session.preset();
    for (const core::SessionSource &src : m_session.sources())
        job.logs.push_back(&src.log);
    m_evalInFlight = true;
    m_evalLabel->setText(job.conditions.uncertainty.method == core::UncertaintyMethod::MonteCarlo
                             ? tr("Monte Carlo uncertainty of %n run(s)…", nullptr,
                                  int(m_session.runs().size()))
                             : tr("Re-evaluating %n run(s)…", nullptr, int(m_session.runs().size())));
    m_evalLabel->show();
    emit evaluationRequested(job);
}

void MainWindow::onEvaluationFinished(std::shared_ptr<EvaluationOutcome> outcome)
{
    m_evalInFlight = false;
    m_evalProgress->hide();
    m_evalCancel->hide();
    m_evalProgress->setValue(0);
    if (outcome->monteCarloCancelled)
        m_status->setText(tr("Monte Carlo evaluation cancelled: the uncertainties shown are those "
                             "of the law of propagation (GUM)."));
    if (m_evalDirty && !outcome->skipped && outcome->serial == m_evalSerial
        && outcome->analyses.size() == m_session.sources().size()) {
        for (std::size_t i = 0; i < outcome->analyses.size(); ++i)
            m_session.setAnalysis(int(i), std::move(outcome->analyses[i]));
        m_evalDirty = false;
        refreshViews();
    }
    if (m_evalDirty) {
        startEvaluation(); // the inputs changed meanwhile: evaluate the latest
        return;
    }
    m_evalLabel->hide();
    emit evaluationFinished();
}

void MainWindow::settleEvaluation()
{
    if (m_bg && m_bg->source >= 0) {
        // A log whose runs are still evaluated in the background: all of them now (the same
        // conditions, the same figures), and its SHA-256, which the session file and the
        // archive carry.
        if (m_bg->runsWanted) {
            stopBackgroundRuns();
            if (!m_evalDirty) {
                m_session.evaluateSource(m_bg->source);
                refreshViews();
            }
        }
        m_session.setSha256(m_bg->source, m_bg->pending->hash->wait());
    }
    if (!m_evalDirty)
        return;
    // The running job only reads the logs; its result will not match the serial any more.
    ++m_evalSerial;
    m_session.evaluate();
    m_evalDirty = false;
    refreshViews();
    if (!m_evalInFlight) {
        m_evalLabel->hide();
        emit evaluationFinished();
    }
}

void MainWindow::changeSources(const std::function<void()> &change)
{
    const EvaluationWorker::SourcesChange guard(*m_evaluator);
    ++m_evalSerial; // a running job's results belong to the old list
    change();
}

void MainWindow::refreshViews()
{
    const core::RunRef keep = m_current;
    m_runModel->setSession(&m_session);
    const int row = m_runModel->rowOf(keep);
    if (row >= 0) {
        m_current = keep;
        m_runView->selectRow(row);
        showRun(keep);
    } else {
        m_current = {};
        showRun({});
    }
    m_runsTitle->setText(tr("Runs (%1)").arg(m_runModel->rowCount()));
    if (m_report)
        m_report->updateEnabled();
    if (m_archive)
        m_archive->updateEnabled();
}

void MainWindow::selectRun(int row)
{
    if (row < 0 || row >= m_runModel->rowCount())
        return;
    m_runView->selectRow(row);
    m_runView->setCurrentIndex(m_runModel->index(row, 0));
    m_current = m_runModel->runAt(row);
    showRun(m_current);
}

void MainWindow::onRunRowChanged()
{
    const int row = m_runView->currentIndex().row();
    const core::RunRef ref = m_runModel->runAt(row);
    if (ref.source >= 0 && !(ref == m_current)) {
        m_current = ref;
        showRun(ref);
    }
}

QString MainWindow::presetName() const
{
    const core::LimitPreset *p = m_session.preset();
    if (!p)
        return QString();
    return tr("%1, %2").arg(Labels::preset(*p), Labels::brakeSystem(p->brakeSystem));
}

void MainWindow::showRun(core::RunRef ref)
{
    // The read-out under the cursor belongs to the run shown before; the next mouse move shows
    // this one's.
    m_speedView->hideReadout();
    m_trajectoryView->hideReadout();
    const core::BrakeRunResult *r = m_session.run(ref);
    if (!r) {
        m_speedChart->clear();
        m_trajectoryChart->clear();
        m_results->clear();
        return;
    }
    const core::SessionSource &src = m_session.sources()[std::size_t(ref.source)];
    if (m_wholeLogAct && m_wholeLogAct->isChecked())
        m_speedChart->setLog(src.log, src.analysis);
    else
        m_speedChart->setRun(src.log, *r);
    m_trajectoryChart->setRun(src.log, *r);
    // The banner numbers the run as the run list does (live runs are one log each).
    const std::vector<core::RunRef> all = m_session.runs();
    const int number = int(std::find(all.begin(), all.end(), ref) - all.begin()) + 1;
    m_results->setRun(src.log, *r, m_session.preset(), presetName(), number);
}

void MainWindow::applySettings()
{
    // Logs opened from now on (and the live recording) read the station's receiver profiles.
    m_receiverProfile = m_settings.receiverProfile();
    m_session.receiverProfile = m_receiverProfile;
    // Every evaluation from now on names the station's instruments (ISO/IEC 17025 6.4).
    m_session.instruments = m_settings.instruments();
    m_form->preparationForm()->setInstruments(m_session.instruments);
    m_session.receiverSerial = m_form->preparationForm()->receiverSerial();
    m_session.pedalSerial = m_form->preparationForm()->pedalSerial();
    m_units.speedUnit = m_settings.speedUnit;
    m_runModel->setUnits(m_units);
    m_live->setUnits(m_units);
    m_speedChart->setUnits(m_units);
    m_trajectoryChart->setUnits(m_units);
    m_results->setUnits(m_units);
    showRun(m_current);
}

void MainWindow::setModified(bool modified)
{
    m_modified = modified;
    updateTitle();
}

void MainWindow::updateTitle()
{
    const QString name = !m_sessionPath.isEmpty() ? QFileInfo(m_sessionPath).fileName()
        : m_archivedTest > 0 && m_archivedVoid    ? tr("Archived test %1 (void)").arg(m_archivedTest)
        : m_archivedTest > 0                      ? tr("Archived test %1").arg(m_archivedTest)
                                                  : tr("Untitled session");
    setWindowTitle(tr("%1[*] — BrakeLab").arg(name));
    setWindowModified(m_modified);
}

void MainWindow::reportError(const QString &title, const QString &text)
{
    if (m_reporter) {
        m_reporter(title, text);
        return;
    }
    // Window-modal, opened without exec(): no nested event loop inside a worker's slot.
    auto *box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName(QStringLiteral("brakelabErrorBox"));
    box->open();
}

// ---- Actions ------------------------------------------------------------------------------------

QString MainWindow::openDialogFilter()
{
    // The log patterns come from the format table; %1 is a list such as "*.csv *.nmea".
    return tr("Logs and sessions (%1 *.brakelab);;BrakeLab sessions (*.brakelab);;All files (*)")
        .arg(core::formats::logFilePatterns().join(QLatin1Char(' ')));
}

void MainWindow::actionOpen()
{
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Open logs"), QString(),
                                                            openDialogFilter());
    if (!paths.isEmpty())
        openFiles(paths);
}

void MainWindow::actionSave()
{
    if (m_sessionPath.isEmpty())
        actionSaveAs();
    else
        saveSession(m_sessionPath);
}

void MainWindow::actionSaveAs()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save session"), m_sessionPath,
                                                tr("BrakeLab sessions (*.brakelab)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".brakelab");
    saveSession(path);
}

void MainWindow::actionSettings()
{
    SettingsDialog dlg(m_settings, this);
    dlg.instrumentsPage()->setSource(m_register->source());
    if (dlg.exec() != QDialog::Accepted)
        return;
    applyPreferences(dlg.settings());
}

void MainWindow::applyPreferences(const AppSettings &chosen)
{
    const AppSettings old = m_settings;
    m_settings = chosen;
    const QString oldArchive = ArchiveActions::folder();
    m_settings.recentFiles = AppSettings::load().recentFiles;
    m_settings.save();
    // The interface switches when the operator chose another language (an empty choice is the
    // system's) and it is not the one in use.
    if (m_settings.language != old.language
        && Language::resolve(m_settings.language) != Language::current())
        Language::set(Language::resolve(m_settings.language));
    applySettings();
    // A station key chosen now, or one skipped after the start: its passphrase is asked.
    if (isVisible())
        PassphraseDialog::askIfLocked(this, [this](const QString &notice) {
            statusBar()->showMessage(notice, 30000);
        });
    // The instrument register is the station's, not the session's: the open session is judged
    // with the changed register at once (its certificates decide whether a result is issued).
    if (m_settings.instrumentRegister != old.instrumentRegister && !m_session.sources().empty()) {
        ++m_conditionsGeneration;
        setModified(true);
        reevaluate();
    }
    // What the operator changed in the register goes to the station archive (a new version of
    // each instrument changed); a register kept only on this computer goes there too.
    const RegisterSource::Kind kind = m_register->source().kind;
    if (ArchiveActions::folder() != oldArchive) {
        m_register->fetch(ArchiveActions::folder());
    } else if (m_register->source().editable()
               && (m_settings.instrumentRegister != old.instrumentRegister
                   || m_settings.instrumentsPending
                   || (kind == RegisterSource::Kind::Empty && m_settings.instruments()))) {
        m_settings.instrumentsPending = true; // until the archive has it
        m_settings.save();
        m_register->setPending(true);
        saveRegisterToArchive();
    }
    // Filter mode, base station and the uncertainty settings are session settings for new
    // sessions; an open session keeps the ones it was evaluated with unless the operator asks
    // otherwise.
    core::EvaluationSettings wanted = m_session.settings;
    wanted.filter = m_settings.filter;
    applyUncertaintySettings(wanted);
    const bool filterChanged = wanted.filter != m_session.settings.filter;
    const core::UncertaintyOptions &now = m_session.settings.uncertainty;
    const bool uncertaintyChanged = wanted.uncertainty.method != now.method
        || wanted.uncertainty.rule != now.rule || wanted.uncertainty.trials != now.trials
        || !(wanted.uncertainty.budget == now.budget);
    if (filterChanged || uncertaintyChanged) {
        const auto answer = QMessageBox::question(
            this, tr("Preferences"),
            filterChanged && uncertaintyChanged
                ? tr("Re-evaluate the open session with the new filtering and measurement "
                     "uncertainty settings?")
            : filterChanged ? tr("Re-evaluate the open session with the new filtering setting?")
                            : tr("Re-evaluate the open session with the new measurement "
                                 "uncertainty settings?"));
        if (answer == QMessageBox::Yes) {
            m_session.settings = wanted;
            ++m_conditionsGeneration;
            setModified(true);
            reevaluate();
        }
    }
}

void MainWindow::refreshInstrumentRegister()
{
    m_register->fetch(ArchiveActions::folder());
}

void MainWindow::saveRegisterToArchive()
{
    if (const std::optional<core::InstrumentRegister> reg = m_settings.instruments())
        m_register->save(ArchiveActions::folder(), *reg);
}

void MainWindow::registerFetched(const std::optional<core::InstrumentRegister> &reg)
{
    const RegisterSource &src = m_register->source();
    if (m_settings.instrumentsPending) {
        // Changes made while the archive could not be reached: saved now that it can be (the
        // archive's history keeps the versions they follow). A server that only a supervisor
        // changes keeps them on this computer, said once.
        if (src.kind == RegisterSource::Kind::Archive || src.kind == RegisterSource::Kind::Empty)
            saveRegisterToArchive();
        else if (src.kind == RegisterSource::Kind::ArchiveOnly)
            statusBar()->showMessage(tr("Your changes to the instrument register are kept on this "
                                        "computer only: only a supervisor changes the station "
                                        "server's register."),
                                     10000);
        return;
    }
    if (!reg)
        return; // none in the archive, or out of reach: the copy stays in use
    const std::optional<core::InstrumentRegister> mine = m_settings.instruments();
    if (mine && mine->toJsonBytes() == reg->toJsonBytes())
        return;
    adoptRegister(reg->toJsonBytes());
    statusBar()->showMessage(tr("The instrument register was read from the station archive."),
                             10000);
}

void MainWindow::adoptRegister(const QByteArray &json)
{
    m_settings.instrumentRegister = json;
    m_settings.recentFiles = AppSettings::load().recentFiles;
    m_settings.save();
    applySettings();
    if (!m_session.sources().empty()) {
        ++m_conditionsGeneration;
        setModified(true);
        reevaluate();
    }
}

void MainWindow::applyUncertaintySettings(core::EvaluationSettings &s) const
{
    // The Preferences' method, rule, trials and budget, of today's model (an evaluation asked
    // for now); a budget the session was given (`--budget`) stays given.
    const bool budgetGiven = s.uncertainty.budgetGiven;
    s.uncertainty = m_settings.uncertainty;
    s.uncertainty.model = core::kUncertaintyModel;
    s.uncertainty.budgetGiven = budgetGiven;
}

void MainWindow::actionAbout()
{
    QMessageBox::about(this, tr("About BrakeLab"),
                       tr("BrakeLab %1\n\nGNSS braking road tests after GB/T 44415-2024, judged "
                          "against GB 7258-2017.\nLicence: GPL-3.0-or-later.")
                           .arg(QStringLiteral(BRAKELAB_VERSION)));
}

// ---- Screen -------------------------------------------------------------------------------------

QRect MainWindow::initialGeometry(const QRect &available, const QRect &saved)
{
    // Room for a window manager's frame and title bar, which are not part of the geometry.
    const QRect room = available.adjusted(0, 0, -8, -40);
    if (saved.isValid() && room.contains(saved))
        return saved;
    const QSize preferred(1500, 950);
    if (room.width() < preferred.width() || room.height() < preferred.height())
        return QRect(); // a laptop screen: all of it
    QRect r(QPoint(0, 0), preferred);
    r.moveCenter(room.center());
    return r;
}

void MainWindow::showOnScreen()
{
    const QScreen *screen = this->screen() ? this->screen() : QGuiApplication::primaryScreen();
    const QRect available = screen->availableGeometry();
    QSettings settings;
    const QByteArray saved = settings.value(QStringLiteral("window/geometry")).toByteArray();
    const bool wasMaximized = settings.value(QStringLiteral("window/maximized")).toBool();
    QRect savedRect;
    if (!saved.isEmpty() && restoreGeometry(saved))
        savedRect = wasMaximized ? QRect() : geometry();
    const QRect r = initialGeometry(available, savedRect);
    if (wasMaximized || r.isNull()) {
        setGeometry(available); // the normal geometry behind the maximised window fits too
        showMaximized();
    } else {
        setGeometry(r);
        show();
    }
    updateLiveLayout();
}

void MainWindow::resizeEvent(QResizeEvent *event)
{
    QMainWindow::resizeEvent(event);
    updateLiveLayout();
}

void MainWindow::updateLiveLayout()
{
    // On a narrow window the live panel takes the place of the run list and the form: what
    // matters while recording is the receiver, the last run's figures (the panel) and its charts
    // and results (docs/gui.md, "Small screens").
    if (!m_left || !m_liveDock)
        return;
    const bool compact = !m_liveDock->isHidden() && !m_liveDock->isFloating()
        && width() < kRoomyWidth;
    if (compact == m_compactLive)
        return;
    m_compactLive = compact;
    m_left->setVisible(!compact);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    // The operator is asked before anything happens: on Cancel a recording goes on untouched.
    // Then the recording ends cleanly (journal closed, a run in progress evaluated and added),
    // and the session is saved with that run when the operator asked for it.
    const bool recording = m_live->isRecording();
    const bool unsaved = m_modified && !m_session.sources().empty();
    if (recording || unsaved) {
        const QString text = unsaved && recording
            ? tr("The session has unsaved changes, and a recording is running. The recording "
                 "is stopped first; a run in progress is added to the session.\n\nSave the "
                 "session?")
            : unsaved ? tr("The session has unsaved changes. Save them?")
                      : tr("A recording is running. Stop it and quit?");
        const UnsavedAnswer answer = askUnsaved(
            unsaved ? tr("Unsaved session") : tr("Recording"), text, unsaved);
        if (answer == UnsavedAnswer::Cancel) {
            event->ignore();
            return;
        }
        if (recording)
            m_live->liveSession()->stopAndWait(5000);
        if (answer == UnsavedAnswer::Save) {
            actionSave();
            if (m_modified) {
                event->ignore();
                return;
            }
        }
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/maximized"), isMaximized());
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    event->accept();
}

bool MainWindow::mayReplaceSession()
{
    if (!m_modified || m_session.sources().empty())
        return true;
    const UnsavedAnswer answer = askUnsaved(
        tr("Unsaved session"),
        tr("The session has unsaved changes. Save them before the session is replaced?"), true);
    if (answer == UnsavedAnswer::Cancel)
        return false;
    if (answer == UnsavedAnswer::Save) {
        actionSave();
        return !m_modified; // a failed or cancelled save keeps the session
    }
    return true;
}

MainWindow::UnsavedAnswer MainWindow::askUnsaved(const QString &title, const QString &text,
                                                 bool canSave)
{
    if (m_unsavedAsker)
        return m_unsavedAsker(title, text, canSave);
    const auto buttons = canSave ? QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel
                                 : QMessageBox::Ok | QMessageBox::Cancel;
    const auto answer = QMessageBox::question(this, title, text, buttons, QMessageBox::Cancel);
    return answer == QMessageBox::Save  ? UnsavedAnswer::Save
        : answer == QMessageBox::Cancel ? UnsavedAnswer::Cancel
                                        : UnsavedAnswer::Discard;
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    QStringList paths;
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    if (!paths.isEmpty()) {
        openFiles(paths);
        event->acceptProposedAction();
    }
}

} // namespace brakelab::ui
