// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/instruments_page.h"

#include "ui/archive/archive_messages.h"

#include "ui/labels.h"

#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetrics>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace brakelab::ui {

namespace {

/// The earliest date of a date editor stands for "not given" (its special value text).
const QDate kNoDate(1990, 1, 1);

QDate dateOf(const QDateEdit *e)
{
    return e->date() == e->minimumDate() ? QDate() : e->date();
}

QString dateText(const QDate &d)
{
    return d.isValid() ? d.toString(Qt::ISODate) : QString();
}

constexpr core::InstrumentRole kRoles[] = {core::InstrumentRole::Receiver,
                                           core::InstrumentRole::PedalSwitch,
                                           core::InstrumentRole::ForceMeter,
                                           core::InstrumentRole::BaseStation};

} // namespace

// ---- Labels ------------------------------------------------------------------------------------

QString InstrumentLabels::role(core::InstrumentRole r)
{
    switch (r) {
    case core::InstrumentRole::Receiver: return tr("Receiver");
    case core::InstrumentRole::PedalSwitch: return tr("Pedal switch");
    case core::InstrumentRole::ForceMeter: return tr("Pedal force meter");
    case core::InstrumentRole::BaseStation: return tr("Base station");
    }
    return QString();
}

QString InstrumentLabels::status(core::CalibrationStatus s)
{
    switch (s) {
    case core::CalibrationStatus::Valid: return tr("valid");
    case core::CalibrationStatus::ExpiresSoon: return tr("expires soon");
    case core::CalibrationStatus::Expired: return tr("expired");
    case core::CalibrationStatus::NoCertificate: break;
    }
    return tr("no certificate");
}

QColor InstrumentLabels::statusColour(core::CalibrationStatus s)
{
    switch (s) {
    case core::CalibrationStatus::Valid: return QColor(0xd4, 0xed, 0xda);
    case core::CalibrationStatus::ExpiresSoon: return QColor(0xff, 0xec, 0xb3);
    case core::CalibrationStatus::Expired:
    case core::CalibrationStatus::NoCertificate: break;
    }
    return QColor(0xff, 0xd6, 0xd6);
}

// ---- One instrument ----------------------------------------------------------------------------

