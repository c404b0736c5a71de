// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/inspection_form.h"
#include "core/analysis/evaluation_options.h"
#include "core/report/text_limits.h"

#include "ui/heavy_vehicle_form.h"
#include "ui/labels.h"
#include "ui/preparation_form.h"
#include "ui/units.h"

#include <QComboBox>
#include <QDateTimeEdit>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace brakelab::ui {

namespace {

constexpr double kMmPerM = 1000.0;
constexpr double kKmhPerMps = 3.6;
const QDateTime kNoTime(QDate(2000, 1, 1), QTime(0, 0));

QDoubleSpinBox *spin(QWidget *parent, double min, double max, int decimals, double step)
{
    auto *s = new QDoubleSpinBox(parent);
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setSingleStep(step);
    s->setKeyboardTracking(false); // evaluate on Enter / focus out / arrows, not per keystroke
    s->setAccelerated(true);
    s->setValue(min);
    return s;
}

/// The spin box minimum stands for "not given" (NaN).
double valueOf(const QDoubleSpinBox *s, double scale = 1.0)
{
    return s->value() == s->minimum() ? core::kNaN : s->value() / scale;
}

void setValueOf(QDoubleSpinBox *s, double v, double scale = 1.0)
{
    s->setValue(std::isfinite(v) ? v * scale : s->minimum());
}

} // namespace

