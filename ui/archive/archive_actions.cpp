// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/archive_actions.h"

#include "core/archive/archive.h"
#include "core/archive/archive_location.h"
#include "core/report/inspection_record.h"
#include "ui/archive/archive_messages.h"
#include "ui/archive/archive_window.h"
#include "ui/archive/archive_worker.h"
#include "ui/language.h"
#include "ui/report/record_painter.h"
#include "ui/report/report_actions.h"

#include <QAction>
#include <QAbstractButton>
#include <QPushButton>
#include <QFile>
#include <QInputDialog>
#include <QLineEdit>
#include <QJsonDocument>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QWidget>

namespace brakelab::ui {

namespace {
    /// A plate or VIN being typed is looked up this long after the last keystroke.
    constexpr int kFormLookupDelayMs = 800;

    struct Saved {
        std::optional<archive::ArchiveError> error;
        archive::SavedVersion version;
    };
    struct Earlier {
        std::optional<archive::ArchiveError> error;
        int count = 0;
    };

    /// Before a save: a test of the archive with the same inputs, and the test this session was
    /// saved as or opened from, when it is still current.
    struct Lookup {
        std::optional<archive::ArchiveError> error;
        qint64 duplicate = 0;
        std::optional<archive::ArchivedVersion> known;
        std::optional<archive::IssuedRecord> issued; ///< the known test's record
    };