InstrumentDialog::InstrumentDialog(const core::Instrument &instrument,
                                   const QStringList &inServiceSerials, QWidget *parent)
    : QDialog(parent), m_original(instrument), m_otherSerials(inServiceSerials)
{
    setWindowTitle(instrument.serial.isEmpty() ? tr("New instrument")
                                               : tr("Instrument %1").arg(instrument.serial));
    auto *layout = new QVBoxLayout(this);
    // Never smaller than what its labels need, whatever the language and font.
    layout->setSizeConstraint(QLayout::SetMinimumSize);
    auto *columns = new QHBoxLayout;
    layout->addLayout(columns);
    auto *left = new QVBoxLayout;
    auto *right = new QVBoxLayout;
    columns->addLayout(left);
    columns->addLayout(right);

    const auto group = [this](const QString &title, QVBoxLayout *column) {
        auto *g = new QGroupBox(title, this);
        auto *f = new QFormLayout(g);
        f->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        column->addWidget(g);
        // A group box's size hint ignores its title: make room for it (both languages).
        QFont bold = g->font();
        bold.setBold(true);
        g->setMinimumWidth(QFontMetrics(bold).horizontalAdvance(title) + 64);
        return f;
    };
    const auto text = [this](QFormLayout *f, const char *key, const QString &label,
                             const QString &value, const QString &placeholder = QString()) {
        auto *e = new QLineEdit(value, this);
        e->setMaxLength(core::kMaxInstrumentTextLength);
        e->setPlaceholderText(placeholder);
        e->setMinimumWidth(e->fontMetrics().horizontalAdvance(QLatin1Char('x')) * 24);
        f->addRow(label, e);
        m_texts[QLatin1String(key)] = e;
        connect(e, &QLineEdit::textChanged, this, &InstrumentDialog::validate);
    };
    const auto date = [this](QFormLayout *f, const char *key, const QString &label,
                             const QDate &value, const QString &none) {
        auto *e = new QDateEdit(this);
        e->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
        e->setMinimumDate(kNoDate);
        e->setMaximumDate(QDate(2200, 12, 31));
        e->setSpecialValueText(none);
        e->setCalendarPopup(true);
        e->setDate(value.isValid() ? value : kNoDate);
        f->addRow(label, e);
        m_dates[QLatin1String(key)] = e;
        connect(e, &QDateEdit::dateChanged, this, &InstrumentDialog::validate);
    };
    // A number of the file shown in the certificate's unit (shown = file * perFile); below zero
    // stands for "not given".
    const auto number = [this](QFormLayout *f, const char *key, const QString &label,
                               double fileValue, double perFile, int decimals, double max,
                               const QString &suffix) {
        auto *e = new QDoubleSpinBox(this);
        e->setDecimals(decimals);
        e->setRange(-std::pow(10.0, -decimals), max);
        e->setSingleStep(std::pow(10.0, -decimals) * (decimals > 1 ? 10.0 : 1.0));
        e->setSpecialValueText(tr("not given"));
        e->setSuffix(suffix);
        e->setValue(std::isfinite(fileValue) ? fileValue * perFile : e->minimum());
        f->addRow(label, e);
        m_numbers[QLatin1String(key)] = Number{e, perFile, e->value(), fileValue};
        connect(e, &QDoubleSpinBox::valueChanged, this, &InstrumentDialog::validate);
    };

    QFormLayout *id = group(tr("Identification"), left);
    m_role = new QComboBox(this);
    m_role->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    for (core::InstrumentRole r : kRoles)
        m_role->addItem(InstrumentLabels::role(r), core::instrumentRoleKey(r));
    m_role->setCurrentIndex(
        std::max(0, m_role->findData(core::instrumentRoleKey(instrument.role))));
    id->addRow(tr("Role"), m_role);
    connect(m_role, &QComboBox::currentIndexChanged, this, &InstrumentDialog::validate);
    text(id, "vendor", tr("Vendor"), instrument.vendor);
    text(id, "model", tr("Model"), instrument.model);
    text(id, "serial", tr("Serial number"), instrument.serial);
    text(id, "firmware", tr("Firmware"), instrument.firmware);
    text(id, "constellations", tr("Constellations"), instrument.constellations.join(tr(", ")),
         tr("e.g. GPS, BDS"));
    text(id, "frequencies", tr("Frequencies"), instrument.frequencies.join(tr(", ")),
         tr("e.g. L1, L5, B1I, B3I"));
    m_texts[QStringLiteral("constellations")]->setToolTip(
        tr("GB/T 44415-2024 5.4.1.1: a multi-frequency receiver using BeiDou (BDS)."));

    QFormLayout *cal = group(tr("Calibration certificate"), left);
    text(cal, "certificate", tr("Certificate number"), instrument.certificate);
    text(cal, "laboratory", tr("Calibration laboratory"), instrument.laboratory);
    date(cal, "calibrated", tr("Calibrated on"), instrument.calibrated, tr("not given"));
    date(cal, "valid_until", tr("Valid until"), instrument.validUntil, tr("not given"));
    left->addStretch();

    QFormLayout *mpe = group(tr("Maximum permissible errors (certificate)"), right);
    number(mpe, "time_s", tr("Time (PPS against UTC)"), instrument.mpe.timeS, 1e6, 3, 1000.0,
           tr(" µs"));
    number(mpe, "speed_kmh", tr("Speed"), instrument.mpe.speedMps * 3.6, 1.0, 3, 100.0,
           tr(" km/h"));
    number(mpe, "position_m", tr("Position"), instrument.mpe.positionM, 1000.0, 1, 10000.0,
           tr(" mm"));
    number(mpe, "heading_deg", tr("Heading"), instrument.mpe.headingDeg, 1.0, 3, 180.0, tr(" °"));
    number(mpe, "force_n", tr("Force (force meter)"), instrument.mpe.forceN, 1.0, 2, 1000.0,
           tr(" N"));
    m_numbers[QStringLiteral("time_s")].edit->setToolTip(
        tr("GB/T 44415-2024 Table 1: time ±1 µs, speed ±0.25 km/h, position ±25 mm, heading "
           "±0.3°; 5.4.2.3: a force meter within ±5 N."));

    QFormLayout *pedal = group(tr("Pedal device (GB/T 44415-2024 5.4.2)"), right);
    number(pedal, "trigger_force_n", tr("Trigger force"), instrument.triggerForceN, 1.0, 2,
           1000.0, tr(" N"));
    number(pedal, "delay_ms", tr("Switch delay"), instrument.delayS * 1000.0, 1.0, 2, 1000.0,
           tr(" ms"));
    m_numbers[QStringLiteral("trigger_force_n")].edit->setToolTip(
        tr("5.4.2.2: the switch fires before the pedal force reaches 10 N; 5.4.2.3: its delay "
           "is at most 5 ms."));

    QFormLayout *other = group(tr("Other"), right);
    text(other, "notes", tr("Notes"), instrument.notes);
    date(other, "retired", tr("Retired on"), instrument.retired, tr("in service"));
    right->addStretch();

    m_problem = new QLabel(this);
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #b00020;"));
    layout->addWidget(m_problem);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    validate();
}

