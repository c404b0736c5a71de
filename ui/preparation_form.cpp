// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/preparation_form.h"

#include "ui/instruments_page.h"
#include "ui/language.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

namespace brakelab::ui {

namespace {

core::PreparationAnswer answerOf(const QComboBox *c)
{
    return core::PreparationAnswer(c->currentData().toInt());
}

} // namespace

PreparationFormWidget::PreparationFormWidget(QWidget *parent) : QWidget(parent)
{
    auto *v = new QVBoxLayout(this);
    v->setContentsMargins(6, 6, 6, 6);
    // The instruments of this test (ISO/IEC 17025 7.5: the record names them).
    auto *instruments = new QGridLayout;
    instruments->setColumnStretch(1, 1);
    m_receiverLabel = new QLabel(this);
    m_pedalLabel = new QLabel(this);
    m_receiver = new QComboBox(this);
    m_pedal = new QComboBox(this);
    for (QComboBox *c : {m_receiver, m_pedal}) {
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(16);
        connect(c, &QComboBox::currentIndexChanged, this, [this] {
            if (!m_loading)
                emit instrumentsChosen();
        });
    }
    instruments->addWidget(m_receiverLabel, 0, 0);
    instruments->addWidget(m_receiver, 0, 1);
    instruments->addWidget(m_pedalLabel, 1, 0);
    instruments->addWidget(m_pedal, 1, 1);
    v->addLayout(instruments);
    v->addSpacing(6);
    m_intro = new QLabel(this);
    m_intro->setWordWrap(true);
    v->addWidget(m_intro);
    auto *grid = new QGridLayout;
    grid->setHorizontalSpacing(8);
    grid->setVerticalSpacing(2);
    grid->setColumnStretch(1, 1);
    v->addLayout(grid);
    int gridRow = 0;
    for (const core::PreparationItem &item : core::preparationItems()) {
        Row r;
        r.id = QString::fromLatin1(item.id);
        r.clause = new QLabel(QString::fromLatin1(item.clause), this);
        r.clause->setStyleSheet(QStringLiteral("font-weight: bold;"));
        r.clause->setAlignment(Qt::AlignLeft | Qt::AlignTop);
        r.text = new QLabel(this);
        r.text->setWordWrap(true);
        r.text->setToolTip(QStringLiteral("META.json: \"preparation\": {\"%1\": …}").arg(r.id));
        r.answer = new QComboBox(this);
        r.answer->setObjectName(r.id);
        // Follows its texts when the language changes (the hint is otherwise kept from before).
        r.answer->setSizeAdjustPolicy(QComboBox::AdjustToContents);
        r.answer->addItem(QString(), int(core::PreparationAnswer::Unanswered));
        r.answer->addItem(QString(), int(core::PreparationAnswer::Yes));
        r.answer->addItem(QString(), int(core::PreparationAnswer::No));
        if (item.mayBeNotApplicable)
            r.answer->addItem(QString(), int(core::PreparationAnswer::NotApplicable));
        r.note = new QLineEdit(this);
        r.note->setMaxLength(core::kMaxInstrumentTextLength);
        auto *answerRow = new QHBoxLayout;
        answerRow->setContentsMargins(0, 0, 0, 6);
        answerRow->addWidget(r.answer);
        answerRow->addWidget(r.note, 1);
        grid->addWidget(r.clause, gridRow, 0);
        grid->addWidget(r.text, gridRow, 1);
        grid->addLayout(answerRow, gridRow + 1, 1);
        gridRow += 2;
        QComboBox *combo = r.answer;
        QLineEdit *note = r.note;
        const std::size_t index = m_rows.size();
        connect(combo, &QComboBox::currentIndexChanged, this, [this] {
            updateSummary();
            if (!m_loading)
                emit answerChanged();
        });
        connect(note, &QLineEdit::textEdited, this, [this] {
            if (!m_loading)
                emit noteEdited();
        });
        connect(note, &QLineEdit::editingFinished, this, [this, index] {
            Row &row = m_rows[index];
            const QString now = row.note->text().trimmed();
            if (m_loading || now == row.lastNote)
                return;
            row.lastNote = now;
            emit noteFinished();
        });
        m_rows.push_back(r);
    }
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    v->addWidget(m_summary);
    v->addStretch(1);
    retranslateUi();
}

void PreparationFormWidget::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void PreparationFormWidget::retranslateUi()
{
    const bool was = m_loading;
    m_loading = true;
    m_receiverLabel->setText(tr("Receiver"));
    m_pedalLabel->setText(tr("Pedal device"));
    fillInstruments();
    m_intro->setText(tr("Asked once per test (GB/T 44415-2024 clause 6, site 5.2.1 and 5.2.3). A "
                        "required item answered No stops the result; an item not answered is "
                        "listed as not recorded."));
    // The item in the standard's words in Chinese, else in English (core::preparationItems()).
    const bool chinese = Language::current().startsWith(QLatin1String("zh"));
    for (Row &r : m_rows) {
        const core::PreparationItem *item = core::preparationItem(r.id);
        r.text->setText(QString::fromUtf8(chinese ? item->zh : item->en));
        r.answer->setItemText(0, tr("not answered"));
        r.answer->setItemText(1, tr("Yes"));
        r.answer->setItemText(2, tr("No"));
        if (r.answer->count() > 3)
            r.answer->setItemText(3, tr("Not applicable"));
        r.note->setPlaceholderText(tr("note"));
    }
    // One width for every answer, so that the notes line up.
    int width = 0;
    for (const Row &r : m_rows)
        width = std::max(width, r.answer->sizeHint().width());
    for (Row &r : m_rows)
        r.answer->setMinimumWidth(width);
    m_loading = was;
    updateSummary();
}

core::PreparationRecord PreparationFormWidget::record() const
{
    core::PreparationRecord p;
    for (const Row &r : m_rows) {
        const core::PreparationAnswer a = answerOf(r.answer);
        if (a != core::PreparationAnswer::Unanswered)
            p.answers[r.id] = a;
        const QString note = r.note->text().trimmed();
        if (!note.isEmpty())
            p.notes[r.id] = note;
    }
    return p;
}

void PreparationFormWidget::setRecord(const core::PreparationRecord &record)
{
    const bool was = m_loading;
    m_loading = true;
    for (Row &r : m_rows) {
        r.answer->setCurrentIndex(std::max(0, r.answer->findData(int(record.answer(r.id)))));
        const auto n = record.notes.find(r.id);
        r.lastNote = n == record.notes.end() ? QString() : n->second;
        r.note->setText(r.lastNote);
    }
    m_loading = was;
    updateSummary();
}

void PreparationFormWidget::setInstruments(const std::optional<core::InstrumentRegister> &reg)
{
    m_register = reg;
    fillInstruments();
}

void PreparationFormWidget::fillInstruments()
{
    const bool was = m_loading;
    m_loading = true;
    const QString rx = receiverSerial(), pedal = pedalSerial();
    m_receiver->clear();
    m_pedal->clear();
    m_receiver->addItem(tr("the one the log names, else the only one"), QString());
    m_pedal->addItem(tr("the only one in the register"), QString());
    if (m_register) {
        for (const core::Instrument &i : m_register->instruments) {
            if (i.retired.isValid())
                continue;
            const QString text = tr("%1 %2, serial number %3")
                                     .arg(InstrumentLabels::role(i.role), i.model, i.serial)
                                     .simplified();
            if (i.role == core::InstrumentRole::Receiver)
                m_receiver->addItem(text, i.serial);
            else if (i.isPedalDevice())
                m_pedal->addItem(text, i.serial);
        }
    }
    m_receiver->setCurrentIndex(std::max(0, m_receiver->findData(rx)));
    m_pedal->setCurrentIndex(std::max(0, m_pedal->findData(pedal)));
    const QString none = tr("No instrument register: Preferences > Instruments");
    for (QComboBox *c : {m_receiver, m_pedal}) {
        c->setEnabled(m_register.has_value());
        c->setToolTip(m_register ? QString() : none);
    }
    m_loading = was;
    // A choice that is no longer offered fell back to the default: the evaluation follows.
    if (!m_loading && (receiverSerial() != rx || pedalSerial() != pedal))
        emit instrumentsChosen();
}

QString PreparationFormWidget::receiverSerial() const
{
    return m_receiver->currentData().toString();
}

QString PreparationFormWidget::pedalSerial() const
{
    return m_pedal->currentData().toString();
}

void PreparationFormWidget::setSerials(const QString &receiver, const QString &pedal)
{
    const bool was = m_loading;
    m_loading = true;
    m_receiver->setCurrentIndex(std::max(0, m_receiver->findData(receiver)));
    m_pedal->setCurrentIndex(std::max(0, m_pedal->findData(pedal)));
    m_loading = was;
}

QComboBox *PreparationFormWidget::answerEdit(const QString &id) const
{
    for (const Row &r : m_rows)
        if (r.id == id)
            return r.answer;
    return nullptr;
}

QLineEdit *PreparationFormWidget::noteEdit(const QString &id) const
{
    for (const Row &r : m_rows)
        if (r.id == id)
            return r.note;
    return nullptr;
}

QLabel *PreparationFormWidget::itemText(const QString &id) const
{
    for (const Row &r : m_rows)
        if (r.id == id)
            return r.text;
    return nullptr;
}

QString PreparationFormWidget::summary() const
{
    return m_summary->text();
}

void PreparationFormWidget::updateSummary()
{
    int answered = 0;
    QStringList notMet;
    for (const Row &r : m_rows) {
        const core::PreparationAnswer a = answerOf(r.answer);
        answered += a != core::PreparationAnswer::Unanswered;
        const bool no = a == core::PreparationAnswer::No;
        r.answer->setStyleSheet(no ? QStringLiteral("QComboBox { background: #ffd6d6; }")
                                   : QString());
        if (no)
            notMet << QString::fromLatin1(core::preparationItem(r.id)->clause);
    }
    const QString text = notMet.isEmpty()
        ? tr("%1 of %2 items answered.").arg(answered).arg(m_rows.size())
        : tr("%1 of %2 items answered. Not met: %3. The result is not issued.")
              .arg(answered)
              .arg(m_rows.size())
              .arg(notMet.join(tr(", ")));
    m_summary->setText(text);
    m_summary->setStyleSheet(notMet.isEmpty() ? QString() : QStringLiteral("color: #b00020;"));
}

} // namespace brakelab::ui
