// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/heavy_vehicle_form.h"
#include "core/report/text_limits.h"

#include "ui/language.h"

#include <QComboBox>
#include <QDoubleValidator>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace brakelab::ui {

namespace {

bool zh()
{
    return Language::current() == QLatin1String("zh_CN");
}

QString fieldLabel(const core::AnnexField &f)
{
    QString text = QString::fromUtf8(zh() ? f.labelZh : f.labelEn);
    if (*f.unit)
        text += QStringLiteral(" (%1)").arg(QString::fromUtf8(f.unit));
    return text;
}

} // namespace

HeavyVehicleForm::HeavyVehicleForm(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_toggle = new QToolButton(this);
    m_toggle->setCheckable(true);
    m_toggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_toggle->setArrowType(Qt::RightArrow);
    m_toggle->setAutoRaise(true);
    m_toggle->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    layout->addWidget(m_toggle);
    m_body = new QWidget(this);
    auto *body = new QVBoxLayout(m_body);
    body->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_body);

    // Axle count and the axle shown (per-axle sections).
    auto *axleRow = new QWidget(m_body);
    auto *axleLayout = new QHBoxLayout(axleRow);
    axleLayout->setContentsMargins(6, 0, 6, 0);
    m_axleCountLabel = new QLabel(axleRow);
    m_axleCount = new QSpinBox(axleRow);
    m_axleCount->setRange(0, core::kMaxAnnexAxles);
    m_axleLabel = new QLabel(axleRow);
    m_axle = new QComboBox(axleRow);
    axleLayout->addWidget(m_axleCountLabel);
    axleLayout->addWidget(m_axleCount);
    axleLayout->addWidget(m_axleLabel);
    axleLayout->addWidget(m_axle, 1);

    bool axleRowPlaced = false;
    for (const core::AnnexSection &s : core::annexSections()) {
        if (s.perAxle && !axleRowPlaced) {
            body->addWidget(axleRow);
            axleRowPlaced = true;
        }
        auto *box = new QGroupBox(m_body);
        auto *form = new QFormLayout(box);
        form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        // Labels above their fields: the draft's labels are long and the form column is narrow.
        form->setRowWrapPolicy(QFormLayout::WrapAllRows);
        form->setContentsMargins(6, 4, 6, 4);
        form->setVerticalSpacing(3);
        for (const core::AnnexField &f : s.fields) {
            QWidget *w = nullptr;
            switch (f.kind) {
            case core::AnnexFieldKind::Text: {
                auto *e = new QLineEdit(box);
                e->setMaxLength(core::kMaxNestedTextLength); // docs/archive.md, "Limits"
                w = e;
                break;
            }
            case core::AnnexFieldKind::Number: {
                auto *e = new QLineEdit(box);
                auto *v = new QDoubleValidator(e);
                v->setLocale(QLocale::c());
                v->setNotation(QDoubleValidator::StandardNotation);
                e->setValidator(v);
                w = e;
                break;
            }
            case core::AnnexFieldKind::YesNo: {
                auto *c = new QComboBox(box);
                c->addItems({QString(), QString(), QString()});
                w = c;
                break;
            }
            }
            auto *label = new QLabel(box);
            label->setWordWrap(true);
            form->addRow(label, w);
            m_editors.push_back({&s, &f, w, label});
        }
        body->addWidget(box);
        m_boxes.push_back(box);
    }
    for (const Editor &e : m_editors) {
        if (auto *l = qobject_cast<QLineEdit *>(e.widget))
            connect(l, &QLineEdit::textEdited, this, [this, e] { onEdited(e); });
        else if (auto *c = qobject_cast<QComboBox *>(e.widget))
            connect(c, &QComboBox::currentIndexChanged, this, [this, e] { onEdited(e); });
    }
    connect(m_toggle, &QToolButton::toggled, this, &HeavyVehicleForm::setExpanded);
    connect(m_axleCount, &QSpinBox::valueChanged, this, [this](int n) {
        if (m_loading)
            return;
        updateAxleCount(n);
        emit changed();
    });
    connect(m_axle, &QComboBox::currentIndexChanged, this, &HeavyVehicleForm::showAxle);
    setExpanded(false);
    updateAxleCount(0);
    retranslateUi();
}

bool HeavyVehicleForm::isExpanded() const
{
    return m_body->isVisibleTo(this);
}

void HeavyVehicleForm::setExpanded(bool expanded)
{
    m_body->setVisible(expanded);
    m_toggle->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
    if (m_toggle->isChecked() != expanded) {
        const QSignalBlocker block(m_toggle);
        m_toggle->setChecked(expanded);
    }
}