QLineEdit *InstrumentDialog::textEdit(const char *key) const
{
    const auto it = m_texts.find(QLatin1String(key));
    return it == m_texts.end() ? nullptr : it->second;
}

QDateEdit *InstrumentDialog::dateEdit(const char *key) const
{
    const auto it = m_dates.find(QLatin1String(key));
    return it == m_dates.end() ? nullptr : it->second;
}

QDoubleSpinBox *InstrumentDialog::numberEdit(const char *key) const
{
    const auto it = m_numbers.find(QLatin1String(key));
    return it == m_numbers.end() ? nullptr : it->second.edit;
}

QJsonObject InstrumentDialog::json() const
{
    // The object of the register file (docs/report.md), so that the dialog accepts exactly what
    // the file reader accepts.
    QJsonObject o;
    o.insert(QStringLiteral("role"), m_role->currentData().toString());
    for (const auto &[key, edit] : m_texts) {
        const QString t = edit->text().trimmed();
        if (t.isEmpty())
            continue;
        if (key == QLatin1String("constellations") || key == QLatin1String("frequencies"))
            o.insert(key, QJsonArray::fromStringList(
                              t.split(QRegularExpression(QStringLiteral("[,，;；\\s]+")),
                                      Qt::SkipEmptyParts)));
        else
            o.insert(key, t);
    }
    for (const auto &[key, edit] : m_dates)
        if (const QDate d = dateOf(edit); d.isValid())
            o.insert(key, dateText(d));
    QJsonObject mpe;
    for (const auto &[key, n] : m_numbers) {
        if (n.edit->value() == n.edit->minimum())
            continue;
        // Unchanged: the file's value as it was (the editor shows it rounded).
        const double v = std::isfinite(n.original) && n.edit->value() == n.shown
            ? n.original
            : n.edit->value() / n.toFile;
        if (key == QLatin1String("trigger_force_n") || key == QLatin1String("delay_ms"))
            o.insert(key, v);
        else
            mpe.insert(key, v);
    }
    if (!mpe.isEmpty())
        o.insert(QStringLiteral("mpe"), mpe);
    return o;
}

core::Result<core::Instrument> InstrumentDialog::instrument() const
{
    core::Result<core::Instrument> i = core::Instrument::fromJson(json(),
                                                                  QStringLiteral("instrument"));
    if (i && !i->retired.isValid() && m_otherSerials.contains(i->serial))
        return core::Error::coded(core::ErrorCode::Format,
                                  core::MessageCode::RegisterDuplicateSerial, {i->serial});
    return i;
}

QString InstrumentDialog::problem() const
{
    return m_problem->text();
}

void InstrumentDialog::validate()
{
    QString problem;
    if (m_texts.at(QStringLiteral("serial"))->text().trimmed().isEmpty()) {
        problem = tr("Give the serial number: the logs and the record name the instrument by it.");
    } else if (const core::Result<core::Instrument> i = instrument(); !i) {
        problem = Labels::errorDetail(i.error());
    }
    m_problem->setText(problem);
    m_problem->setVisible(!problem.isEmpty());
    m_ok->setEnabled(problem.isEmpty());
}

// ---- The page ----------------------------------------------------------------------------------

