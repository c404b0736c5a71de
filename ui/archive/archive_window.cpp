// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/archive_window.h"

#include "core/archive/archive.h"
#include "core/archive/archive_location.h"
#include "core/archive/server_address.h"
#include "core/formats/log_reader.h"
#include "core/report/inspection_record.h"
#include "core/report/text_limits.h"
#include "ui/archive/archive_list_model.h"
#include "ui/archive/archive_messages.h"
#include "ui/archive/archive_worker.h"
#include "ui/archive/passphrase_dialog.h"
#include "ui/archive/station_key_store.h"
#include "ui/inspection_form.h"
#include "ui/labels.h"
#include "ui/language.h"
#include "ui/report/record_painter.h"
#include "ui/report/report_actions.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPrintDialog>
#include <QPrinter>
#include <QProcess>
#include <QPushButton>
#include <QSaveFile>
#include <QScrollArea>
#include <QSettings>
#include <QGuiApplication>
#include <QScreen>
#include <QShortcut>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QTextBrowser>
#include <QTimer>
#include <QUrl>
#include <QVBoxLayout>

#include <cmath>
#include <optional>

namespace brakelab::ui {

namespace {

/// `wanted`, but no larger than the available area of the screen `w` opens on, less the window
/// frame (title bar and borders: a laptop's 768 pixels leave about 720 for a window's content).
QSize fitScreen(const QWidget *w, QSize wanted)
{
    const QScreen *screen = w && w->screen() ? w->screen() : QGuiApplication::primaryScreen();
    if (!screen)
        return wanted;
    return wanted.boundedTo(screen->availableGeometry().size() - QSize(16, 48));
}

    using archive::ArchiveError;
    using archive::ArchivedVersion;
    using Access = ArchiveWorker::Access;

    /// Search-as-you-type: the query starts this long after the last keystroke.
    constexpr int kTypingDelayMs = 150;
    const QString kOperatorKey = QStringLiteral("archive/operator");

    QString esc(const QString &s)
    {
        return s.toHtmlEscaped();
    }

    QString figure(const QJsonObject &run, const char *key, int decimals)
    {
        const QJsonValue v = run.value(QLatin1String(key));
        return v.isDouble() ? core::canonicalNumber(v.toDouble(), decimals) : QStringLiteral("—");
    }

    QString localTime(const QDateTime &utc)
    {
        return utc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
    }

    /// The saved analysis of a log without the keys analyze adds around it, as the session's
    /// reopen check compares it (core::sameResults).
    QJsonObject resultsOnly(QJsonObject a)
    {
        for (const char *k : { "source", "format", "rejected_messages" })
            a.remove(QLatin1String(k));
        return a;
    }

    struct Details {
        std::optional<ArchiveError> error;
        std::optional<ArchivedVersion> version;
        std::vector<ArchivedVersion> history;
    };

    struct Opened {
        std::optional<ArchiveError> error;
        QString problem;
        core::SessionFileContent content;
        qint64 testId = 0;
        std::optional<core::RecordVoid> voided; ///< a void test: its records are marked so
    };

    /// The logs of a version decoded and evaluated with a form (the amendment), on the worker.
    struct Evaluated {
        std::optional<ArchiveError> error;
        QString problem;
        std::shared_ptr<core::Session> session;
        std::optional<core::RecordAmendment> amendment; ///< what the new record replaces
        std::optional<core::RecordVoid> voided;          ///< a void test's reprint
        QString language;                                ///< the archived record's
    };

    /// `record` sealed with the station key and printed through the temporary file `pdfPath`:
    /// the PDF's bytes, or nothing with `why` said.
    std::optional<QByteArray> sealedPdf(core::InspectionRecord &record, const QString &pdfPath,
                                        QString *why)
    {
        if (!sealWithStationKey(record, why) || !RecordPainter(record).writePdf(pdfPath, why))
            return std::nullopt;
        QFile pdf(pdfPath);
        std::optional<QByteArray> bytes;
        if (pdf.open(QIODevice::ReadOnly))
            bytes = pdf.readAll();
        else
            *why = pdf.errorString();
        pdf.close();
        QFile::remove(pdfPath);
        return bytes;
    }

    /// Why the archived form or settings of a test cannot be used, in the interface's language.
    QString unreadable(const core::Error &e)
    {
        return ArchiveWindow::tr("The archived inspection data or settings of this test cannot be "
                                 "read.\n\n%1")
            .arg(Labels::errorDetail(e));
    }

    /// The archived logs of `v` decoded into a session with `form` and the archived settings.
    void evaluateArchived(const archive::Archive &a, const ArchivedVersion &v,
                          const core::InspectionForm &form, Evaluated &e)
    {
        auto settings = archive::settingsFromJson(v.settings());
        if (!settings) {
            e.problem = unreadable(settings.error());
            return;
        }
        auto s = std::make_shared<core::Session>();
        s->form = form;
        s->settings = *settings;
        if (auto issued = a.issuedRecord(v))
            archive::restoreIssuedInstruments(*issued, *s);
        for (const archive::StoredFile &f : v.files) {
            if (f.role != QLatin1String("log"))
                continue;
            auto bytes = a.fileBytes(f);
            if (!bytes) {
                e.error = bytes.error();
                return;
            }
            const auto fmt = core::formats::parseLogFormat(f.format);
            core::SessionSource src;
            src.format = fmt ? *fmt : core::formats::LogFormat::Auto;
            auto log = core::formats::readLogData(*bytes, f.name, s->readOptions(src.format));
            if (!log) {
                e.problem = ArchiveWindow::tr("%1: %2").arg(f.name, Labels::errorDetail(log.error()));
                return;
            }
            src.path = f.name;
            src.sha256Hex = f.sha256Hex;
            src.sizeBytes = f.sizeBytes;
            src.rawData = std::move(*bytes);
            src.log = std::move(*log);
            s->addSource(std::move(src));
        }
        s->evaluate();
        e.session = s;
    }

    struct Outcome {
        std::optional<ArchiveError> error;
        qint64 id = 0;
        QString text;
        QByteArray bytes;
    };

    /// A dialog that asks before it drops what was typed into it: Escape, Cancel and the
    /// window's close button all go through reject().
    class EditDialog : public QDialog
    {
    public:
        using QDialog::QDialog;
        std::function<bool()> edited;      ///< anything typed?
        std::function<bool()> mayDiscard;  ///< the operator's yes to dropping it