    QByteArrayList logHashes(const archive::NewTest &t)
    {
        QByteArrayList out;
        for (const archive::NewFile &f : t.files)
            if (f.role == QLatin1String("log"))
                out << f.sha256Hex;
        return out;
    }
} // namespace

ArchiveActions::ArchiveActions(QWidget *dialogParent, QObject *parent)
    : QObject(parent)
    , m_parent(dialogParent)
{
    m_worker = new ArchiveWorker(this);
    m_save = new QAction(this);
    m_open = new QAction(this);
    connect(m_save, &QAction::triggered, this, &ArchiveActions::saveSession);
    connect(m_open, &QAction::triggered, this, [this] { showArchive(); });
    m_hint = new QLabel(dialogParent);
    m_hint->setObjectName(QStringLiteral("archiveVehicleHint"));
    m_hint->setTextFormat(Qt::RichText);
    m_hint->hide();
    connect(m_hint, &QLabel::linkActivated, this, [this] { showArchive(m_hintSearch); });
    m_formTimer = new QTimer(this);
    m_formTimer->setSingleShot(true);
    m_formTimer->setInterval(kFormLookupDelayMs);
    connect(m_formTimer, &QTimer::timeout, this, [this] {
        if (!m_session)
            return;
        const QString plate = archive::plateKey(m_session->form.plate);
        const QString vin = archive::vinKey(m_session->form.vin);
        if (plate == m_lookedUpPlate && vin == m_lookedUpVin && m_lookedUpExclude == 0)
            return;
        lookUpVehicle(m_session->form.plate, m_session->form.vin, 0);
    });
    retranslate();
    updateEnabled();
}

ArchiveActions::~ArchiveActions()
{
    delete m_window; // its worker thread ends before the application's objects go
}

ArchiveWindow *ArchiveActions::archiveWindow() const
{
    return m_window;
}

QList<QAction *> ArchiveActions::actions() const
{
    return { m_save, m_open };
}

QString ArchiveActions::folder()
{
    return archive::ArchiveLocation::resolve(
        QString(), QSettings().value(archive::ArchiveLocation::settingsKey()).toString());
}

void ArchiveActions::setSession(const core::Session *session)
{
    m_session = session;
    updateEnabled();
}

void ArchiveActions::setReportActions(ReportActions *report)
{
    m_report = report;
    if (report) {
        connect(report, &ReportActions::exported, this, &ArchiveActions::offerToSave);
        connect(report, &ReportActions::printed, this, &ArchiveActions::offerToSave);
    }
}

void ArchiveActions::updateEnabled()
{
    m_save->setEnabled(!m_saving && m_session && !m_session->runs().empty());
}

void ArchiveActions::retranslate()
{
    m_save->setText(tr("Save to a&rchive"));
    m_save->setToolTip(tr("Keep this test in the station archive: the logs, the record and every "
                          "result, unchangeable"));
    m_open->setText(tr("Arc&hive…"));
    m_open->setToolTip(tr("Find, open, reprint, amend or void archived tests"));
    if (m_earlier > 0)
        m_hint->setText(QStringLiteral("<a href='#'>%1</a>")
                            .arg(tr("%n earlier test(s) of this vehicle in the archive", nullptr, m_earlier)
                                     .toHtmlEscaped()));
}

ArchiveWindow *ArchiveActions::showArchive(const QString &search)
{
    if (!m_window) {
        m_window = new ArchiveWindow(m_parent);
        m_window->setAttribute(Qt::WA_DeleteOnClose, false);
        // A test opened from the archive is that test: saving it changed is offered as its
        // amendment.
        connect(m_window, &ArchiveWindow::openInSession, this, [this] {
            if (!m_window || !m_window->currentVersion())
                return;
            const archive::ArchivedVersion &v = *m_window->currentVersion();
            m_archivedId = v.id;
            m_archivedLogs.clear();
            for (const archive::StoredFile &f : v.files)
                if (f.role == QLatin1String("log"))
                    m_archivedLogs << f.sha256Hex;
        });
        connect(m_window, &ArchiveWindow::openInSession, this, &ArchiveActions::openInSession);
        m_window->setFolder(folder());
    } else if (m_window->folder() != folder()) {
        m_window->setFolder(folder());
    }
    m_window->setSyncServer(QSettings().value(archive::ArchiveLocation::serverSettingsKey()).toString());
    if (!search.isNull())
        m_window->setSearchText(search);
    else
        m_window->refresh();
    m_window->show();
    m_window->raise();
    m_window->activateWindow();
    return m_window;
}

QByteArray ArchiveActions::fingerprint() const
{
    if (!m_session)
        return {};
    const archive::NewTest t = archive::newTestFromSession(
        *m_session, m_report ? m_report->metadata() : core::RecordMetadata(), {}, QString());
    QJsonObject o;
    o[QLatin1String("meta")] = t.meta;
    o[QLatin1String("settings")] = t.settings;
    o[QLatin1String("analysis")] = t.analysis;
    QJsonArray files;
    for (const archive::NewFile &f : t.files)
        files.append(QString::fromLatin1(f.sha256Hex));
    o[QLatin1String("files")] = files;
    return core::sha256Hex(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

bool ArchiveActions::sessionArchived() const
{
    return !m_archivedFingerprint.isEmpty() && m_archivedFingerprint == fingerprint();
}

QString ArchiveActions::recordLanguage()
{
    // The record as Print… would print it now, in the interface's language.
    return Language::current() == QLatin1String("zh_CN") ? QStringLiteral("zh_CN")
                                                          : QStringLiteral("en");
}

void ArchiveActions::saveSession()
{
    if (m_beforeSave)
        m_beforeSave();
    if (!m_session || m_session->runs().empty() || m_saving)
        return;
    const core::RecordMetadata meta = m_report ? m_report->metadata() : core::RecordMetadata();
    const archive::NewTest inputs
        = archive::newTestFromSession(*m_session, meta, {}, recordLanguage());
    // The test this session was saved as (or opened from), when its logs are these.
    const qint64 known = m_archivedId > 0 && m_archivedLogs == logHashes(inputs) ? m_archivedId : 0;
    m_saving = true;
    updateEnabled();
    m_worker->setFolder(folder());
    m_worker->post<Lookup>(
        this,
        [inputs, known](const ArchiveWorker::Access &a) {
            Lookup l;
            // An archive that does not exist yet holds nothing (it is created on save).
            if (!a) {
                if (a.error().code == archive::ArchiveErrorCode::PasswordNeeded)
                    l.error = a.error();
                return l;
            }
            auto dup = (*a)->findDuplicate(inputs);
            if (!dup) {
                l.error = dup.error();
                return l;
            }
            l.duplicate = dup->value_or(0);
            if (known > 0 && l.duplicate == 0) {
                auto v = (*a)->version(known);
                if (v && !v->replacedBy && !v->voided) {
                    l.known = *v;
                    if (auto issued = (*a)->issuedRecord(*v))
                        l.issued = *issued;
                }
            }
            return l;
        },
        [this, meta](Lookup l) {
            m_saving = false;
            updateEnabled();
            if (l.error && l.error->code == archive::ArchiveErrorCode::PasswordNeeded
                && ArchiveWorker::askPassword(m_parent, folder())) {
                saveSession(); // with the password typed
                return;
            }
            if (l.error) {
                emit failed(tr("Cannot save to the archive"), ArchiveMessages::errorText(*l.error));
                return;
            }
            if (l.duplicate > 0) {
                // Saving the same test twice would make two tests of one.
                archive::ArchiveError e { archive::ArchiveErrorCode::Duplicate, QString(), l.duplicate };
                emit failed(tr("Cannot save to the archive"), ArchiveMessages::errorText(e));
                return;
            }
            if (!l.known) {
                printAndSave(meta, 0, QString(), std::nullopt);
                return;
            }
            // Changed since it was archived: a new test, or the amendment of the archived one.
            const qint64 id = l.known->id;
            const QString title = tr("Save to archive");
            const QString text = tr("This test was archived as test %1 and has changed since. "
                                    "Save it as a new test, or as an amendment of test %1 (a "
                                    "new version that replaces it; test %1 stays in the archive)?")
                                     .arg(id);
            const QStringList choices { tr("Save as a new test"), tr("Amend test %1").arg(id) };
            const int choice = m_chooser ? m_chooser(title, text, choices) : askChoice(title, text, choices);
            if (choice == 0) {
                printAndSave(meta, 0, QString(), std::nullopt);
            } else if (choice == 1) {
                const QString label = tr("Reason for the amendment of test %1:").arg(id);
                const std::optional<QString> reason
                    = m_textAsker ? m_textAsker(tr("Amend test %1").arg(id), label)
                                  : askText(tr("Amend test %1").arg(id), label);
                if (!reason || reason->trimmed().isEmpty())
                    return;
                std::optional<core::RecordAmendment> amendment;
                if (l.issued)
                    amendment = archive::Archive::amendmentOf(*l.issued, reason->trimmed());
                printAndSave(meta, id, reason->trimmed(), amendment);
            }
        },
        true);
}

int ArchiveActions::askChoice(const QString &title, const QString &text, const QStringList &choices)
{
    QMessageBox box(QMessageBox::Question, title, text, QMessageBox::Cancel, m_parent);
    QList<QAbstractButton *> buttons;
    for (const QString &c : choices)
        buttons << box.addButton(c, QMessageBox::AcceptRole);
    box.exec();
    return int(buttons.indexOf(box.clickedButton()));
}

std::optional<QString> ArchiveActions::askText(const QString &title, const QString &label)
{
    bool ok = false;
    const QString text = QInputDialog::getText(m_parent, title, label, QLineEdit::Normal, QString(), &ok);
    if (!ok)
        return std::nullopt;
    return text;
}

void ArchiveActions::printAndSave(const core::RecordMetadata &meta, qint64 amendId,
                                  const QString &reason,
                                  const std::optional<core::RecordAmendment> &amendment)
{
    if (!m_session || m_session->runs().empty() || m_saving)
        return;
    const QString lang = recordLanguage();
    core::InspectionRecord record
        = core::buildInspectionRecord(*m_session, meta, lang, QDateTime::currentDateTimeUtc());
    record.amendment = amendment;
    QString sealWhy;
    if (!sealWithStationKey(record, &sealWhy)) {
        emit failed(tr("Cannot save to the archive"), sealWhy);
        return;
    }
    QTemporaryDir tmp;
    const QString pdfPath = tmp.filePath(QStringLiteral("record.pdf"));
    QString why;
    QByteArray pdf;
    if (!tmp.isValid() || !RecordPainter(record).writePdf(pdfPath, &why)) {
        emit failed(tr("Cannot save to the archive"),
                    tr("The record could not be printed: %1").arg(why));
        return;
    }
    QFile f(pdfPath);
    if (f.open(QIODevice::ReadOnly))
        pdf = f.readAll();
    const archive::NewTest test = archive::newTestFromSession(*m_session, meta, pdf, lang);
    const QByteArray print = fingerprint();
    const QByteArrayList logs = logHashes(test);
    const QString plate = m_session->form.plate, vin = m_session->form.vin;
    const QString who = ArchiveWindow::defaultOperator();
    m_saving = true;
    updateEnabled();
    emit message(tr("Saving to the archive…"));
    m_worker->setFolder(folder());
    m_worker->post<Saved>(
        this,
        [test, amendId, reason, who](const ArchiveWorker::Access &a) {
            Saved s;
            if (!a) {
                s.error = a.error();
                return s;
            }
            auto r = amendId > 0 ? (*a)->amend(amendId, test, reason, who) : (*a)->add(test);
            if (!r)
                s.error = r.error();
            else
                s.version = *r;
            return s;
        },
        [this, print, logs, plate, vin, amendId](Saved s) {
            m_saving = false;
            updateEnabled();
            if (s.error && s.error->code == archive::ArchiveErrorCode::PasswordNeeded
                && ArchiveWorker::askPassword(m_parent, folder())) {
                saveSession(); // with the password typed
                return;
            }
            if (s.error) {
                emit failed(tr("Cannot save to the archive"), ArchiveMessages::errorText(*s.error));
                return;
            }
            m_archivedFingerprint = print;
            m_archivedId = s.version.id;
            m_archivedLogs = logs;
            emit message(amendId > 0 ? tr("Saved to the archive as test %1 (version %2), which "
                                          "replaces test %3")
                                           .arg(s.version.id)
                                           .arg(s.version.version)
                                           .arg(amendId)
                                     : tr("Saved to the archive as test %1").arg(s.version.id));
            if (m_window)
                m_window->refresh();
            emit saved(s.version.id);
            lookUpVehicle(plate, vin, s.version.testId);
        },
        true);
}

void ArchiveActions::offerToSave()
{
    if (!m_session || m_session->runs().empty() || m_saving || sessionArchived())
        return;
    // A void test's record, printed again for review, is not a new test to archive.
    if (m_report && m_report->voidMark())
        return;
    const QString title = tr("Save to archive");
    const QString text = tr("This test is not in the station archive yet. Save it there now, with "
                            "its logs and the record as printed?");
    const bool yes = m_asker ? m_asker(title, text)
                             : QMessageBox::question(m_parent, title, text) == QMessageBox::Yes;
    if (yes)
        saveSession();
}

void ArchiveActions::formEdited()
{
    m_formTimer->start();
}

void ArchiveActions::lookUpVehicle(const QString &plate, const QString &vin, qint64 excludeTestId)
{
    m_lookedUpPlate = archive::plateKey(plate);
    m_lookedUpVin = archive::vinKey(vin);
    m_lookedUpExclude = excludeTestId;
    const quint64 serial = ++m_lookupSerial;
    if (m_lookedUpPlate.isEmpty() && m_lookedUpVin.isEmpty()) {
        m_earlier = 0;
        m_hint->hide();
        emit earlierTestsLookedUp(0);
        return;
    }
    archive::ListQuery q;
    q.samePlate = plate;
    q.sameVin = vin;
    q.excludeTestId = excludeTestId;
    q.limit = 100;
    m_hintSearch = m_lookedUpPlate.isEmpty() ? vin.trimmed() : plate.trimmed();
    m_worker->setFolder(folder());
    m_worker->post<Earlier>(
        this,
        [q](const ArchiveWorker::Access &a) {
            Earlier e;
            // An archive that does not exist yet has no earlier tests (it is created on save).
            if (!a)
                return e;
            auto r = (*a)->list(q);
            if (r)
                e.count = int(r->size());
            return e;
        },
        [this, serial](Earlier e) {
            if (serial != m_lookupSerial)
                return;
            m_earlier = e.count;
            m_hint->setVisible(e.count > 0);
            retranslate();
            emit earlierTestsLookedUp(e.count);
        });
}

} // namespace brakelab::ui
