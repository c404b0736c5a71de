// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/settings_dialog.h"

#include "core/analysis/limits.h"
#include "core/archive/archive_location.h"
#include "core/formats/log_reader.h"
#include "ui/labels.h"

#include <QComboBox>
#include <QDir>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace brakelab::ui {

SettingsDialog::SettingsDialog(const AppSettings &s, QWidget *parent)
    : QDialog(parent), m_settings(s)
{
    setWindowTitle(tr("Preferences"));
    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    layout->addLayout(form);

    m_language = new QComboBox(this);
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("中文（简体）"), QStringLiteral("zh_CN"));
    m_language->setCurrentIndex(std::max(0, m_language->findData(s.language)));
    form->addRow(tr("Language"), m_language);

    m_preset = new QComboBox(this);
    m_preset->addItem(tr("None (no verdict)"), QString());
    for (const core::LimitPreset &p : core::LimitTable::builtin().presets())
        m_preset->addItem(Labels::preset(p), p.id);
    m_preset->setCurrentIndex(std::max(0, m_preset->findData(s.defaultPreset)));
    form->addRow(tr("Default GB 7258 preset"), m_preset);

    m_filter = new QComboBox(this);
    m_filter->addItem(Labels::filterMode(core::FilterMode::Iso15037), QStringLiteral("iso15037"));
    m_filter->addItem(Labels::filterMode(core::FilterMode::None), QStringLiteral("none"));
    m_filter->setCurrentIndex(s.filter == core::FilterMode::None ? 1 : 0);
    form->addRow(tr("Filtering"), m_filter);

    m_speedUnit = new QComboBox(this);
    m_speedUnit->addItem(tr("km/h (as GB/T 44415)"), QStringLiteral("km/h"));
    m_speedUnit->addItem(tr("m/s"), QStringLiteral("m/s"));
    m_speedUnit->setCurrentIndex(s.speedUnit == SpeedUnit::Mps ? 1 : 0);
    form->addRow(tr("Speed unit"), m_speedUnit);

    m_base = new QLineEdit(this);
    m_base->setPlaceholderText(tr("latitude, longitude, ellipsoidal height (empty: from the log)"));
    if (s.base)
        m_base->setText(QStringLiteral("%1, %2, %3")
                            .arg(s.base->latDeg, 0, 'f', 9)
                            .arg(s.base->lonDeg, 0, 'f', 9)
                            .arg(s.base->heightM, 0, 'f', 3));
    form->addRow(tr("Base station"), m_base);
    m_baseError = new QLabel(this);
    m_baseError->setStyleSheet(QStringLiteral("color: #b00020;"));
    form->addRow(QString(), m_baseError);

    m_embed = new QSpinBox(this);
    m_embed->setRange(0, 4096);
    m_embed->setSuffix(tr(" MB"));
    m_embed->setValue(s.embedLimitMb);
    m_embed->setToolTip(tr("Logs up to this size are stored inside the session file; larger "
                           "ones are referenced by path and SHA-256."));
    form->addRow(tr("Embed logs in sessions up to"), m_embed);

    m_archive = new QLineEdit(s.archiveLocation, this);
    m_archive->setPlaceholderText(QDir::toNativeSeparators(archive::ArchiveLocation::defaultFolder()));
    m_archive->setToolTip(tr("The folder of the station archive (its database and the store of "
                             "logs and records). Empty: the folder shown. The environment "
                             "variable BRAKELAB_ARCHIVE takes precedence."));
    form->addRow(tr("Archive folder"), m_archive);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    connect(m_base, &QLineEdit::textChanged, this, &SettingsDialog::validate);
    connect(m_base, &QLineEdit::textChanged, this, [this, buttons] {
        buttons->button(QDialogButtonBox::Ok)->setEnabled(m_baseError->text().isEmpty());
    });
    validate();
}

void SettingsDialog::validate()
{
    const QString t = m_base->text().trimmed();
    m_baseError->setText(t.isEmpty() || core::formats::parseGeodeticOrigin(t)
                             ? QString()
                             : tr("Give latitude, longitude (degrees) and height (m), separated "
                                  "by commas."));
}

AppSettings SettingsDialog::settings() const
{
    AppSettings s = m_settings;
    s.language = m_language->currentData().toString();
    s.defaultPreset = m_preset->currentData().toString();
    s.filter = m_filter->currentData().toString() == QLatin1String("none")
        ? core::FilterMode::None : core::FilterMode::Iso15037;
    s.speedUnit = m_speedUnit->currentData().toString() == QLatin1String("m/s") ? SpeedUnit::Mps
                                                                                : SpeedUnit::Kmh;
    s.base = core::formats::parseGeodeticOrigin(m_base->text().trimmed());
    s.embedLimitMb = m_embed->value();
    s.archiveLocation = m_archive->text().trimmed();
    return s;
}

} // namespace brakelab::ui