InstrumentsPage::InstrumentsPage(const QByteArray &registerJson, QWidget *parent)
    : QWidget(parent), m_openedJson(registerJson)
{
    auto *v = new QVBoxLayout(this);
    auto *intro = new QLabel(
        tr("The station's instruments and their calibration certificates (ISO/IEC 17025 6.4). "
           "Every log is evaluated with them: the receiver the log names (or the only one), the "
           "pedal device and the base station. A run measured with an instrument whose "
           "certificate has expired or is missing is not judged; the certified errors are the "
           "inputs of the uncertainty budget."),
        this);
    intro->setWordWrap(true);
    v->addWidget(intro);
    m_sourceLabel = new QLabel(this);
    m_sourceLabel->setWordWrap(true);
    m_sourceLabel->hide();
    v->addWidget(m_sourceLabel);
    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setHorizontalHeaderLabels({tr("Role"), tr("Vendor and model"), tr("Serial number"),
                                        tr("Certificate"), tr("Laboratory"), tr("Calibrated"),
                                        tr("Valid until"), tr("Status today")});
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setWordWrap(false);
    v->addWidget(m_table, 1);
    m_error = new QLabel(this);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    v->addWidget(m_error);

    auto *row = new QHBoxLayout;
    auto *add = m_add = new QPushButton(tr("Add…"), this);
    m_edit = new QPushButton(tr("Edit…"), this);
    m_retire = new QPushButton(tr("Retire…"), this);
    auto *import = m_import = new QPushButton(tr("Import register…"), this);
    m_export = new QPushButton(tr("Export register…"), this);
    m_retire->setToolTip(tr("A retired instrument stays in the register, greyed, and is no longer "
                            "chosen for a run (ISO/IEC 17025 6.4.13: the records of the tests it "
                            "measured still name it)."));
    for (QPushButton *b : {add, m_edit, m_retire})
        row->addWidget(b);
    row->addStretch();
    row->addWidget(import);
    row->addWidget(m_export);
    v->addLayout(row);
    connect(add, &QPushButton::clicked, this, &InstrumentsPage::onAdd);
    connect(m_edit, &QPushButton::clicked, this, &InstrumentsPage::onEdit);
    connect(m_retire, &QPushButton::clicked, this, &InstrumentsPage::onRetire);
    connect(import, &QPushButton::clicked, this, &InstrumentsPage::onImport);
    connect(m_export, &QPushButton::clicked, this, &InstrumentsPage::onExport);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, &InstrumentsPage::updateButtons);
    connect(m_table, &QTableWidget::cellDoubleClicked, this, &InstrumentsPage::onEdit);

    if (!registerJson.trimmed().isEmpty()) {
        core::Result<core::InstrumentRegister> reg
            = core::InstrumentRegister::fromJson(registerJson);
        if (reg)
            m_register = std::move(reg).value();
        else
            m_error->setText(tr("The register kept in the settings cannot be read (%1); it is "
                                "kept as it is until another is imported or an instrument added.")
                                 .arg(Labels::errorDetail(reg.error())));
    }
    refresh();
}

QByteArray InstrumentsPage::registerJson() const
{
    return m_changed ? m_register.toJsonBytes() : m_openedJson;
}

void InstrumentsPage::setToday(const QDate &day)
{
    m_today = day;
    refresh();
}

QString InstrumentsPage::error() const
{
    return m_error->text();
}

void InstrumentsPage::refresh()
{
    const int current = m_table->currentRow();
    m_table->setRowCount(int(m_register.instruments.size()));
    const QColor grey = palette().color(QPalette::Disabled, QPalette::Text);
    for (int r = 0; r < m_table->rowCount(); ++r) {
        const core::Instrument &i = m_register.instruments[std::size_t(r)];
        QString who = i.vendor;
        if (!i.model.isEmpty())
            who += (who.isEmpty() ? QString() : QStringLiteral(" ")) + i.model;
        const core::CalibrationStatus status = core::calibrationStatus(i, m_today);
        QString statusText = InstrumentLabels::status(status);
        QString tip;
        if (i.retired.isValid())
            statusText = tr("retired on %1").arg(dateText(i.retired));
        else if (status == core::CalibrationStatus::Valid
                 || status == core::CalibrationStatus::ExpiresSoon)
            tip = tr("Valid for %1 more days (until %2)")
                      .arg(m_today.daysTo(i.validUntil))
                      .arg(dateText(i.validUntil));
        else if (status == core::CalibrationStatus::Expired)
            tip = i.calibrated.isValid() && m_today < i.calibrated
                ? tr("Calibrated only on %1").arg(dateText(i.calibrated))
                : tr("Expired on %1").arg(dateText(i.validUntil));
        else
            tip = tr("No certificate number or no date of validity: runs measured with it are not "
                     "judged.");
        const QStringList cells = {InstrumentLabels::role(i.role), who, i.serial, i.certificate,
                                   i.laboratory, dateText(i.calibrated), dateText(i.validUntil),
                                   statusText};
        for (int c = 0; c < ColumnCount; ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
            if (i.retired.isValid())
                item->setForeground(grey);
            if (c == ColStatus) {
                item->setToolTip(tip);
                if (!i.retired.isValid()) {
                    item->setBackground(InstrumentLabels::statusColour(status));
                    item->setForeground(QColor(Qt::black));
                }
            }
            m_table->setItem(r, c, item);
        }
    }
    if (current >= 0 && current < m_table->rowCount())
        m_table->selectRow(current);
    // Every column whole: the page is as wide as the table's texts (both languages).
    int width = 2 * m_table->frameWidth() + m_table->verticalScrollBar()->sizeHint().width();
    const QAbstractItemView *view = m_table; // sizeHintForColumn is public there
    for (int c = 0; c < ColumnCount; ++c)
        width += std::max(m_table->horizontalHeader()->sectionSizeHint(c),
                          view->sizeHintForColumn(c));
    m_table->setMinimumWidth(width);
    updateButtons();
}

