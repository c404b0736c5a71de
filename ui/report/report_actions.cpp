// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/report/report_actions.h"
#include "core/archive/archive_location.h"
#include "core/archive/station_key.h"
#include "core/report/text_limits.h"
#include "ui/archive/station_key_store.h"
#include "ui/labels.h"

#include "ui/language.h"
#include "ui/report/record_painter.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGuiApplication>
#include <QJsonDocument>
#include <QLineEdit>
#include <QPainter>
#include <QPrintDialog>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QSaveFile>
#include <QScreen>
#include <QSettings>

#include <algorithm>

namespace brakelab::ui {

namespace {

    bool saveBytes(const QString &path, const QByteArray &bytes, QString *error)
    {
        QSaveFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
            if (error)
                *error = f.errorString();
            return false;
        }
        return true;
    }

} // namespace

ReportActions::ReportActions(QWidget *dialogParent, QObject *parent)
    : QObject(parent)
    , m_parent(dialogParent)
{
    m_print = new QAction(this);
    m_print->setShortcut(QKeySequence::Print);
    m_preview = new QAction(this);
    m_exportPdf = new QAction(this);
    m_exportCsv = new QAction(this);
    m_exportJson = new QAction(this);
    m_station = new QAction(this);
    m_separator = new QAction(this);
    m_separator->setSeparator(true);
    connect(m_print, &QAction::triggered, this, &ReportActions::onPrint);
    connect(m_preview, &QAction::triggered, this, &ReportActions::onPreview);
    connect(m_exportPdf, &QAction::triggered, this, [this] { onExport(0); });
    connect(m_exportCsv, &QAction::triggered, this, [this] { onExport(1); });
    connect(m_exportJson, &QAction::triggered, this, [this] { onExport(2); });
    connect(m_station, &QAction::triggered, this, &ReportActions::onStation);
    const QSettings settings;
    m_meta.stationName = settings.value(QStringLiteral("report/station")).toString();
    m_meta.reviewer = settings.value(QStringLiteral("report/reviewer")).toString();
    retranslate();
    updateEnabled();
}

QList<QAction *> ReportActions::actions() const
{
    return { m_print, m_preview, m_exportPdf, m_separator, m_exportCsv, m_exportJson, m_station };
}

void ReportActions::setSession(const core::Session *session)
{
    m_session = session;
    updateEnabled();
}

void ReportActions::setMetadata(const core::RecordMetadata &meta)
{
    m_meta = meta;
}

void ReportActions::updateEnabled()
{
    const bool any = m_session && !m_session->runs().empty();
    for (QAction *a : { m_print, m_preview, m_exportPdf, m_exportCsv, m_exportJson })
        a->setEnabled(any);
}

void ReportActions::retranslate()
{
    m_print->setText(tr("&Print record…"));
    m_preview->setText(tr("Print pre&view…"));
    m_exportPdf->setText(tr("Export record as &PDF…"));
    m_exportCsv->setText(tr("Export results as &CSV…"));
    m_exportJson->setText(tr("Export results as &JSON…"));
    m_station->setText(tr("Station and reviewer…"));
}

bool sealWithStationKey(core::InspectionRecord &record, QString *why)
{
    const QString path
        = QSettings().value(archive::ArchiveLocation::keySettingsKey()).toString().trimmed();
    if (path.isEmpty())
        return true;
    // The key unlocked after the start (docs/archive.md, "The station key at rest"): a locked,
    // unreadable or wrongly unlocked key issues nothing, never an unsealed record.
    auto key = StationKeyStore::forSealing(path);
    if (!key) {
        if (why)
            *why = QCoreApplication::translate("ReportActions",
                                               "The station key %1 cannot be used to seal the "
                                               "record: %2 Fix or clear it in Preferences.")
                       .arg(path, Labels::message(key.error().message, key.error().args));
        return false;
    }
    archive::sealRecord(record, *key);
    return true;
}

core::InspectionRecord ReportActions::record() const
{
    static const core::Session empty;
    if (m_beforeRecord)
        m_beforeRecord();
    const QString lang = Language::current().isEmpty() ? QStringLiteral("en") : Language::current();
    core::InspectionRecord rec = core::buildInspectionRecord(
        m_session ? *m_session : empty, m_meta, lang, QDateTime::currentDateTimeUtc());
    rec.voided = m_void;
    return rec;
}

std::optional<core::InspectionRecord> ReportActions::issuedRecord(QString *why) const
{
    core::InspectionRecord rec = record();
    if (!sealWithStationKey(rec, why))
        return std::nullopt;
    return rec;
}

bool ReportActions::exportPdf(const QString &path, QString *error) const
{
    const std::optional<core::InspectionRecord> rec = issuedRecord(error);
    return rec && RecordPainter(*rec).writePdf(path, error);
}

bool ReportActions::exportCsv(const QString &path, QString *error) const
{
    return saveBytes(path, core::recordResultsCsv(record()), error);
}

bool ReportActions::exportJson(const QString &path, QString *error) const
{
    static const core::Session empty;
    const core::InspectionRecord rec = record();
    return saveBytes(path,
        QJsonDocument(core::recordResultsJson(rec, m_session ? *m_session : empty)).toJson(),
        error);
}

