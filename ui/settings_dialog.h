// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/app_settings.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QTabWidget;
class QLineEdit;
class QSpinBox;
class QLabel;

namespace brakelab::ui {

/// Preferences: language, default preset, filtering, display units, base station, embedding,
/// archive folder; on a second page the measurement uncertainty (method, decision rule, the
/// receiver's calibration certificate).
class SettingsDialog : public QDialog
{
    Q_OBJECT

public:
    explicit SettingsDialog(const AppSettings &settings, QWidget *parent = nullptr);
    AppSettings settings() const;
    /// Opens on the page of the measurement uncertainty (the receiver's certificate).
    void showUncertaintyPage();

private:
    void validate();
    void buildUncertaintyPage(const AppSettings &s);
    void setBudget(const core::UncertaintyBudget &b);
    core::UncertaintyBudget budget() const;

    AppSettings m_settings;
    QComboBox *m_language, *m_preset, *m_filter, *m_speedUnit;
    QLineEdit *m_base, *m_archive, *m_server = nullptr, *m_key = nullptr;
    QSpinBox *m_embed;
    QLabel *m_baseError;
    QTabWidget *m_tabs;
    QComboBox *m_method, *m_rule;
    QSpinBox *m_trials;
    QDoubleSpinBox *m_speedMpe, *m_positionMpe, *m_headingMpe, *m_timeMpe, *m_pedalMin, *m_pedalMax;
    QCheckBox *m_noiseFromData;
    QDoubleSpinBox *m_noisePosition, *m_noiseUp, *m_noiseSpeed, *m_noiseHeading;
    QLabel *m_serverError = nullptr;
    QLabel *m_keyInfo = nullptr;
};

} // namespace brakelab::ui