void InstrumentsPage::updateButtons()
{
    const int r = m_table->currentRow();
    const bool selected = r >= 0 && r < int(m_register.instruments.size())
        && !m_table->selectedItems().isEmpty();
    const bool editable = m_source.editable();
    m_add->setEnabled(editable);
    m_import->setEnabled(editable);
    m_edit->setEnabled(editable && selected);
    m_retire->setEnabled(editable && selected
                         && !m_register.instruments[std::size_t(r)].retired.isValid());
    m_export->setEnabled(!m_register.isEmpty());
}

void InstrumentsPage::setSource(const RegisterSource &source)
{
    m_source = source;
    const QString where = QDir::toNativeSeparators(source.location);
    m_sourceLabel->setText(sourceText());
    m_sourceLabel->setVisible(!m_sourceLabel->text().isEmpty());
    m_sourceLabel->setToolTip(source.error ? ArchiveMessages::errorText(*source.error) : where);
    updateButtons();
}

QString InstrumentsPage::sourceText() const
{
    const QString where = QDir::toNativeSeparators(m_source.location);
    const QString pending = m_source.pending
        ? QStringLiteral(" ")
            + tr("Changes made while the archive could not be reached are saved there at the next "
                 "chance.")
        : QString();
    switch (m_source.kind) {
    case RegisterSource::Kind::NotRead:
        return QString();
    case RegisterSource::Kind::Archive:
        return tr("The register of the station archive %1. What you change here is saved there "
                  "when you press OK, as a new version of each instrument changed; earlier "
                  "versions are kept.")
                   .arg(where)
            + pending;
    case RegisterSource::Kind::ArchiveOnly:
        return tr("The register of the station server %1. Only a supervisor changes it "
                  "(ISO/IEC 17025 6.4): you can look at it and export it.")
            .arg(where);
    case RegisterSource::Kind::Empty:
        return tr("The station archive %1 holds no register yet: the one below is saved there "
                  "when you press OK.")
            .arg(where);
    case RegisterSource::Kind::Unreachable:
        return tr("The station archive %1 could not be read (%2). This is the copy kept on this "
                  "computer; what you change is saved to the archive as soon as it can be "
                  "reached.")
            .arg(where,
                 m_source.error ? ArchiveMessages::errorText(*m_source.error).section(u'\n', 0, 0)
                                : QString());
    }
    return QString();
}

bool InstrumentsPage::take(core::InstrumentRegister reg)
{
    // The register as its file would be read again: one serial in service once.
    core::Result<core::InstrumentRegister> checked
        = core::InstrumentRegister::fromJson(reg.toJsonBytes());
    if (!checked) {
        m_error->setText(Labels::errorDetail(checked.error()));
        return false;
    }
    m_register = std::move(checked).value();
    m_changed = true;
    m_error->clear();
    refresh();
    emit changed();
    return true;
}

bool InstrumentsPage::addInstrument(const core::Instrument &i)
{
    core::InstrumentRegister reg = m_register;
    reg.instruments.push_back(i);
    if (!take(std::move(reg)))
        return false;
    m_table->selectRow(m_table->rowCount() - 1);
    return true;
}