InspectionFormWidget::InspectionFormWidget(QWidget *parent) : QWidget(parent)
{
    // Two pages: Table A.1 and the limits, then the preparation (GB/T 44415-2024 clause 6).
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    m_pages = new QTabWidget(this);
    m_pages->setDocumentMode(true);
    outer->addWidget(m_pages);
    auto *formPage = new QWidget(m_pages);
    auto *layout = new QVBoxLayout(formPage);
    layout->setContentsMargins(0, 0, 0, 0);
    m_preparation = new PreparationFormWidget(m_pages);
    m_pages->addTab(formPage, QString());
    m_pages->addTab(m_preparation, QString());
    m_vehicleBox = new QGroupBox(this);
    m_conditionsBox = new QGroupBox(this);
    m_limitsBox = new QGroupBox(this);
    m_vehicleForm = new QFormLayout(m_vehicleBox);
    m_conditionsForm = new QFormLayout(m_conditionsBox);
    m_limitsForm = new QFormLayout(m_limitsBox);
    for (QFormLayout *f : {m_vehicleForm, m_conditionsForm, m_limitsForm}) {
        f->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        f->setContentsMargins(6, 4, 6, 4);
        f->setVerticalSpacing(3);
    }
    layout->addWidget(m_vehicleBox);
    layout->addWidget(m_conditionsBox);
    layout->addWidget(m_limitsBox);

    // The limits of the archive and of META.json (docs/archive.md, "Limits").
    auto limit = [](QLineEdit *e, const char *key) {
        e->setMaxLength(core::textFieldLimit(QLatin1StringView(key)));
    };
    m_plate = new QLineEdit(this);
    limit(m_plate, "plate");
    m_vin = new QLineEdit(this);
    limit(m_vin, "vin");
    m_makeModel = new QLineEdit(this);
    limit(m_makeModel, "make_model");
    m_transmission = new QComboBox(this);
    for (const char *k : {"", "manual", "automatic", "other"})
        m_transmission->addItem(QString(), QString::fromLatin1(k));
    m_length = spin(this, 0, 30000, 0, 10);
    m_width = spin(this, 0, 5000, 0, 10);
    // The antenna position is a plain number (0 = at the centre, as 6.2.3 asks), no "not given",
    // within the bounds of `--antenna-position`.
    m_antennaForward = spin(this, -core::kMaxAntennaForwardM, core::kMaxAntennaForwardM, 2, 0.1);
    m_antennaForward->setValue(0.0);
    m_antennaLeft = spin(this, -core::kMaxAntennaLeftM, core::kMaxAntennaLeftM, 2, 0.1);
    m_antennaLeft->setValue(0.0);
    for (QWidget *w : {static_cast<QWidget *>(m_plate), static_cast<QWidget *>(m_vin),
                       static_cast<QWidget *>(m_makeModel), static_cast<QWidget *>(m_transmission),
                       static_cast<QWidget *>(m_length), static_cast<QWidget *>(m_width),
                       static_cast<QWidget *>(m_antennaForward),
                       static_cast<QWidget *>(m_antennaLeft)})
        m_vehicleForm->addRow(new QLabel(this), w);

    m_site = new QLineEdit(this);
    limit(m_site, "test_site");
    m_time = new QDateTimeEdit(this);
    m_time->setCalendarPopup(true);
    m_time->setMinimumDateTime(kNoTime);
    m_time->setDisplayFormat(QStringLiteral("yyyy-MM-dd HH:mm"));
    m_time->setDateTime(kNoTime);
    m_temperature = spin(this, -51, 60, 1, 1);
    m_wind = spin(this, -0.1, 40, 1, 0.5);
    m_humidity = spin(this, -1, 100, 0, 5);
    m_nominalSpeed = spin(this, 0, 200, 1, 5);
    m_laneWidth = spin(this, 0, 10, 2, 0.1);
    m_transverse = spin(this, -10.01, 10, 2, 0.1);
    // What starts a run: GB/T 44415 5.4.2.4's pedal switch, or a trigger (a deviation).
    // Two rows: the source, then (for a trigger) the channel and the threshold, so that a long
    // channel name fits the form's width.
    auto *triggerRow = new QWidget(this);
    auto *triggerLayout = new QHBoxLayout(triggerRow);
    triggerLayout->setContentsMargins(0, 0, 0, 0);
    m_triggerSource = new QComboBox(this);
    for (int s : {int(core::TriggerSource::PedalEvent), int(core::TriggerSource::Channel),
                  int(core::TriggerSource::Deceleration)})
        m_triggerSource->addItem(QString(), s);
    m_triggerChannel = new QComboBox(triggerRow);
    m_triggerChannel->setEditable(true);
    m_triggerChannel->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_triggerChannel->setMinimumContentsLength(12);
    m_triggerThreshold = spin(triggerRow, -1e6, 1e6, 2, 0.5);
    m_triggerThreshold->setValue(2.0);
    triggerLayout->addWidget(m_triggerChannel, 1);
    triggerLayout->addWidget(m_triggerThreshold);
    for (QWidget *w : {static_cast<QWidget *>(m_site), static_cast<QWidget *>(m_time),
                       static_cast<QWidget *>(m_temperature), static_cast<QWidget *>(m_wind),
                       static_cast<QWidget *>(m_humidity), static_cast<QWidget *>(m_transverse),
                       static_cast<QWidget *>(m_nominalSpeed),
                       static_cast<QWidget *>(m_laneWidth),
                       static_cast<QWidget *>(m_triggerSource), triggerRow})
        m_conditionsForm->addRow(new QLabel(this), w);

    m_preset = new QComboBox(this);
    m_preset->addItem(QString(), QString());
    for (const core::LimitPreset &p : core::LimitTable::builtin().presets())
        m_preset->addItem(QString(), p.id);
    m_preset->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_preset->setMinimumContentsLength(16);
    m_brakeSystem = new QComboBox(this);
    for (const char *k : {"", "hydraulic", "air", "articulated"})
        m_brakeSystem->addItem(QString(), QString::fromLatin1(k));
    m_operator = new QLineEdit(this);
    limit(m_operator, "operator");
    for (QWidget *w : {static_cast<QWidget *>(m_preset), static_cast<QWidget *>(m_brakeSystem),
                       static_cast<QWidget *>(m_operator)})
        m_limitsForm->addRow(new QLabel(this), w);

    m_flags = new QLabel(this);
    m_flags->setWordWrap(true);
    m_flags->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_flags->hide();
    layout->addWidget(m_flags);
    m_heavy = new HeavyVehicleForm(this);
    layout->addWidget(m_heavy);
    layout->addStretch(1);
    connect(m_heavy, &HeavyVehicleForm::changed, this, &InspectionFormWidget::onOtherEdited);
    connect(m_preparation, &PreparationFormWidget::answerChanged, this,
            &InspectionFormWidget::onConditionEdited);
    connect(m_preparation, &PreparationFormWidget::noteFinished, this,
            &InspectionFormWidget::onConditionEdited);
    connect(m_preparation, &PreparationFormWidget::noteEdited, this,
            &InspectionFormWidget::onOtherEdited);

    for (QDoubleSpinBox *s : {m_length, m_width, m_nominalSpeed, m_laneWidth, m_antennaForward,
                              m_antennaLeft, m_temperature, m_wind, m_humidity, m_transverse})
        connect(s, &QDoubleSpinBox::valueChanged, this, &InspectionFormWidget::onConditionEdited);
    connect(m_preset, &QComboBox::currentIndexChanged, this,
            &InspectionFormWidget::onConditionEdited);
    connect(m_brakeSystem, &QComboBox::currentIndexChanged, this,
            &InspectionFormWidget::onConditionEdited);
    for (QLineEdit *e : {m_plate, m_vin, m_makeModel, m_site, m_operator})
        connect(e, &QLineEdit::textEdited, this, &InspectionFormWidget::onOtherEdited);
    connect(m_transmission, &QComboBox::currentIndexChanged, this,
            &InspectionFormWidget::onOtherEdited);
    connect(m_time, &QDateTimeEdit::dateTimeChanged, this, &InspectionFormWidget::onOtherEdited);
    connect(m_triggerSource, &QComboBox::currentIndexChanged, this, [this] {
        updateTriggerEdits();
        onConditionEdited();
    });
    // A typed channel name is taken when it is complete (Enter, focus out), not per keystroke.
    connect(m_triggerChannel, &QComboBox::currentIndexChanged, this,
            &InspectionFormWidget::onConditionEdited);
    connect(m_triggerChannel->lineEdit(), &QLineEdit::editingFinished, this,
            &InspectionFormWidget::onConditionEdited);
    connect(m_triggerThreshold, &QDoubleSpinBox::valueChanged, this,
            &InspectionFormWidget::onConditionEdited);
    retranslateUi();
    updateTriggerEdits();
}