        void reject() override
        {
            if (edited && edited() && mayDiscard && !mayDiscard())
                return;
            QDialog::reject();
        }
    };

    QString recordLanguage()
    {
        return Language::current() == QLatin1String("zh_CN") ? QStringLiteral("zh_CN")
                                                              : QStringLiteral("en");
    }

} // namespace

ArchiveWindow::ArchiveWindow(QWidget *parent)
    : QMainWindow(parent)
{
    setWindowFlag(Qt::Window);
    setObjectName(QStringLiteral("archiveWindow"));
    qRegisterMetaType<core::SessionFileContent>();
    m_worker = new ArchiveWorker(this);
    m_model = new ArchiveListModel(this);

    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(8, 6, 8, 6);
    m_folderLabel = new QLabel(central);
    m_folderLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_folderLabel->setWordWrap(true);
    layout->addWidget(m_folderLabel);

    // The station key locked (Skip at the start): the archive opens for reading and refuses
    // every save, amendment and void; said here at once rather than at the first refusal.
    m_keyBanner = new QWidget(central);
    m_keyBanner->setObjectName(QStringLiteral("keyBanner"));
    m_keyBanner->setAutoFillBackground(true);
    {
        QPalette pal = m_keyBanner->palette();
        pal.setColor(QPalette::Window, QColor(0xff, 0xf4, 0xce));
        pal.setColor(QPalette::WindowText, QColor(0x3b, 0x2f, 0x00));
        m_keyBanner->setPalette(pal);
    }
    auto *bannerLayout = new QHBoxLayout(m_keyBanner);
    bannerLayout->setContentsMargins(8, 4, 8, 4);
    m_keyBannerText = new QLabel(m_keyBanner);
    m_keyBannerText->setWordWrap(true);
    m_unlock = new QPushButton(m_keyBanner);
    bannerLayout->addWidget(m_keyBannerText, 1);
    bannerLayout->addWidget(m_unlock);
    m_keyBanner->hide();
    layout->addWidget(m_keyBanner);
    connect(m_unlock, &QPushButton::clicked, this, [this] {
        const QString path = QSettings()
                                 .value(archive::ArchiveLocation::keySettingsKey())
                                 .toString()
                                 .trimmed();
        if (path.isEmpty())
            return;
        PassphraseDialog dlg(PassphraseDialog::Mode::Unlock, path, this);
        dlg.exec();
        updateKeyBanner();
        if (StationKeyStore::isUnlocked(path))
            refresh(); // the worker opens the archive again, now for saving
    });

    auto *filters = new QHBoxLayout;
    m_searchLabel = new QLabel(central);
    m_search = new QLineEdit(central);
    m_search->setClearButtonEnabled(true);
    m_search->setMaxLength(core::kMaxSearchLength); // docs/archive.md, "Limits"
    m_search->setMinimumWidth(260);
    m_searchLabel->setBuddy(m_search);
    m_fromCheck = new QCheckBox(central);
    m_from = new QDateEdit(QDate::currentDate().addMonths(-1), central);
    m_toCheck = new QCheckBox(central);
    m_to = new QDateEdit(QDate::currentDate(), central);
    for (QDateEdit *d : { m_from, m_to }) {
        d->setCalendarPopup(true);
        d->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
        d->setEnabled(false);
    }
    m_verdictLabel = new QLabel(central);
    m_verdict = new QComboBox(central);
    for (const char *k : { "", "pass", "fail", "invalid", "not_judged" })
        m_verdict->addItem(QString(), QString::fromLatin1(k));
    m_verdictLabel->setBuddy(m_verdict);
    filters->addWidget(m_searchLabel);
    filters->addWidget(m_search, 3);
    filters->addSpacing(12);
    filters->addWidget(m_fromCheck);
    filters->addWidget(m_from);
    filters->addWidget(m_toCheck);
    filters->addWidget(m_to);
    filters->addSpacing(12);
    filters->addWidget(m_verdictLabel);
    filters->addWidget(m_verdict);
    layout->addLayout(filters);

    m_table = new QTableView(central);
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->setAlternatingRowColors(true);
    m_table->setWordWrap(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(ArchiveListModel::ColMake, QHeaderView::Stretch);
    m_details = new QTextBrowser(central);
    m_details->setOpenLinks(false);
    auto *split = new QSplitter(Qt::Vertical, central);
    split->addWidget(m_table);
    split->addWidget(m_details);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    layout->addWidget(split, 1);

    auto *buttons = new QHBoxLayout;
    m_open = new QPushButton(central);
    m_reprint = new QPushButton(central);
    m_export = new QPushButton(central);
    m_amend = new QPushButton(central);
    m_void = new QPushButton(central);
    m_refresh = new QPushButton(central);
    m_sync = new QPushButton(central);
    m_sync->hide();
    m_close = new QPushButton(central);
    for (QPushButton *b : { m_open, m_reprint, m_export, m_amend, m_void })
        buttons->addWidget(b);
    buttons->addStretch(1);
    buttons->addWidget(m_sync);
    buttons->addWidget(m_refresh);
    buttons->addWidget(m_close);
    layout->addLayout(buttons);
    setCentralWidget(central);
    m_status = new QLabel(this);
    statusBar()->addWidget(m_status, 1);

    m_typing = new QTimer(this);
    m_typing->setSingleShot(true);
    m_typing->setInterval(kTypingDelayMs);
    connect(m_typing, &QTimer::timeout, this, &ArchiveWindow::runQuery);
    connect(m_search, &QLineEdit::textChanged, this, &ArchiveWindow::scheduleQuery);
    for (QCheckBox *c : { m_fromCheck, m_toCheck })
        connect(c, &QCheckBox::toggled, this, [this] {
            m_from->setEnabled(m_fromCheck->isChecked());
            m_to->setEnabled(m_toCheck->isChecked());
            runQuery();
        });
    connect(m_from, &QDateEdit::dateChanged, this, &ArchiveWindow::scheduleQuery);
    connect(m_to, &QDateEdit::dateChanged, this, &ArchiveWindow::scheduleQuery);
    connect(m_verdict, &QComboBox::currentIndexChanged, this, &ArchiveWindow::runQuery);
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &ArchiveWindow::onSelectionChanged);
    connect(m_table, &QTableView::doubleClicked, this, &ArchiveWindow::onOpenClicked);
    connect(m_open, &QPushButton::clicked, this, &ArchiveWindow::onOpenClicked);
    connect(m_reprint, &QPushButton::clicked, this, &ArchiveWindow::onReprintClicked);
    connect(m_export, &QPushButton::clicked, this, &ArchiveWindow::onExportClicked);
    connect(m_amend, &QPushButton::clicked, this, &ArchiveWindow::onAmendClicked);
    connect(m_void, &QPushButton::clicked, this, &ArchiveWindow::onVoidClicked);
    connect(m_refresh, &QPushButton::clicked, this, &ArchiveWindow::refresh);
    connect(m_sync, &QPushButton::clicked, this, &ArchiveWindow::syncNow);
    connect(m_close, &QPushButton::clicked, this, &QWidget::close);
    // A window of its own, closed like a dialog (the main window stays open).
    auto *escape = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    connect(escape, &QShortcut::activated, this, &QWidget::close);

    retranslateUi();
    updateButtons();
    resize(fitScreen(this, QSize(1180, 760)));
}

ArchiveWindow::~ArchiveWindow() = default;

void ArchiveWindow::setSyncServer(const QString &server)
{
    m_syncServer = server.trimmed();
    m_sync->setVisible(archive::ServerAddress::isServer(m_syncServer)
                       && !archive::ServerAddress::isServer(folder()));
    retranslateUi();
}

void ArchiveWindow::syncNow()
{
    if (!archive::ServerAddress::isServer(m_syncServer))
        return;
    struct Synced {
        std::optional<ArchiveError> error;
        archive::SyncReport report;
    };
    const QString server = m_syncServer;
    const QString password = ArchiveWorker::password(server);
    m_sync->setEnabled(false);
    m_status->setText(tr("Uploading to the station server…"));
    m_worker->post<Synced>(
        this,
        [server, password](const Access &a) {
            Synced o;
            if (!a) {
                o.error = a.error();
                return o;
            }
            // The server's connection lives on this thread for the sync only.
            auto s = archive::Archive::openExisting(server, password);
            if (!s) {
                o.error = s.error();
                return o;
            }
            auto r = (*a)->uploadTo(**s);
            if (!r)
                o.error = r.error();
            else
                o.report = *r;
            return o;
        },
        [this, server](Synced o) {
            m_sync->setEnabled(true);
            if (o.error && o.error->code == archive::ArchiveErrorCode::PasswordNeeded
                && !m_askingPassword) {
                m_askingPassword = true;
                const bool typed = ArchiveWorker::askPassword(this, server);
                m_askingPassword = false;
                if (typed) {
                    syncNow();
                    return;
                }
            }
            if (o.error) {
                m_status->setText(tr("Not synced"));
                fail(tr("Cannot sync with the station server"), ArchiveMessages::errorText(*o.error));
                return;
            }
            const archive::SyncReport &r = o.report;
            const QString summary
                = tr("Synced with %1: %2 uploaded, %3 already on the server.")
                      .arg(archive::ServerAddress::parse(server) ? archive::ServerAddress::parse(server)->host
                                                                 : server)
                      .arg(tr("%n test(s)", nullptr, r.versionsUploaded + r.voidsUploaded))
                      .arg(r.alreadyThere + r.alreadyMarked);
            m_status->setText(summary);
            QStringList refusals;
            for (const archive::SyncRefusal &refusal : r.refusals)
                refusals << ArchiveMessages::refusalText(refusal);
            if (!refusals.isEmpty())
                fail(tr("Some tests were not uploaded"),
                    tr("The station server did not take %n test(s). Amendments and voids are "
                       "uploaded by a supervisor's login; ask the station's supervisor to sync "
                       "this computer.",
                        nullptr, int(refusals.size()))
                        + QStringLiteral("\n\n") + refusals.join(u'\n'));
            refresh();
            emit synced(summary);
        });
}

void ArchiveWindow::setFolder(const QString &folder)
{
    m_worker->setFolder(folder);
    m_sync->setVisible(archive::ServerAddress::isServer(m_syncServer)
                       && !archive::ServerAddress::isServer(folder));
    m_folderLabel->setText(tr("Archive: %1").arg(QDir::toNativeSeparators(folder)));
    m_current.reset();
    m_details->clear();
    refresh();
}

void ArchiveWindow::updateKeyBanner()
{
    const QString path
        = QSettings().value(archive::ArchiveLocation::keySettingsKey()).toString().trimmed();
    bool locked = false;
    if (!path.isEmpty() && !StationKeyStore::isUnlocked(path)
        && !qEnvironmentVariableIsSet("BRAKELAB_KEY_PASSPHRASE")) {
        const auto info = archive::StationKey::inspect(path);
        locked = info && info->isProtected;
    }
    m_keyBanner->setVisible(locked);
}

void ArchiveWindow::showEvent(QShowEvent *event)
{
    updateKeyBanner();
    QMainWindow::showEvent(event);
}

QString ArchiveWindow::folder() const
{
    return m_worker->folder();
}

void ArchiveWindow::setSearchText(const QString &text)
{
    m_search->setText(text);
}

void ArchiveWindow::refresh()
{
    runQuery();
}

void ArchiveWindow::scheduleQuery()
{
    m_typing->start();
}

void ArchiveWindow::runQuery()
{
    m_typing->stop();
    archive::ListQuery q;
    q.text = m_search->text();
    if (m_fromCheck->isChecked())
        q.from = m_from->date();
    if (m_toCheck->isChecked())
        q.to = m_to->date();
    q.verdict = m_verdict->currentData().toString();
    q.limit = 500;
    const quint64 serial = ++m_querySerial;
    m_status->setText(tr("Searching…"));
    using Listed = std::pair<std::optional<ArchiveError>, std::vector<archive::TestSummary>>;
    m_worker->post<Listed>(
        this,
        [q](const Access &a) -> Listed {
            if (!a)
                return { a.error(), {} };
            auto r = (*a)->list(q);
            if (!r)
                return { r.error(), {} };
            return { std::nullopt, std::move(*r) };
        },
        [this, serial](Listed r) {
            if (serial != m_querySerial)
                return; // a later query is on its way: the latest wins
            const qint64 keep = m_selectAfterQuery ? m_selectAfterQuery : currentId();
            m_selectAfterQuery = 0;
            if (r.first && r.first->code == archive::ArchiveErrorCode::NotFound) {
                // A station that has not saved a test yet.
                m_model->setTests({});
                m_lastError.clear();
                m_status->setToolTip(QString());
                m_status->setText(tr("No test saved yet: File > Save to archive keeps the first one here"));
            } else if (r.first && r.first->code == archive::ArchiveErrorCode::PasswordNeeded
                       && !m_askingPassword && isVisible()) {
                // The server wants the password of the login: asked once, then the list again.
                m_askingPassword = true;
                const bool typed = ArchiveWorker::askPassword(this, folder());
                m_askingPassword = false;
                m_model->setTests({});
                m_status->setText(ArchiveMessages::errorText(*r.first).section(u'\n', 0, 0));
                if (typed)
                    refresh();
                return;
            } else if (r.first) {
                m_model->setTests({});
                m_status->setText(ArchiveMessages::errorText(*r.first).section(u'\n', 0, 0));
                m_status->setToolTip(ArchiveMessages::errorText(*r.first));
                m_lastError = r.first->detail;
            } else {
                m_lastError.clear();
                m_status->setToolTip(QString());
                const int n = int(r.second.size());
                m_model->setTests(std::move(r.second));
                m_status->setText(n >= 500 ? tr("The newest 500 tests that match; narrow the search")
                                           : tr("%n test(s)", nullptr, n));
            }
            const int row = m_model->rowOfId(keep);
            if (row >= 0)
                m_table->selectRow(row);
            else if (m_model->rowCount() > 0 && !keep)
                m_table->selectRow(0);
            else {
                m_current.reset();
                m_details->clear();
            }
            updateButtons();
            emit listed();
        });
}

qint64 ArchiveWindow::currentId() const
{
    const archive::TestSummary *t = m_model->testAt(m_table->currentIndex().row());
    return t ? t->id : 0;
}

void ArchiveWindow::selectTest(qint64 id)
{
    const int row = m_model->rowOfId(id);
    if (row >= 0)
        m_table->selectRow(row);
}

void ArchiveWindow::onSelectionChanged()
{
    const qint64 id = currentId();
    updateButtons();
    if (!id)
        return;
    const quint64 serial = ++m_detailSerial;
    m_worker->post<Details>(
        this,
        [id](const Access &a) {
            Details d;
            if (!a) {
                d.error = a.error();
                return d;
            }
            auto v = (*a)->version(id);
            if (!v) {
                d.error = v.error();
                return d;
            }
            auto h = (*a)->history(v->testId);
            if (h)
                d.history = std::move(*h);
            d.version = std::move(*v);
            return d;
        },
        [this, serial](Details d) {
            if (serial != m_detailSerial)
                return;
            if (d.error) {
                m_current.reset();
                m_details->setPlainText(ArchiveMessages::errorText(*d.error));
                updateButtons();
                return;
            }
            showDetails(*d.version, d.history);
        });
}

void ArchiveWindow::showDetails(const ArchivedVersion &v, const std::vector<ArchivedVersion> &history)
{
    m_current = v;
    m_history = history;
    m_details->setHtml(detailsHtml(v, history));
    updateButtons();
    emit detailsShown(v.id);
}

QString ArchiveWindow::detailsHtml(const ArchivedVersion &v,
                                   const std::vector<ArchivedVersion> &history) const
{
    const QJsonObject m = v.meta();
    auto s = [&m](const char *k) { return esc(m.value(QLatin1String(k)).toString()); };
    QString h;
    h += QStringLiteral("<h3>%1</h3>")
             .arg(esc(tr("Test %1, version %2").arg(v.id).arg(v.version)));
    if (v.voided)
        h += QStringLiteral("<p style='color:#b00020'><b>%1</b></p>")
                 .arg(esc(tr("Void since %1, by %2: %3")
                              .arg(localTime(v.voided->created), v.voided->operatorName,
                                   v.voided->reason)));
    if (v.replacedBy)
        h += QStringLiteral("<p style='color:#9a6700'>%1</p>")
                 .arg(esc(tr("Replaced by test %1: this version is kept unchanged.").arg(*v.replacedBy)));
    const QJsonObject amendment = v.json.value(QLatin1String("amendment")).toObject();
    if (v.previousId)
        h += QStringLiteral("<p>%1</p>")
                 .arg(esc(tr("Amends test %1 (%2, by %3)")
                              .arg(*v.previousId)
                              .arg(amendment.value(QLatin1String("reason")).toString(),
                                   amendment.value(QLatin1String("operator")).toString())));
    // Two columns: the test on the left, its runs, files and versions on the right.
    h += QStringLiteral("<table cellspacing='0' cellpadding='0'><tr><td valign='top'>");
    h += QStringLiteral("<table cellspacing='0' cellpadding='2'>");
    auto row = [&h](const QString &label, const QString &value) {
        if (!value.isEmpty())
            h += QStringLiteral("<tr><td><b>%1</b>&nbsp;&nbsp;</td><td>%2</td></tr>").arg(esc(label), value);
    };
    row(tr("Plate"), s("plate"));
    row(tr("VIN"), s("vin"));
    row(tr("Make and model"), s("make_model"));
    row(tr("Test date"), esc(v.json.value(QLatin1String("summary")).toObject()
                                 .value(QLatin1String("test_date")).toString().replace(u'T', u' ')));
    row(tr("Site"), s("test_site"));
    row(tr("Operator"), s("operator"));
    row(tr("Station"), s("station"));
    row(tr("Reviewer"), s("reviewer"));
    // The limits as they were used, saved with the test (the table may change later).
    const QJsonObject limits = v.settings().value(QLatin1String("limits")).toObject();
    if (!limits.isEmpty()) {
        core::LimitPreset p;
        p.categoryEn = limits.value(QLatin1String("category_en")).toString();
        p.categoryZh = limits.value(QLatin1String("category_zh")).toString();
        p.load = limits.value(QLatin1String("load")).toString();
        p.initialSpeedMps = limits.value(QLatin1String("initial_speed_kmh")).toDouble() / 3.6;
        p.uncertain = limits.value(QLatin1String("uncertain")).toBool();
        row(tr("GB 7258 preset"), esc(Labels::preset(p)));
    } else {
        row(tr("GB 7258 preset"), esc(tr("none (no verdict)")));
    }
    row(tr("Verdict"), esc(ArchiveListModel::verdictText(v.verdict())));
    row(tr("Saved"), esc(tr("%1 by %2").arg(localTime(v.created),
                                            v.json.value(QLatin1String("software")).toString())));
    // On the station's server: the login that saved it, as the server recorded it.
    if (!v.savedBy.isEmpty())
        row(tr("Server login"), esc(v.savedBy));
    // The station's seal: who signed it, and whether it still holds.
    if (v.signature)
        row(tr("Signed"), esc(v.signature->valid
                                  ? tr("by the station key %1").arg(v.signature->fingerprint)
                                  : tr("INVALID: changed after the station key %1 signed it")
                                        .arg(v.signature->fingerprint)));
    h += QStringLiteral("</table></td><td width='24'></td><td valign='top'>");

    // The figures exactly as saved (the printed precision of the record).
    h += QStringLiteral("<b>%1</b><table border='1' cellspacing='0' cellpadding='3'>"
                        "<tr><th>%2</th><th>v<sub>a0</sub> km/h</th><th>S m</th>"
                        "<th>MFDD m/s²</th><th>t<sub>r</sub> s</th><th>S<sub>norm</sub> m</th>"
                        "<th>Δd m</th><th>%3</th></tr>")
             .arg(esc(tr("Runs as saved")), esc(tr("Run")), esc(tr("Verdict")));
    int n = 0;
    for (const QJsonValue &rv : v.runs()) {
        const QJsonObject r = rv.toObject();
        h += QStringLiteral("<tr><td>%1</td><td align='right'>%2</td><td align='right'>%3</td>"
                            "<td align='right'>%4</td><td align='right'>%5</td>"
                            "<td align='right'>%6</td><td align='right'>%7</td><td>%8</td></tr>")
                 .arg(++n)
                 .arg(figure(r, "v_a0_kmh", 1), figure(r, "braking_distance_m", 2),
                      figure(r, "mfdd_ms2", 2), figure(r, "coordination_time_s", 2),
                      figure(r, "corrected_distance_m", 2), figure(r, "lane_departure_m", 2),
                      esc(ArchiveListModel::verdictText(archive::runStatusKey(r))));
    }
    h += QStringLiteral("</table>");

    h += QStringLiteral("<p><b>%1</b></p><ul>").arg(esc(tr("Files (SHA-256)")));
    for (const archive::StoredFile &f : v.files)
        h += QStringLiteral("<li>%1 <tt>%2</tt></li>")
                 .arg(esc(f.role == QLatin1String("record") ? tr("Printed record") : f.name),
                      QString::fromLatin1(f.sha256Hex));
    h += QStringLiteral("</ul>");
    if (history.size() > 1) {
        h += QStringLiteral("<p><b>%1</b></p><ul>").arg(esc(tr("Versions of this test")));
        for (const ArchivedVersion &e : history)
            h += QStringLiteral("<li>%1</li>")
                     .arg(esc(tr("Version %1: test %2, saved %3").arg(e.version).arg(e.id).arg(localTime(e.created))));
        h += QStringLiteral("</ul>");
    }
    h += QStringLiteral("</td></tr></table>");
    return h;
}

void ArchiveWindow::updateButtons()
{
    const bool any = m_current && m_current->id == currentId();
    const bool current = any && !m_current->replacedBy;
    const bool open = current && !m_current->voided;
    m_open->setEnabled(any);
    m_reprint->setEnabled(any && m_current->record());
    m_export->setEnabled(any);
    m_amend->setEnabled(open);
    m_void->setEnabled(open);
}

bool ArchiveWindow::confirmDiscard(QWidget *dialog)
{
    const QString title = tr("Discard the changes");
    const QString text = tr("What was typed into this dialog is lost. Discard it?");
    if (m_asker)
        return m_asker(title, text);
    return QMessageBox::question(dialog, title, text, QMessageBox::Discard | QMessageBox::Cancel,
                                 QMessageBox::Cancel)
        == QMessageBox::Discard;
}

void ArchiveWindow::fail(const QString &title, const QString &text)
{
    if (m_reporter) {
        m_reporter(title, text);
        return;
    }
    auto *box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

// ---- Open ----------------------------------------------------------------------------------

void ArchiveWindow::onOpenClicked()
{
    openCurrent();
}

void ArchiveWindow::openCurrent()
{
    if (!m_current)
        return;
    const ArchivedVersion v = *m_current;
    m_worker->post<Opened>(
        this,
        [v](const Access &a) {
            Opened o;
            if (!a) {
                o.error = a.error();
                return o;
            }
            auto form = archive::metaToForm(v.meta());
            auto settings = archive::settingsFromJson(v.settings());
            if (!form || !settings) {
                o.problem = unreadable(!form ? form.error() : settings.error());
                return o;
            }
            o.content.form = form->first;
            o.content.settings = *settings;
            const QJsonArray analysis = v.analysis();
            int log = 0;
            for (const archive::StoredFile &f : v.files) {
                if (f.role != QLatin1String("log"))
                    continue;
                auto bytes = (*a)->fileBytes(f);
                if (!bytes) {
                    o.error = bytes.error();
                    return o;
                }
                core::SessionSourceRef ref;
                ref.path = f.name;
                ref.sha256Hex = f.sha256Hex;
                ref.sizeBytes = f.sizeBytes;
                ref.embeddedData = std::move(*bytes);
                ref.embedded = true;
                const auto fmt = core::formats::parseLogFormat(f.format);
                ref.format = fmt ? *fmt : core::formats::LogFormat::Auto;
                ref.savedResults = resultsOnly(analysis.at(log++).toObject());
                o.content.sources.push_back(std::move(ref));
            }
            o.testId = v.id;
            if (v.voided) {
                auto voided = (*a)->recordVoid(v);
                if (!voided) {
                    o.error = voided.error();
                    return o;
                }
                o.voided = *voided;
            }
            return o;
        },
        [this](Opened o) {
            if (o.error || !o.problem.isEmpty()) {
                fail(tr("Cannot open the test"),
                     o.error ? ArchiveMessages::errorText(*o.error) : o.problem);
                return;
            }
            emit openInSession(o.content, o.testId, o.voided);
        });
}

// ---- Export and reprint ----------------------------------------------------------------------

void ArchiveWindow::onExportClicked()
{
    if (!m_current)
        return;
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the test into a folder"));
    if (!dir.isEmpty())
        exportCurrent(QDir(dir).filePath(QStringLiteral("test-%1").arg(m_current->id)));
}

void ArchiveWindow::exportCurrent(const QString &folder)
{
    if (!m_current)
        return;
    const ArchivedVersion v = *m_current;
    m_worker->post<Outcome>(
        this,
        [v, folder](const Access &a) {
            Outcome o;
            if (!a) {
                o.error = a.error();
                return o;
            }
            auto r = (*a)->exportVersion(v, folder);
            if (!r)
                o.error = r.error();
            else
                o.text = r->join(QStringLiteral(", "));
            return o;
        },
        [this, folder](Outcome o) {
            if (o.error) {
                fail(tr("Cannot export the test"), ArchiveMessages::errorText(*o.error));
                return;
            }
            m_status->setText(tr("Exported to %1: %2").arg(QDir::toNativeSeparators(folder), o.text));
            emit exported(folder);
        });
}

bool ArchiveWindow::confirmVoidReprint()
{
    if (!m_current || !m_current->voided)
        return true;
    const archive::VoidMark &v = *m_current->voided;
    const QString title = tr("Reprint a void test");
    const QString text = tr("Test %1 is void since %2 (voided by %3: %4).\n\nIts record is "
                            "printed anew with VOID across every page, with the reason, the date "
                            "and who voided it. Reprint it?")
                             .arg(m_current->id)
                             .arg(localTime(v.created), v.operatorName, v.reason);
    if (m_asker)
        return m_asker(title, text);
    return QMessageBox::warning(this, title, text, QMessageBox::Yes | QMessageBox::Cancel,
                                QMessageBox::Cancel)
        == QMessageBox::Yes;
}

void ArchiveWindow::onReprintClicked()
{
    if (!m_current || !m_current->record())
        return;
    if (!confirmVoidReprint())
        return;
    QPrinter printer(QPrinter::HighResolution);
    QPrintDialog dlg(&printer, this);
    dlg.setWindowTitle(tr("Reprint the archived record"));
    dlg.setOptions(QAbstractPrintDialog::PrintToFile);
    if (dlg.exec() != QDialog::Accepted)
        return;
    startReprint(printer.printerName(), printer.copyCount(), printer.outputFileName());
}

void ArchiveWindow::reprintCurrent(const QString &printer, int copies, const QString &toFile)
{
    if (!m_current || !m_current->record())
        return;
    if (!confirmVoidReprint())
        return;
    startReprint(printer, copies, toFile);
}

void ArchiveWindow::startReprint(const QString &printer, int copies, const QString &toFile)
{
    if (!m_current || !m_current->record())
        return;
    const ArchivedVersion v = *m_current;
    if (v.voided) {
        // A void test's record is printed anew, marked void on every page (the archived one
        // stays as it was issued: export gives it).
        auto form = archive::metaToForm(v.meta());
        if (!form) {
            fail(tr("Cannot reprint the record"), unreadable(form.error()));
            return;
        }
        m_worker->post<Evaluated>(
            this,
            [v, f = form->first](const Access &a) {
                Evaluated e;
                if (!a) {
                    e.error = a.error();
                    return e;
                }
                auto voided = (*a)->recordVoid(v);
                auto amendment = (*a)->recordAmendment(v);
                auto issued = (*a)->issuedRecord(v);
                if (!voided || !amendment) {
                    e.error = !voided ? voided.error() : amendment.error();
                    return e;
                }
                e.voided = *voided;
                e.amendment = *amendment;
                e.language = issued ? issued->language : QString();
                evaluateArchived(**a, v, f, e);
                return e;
            },
            [this, v, meta = form->second, printer, copies, toFile](Evaluated e) {
                if (e.error || !e.problem.isEmpty()) {
                    fail(tr("Cannot reprint the record"),
                         e.error ? ArchiveMessages::errorText(*e.error) : e.problem);
                    return;
                }
                const QString lang = e.language.isEmpty() ? recordLanguage() : e.language;
                core::InspectionRecord record = core::buildInspectionRecord(
                    *e.session, meta, lang, QDateTime::currentDateTimeUtc());
                record.amendment = e.amendment;
                record.voided = e.voided;
                QString why;
                const auto bytes = sealedPdf(record, m_tmp.filePath(QStringLiteral("void-reprint.pdf")), &why);
                if (!bytes) {
                    fail(tr("Cannot reprint the record"), why);
                    return;
                }
                deliverReprint(*bytes, printer, copies, toFile, v.id);
            });
        return;
    }
    const archive::StoredFile record = *v.record();
    m_worker->post<Outcome>(
        this,
        [record](const Access &a) {
            Outcome o;
            if (!a) {
                o.error = a.error();
                return o;
            }
            auto bytes = (*a)->fileBytes(record);
            if (!bytes)
                o.error = bytes.error();
            else
                o.bytes = std::move(*bytes);
            return o;
        },
        [this, printer, copies, toFile, id = v.id](Outcome o) {
            if (o.error) {
                fail(tr("Cannot reprint the record"), ArchiveMessages::errorText(*o.error));
                return;
            }
            // The archived PDF itself: the reprint is the record as it was issued.
            deliverReprint(o.bytes, printer, copies, toFile, id);
        });
}

void ArchiveWindow::deliverReprint(const QByteArray &bytes, const QString &printer, int copies,
                                   const QString &toFile, qint64 id)
{
    const QString path = toFile.isEmpty()
        ? m_tmp.filePath(QStringLiteral("record-test-%1.pdf").arg(id))
        : toFile;
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        fail(tr("Cannot reprint the record"),
             tr("%1 could not be written: %2").arg(QDir::toNativeSeparators(path), f.errorString()));
        return;
    }
    if (!toFile.isEmpty()) {
        m_status->setText(tr("The archived record of test %1 was written to %2")
                              .arg(id).arg(QDir::toNativeSeparators(path)));
        emit printed(path);
        return;
    }
    const QString lp = QStandardPaths::findExecutable(QStringLiteral("lp"));
    if (lp.isEmpty()) {
        QDesktopServices::openUrl(QUrl::fromLocalFile(path));
        m_status->setText(tr("No print service (CUPS lp) was found: the archived record "
                             "is open in the PDF viewer; print it from there"));
        emit printed(path);
        return;
    }
    QStringList args;
    if (!printer.isEmpty())
        args << QStringLiteral("-d") << printer;
    args << QStringLiteral("-n") << QString::number(std::max(1, copies))
         << QStringLiteral("-t") << tr("Record of test %1").arg(id) << path;
    auto *proc = new QProcess(this);
    connect(proc, &QProcess::finished, this, [this, proc, id, printer](int code, QProcess::ExitStatus st) {
        proc->deleteLater();
        if (st != QProcess::NormalExit || code != 0) {
            fail(tr("Cannot reprint the record"),
                 tr("The print service refused the record: %1")
                     .arg(QString::fromLocal8Bit(proc->readAllStandardError()).trimmed()));
            return;
        }
        m_status->setText(tr("The archived record of test %1 was sent to the printer %2")
                              .arg(id)
                              .arg(printer.isEmpty() ? tr("(default)") : printer));
        emit printed(printer);
    });
    proc->start(lp, args);
}

// ---- Void and amend --------------------------------------------------------------------------

QString ArchiveWindow::defaultOperator()
{
    const QString saved = QSettings().value(kOperatorKey).toString();
    if (!saved.isEmpty())
        return saved;
    return archive::systemLogin();
}

void ArchiveWindow::onVoidClicked()
{
    if (!m_current)
        return;
    EditDialog dlg(this);
    dlg.setWindowTitle(tr("Void test %1").arg(m_current->id));
    auto *form = new QFormLayout(&dlg);
    auto *note = new QLabel(tr("A void test stays in the archive, marked void with the reason, "
                               "who and when. It cannot be undone."),
                            &dlg);
    note->setWordWrap(true);
    form->addRow(note);
    auto *reason = new QPlainTextEdit(&dlg);
    reason->setMinimumHeight(70);
    const QString proposed = defaultOperator();
    auto *who = new QLineEdit(proposed, &dlg);
    who->setMaxLength(core::textFieldLimit(QLatin1StringView("operator")));
    dlg.edited = [reason, who, proposed] {
        return !reason->toPlainText().trimmed().isEmpty() || who->text() != proposed;
    };
    dlg.mayDiscard = [this, &dlg] { return confirmDiscard(&dlg); };
    form->addRow(tr("Reason"), reason);
    form->addRow(tr("Voided by"), who);
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    box->button(QDialogButtonBox::Ok)->setText(tr("Void the test"));
    box->button(QDialogButtonBox::Ok)->setEnabled(false);
    connect(reason, &QPlainTextEdit::textChanged, &dlg, [reason, box] {
        box->button(QDialogButtonBox::Ok)->setEnabled(!reason->toPlainText().trimmed().isEmpty());
    });
    connect(box, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    form->addRow(box);
    if (dlg.exec() != QDialog::Accepted)
        return;
    voidCurrent(reason->toPlainText().trimmed(), who->text().trimmed());
}

void ArchiveWindow::voidCurrent(const QString &reason, const QString &operatorName)
{
    if (!m_current)
        return;
    QSettings().setValue(kOperatorKey, operatorName);
    const qint64 id = m_current->id;
    m_worker->post<Outcome>(
        this,
        [id, reason, operatorName](const Access &a) {
            Outcome o;
            if (!a) {
                o.error = a.error();
                return o;
            }
            auto r = (*a)->voidTest(id, reason, operatorName);
            if (!r)
                o.error = r.error();
            o.id = id;
            return o;
        },
        [this](Outcome o) {
            if (o.error) {
                fail(tr("Cannot void the test"), ArchiveMessages::errorText(*o.error));
                refresh();
                return;
            }
            m_status->setText(tr("Test %1 is void").arg(o.id));
            m_selectAfterQuery = o.id;
            refresh();
            emit changed(o.id);
        });
}

void ArchiveWindow::onAmendClicked()
{
    if (!m_current)
        return;
    auto form = archive::metaToForm(m_current->meta());
    if (!form) {
        fail(tr("Cannot amend the test"), unreadable(form.error()));
        return;
    }
    EditDialog dlg(this);
    dlg.setWindowTitle(tr("Amend test %1").arg(m_current->id));
    auto *layout = new QVBoxLayout(&dlg);
    auto *note = new QLabel(tr("The amendment is saved as a new version of the test, linked to "
                               "this one, which stays in the archive unchanged. The archived logs "
                               "are evaluated again with the corrected data and a new record is "
                               "printed."),
                            &dlg);
    note->setWordWrap(true);
    layout->addWidget(note);
    auto *editor = new InspectionFormWidget(&dlg);
    editor->setForm(form->first);
    auto *scroll = new QScrollArea(&dlg);
    scroll->setWidget(editor);
    scroll->setWidgetResizable(true);
    layout->addWidget(scroll, 1);
    auto *more = new QFormLayout;
    auto *station = new QLineEdit(form->second.stationName, &dlg);
    auto *reviewer = new QLineEdit(form->second.reviewer, &dlg);
    auto *reason = new QLineEdit(&dlg);
    station->setMaxLength(core::textFieldLimit(QLatin1StringView("station")));
    reviewer->setMaxLength(core::textFieldLimit(QLatin1StringView("reviewer")));
    reason->setMaxLength(core::kMaxReasonLength);
    // The amendment is the operator's of the test, as the form names them; the name typed last
    // time where the form has none.
    const QString proposed = !form->first.operatorName.trimmed().isEmpty()
        ? form->first.operatorName.trimmed()
        : defaultOperator();
    auto *who = new QLineEdit(proposed, &dlg);
    who->setMaxLength(core::textFieldLimit(QLatin1StringView("operator")));
    // What the editor shows before any edit (its widgets round some values: compared with what
    // they give back, not with the archived form).
    dlg.edited = [editor, station, reviewer, reason, who, proposed, shown = editor->form(),
                  meta = form->second] {
        return !(editor->form() == shown) || station->text() != meta.stationName
            || reviewer->text() != meta.reviewer || !reason->text().trimmed().isEmpty()
            || who->text() != proposed;
    };
    dlg.mayDiscard = [this, &dlg] { return confirmDiscard(&dlg); };
    more->addRow(tr("Inspection body"), station);
    more->addRow(tr("Reviewer"), reviewer);
    more->addRow(tr("Reason for the amendment"), reason);
    more->addRow(tr("Amended by"), who);
    layout->addLayout(more);
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    box->button(QDialogButtonBox::Ok)->setText(tr("Save the amendment"));
    box->button(QDialogButtonBox::Ok)->setEnabled(false);
    connect(reason, &QLineEdit::textChanged, &dlg, [reason, box] {
        box->button(QDialogButtonBox::Ok)->setEnabled(!reason->text().trimmed().isEmpty());
    });
    connect(box, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    layout->addWidget(box);
    dlg.resize(fitScreen(this, QSize(560, 760)));
    if (dlg.exec() != QDialog::Accepted)
        return;
    core::RecordMetadata meta;
    meta.stationName = station->text().trimmed();
    meta.reviewer = reviewer->text().trimmed();
    amendCurrent(editor->form(), meta, reason->text().trimmed(), who->text().trimmed());
}

void ArchiveWindow::amendCurrent(const core::InspectionForm &form, const core::RecordMetadata &meta,
                                 const QString &reason, const QString &operatorName)
{
    if (!m_current)
        return;
    QSettings().setValue(kOperatorKey, operatorName);
    const ArchivedVersion v = *m_current;
    m_status->setText(tr("Evaluating the archived logs with the corrected data…"));
    // 1. On the worker: the archived logs, decoded and evaluated with the corrected form.
    m_worker->post<Evaluated>(
        this,
        [v, form, reason](const Access &a) {
            Evaluated e;
            if (!a) {
                e.error = a.error();
                return e;
            }
            // The new record names the record it replaces.
            if (auto issued = (*a)->issuedRecord(v))
                e.amendment = archive::Archive::amendmentOf(*issued, reason);
            else if (issued.error().code != archive::ArchiveErrorCode::NotFound) {
                e.error = issued.error();
                return e;
            }
            evaluateArchived(**a, v, form, e);
            return e;
        },
        // 2. On the GUI thread: the new record printed; 3. on the worker: saved.
        [this, v, meta, reason, operatorName](Evaluated e) {
            if (e.error || !e.problem.isEmpty()) {
                fail(tr("Cannot amend the test"),
                     e.error ? ArchiveMessages::errorText(*e.error) : e.problem);
                return;
            }
            const QString lang = recordLanguage();
            core::InspectionRecord record
                = core::buildInspectionRecord(*e.session, meta, lang, QDateTime::currentDateTimeUtc());
            record.amendment = e.amendment;
            QString why;
            const auto pdf = sealedPdf(record, m_tmp.filePath(QStringLiteral("amended.pdf")), &why);
            if (!pdf) {
                fail(tr("Cannot amend the test"), why);
                return;
            }
            const QByteArray &bytes = *pdf;
            const archive::NewTest test = archive::newTestFromSession(*e.session, meta, bytes, lang);
            const qint64 id = v.id;
            m_worker->post<Outcome>(
                this,
                [id, test, reason, operatorName](const Access &a) {
                    Outcome o;
                    if (!a) {
                        o.error = a.error();
                        return o;
                    }
                    auto r = (*a)->amend(id, test, reason, operatorName);
                    if (!r)
                        o.error = r.error();
                    else
                        o.id = r->id;
                    return o;
                },
                [this, id](Outcome o) {
                    if (o.error) {
                        fail(tr("Cannot amend the test"), ArchiveMessages::errorText(*o.error));
                        refresh();
                        return;
                    }
                    m_status->setText(tr("Saved as test %1, which replaces test %2").arg(o.id).arg(id));
                    m_selectAfterQuery = o.id;
                    refresh();
                    emit changed(o.id);
                });
        });
}

// ---- Language ------------------------------------------------------------------------------

void ArchiveWindow::retranslateUi()
{
    setWindowTitle(tr("Archive — BrakeLab"));
    m_searchLabel->setText(tr("&Search"));
    m_search->setPlaceholderText(tr("Plate, VIN, make and model, operator or site"));
    m_fromCheck->setText(tr("From"));
    m_toCheck->setText(tr("to"));
    m_verdictLabel->setText(tr("&Verdict"));
    m_verdict->setItemText(0, tr("All"));
    for (int i = 1; i < m_verdict->count(); ++i)
        m_verdict->setItemText(i, ArchiveListModel::verdictText(m_verdict->itemData(i).toString()));
    m_open->setText(tr("&Open in the session"));
    m_open->setToolTip(tr("Load the test's logs, form and settings into the main window (the "
                          "results are checked against the archived ones)"));
    m_reprint->setText(tr("&Reprint record…"));
    m_reprint->setToolTip(tr("Print the archived record exactly as it was issued; a void "
                             "test's record is printed anew, marked VOID on every page"));
    m_export->setText(tr("&Export…"));
    m_export->setToolTip(tr("Write the raw logs, record.pdf and results.json into a folder"));
    m_amend->setText(tr("&Amend…"));
    m_amend->setToolTip(tr("Correct the test: a new version that replaces this one, which is kept"));
    m_void->setText(tr("&Void…"));
    m_void->setToolTip(tr("Mark the test void, with a reason; it stays in the archive"));
    m_refresh->setText(tr("Refresh"));
    m_close->setText(tr("Close"));
    m_keyBannerText->setText(tr("The station key is locked: this archive can be read, but no "
                                "test can be saved, amended or voided until the key is unlocked."));
    m_unlock->setText(tr("&Unlock the station key…"));
    m_sync->setText(tr("&Sync to station server"));
    m_sync->setToolTip(tr("Upload the tests of this computer's archive that the station server "
                          "%1 does not hold yet; nothing is uploaded twice")
                           .arg(m_syncServer));
    if (!folder().isEmpty())
        m_folderLabel->setText(tr("Archive: %1").arg(QDir::toNativeSeparators(folder())));
    m_model->retranslate();
    if (m_current)
        m_details->setHtml(detailsHtml(*m_current, m_history));
}

void ArchiveWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange && m_search) {
        retranslateUi();
        // The status line ("12 tests", "Searching…") is the last query's: asked again, it
        // speaks the new language.
        if (!folder().isEmpty())
            refresh();
    }
    QMainWindow::changeEvent(event);
}

} // namespace brakelab::ui