bool InstrumentsPage::replaceInstrument(int row, const core::Instrument &i)
{
    if (row < 0 || row >= int(m_register.instruments.size()))
        return false;
    core::InstrumentRegister reg = m_register;
    reg.instruments[std::size_t(row)] = i;
    return take(std::move(reg));
}

bool InstrumentsPage::retireInstrument(int row, const QDate &day)
{
    if (row < 0 || row >= int(m_register.instruments.size()) || !day.isValid())
        return false;
    core::Instrument i = m_register.instruments[std::size_t(row)];
    i.retired = day;
    return replaceInstrument(row, i);
}

bool InstrumentsPage::importRegister(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        m_error->setText(tr("%1 cannot be read: %2")
                             .arg(QDir::toNativeSeparators(path), f.errorString()));
        return false;
    }
    core::Result<core::InstrumentRegister> reg = core::InstrumentRegister::fromJson(f.readAll());
    if (!reg) {
        m_error->setText(
            tr("%1: %2").arg(QFileInfo(path).fileName(), Labels::errorDetail(reg.error())));
        return false;
    }
    return take(std::move(reg).value());
}

bool InstrumentsPage::exportRegister(const QString &path)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(m_register.toJsonBytes()) < 0 || !f.commit()) {
        m_error->setText(tr("%1 cannot be written: %2")
                             .arg(QDir::toNativeSeparators(path), f.errorString()));
        return false;
    }
    m_error->clear();
    return true;
}

QStringList InstrumentsPage::otherSerials(int exceptRow) const
{
    QStringList out;
    for (int r = 0; r < int(m_register.instruments.size()); ++r) {
        const core::Instrument &i = m_register.instruments[std::size_t(r)];
        if (r != exceptRow && !i.retired.isValid())
            out << i.serial;
    }
    return out;
}

void InstrumentsPage::onAdd()
{
    InstrumentDialog dlg(core::Instrument(), otherSerials(-1), this);
    if (dlg.exec() == QDialog::Accepted)
        if (core::Result<core::Instrument> i = dlg.instrument())
            addInstrument(*i);
}

void InstrumentsPage::onEdit()
{
    const int row = m_table->currentRow();
    if (row < 0 || row >= int(m_register.instruments.size()))
        return;
    InstrumentDialog dlg(m_register.instruments[std::size_t(row)], otherSerials(row), this);
    if (dlg.exec() == QDialog::Accepted)
        if (core::Result<core::Instrument> i = dlg.instrument())
            replaceInstrument(row, *i);
}

void InstrumentsPage::onRetire()
{
    const int row = m_table->currentRow();
    if (row < 0 || row >= int(m_register.instruments.size()))
        return;
    const core::Instrument &i = m_register.instruments[std::size_t(row)];
    QDialog dlg(this);
    dlg.setWindowTitle(tr("Retire an instrument"));
    auto *v = new QVBoxLayout(&dlg);
    auto *text = new QLabel(tr("%1 %2 (serial number %3) is retired on the day below. It stays in "
                               "the register, greyed, and is no longer chosen for a run.")
                                .arg(InstrumentLabels::role(i.role), i.model, i.serial),
                            &dlg);
    text->setWordWrap(true);
    v->addWidget(text);
    auto *day = new QDateEdit(m_today, &dlg);
    day->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    day->setCalendarPopup(true);
    auto *f = new QFormLayout;
    f->addRow(tr("Retired on"), day);
    v->addLayout(f);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    connect(buttons, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    v->addWidget(buttons);
    if (dlg.exec() == QDialog::Accepted)
        retireInstrument(row, day->date());
}

void InstrumentsPage::onImport()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import instrument register"),
                                                      QString(),
                                                      tr("Instrument registers (*.json)"));
    if (path.isEmpty())
        return;
    if (!m_register.isEmpty()
        && QMessageBox::question(this, tr("Import instrument register"),
                                 tr("Replace the %1 instruments of the register by those of %2?")
                                     .arg(m_register.instruments.size())
                                     .arg(QFileInfo(path).fileName()))
               != QMessageBox::Yes)
        return;
    importRegister(path);
}

void InstrumentsPage::onExport()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Export instrument register"),
                                                QStringLiteral("instruments.json"),
                                                tr("Instrument registers (*.json)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".json");
    exportRegister(path);
}

} // namespace brakelab::ui