bool ReportActions::printTo(QPrinter &printer, QString *error) const
{
    const std::optional<core::InspectionRecord> rec = issuedRecord(error);
    if (!rec)
        return false;
    const RecordPainter painter(*rec);
    RecordPainter::setupPage(printer);
    printer.setDocName(painter.title());
    QPainter p;
    if (!p.begin(&printer)) {
        if (error)
            *error = tr("The printer cannot be opened.");
        return false;
    }
    int from = 0, to = 0;
    if (printer.printRange() == QPrinter::PageRange) {
        from = printer.fromPage();
        to = printer.toPage();
    }
    painter.paint(p, printer, from, to);
    p.end();
    return true;
}

namespace {
/// The available area of the screen a window opens on.
QRect availableArea(const QWidget *parent)
{
    const QScreen *screen = parent && parent->screen() ? parent->screen()
                                                       : QGuiApplication::primaryScreen();
    return screen ? screen->availableGeometry() : QRect(0, 0, 1366, 768);
}
} // namespace

void ReportActions::onPrint()
{
    QPrinter printer(QPrinter::HighResolution);
    RecordPainter::setupPage(printer);
    auto *dlg = new QPrintDialog(&printer, m_parent);
    dlg->setAttribute(Qt::WA_DeleteOnClose, false);
    dlg->setOption(QAbstractPrintDialog::PrintPageRange, true);
    if (dlg->exec() == QDialog::Accepted) {
        QString why;
        if (printTo(printer, &why))
            emit printed();
        else
            emit failed(tr("Print"), why);
    }
    delete dlg;
}

void ReportActions::onPreview()
{
    QPrinter printer(QPrinter::HighResolution);
    RecordPainter::setupPage(printer);
    QPrintPreviewDialog dlg(&printer, m_parent);
    dlg.setWindowTitle(tr("Print preview"));
    connect(&dlg, &QPrintPreviewDialog::paintRequested, this, [this](QPrinter *p) {
        QString why;
        if (!printTo(*p, &why))
            emit failed(tr("Print preview"), why);
    });
    // An A4 page at a readable size where the screen has room, else what the screen has (a
    // laptop's 768 pixels): the window and its frame inside the screen's available area.
    dlg.resize(QSize(900, 1000).boundedTo(availableArea(m_parent).size() - QSize(16, 48)));
    dlg.exec();
}

QString ReportActions::suggestedName(const QString &suffix) const
{
    QString base = QStringLiteral("record");
    if (m_session && !m_session->form.plate.isEmpty())
        base += u'-' + m_session->form.plate;
    else if (m_session && !m_session->sources().empty())
        base += u'-' + QFileInfo(m_session->sources().front().path).completeBaseName();
    return base + suffix;
}

void ReportActions::onExport(int kind)
{
    static const char *suffix[3] = { ".pdf", ".csv", ".json" };
    const QString filters[3] = { tr("PDF (*.pdf)"), tr("CSV (*.csv)"), tr("JSON (*.json)") };
    const QString captions[3]
        = { tr("Export record as PDF"), tr("Export results as CSV"), tr("Export results as JSON") };
    const QString suggested = suggestedName(QString::fromLatin1(suffix[kind]));
    const QString path = m_fileName
        ? m_fileName(captions[kind], suggested, filters[kind])
        : QFileDialog::getSaveFileName(m_parent, captions[kind], suggested, filters[kind]);
    if (path.isEmpty())
        return;
    QString error;
    const bool ok = kind == 0 ? exportPdf(path, &error)
        : kind == 1           ? exportCsv(path, &error)
                              : exportJson(path, &error);
    if (ok)
        emit exported(path);
    else
        emit failed(captions[kind], tr("Cannot write %1: %2").arg(path, error));
}

void ReportActions::onStation()
{
    QDialog dlg(m_parent);
    dlg.setWindowTitle(tr("Station and reviewer"));
    auto *form = new QFormLayout(&dlg);
    auto *station = new QLineEdit(m_meta.stationName, &dlg);
    auto *reviewer = new QLineEdit(m_meta.reviewer, &dlg);
    station->setMaxLength(core::textFieldLimit(QLatin1StringView("station")));
    reviewer->setMaxLength(core::textFieldLimit(QLatin1StringView("reviewer")));
    // Room for a station's full name (they are long: "……机动车安全技术检验有限公司") and more,
    // within the screen.
    const QFontMetrics fm(station->font());
    const int room = std::max({fm.horizontalAdvance(QString(36, u'中')),
                               fm.horizontalAdvance(m_meta.stationName) + fm.averageCharWidth() * 4,
                               fm.horizontalAdvance(m_meta.reviewer) + fm.averageCharWidth() * 4});
    station->setMinimumWidth(std::min(room, availableArea(m_parent).width() * 2 / 3));
    form->addRow(tr("Inspection body"), station);
    form->addRow(tr("Reviewer"), reviewer);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    if (dlg.exec() != QDialog::Accepted)
        return;
    m_meta.stationName = station->text().trimmed();
    m_meta.reviewer = reviewer->text().trimmed();
    QSettings settings;
    settings.setValue(QStringLiteral("report/station"), m_meta.stationName);
    settings.setValue(QStringLiteral("report/reviewer"), m_meta.reviewer);
}

} // namespace brakelab::ui
