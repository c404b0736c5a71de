// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/report/session.h"

#include <QWidget>

class QComboBox;
class QDateTimeEdit;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QTabWidget;

namespace brakelab::ui {

class HeavyVehicleForm;
class PreparationFormWidget;

/// The inspection data of GB/T 44415-2024 Table A.1 (vehicle, test conditions) with the
/// relative humidity of 5.1.3, the GB 7258 preset (category, load, brake system for the t_r
/// limit) and the operator; on a page of its own the preparation of clause 6 and the site of
/// 5.2.1 / 5.2.3 (PreparationFormWidget). Values that enter the evaluation emit conditionsChanged() at once;
/// values outside GB/T 44415 5.1 (0-40 °C, wind <= 3 m/s, humidity <= 95 %) are flagged.
class InspectionFormWidget : public QWidget
{
    Q_OBJECT

public:
    explicit InspectionFormWidget(QWidget *parent = nullptr);

    core::InspectionForm form() const;
    /// Shows a form without emitting signals.
    void setForm(const core::InspectionForm &form);

    /// The environment findings currently flagged (ids of failed 5.1 checks).
    QStringList flaggedIds() const;

    // Editors, for tests.
    QDoubleSpinBox *laneWidthEdit() const { return m_laneWidth; }
    QDoubleSpinBox *vehicleLengthEdit() const { return m_length; }
    QDoubleSpinBox *vehicleWidthEdit() const { return m_width; }
    QDoubleSpinBox *temperatureEdit() const { return m_temperature; }
    QDoubleSpinBox *windEdit() const { return m_wind; }
    QDoubleSpinBox *humidityEdit() const { return m_humidity; }
    QDoubleSpinBox *nominalSpeedEdit() const { return m_nominalSpeed; }
    QComboBox *presetEdit() const { return m_preset; }
    QComboBox *brakeSystemEdit() const { return m_brakeSystem; }
    QLineEdit *plateEdit() const { return m_plate; }
    QDoubleSpinBox *transverseSlopeEdit() const { return m_transverse; }
    QDoubleSpinBox *antennaForwardEdit() const { return m_antennaForward; }
    QDoubleSpinBox *antennaLeftEdit() const { return m_antennaLeft; }
    HeavyVehicleForm *heavyVehicleForm() const { return m_heavy; }
    PreparationFormWidget *preparationForm() const { return m_preparation; }
    /// The pages: the vehicle and test conditions, then the preparation.
    QTabWidget *pages() const { return m_pages; }
    /// What starts a run (run_trigger.h): pedal switch, a channel of the log, the deceleration.
    QComboBox *triggerSourceEdit() const { return m_triggerSource; }
    QComboBox *triggerChannelEdit() const { return m_triggerChannel; }
    QDoubleSpinBox *triggerThresholdEdit() const { return m_triggerThreshold; }
    /// The channels the open logs have, offered for a trigger by channel.
    void setTriggerChannels(const QStringList &names);

signals:
    /// Any value changed (the session is modified).
    void formChanged();
    /// A value that enters the evaluation changed (vehicle size, antenna position, nominal speed,
    /// lane width, preset, brake system, the environment values the deviations list, the
    /// preparation answers and notes): re-evaluate.
    void conditionsChanged();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void updateFlags();
    void onConditionEdited();
    void onOtherEdited();

    QGroupBox *m_vehicleBox, *m_conditionsBox, *m_limitsBox;
    QFormLayout *m_vehicleForm, *m_conditionsForm, *m_limitsForm;
    QLineEdit *m_plate, *m_vin, *m_makeModel, *m_site, *m_operator;
    QComboBox *m_transmission, *m_preset, *m_brakeSystem;
    QDoubleSpinBox *m_length, *m_width, *m_temperature, *m_wind, *m_humidity, *m_nominalSpeed,
        *m_laneWidth, *m_transverse, *m_antennaForward, *m_antennaLeft;
    HeavyVehicleForm *m_heavy;
    PreparationFormWidget *m_preparation;
    QTabWidget *m_pages;
    QComboBox *m_triggerSource, *m_triggerChannel;
    QDoubleSpinBox *m_triggerThreshold;
    void updateTriggerEdits();
    QDateTimeEdit *m_time;
    QLabel *m_flags;
    bool m_loading = false;
};

} // namespace brakelab::ui
