// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The form's page "Preparation": the preparation steps of GB/T 44415-2024 clause 6 and the site
// of 5.2.1 / 5.2.3 (core::preparationItems()), each asked once per test with its clause, answered
// yes / no / not applicable (only where the item allows it) with an optional note. A required
// item answered "no" stops the result (docs/report.md, "Preparation items"). Above the items, the
// instruments of this test: which receiver and which pedal device of the station's register
// (Preferences > Instruments) measured it, when the log does not name them.

#include "core/model/instruments.h"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;

namespace brakelab::ui {

class PreparationFormWidget : public QWidget
{
    Q_OBJECT

public:
    explicit PreparationFormWidget(QWidget *parent = nullptr);

    /// The answers and notes as entered (InspectionForm::preparation).
    core::PreparationRecord record() const;
    /// Shows a record without emitting signals.
    void setRecord(const core::PreparationRecord &record);

    // Editors, for tests: nullptr for an unknown item id.
    QComboBox *answerEdit(const QString &id) const;
    QLineEdit *noteEdit(const QString &id) const;
    QLabel *itemText(const QString &id) const;
    /// The line under the items: how many are answered, which are not met.
    QString summary() const;

    /// The station's register the instrument choices offer (the receivers and pedal devices in
    /// service); nullopt: none, the choices are disabled. A chosen serial no longer offered falls
    /// back to the default.
    void setInstruments(const std::optional<core::InstrumentRegister> &reg);
    /// The receiver chosen for this test (core::Session::receiverSerial): empty = the one the
    /// log names, else the only one in the register.
    QString receiverSerial() const;
    /// The pedal device chosen (core::Session::pedalSerial): empty = the only one.
    QString pedalSerial() const;
    /// Shows a choice without emitting signals.
    void setSerials(const QString &receiver, const QString &pedal);
    QComboBox *receiverEdit() const { return m_receiver; }
    QComboBox *pedalEdit() const { return m_pedal; }

signals:
    /// An answer changed: the preparation check changes, re-evaluate.
    void answerChanged();
    /// A note is being typed (the session is modified).
    void noteEdited();
    /// A note was finished (Enter, focus out) and differs from before: re-evaluate.
    void noteFinished();
    /// Another receiver or pedal device was chosen: re-evaluate.
    void instrumentsChosen();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateSummary();
    void fillInstruments();

    struct Row {
        QString id;
        QLabel *clause = nullptr;
        QLabel *text = nullptr;
        QComboBox *answer = nullptr;
        QLineEdit *note = nullptr;
        QString lastNote; ///< as of the last noteFinished()
    };
    std::vector<Row> m_rows;
    QLabel *m_intro, *m_summary, *m_receiverLabel, *m_pedalLabel;
    QComboBox *m_receiver, *m_pedal;
    std::optional<core::InstrumentRegister> m_register;
    bool m_loading = false;
};

} // namespace brakelab::ui
