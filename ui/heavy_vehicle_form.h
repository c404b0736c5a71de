// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/report/annex_data.h"

#include <QWidget>

#include <vector>

class QComboBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QSpinBox;
class QToolButton;

namespace brakelab::ui {

/// The optional heavy-vehicle report data of ISO 15037-2 Annex A (general data) and Annex B
/// (test conditions), as a collapsible section of the inspection form. The editors are built from
/// the schema core::annexSections(); per-axle sections show one axle at a time (axle selector),
/// so the section stays as narrow as the rest of the form.
class HeavyVehicleForm : public QWidget
{
    Q_OBJECT

public:
    explicit HeavyVehicleForm(QWidget *parent = nullptr);

    core::AnnexData data() const;
    /// Shows data without emitting changed(); expands the section when anything is filled in.
    void setData(const core::AnnexData &data);

    bool isExpanded() const;
    void setExpanded(bool expanded);
    /// The editor of a field (axle fields: of the axle shown), for tests.
    QWidget *editor(const QString &key) const;
    QSpinBox *axleCountEdit() const { return m_axleCount; }
    QComboBox *axleEdit() const { return m_axle; }

signals:
    void changed();

protected:
    void changeEvent(QEvent *event) override;

private:
    struct Editor {
        const core::AnnexSection *section;
        const core::AnnexField *field;
        QWidget *widget;
        QLabel *label;
    };
    void retranslateUi();
    void showAxle(int index);
    void onEdited(const Editor &e);
    QJsonValue valueOf(const Editor &e) const;
    void setValueOf(const Editor &e, const QJsonValue &v);
    void updateAxleCount(int count);

    QToolButton *m_toggle;
    QWidget *m_body;
    std::vector<QGroupBox *> m_boxes;
    std::vector<Editor> m_editors;
    QSpinBox *m_axleCount;
    QComboBox *m_axle;
    QLabel *m_axleCountLabel, *m_axleLabel;
    core::AnnexData m_data;
    bool m_loading = false;
};

} // namespace brakelab::ui
