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
#include <QFile>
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

void ArchiveActions::saveSession()
{
    if (m_beforeSave)
        m_beforeSave();
    if (!m_session || m_session->runs().empty() || m_saving)
        return;
    // The record as Print… would print it now, in the interface's language.
    const QString lang = Language::current() == QLatin1String("zh_CN") ? QStringLiteral("zh_CN")
                                                                        : QStringLiteral("en");
    const core::RecordMetadata meta = m_report ? m_report->metadata() : core::RecordMetadata();
    core::InspectionRecord record
        = core::buildInspectionRecord(*m_session, meta, lang, QDateTime::currentDateTimeUtc());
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
    const QString plate = m_session->form.plate, vin = m_session->form.vin;
    m_saving = true;
    updateEnabled();
    emit message(tr("Saving to the archive…"));
    m_worker->setFolder(folder());
    m_worker->post<Saved>(
        this,
        [test](const ArchiveWorker::Access &a) {
            Saved s;
            if (!a) {
                s.error = a.error();
                return s;
            }
            auto r = (*a)->add(test);
            if (!r)
                s.error = r.error();
            else
                s.version = *r;
            return s;
        },
        [this, print, plate, vin](Saved s) {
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
            emit message(tr("Saved to the archive as test %1").arg(s.version.id));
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