void HeavyVehicleForm::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void HeavyVehicleForm::retranslateUi()
{
    const bool was = m_loading;
    m_loading = true;
    m_toggle->setText(tr("Heavy-vehicle data (ISO 15037-2 Annex A and B, optional)"));
    m_toggle->setToolTip(tr("Printed as extra pages of the record when filled in"));
    m_axleCountLabel->setText(tr("Axles"));
    m_axleLabel->setText(tr("Shown"));
    std::size_t i = 0;
    for (const core::AnnexSection &s : core::annexSections()) {
        QString title = QString::fromUtf8(zh() ? s.titleZh : s.titleEn);
        title += s.testConditions ? tr(" (Annex B)") : tr(" (Annex A)");
        if (s.perAxle)
            title += QStringLiteral(" — ") + tr("axle %1").arg(m_axle->currentIndex() + 1);
        m_boxes[i++]->setTitle(title);
    }
    for (const Editor &e : m_editors) {
        e.label->setText(fieldLabel(*e.field));
        if (auto *c = qobject_cast<QComboBox *>(e.widget)) {
            c->setItemText(0, tr("not given"));
            c->setItemText(1, tr("Yes"));
            c->setItemText(2, tr("No"));
        }
    }
    for (int k = 0; k < m_axle->count(); ++k)
        m_axle->setItemText(k, tr("Axle %1").arg(k + 1));
    m_loading = was;
}

void HeavyVehicleForm::updateAxleCount(int count)
{
    const bool was = m_loading;
    m_loading = true;
    while (m_data.axles.size() < count)
        m_data.axles.append(QJsonObject());
    while (m_data.axles.size() > count)
        m_data.axles.removeLast();
    const int shown = m_axle->currentIndex();
    m_axle->clear();
    for (int k = 0; k < count; ++k)
        m_axle->addItem(tr("Axle %1").arg(k + 1));
    m_axle->setCurrentIndex(count == 0 ? -1 : std::clamp(shown, 0, count - 1));
    m_loading = was;
    showAxle(m_axle->currentIndex());
}

void HeavyVehicleForm::showAxle(int index)
{
    const bool was = m_loading;
    m_loading = true;
    const QJsonObject axle = index >= 0 && index < m_data.axles.size()
        ? m_data.axles.at(index).toObject() : QJsonObject();
    for (std::size_t i = 0; i < m_boxes.size(); ++i)
        if (core::annexSections()[i].perAxle)
            m_boxes[i]->setEnabled(index >= 0);
    for (const Editor &e : m_editors)
        if (e.section->perAxle)
            setValueOf(e, axle.value(QLatin1String(e.field->key)));
    m_loading = was;
    retranslateUi();
}

QJsonValue HeavyVehicleForm::valueOf(const Editor &e) const
{
    if (auto *c = qobject_cast<QComboBox *>(e.widget))
        return c->currentIndex() == 1 ? QJsonValue(true)
            : c->currentIndex() == 2  ? QJsonValue(false)
                                      : QJsonValue(QJsonValue::Null);
    const QString text = qobject_cast<QLineEdit *>(e.widget)->text().trimmed();
    if (text.isEmpty())
        return QJsonValue(QJsonValue::Null);
    if (e.field->kind == core::AnnexFieldKind::Number) {
        bool ok = false;
        const double v = QLocale::c().toDouble(text, &ok);
        return ok ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
    }
    return text;
}

void HeavyVehicleForm::setValueOf(const Editor &e, const QJsonValue &v)
{
    if (auto *c = qobject_cast<QComboBox *>(e.widget)) {
        c->setCurrentIndex(v.isBool() ? (v.toBool() ? 1 : 2) : 0);
        return;
    }
    auto *l = qobject_cast<QLineEdit *>(e.widget);
    if (v.isDouble())
        l->setText(QString::number(v.toDouble(), 'g', 10));
    else
        l->setText(v.toString());
}

void HeavyVehicleForm::onEdited(const Editor &e)
{
    if (m_loading)
        return;
    const QJsonValue v = valueOf(e);
    const QLatin1String key(e.field->key);
    if (e.section->perAxle) {
        const int i = m_axle->currentIndex();
        if (i < 0 || i >= m_data.axles.size())
            return;
        QJsonObject axle = m_data.axles.at(i).toObject();
        if (v.isNull())
            axle.remove(key);
        else
            axle[key] = v;
        m_data.axles[i] = axle;
    } else if (v.isNull()) {
        m_data.values.remove(key);
    } else {
        m_data.values[key] = v;
    }
    emit changed();
}

core::AnnexData HeavyVehicleForm::data() const
{
    core::AnnexData d;
    d.values = m_data.values;
    d.axles = m_data.axles;
    return d;
}

void HeavyVehicleForm::setData(const core::AnnexData &data)
{
    m_loading = true;
    m_data = data;
    m_axleCount->setValue(int(data.axles.size()));
    for (const Editor &e : m_editors)
        if (!e.section->perAxle)
            setValueOf(e, data.values.value(QLatin1String(e.field->key)));
    m_loading = false;
    updateAxleCount(int(data.axles.size()));
    if (!data.isEmpty())
        setExpanded(true);
}

QWidget *HeavyVehicleForm::editor(const QString &key) const
{
    for (const Editor &e : m_editors)
        if (key == QLatin1String(e.field->key))
            return e.widget;
    return nullptr;
}

} // namespace brakelab::ui