void InspectionFormWidget::updateTriggerEdits()
{
    const auto s = core::TriggerSource(m_triggerSource->currentData().toInt());
    m_triggerChannel->setVisible(s == core::TriggerSource::Channel);
    m_conditionsForm->setRowVisible(9, s != core::TriggerSource::PedalEvent);
    m_triggerThreshold->setSuffix(s == core::TriggerSource::Deceleration ? tr(" m/s²") : QString());
}

void InspectionFormWidget::setTriggerChannels(const QStringList &names)
{
    const bool was = m_loading;
    m_loading = true;
    const QString current = m_triggerChannel->currentText();
    m_triggerChannel->clear();
    m_triggerChannel->addItems(names);
    m_triggerChannel->setCurrentText(current.isEmpty() && !names.isEmpty() ? names.front()
                                                                           : current);
    m_loading = was;
}

void InspectionFormWidget::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void InspectionFormWidget::retranslateUi()
{
    const bool was = m_loading;
    m_loading = true;
    m_pages->setTabText(0, tr("Vehicle and conditions"));
    m_pages->setTabText(1, tr("Preparation"));
    m_pages->setTabToolTip(1, tr("The preparation of GB/T 44415-2024 clause 6 and the site of "
                                 "5.2.1 and 5.2.3, answered once per test"));
    m_vehicleBox->setTitle(tr("Vehicle"));
    m_conditionsBox->setTitle(tr("Test conditions"));
    m_limitsBox->setTitle(tr("Limits and operator"));
    auto label = [](QFormLayout *f, int row, const QString &text) {
        if (auto *l = qobject_cast<QLabel *>(f->itemAt(row, QFormLayout::LabelRole)->widget()))
            l->setText(text);
    };
    label(m_vehicleForm, 0, tr("Plate number"));
    label(m_vehicleForm, 1, tr("VIN"));
    label(m_vehicleForm, 2, tr("Make and model"));
    label(m_vehicleForm, 3, tr("Transmission"));
    label(m_vehicleForm, 4, tr("Vehicle length"));
    label(m_vehicleForm, 5, tr("Vehicle width"));
    label(m_vehicleForm, 6, tr("Main antenna ahead of the centre"));
    label(m_vehicleForm, 7, tr("Main antenna left of the centre"));
    label(m_conditionsForm, 0, tr("Test site"));
    label(m_conditionsForm, 1, tr("Date and time"));
    label(m_conditionsForm, 2, tr("Ambient temperature"));
    label(m_conditionsForm, 3, tr("Wind speed"));
    label(m_conditionsForm, 4, tr("Relative humidity"));
    label(m_conditionsForm, 5, tr("Transverse slope of the road"));
    label(m_conditionsForm, 6, tr("Nominal braking speed"));
    label(m_conditionsForm, 7, tr("Lane width"));
    label(m_conditionsForm, 8, tr("Start of the run"));
    label(m_conditionsForm, 9, tr("Trigger threshold"));
    m_triggerSource->setItemText(0, tr("Brake pedal switch (event input)"));
    m_triggerSource->setItemText(1, tr("Channel of the log above"));
    m_triggerSource->setItemText(2, tr("Deceleration above"));
    m_triggerSource->setToolTip(tr("GB/T 44415-2024 5.4.2.4 wants the brake pedal switch on the "
                                   "receiver's event input. A log without it can be evaluated "
                                   "from a channel it logged (e.g. brake pressure) or from the "
                                   "deceleration crossing a threshold; such runs are listed as a "
                                   "deviation and never conform."));
    updateTriggerEdits();
    label(m_limitsForm, 0, tr("GB 7258 preset"));
    label(m_limitsForm, 1, tr("Brake system"));
    label(m_limitsForm, 2, tr("Operator"));
    for (int i = 0; i < m_transmission->count(); ++i)
        m_transmission->setItemText(i, Labels::transmission(m_transmission->itemData(i).toString()));
    m_preset->setItemText(0, tr("None (no verdict)"));
    for (int i = 1; i < m_preset->count(); ++i)
        if (const core::LimitPreset *p
            = core::LimitTable::builtin().find(m_preset->itemData(i).toString()))
            m_preset->setItemText(i, Labels::preset(*p));
    m_brakeSystem->setItemText(0, tr("As the preset"));
    for (int i = 1; i < m_brakeSystem->count(); ++i) {
        const QString key = m_brakeSystem->itemData(i).toString();
        const double limit = core::LimitTable::builtin().coordinationLimitS(key);
        m_brakeSystem->setItemText(
            i, tr("%1 (t_r ≤ %2 s)").arg(Labels::brakeSystem(key)).arg(limit, 0, 'f', 2));
    }
    const QString notGiven = tr("not given");
    m_length->setSpecialValueText(notGiven);
    m_width->setSpecialValueText(notGiven);
    m_length->setSuffix(tr(" mm"));
    m_width->setSuffix(tr(" mm"));
    m_temperature->setSpecialValueText(notGiven);
    m_temperature->setSuffix(tr(" °C"));
    m_wind->setSpecialValueText(notGiven);
    m_wind->setSuffix(tr(" m/s"));
    m_humidity->setSpecialValueText(notGiven);
    m_humidity->setSuffix(tr(" %"));
    m_transverse->setSpecialValueText(notGiven);
    m_transverse->setSuffix(tr(" %"));
    m_transverse->setToolTip(tr("From the site survey: one antenna cannot measure it "
                                "(GB/T 44415-2024 5.2.2: at most 2.0 %)"));
    m_antennaForward->setSuffix(tr(" m"));
    m_antennaLeft->setSuffix(tr(" m"));
    const QString antennaTip = tr("GB/T 44415-2024 6.2.3 puts the main antenna at the vehicle "
                                  "centre; on a truck or bus it often sits on the cab. Give its "
                                  "position and the positions are converted to the centre.");
    m_antennaForward->setToolTip(antennaTip);
    m_antennaLeft->setToolTip(antennaTip);
    m_nominalSpeed->setSpecialValueText(tr("as the preset"));
    m_nominalSpeed->setSuffix(tr(" km/h"));
    m_laneWidth->setSpecialValueText(tr("as the preset"));
    m_laneWidth->setSuffix(tr(" m"));
    m_time->setSpecialValueText(notGiven);
    m_plate->setPlaceholderText(tr("e.g. 粤A12345"));
    m_vin->setPlaceholderText(tr("17 characters"));
    m_loading = was;
    updateFlags();
}

