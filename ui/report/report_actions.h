// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The record's actions for the main window (docs/report.md): Print…, Print preview, Export PDF…,
// Export results CSV…, Export results JSON…. The main window adds them to its menus with
//
//     m_report = new ReportActions(this, this);
//     m_report->setSession(&m_session);
//     m_fileMenu->addActions(m_report->actions());
//
// and calls m_report->retranslate() on QEvent::LanguageChange. Everything the dialogs do is also
// a plain method (exportPdf(path), …) so that tests never open a dialog.

#include "core/report/inspection_record.h"
#include "core/report/session.h"

#include <QList>
#include <QObject>
#include <QString>

#include <functional>
#include <optional>

class QAction;
class QPrinter;
class QWidget;

namespace brakelab::ui {

/// Seals the record with the station key of Preferences (Archive: station key file), when one is
/// set. False, with the reason in the operator's language, when that key file cannot be used:
/// the record is then not issued (a station that seals its records never issues an unsealed one
/// by accident).
bool sealWithStationKey(core::InspectionRecord &record, QString *why);

class ReportActions : public QObject
{
    Q_OBJECT

public:
    /// `dialogParent`: the window the dialogs belong to.
    ReportActions(QWidget *dialogParent, QObject *parent = nullptr);

    /// The session to print (not owned; may be null: the actions are then disabled). Call
    /// updateEnabled() when its runs change.
    void setSession(const core::Session *session);
    /// Station name and reviewer printed on the record; defaults from QSettings
    /// ("report/station", "report/reviewer"), saved by the Station dialog.
    void setMetadata(const core::RecordMetadata &meta);
    core::RecordMetadata metadata() const { return m_meta; }
    /// The session is a void archived test (opened from the Archive window): every record printed
    /// or exported from it carries this void mark on every page, as the Archive window's reprint
    /// does (ISO/IEC 17025 7.5). std::nullopt: an ordinary session.
    void setVoidMark(const std::optional<core::RecordVoid> &mark) { m_void = mark; }
    const std::optional<core::RecordVoid> &voidMark() const { return m_void; }

    QAction *printAction() const { return m_print; }
    QAction *previewAction() const { return m_preview; }
    QAction *exportPdfAction() const { return m_exportPdf; }
    QAction *exportCsvAction() const { return m_exportCsv; }
    QAction *exportJsonAction() const { return m_exportJson; }
    QAction *stationAction() const { return m_station; }
    /// All of them, in menu order (a separator action between printing and exporting).
    QList<QAction *> actions() const;

    /// The record of the current session in the current language (Language::current()), not
    /// sealed (the results exports, which carry no seal).
    core::InspectionRecord record() const;
    /// record() sealed with the station key of Preferences: what is printed and exported as PDF.
    /// Empty, with the reason in `why`, when the key set there cannot be used.
    std::optional<core::InspectionRecord> issuedRecord(QString *why) const;

    /// Without dialogs: false with `error` set on failure.
    bool exportPdf(const QString &path, QString *error = nullptr) const;
    bool exportCsv(const QString &path, QString *error = nullptr) const;
    bool exportJson(const QString &path, QString *error = nullptr) const;
    /// Paints the issued record on a printer (honours its page range); false, with the reason in
    /// `error`, when it cannot be sealed (nothing is painted).
    bool printTo(QPrinter &printer, QString *error = nullptr) const;

    /// Replaces the save-file dialog (tests): (caption, suggested name, filter) -> path or empty.
    using FileNameProvider
        = std::function<QString(const QString &, const QString &, const QString &)>;
    void setFileNameProvider(FileNameProvider provider) { m_fileName = std::move(provider); }
    /// Called before every record is built from the session (the main window finishes a
    /// pending re-evaluation there, so the record carries the results of its form).
    void setBeforeRecord(std::function<void()> hook) { m_beforeRecord = std::move(hook); }

    void updateEnabled();
    void retranslate();

signals:
    /// A file was written (path), for the status bar.
    void exported(const QString &path);
    /// The record was sent to a printer (Print…).
    void printed();
    /// Something failed (title, text); the owner shows it.
    void failed(const QString &title, const QString &text);

private:
    void onPrint();
    void onPreview();
    void onExport(int kind);
    void onStation();
    QString suggestedName(const QString &suffix) const;

    QWidget *m_parent = nullptr;
    const core::Session *m_session = nullptr;
    core::RecordMetadata m_meta;
    std::optional<core::RecordVoid> m_void;
    FileNameProvider m_fileName;
    std::function<void()> m_beforeRecord;
    QAction *m_print = nullptr, *m_preview = nullptr, *m_exportPdf = nullptr,
            *m_exportCsv = nullptr, *m_exportJson = nullptr, *m_station = nullptr,
            *m_separator = nullptr;
};

} // namespace brakelab::ui
