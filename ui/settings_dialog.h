// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/app_settings.h"

#include <QDialog>

class QComboBox;
class QLineEdit;
class QSpinBox;
class QLabel;

namespace brakelab::ui {

/// Preferences: language, default preset, filtering, display units, base station, embedding.
class SettingsDialog : public QDialog
{
    Q_OBJECT

public:
    explicit SettingsDialog(const AppSettings &settings, QWidget *parent = nullptr);
    AppSettings settings() const;

private:
    void validate();

    AppSettings m_settings;
    QComboBox *m_language, *m_preset, *m_filter, *m_speedUnit;
    QLineEdit *m_base, *m_archive;
    QSpinBox *m_embed;
    QLabel *m_baseError;
};

} // namespace brakelab::ui
