// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The form's page "Preparation": the preparation steps of GB/T 44415-2024 clause 6 and the site
// of 5.2.1 / 5.2.3 (core::preparationItems()), each asked once per test with its clause, answered
// yes / no / not applicable (only where the item allows it) with an optional note. A required
// item answered "no" stops the result (docs/report.md, "Preparation items").

#include "core/model/instruments.h"

#include <QWidget>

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

signals:
    /// An answer changed: the preparation check changes, re-evaluate.
    void answerChanged();
    /// A note is being typed (the session is modified).
    void noteEdited();
    /// A note was finished (Enter, focus out) and differs from before: re-evaluate.
    void noteFinished();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateSummary();

    struct Row {
        QString id;
        QLabel *clause = nullptr;
        QLabel *text = nullptr;
        QComboBox *answer = nullptr;
        QLineEdit *note = nullptr;
        QString lastNote; ///< as of the last noteFinished()
    };
    std::vector<Row> m_rows;
    QLabel *m_intro, *m_summary;
    bool m_loading = false;
};

} // namespace brakelab::ui