core::InspectionForm InspectionFormWidget::form() const
{
    core::InspectionForm f;
    f.plate = m_plate->text().trimmed();
    f.vin = m_vin->text().trimmed();
    f.makeModel = m_makeModel->text().trimmed();
    f.transmission = m_transmission->currentData().toString();
    f.vehicleLengthM = valueOf(m_length, kMmPerM);
    f.vehicleWidthM = valueOf(m_width, kMmPerM);
    f.testSite = m_site->text().trimmed();
    f.testTime = m_time->dateTime() == kNoTime ? QDateTime() : m_time->dateTime();
    f.ambientTempC = valueOf(m_temperature);
    f.windSpeedMps = valueOf(m_wind);
    f.humidityPct = valueOf(m_humidity);
    f.nominalSpeedMps = valueOf(m_nominalSpeed, kKmhPerMps);
    f.laneWidthM = valueOf(m_laneWidth);
    f.presetId = m_preset->currentData().toString();
    f.brakeSystem = m_brakeSystem->currentData().toString();
    f.operatorName = m_operator->text().trimmed();
    f.transverseSlope = valueOf(m_transverse, 100.0);
    f.antennaForwardM = m_antennaForward->value();
    f.antennaLeftM = m_antennaLeft->value();
    f.heavyVehicle = m_heavy->data();
    f.preparation = m_preparation->record();
    f.trigger.source = core::TriggerSource(m_triggerSource->currentData().toInt());
    if (!f.trigger.isPedalEvent()) {
        f.trigger.threshold = m_triggerThreshold->value();
        if (f.trigger.source == core::TriggerSource::Channel)
            f.trigger.channel = m_triggerChannel->currentText().trimmed();
    }
    return f;
}

