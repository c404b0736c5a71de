// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Preferences > Instruments: the station's instrument register (ISO/IEC 17025 6.4: identified,
// calibrated instruments; GB/T 44415-2024 5.4) as a table with the status of each certificate
// today, and the dialog that edits one instrument. The register is kept in the application's
// settings as the JSON of its file (docs/report.md, "Instruments and preparation").

#include "core/model/instruments.h"
#include "ui/archive/archive_register.h"

#include <QColor>
#include <QCoreApplication>
#include <QDate>
#include <QDialog>
#include <QWidget>

#include <map>

class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace brakelab::ui {

/// Names of roles and certificate states in the interface's language.
class InstrumentLabels
{
    Q_DECLARE_TR_FUNCTIONS(brakelab::ui::InstrumentLabels)

public:
    static QString role(core::InstrumentRole r);
    static QString status(core::CalibrationStatus s);
    /// Background of a status cell: green valid, amber expires soon, red expired or none.
    static QColor statusColour(core::CalibrationStatus s);
};

/// The dialog of one instrument: every field of core::Instrument, in the units of a certificate
/// (maximum errors in µs, km/h, mm, °, N; the pedal device's trigger force in N and delay in ms).
/// It validates as the register file is read (core::Instrument::fromJson): OK is enabled only
/// for an instrument the register accepts.
class InstrumentDialog : public QDialog
{
    Q_OBJECT

public:
    /// `inServiceSerials`: the serials of the other instruments in service (a second instrument
    /// in service with one of them is refused, as InstrumentRegister::fromJson does).
    InstrumentDialog(const core::Instrument &instrument, const QStringList &inServiceSerials,
                     QWidget *parent = nullptr);

    /// The instrument as entered, or why the register would refuse it.
    core::Result<core::Instrument> instrument() const;
    /// Why OK is disabled (empty when the instrument is valid), as shown.
    QString problem() const;

    // Editors, for tests.
    QComboBox *roleEdit() const { return m_role; }
    QLineEdit *textEdit(const char *key) const; ///< "vendor", "model", "serial", ... "notes"
    QDateEdit *dateEdit(const char *key) const; ///< "calibrated", "valid_until", "retired"
    /// "time_s", "speed_kmh", "position_m", "heading_deg", "force_n", "trigger_force_n",
    /// "delay_ms" (the editor shows the unit of its suffix).
    QDoubleSpinBox *numberEdit(const char *key) const;

private:
    void validate();
    QJsonObject json() const;

    core::Instrument m_original;
    QStringList m_otherSerials;
    QComboBox *m_role;
    std::map<QString, QLineEdit *> m_texts;
    std::map<QString, QDateEdit *> m_dates;
    struct Number {
        QDoubleSpinBox *edit = nullptr;
        double toFile = 1.0;        ///< file value = shown value * toFile
        double shown = 0.0;         ///< the value shown when the dialog opened
        double original = core::kNaN; ///< the file value it was opened with
    };
    std::map<QString, Number> m_numbers;
    QLabel *m_problem;
    QPushButton *m_ok;
};

/// The page of Preferences: the table and Add…, Edit…, Retire…, Import register…, Export
/// register….
class InstrumentsPage : public QWidget
{
    Q_OBJECT

public:
    /// `registerJson`: AppSettings::instrumentRegister (empty: none).
    explicit InstrumentsPage(const QByteArray &registerJson, QWidget *parent = nullptr);

    /// What to keep in the settings: the JSON it was opened with when nothing changed, else the
    /// register's file (InstrumentRegister::toJsonBytes).
    QByteArray registerJson() const;
    const core::InstrumentRegister &instrumentRegister() const { return m_register; }
    /// Where the register comes from (the station archive, or the copy on this computer): said
    /// above the table; a register only a supervisor changes is shown without Add, Edit, Retire
    /// and Import.
    void setSource(const RegisterSource &source);
    QString sourceText() const;
    bool editable() const { return m_source.editable(); }
    /// The day the status column is judged on (today unless a test sets another).
    void setToday(const QDate &day);
    QTableWidget *table() const { return m_table; }
    /// The problem shown under the table (an import refused, the kept register unreadable).
    QString error() const;

    /// What the buttons do after their dialogs. Each returns false and shows why when the
    /// register would refuse the result (a serial twice in service, a bad file).
    bool addInstrument(const core::Instrument &i);
    bool replaceInstrument(int row, const core::Instrument &i);
    /// Marks the instrument at `row` retired on `day` (kept in the register, greyed).
    bool retireInstrument(int row, const QDate &day);
    /// Replaces the register by the file's; the error names the file and the key.
    bool importRegister(const QString &path);
    bool exportRegister(const QString &path);

    enum Column {
        ColRole,
        ColModel,
        ColSerial,
        ColCertificate,
        ColLaboratory,
        ColCalibrated,
        ColValidUntil,
        ColStatus,
        ColumnCount
    };

signals:
    void changed();

private:
    void refresh();
    void updateButtons();
    bool take(core::InstrumentRegister reg);
    void onAdd();
    void onEdit();
    void onRetire();
    void onImport();
    void onExport();
    QStringList otherSerials(int exceptRow) const;

    core::InstrumentRegister m_register;
    QByteArray m_openedJson;
    bool m_changed = false;
    QDate m_today = QDate::currentDate();
    QTableWidget *m_table;
    QLabel *m_error;
    QLabel *m_sourceLabel;
    RegisterSource m_source;
    QPushButton *m_add, *m_edit, *m_retire, *m_import, *m_export;
};

} // namespace brakelab::ui