void InspectionFormWidget::setForm(const core::InspectionForm &f)
{
    m_loading = true;
    // A text the form is given is shown whole: a test an earlier BrakeLab archived may hold a
    // longer one (the limit then stops further typing, and a save names the field).
    auto show = [](QLineEdit *e, const char *key, const QString &text) {
        e->setMaxLength(std::max<int>(core::textFieldLimit(QLatin1StringView(key)), int(text.size())));
        e->setText(text);
    };
    show(m_plate, "plate", f.plate);
    show(m_vin, "vin", f.vin);
    show(m_makeModel, "make_model", f.makeModel);
    m_transmission->setCurrentIndex(std::max(0, m_transmission->findData(f.transmission)));
    setValueOf(m_length, f.vehicleLengthM, kMmPerM);
    setValueOf(m_width, f.vehicleWidthM, kMmPerM);
    show(m_site, "test_site", f.testSite);
    m_time->setDateTime(f.testTime.isValid() ? f.testTime.toLocalTime() : kNoTime);
    setValueOf(m_temperature, f.ambientTempC);
    setValueOf(m_wind, f.windSpeedMps);
    setValueOf(m_humidity, f.humidityPct);
    setValueOf(m_nominalSpeed, f.nominalSpeedMps, kKmhPerMps);
    setValueOf(m_laneWidth, f.laneWidthM);
    m_preset->setCurrentIndex(std::max(0, m_preset->findData(f.presetId)));
    m_brakeSystem->setCurrentIndex(std::max(0, m_brakeSystem->findData(f.brakeSystem)));
    show(m_operator, "operator", f.operatorName);
    setValueOf(m_transverse, f.transverseSlope, 100.0);
    m_antennaForward->setValue(f.antennaForwardM);
    m_antennaLeft->setValue(f.antennaLeftM);
    m_heavy->setData(f.heavyVehicle);
    m_preparation->setRecord(f.preparation);
    m_triggerSource->setCurrentIndex(
        std::max(0, m_triggerSource->findData(int(f.trigger.source))));
    if (f.trigger.source == core::TriggerSource::Channel)
        m_triggerChannel->setCurrentText(f.trigger.channel);
    if (!f.trigger.isPedalEvent())
        m_triggerThreshold->setValue(f.trigger.threshold);
    updateTriggerEdits();
    m_loading = false;
    updateFlags();
}

void InspectionFormWidget::onConditionEdited()
{
    updateFlags();
    if (m_loading)
        return;
    emit formChanged();
    emit conditionsChanged();
}

void InspectionFormWidget::onOtherEdited()
{
    updateFlags();
    if (m_loading)
        return;
    emit formChanged();
}

QStringList InspectionFormWidget::flaggedIds() const
{
    QStringList ids;
    for (const core::CheckResult &c : core::environmentChecks(form()))
        if (c.status == core::CheckStatus::Fail)
            ids << c.id;
    return ids;
}

void InspectionFormWidget::updateFlags()
{
    const std::vector<core::CheckResult> checks = core::environmentChecks(form());
    QStringList lines;
    auto edit = [&](const QString &id) -> QDoubleSpinBox * {
        if (id == QLatin1String("ambient_temperature"))
            return m_temperature;
        if (id == QLatin1String("wind_speed"))
            return m_wind;
        if (id == QLatin1String("transverse_slope"))
            return m_transverse;
        return m_humidity;
    };
    for (const core::CheckResult &c : checks) {
        QDoubleSpinBox *e = edit(c.id);
        const bool bad = c.status == core::CheckStatus::Fail;
        e->setStyleSheet(bad ? QStringLiteral("QDoubleSpinBox { background: #ffd6d6; }")
                             : QString());
        QString limit;
        if (c.id == QLatin1String("ambient_temperature"))
            limit = tr("0 to 40 °C");
        else if (c.id == QLatin1String("wind_speed"))
            limit = tr("at most 3 m/s");
        else if (c.id == QLatin1String("transverse_slope"))
            limit = tr("at most 2.0 %");
        else
            limit = tr("at most 95 %");
        const QString tip = tr("GB/T 44415-2024 %1: %2").arg(c.clause.section(u' ', -1), limit);
        e->setToolTip(tip);
        if (bad)
            lines << tr("%1 outside GB/T 44415-2024 %2 (%3)")
                         .arg(Labels::checkName(c.id), c.clause.section(u' ', -1), limit);
    }
    m_flags->setText(lines.join(u'\n'));
    m_flags->setVisible(!lines.isEmpty());
}

} // namespace brakelab::ui
