// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/settings_dialog.h"

#include "core/analysis/evaluation_options.h"
#include "core/analysis/limits.h"
#include "core/archive/archive_location.h"
#include "core/archive/server_address.h"
#include "core/archive/station_key.h"
#include "core/formats/log_reader.h"
#include "core/formats/receiver_profile.h"
#include "ui/archive/passphrase_dialog.h"
#include "ui/instruments_page.h"
#include "ui/labels.h"
#include "ui/language.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QTabWidget>
#include <QDir>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QListWidget>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace brakelab::ui {

/// The files of the connection to the station server, as the Archive page shows them.
struct TlsFiles {
    QString ca, cert, key;
};

namespace {

    /// A server address without the parameters the Archive page shows in fields of their own
    /// (sslrootcert, sslcert, sslkey, and the sslmode=verify-full that goes with the CA); their
    /// values into `files` (the first address that has them). Anything else: unchanged.
    QString withoutTls(const QString &text, TlsFiles *files)
    {
        if (!archive::ServerAddress::isServer(text))
            return text;
        auto a = archive::ServerAddress::parse(text);
        if (!a)
            return text;
        const QString ca = a->parameter(QStringLiteral("sslrootcert"));
        const QString cert = a->parameter(QStringLiteral("sslcert"));
        const QString key = a->parameter(QStringLiteral("sslkey"));
        if (ca.isEmpty() && cert.isEmpty() && key.isEmpty())
            return text;
        if (files->ca.isEmpty() && files->cert.isEmpty() && files->key.isEmpty())
            *files = { ca, cert, key };
        for (const char *name : { "sslrootcert", "sslcert", "sslkey" })
            a->setParameter(QLatin1String(name), QString());
        if (!ca.isEmpty() && a->parameter(QStringLiteral("sslmode")) == QLatin1String("verify-full"))
            a->setParameter(QStringLiteral("sslmode"), QString());
        return a->toString();
    }

    /// The address with the page's files as its parameters: the CA certificate with
    /// sslmode=verify-full (unless the address asks for verify-ca), the client certificate and
    /// key. An address that cannot be parsed, or no files: unchanged.
    QString withTls(const QString &text, const TlsFiles &files)
    {
        if (!archive::ServerAddress::isServer(text)
            || (files.ca.isEmpty() && files.cert.isEmpty() && files.key.isEmpty()))
            return text;
        auto a = archive::ServerAddress::parse(text);
        if (!a)
            return text;
        if (!files.ca.isEmpty()) {
            if (a->parameter(QStringLiteral("sslmode")) != QLatin1String("verify-ca"))
                a->setParameter(QStringLiteral("sslmode"), QStringLiteral("verify-full"));
            a->setParameter(QStringLiteral("sslrootcert"), QDir::fromNativeSeparators(files.ca));
        }
        a->setParameter(QStringLiteral("sslcert"), QDir::fromNativeSeparators(files.cert));
        a->setParameter(QStringLiteral("sslkey"), QDir::fromNativeSeparators(files.key));
        return a->toString();
    }

} // namespace

SettingsDialog::SettingsDialog(const AppSettings &s, QWidget *parent)
    : QDialog(parent), m_settings(s)
{
    setWindowTitle(tr("Preferences"));
    auto *layout = new QVBoxLayout(this);
    m_tabs = new QTabWidget(this);
    layout->addWidget(m_tabs);
    auto *general = new QWidget(m_tabs);
    auto *form = new QFormLayout(general);
    m_tabs->addTab(general, tr("General"));

    // What is in use: the system's language (no choice stored: the interface follows the
    // system), or one chosen. Each language is named in its own words.
    m_language = new QComboBox(this);
    m_language->addItem(tr("System (%1)").arg(Language::nativeName(Language::systemDefault())),
                        QString());
    for (const QString &code : Language::available())
        m_language->addItem(Language::nativeName(code), code);
    m_language->setCurrentIndex(std::max(0, m_language->findData(s.language)));
    form->addRow(tr("Language"), m_language);

    m_preset = new QComboBox(this);
    m_preset->addItem(tr("None (no verdict)"), QString());
    for (const core::LimitPreset &p : core::LimitTable::builtin().presets())
        m_preset->addItem(Labels::preset(p), p.id);
    m_preset->setCurrentIndex(std::max(0, m_preset->findData(s.defaultPreset)));
    form->addRow(tr("Default GB 7258 preset"), m_preset);

    m_filter = new QComboBox(this);
    for (core::FilterMode m : {core::FilterMode::Iso15037, core::FilterMode::None})
        m_filter->addItem(Labels::filterMode(m), core::filterModeKey(m));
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

    buildUncertaintyPage(s);
    m_profiles = s.receiverProfiles;
    buildReceiversPage();
    m_instruments = new InstrumentsPage(s.instrumentRegister, m_tabs);
    m_tabs->addTab(m_instruments, tr("Instruments"));
    buildArchivePage(s);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    connect(m_base, &QLineEdit::textChanged, this, &SettingsDialog::validate);
    for (QLineEdit *e : { m_base, m_server, m_archive, m_key, m_caFile, m_clientCert, m_clientKey })
        connect(e, &QLineEdit::textChanged, this, [this, buttons] {
            validate();
            buttons->button(QDialogButtonBox::Ok)->setEnabled(m_baseError->text().isEmpty()
                                                              && m_serverError->text().isEmpty());
        });
    validate();
}

namespace {

QDoubleSpinBox *spin(QWidget *parent, double max, int decimals, double step, const QString &suffix)
{
    auto *b = new QDoubleSpinBox(parent);
    b->setRange(0.0, max);
    b->setDecimals(decimals);
    b->setSingleStep(step);
    b->setSuffix(suffix);
    return b;
}

} // namespace

void SettingsDialog::buildUncertaintyPage(const AppSettings &s)
{
    // The receiver's calibration certificate and the evaluation of measurement uncertainty
    // (docs/uncertainty.md). Entered in the units of the certificate and of GB/T 44415 Table 1;
    // stored in SI.
    auto *page = new QWidget(m_tabs);
    auto *v = new QVBoxLayout(page);
    auto *top = new QFormLayout;
    v->addLayout(top);
    m_method = new QComboBox(page);
    const core::UncertaintyOptions &u = s.uncertainty;
    m_method->addItem(tr("Law of propagation (GUM, JJF 1059.1)"),
                      core::uncertaintyMethodKey(core::UncertaintyMethod::Gum));
    m_method->addItem(tr("Monte Carlo (JJF 1059.2)"),
                      core::uncertaintyMethodKey(core::UncertaintyMethod::MonteCarlo));
    m_method->addItem(tr("Not evaluated"),
                      core::uncertaintyMethodKey(core::UncertaintyMethod::None));
    m_method->setCurrentIndex(
        std::max(0, m_method->findData(core::uncertaintyMethodKey(u.method))));
    top->addRow(tr("Method"), m_method);
    m_trials = new QSpinBox(page);
    m_trials->setObjectName(QStringLiteral("trials"));
    // 0 is the adaptive procedure; 1 to 99 are raised to the least fixed number when the field
    // is left (core/analysis/evaluation_options.h).
    m_trials->setRange(0, int(core::kMaxMonteCarloTrials));
    m_trials->setSingleStep(10000);
    m_trials->setSpecialValueText(tr("adaptive (GUM-S1 7.9)"));
    m_trials->setValue(int(core::validMonteCarloTrials(u.trials) ? u.trials : 0));
    connect(m_trials, &QSpinBox::editingFinished, this, [this] {
        if (m_trials->value() > 0 && m_trials->value() < core::kMinMonteCarloTrials)
            m_trials->setValue(int(core::kMinMonteCarloTrials));
    });
    top->addRow(tr("Monte Carlo trials"), m_trials);
    m_rule = new QComboBox(page);
    m_rule->addItem(tr("Simple acceptance (shared risk)"),
                    core::decisionRuleKey(core::DecisionRule::Simple));
    m_rule->addItem(tr("Guard band w = U (conditional pass / fail)"),
                    core::decisionRuleKey(core::DecisionRule::Guarded));
    m_rule->setCurrentIndex(u.rule == core::DecisionRule::Guarded ? 1 : 0);
    m_rule->setToolTip(tr("ILAC-G8:09/2019: with simple acceptance the measured value is compared "
                          "with the limit; with the guard band a verdict is pass or fail only "
                          "when the whole interval ± U is on one side of the limit."));
    top->addRow(tr("Decision rule"), m_rule);

    auto *cert = new QGroupBox(tr("Receiver calibration certificate (maximum permissible errors)"), page);
    auto *cf = new QFormLayout(cert);
    m_speedMpe = spin(cert, 5.0, 3, 0.01, tr(" km/h"));
    m_positionMpe = spin(cert, 1000.0, 1, 1.0, tr(" mm"));
    m_headingMpe = spin(cert, 10.0, 2, 0.05, tr(" °"));
    m_timeMpe = spin(cert, 1000.0, 2, 0.5, tr(" µs"));
    m_pedalMin = spin(cert, 100.0, 2, 0.5, tr(" ms"));
    m_pedalMax = spin(cert, 100.0, 2, 0.5, tr(" ms"));
    cf->addRow(tr("Speed"), m_speedMpe);
    cf->addRow(tr("Position"), m_positionMpe);
    cf->addRow(tr("Heading"), m_headingMpe);
    cf->addRow(tr("Time"), m_timeMpe);
    auto *pedal = new QHBoxLayout;
    pedal->addWidget(m_pedalMin);
    pedal->addWidget(new QLabel(tr("to"), cert));
    pedal->addWidget(m_pedalMax);
    cf->addRow(tr("Pedal switch delay (5.4.2.3)"), pedal);
    v->addWidget(cert);

    auto *noise = new QGroupBox(tr("Receiver noise"), page);
    auto *nf = new QFormLayout(noise);
    m_noiseFromData = new QCheckBox(tr("Estimated from each run's own data"), noise);
    nf->addRow(m_noiseFromData);
    m_noisePosition = spin(noise, 1000.0, 1, 1.0, tr(" mm"));
    m_noiseUp = spin(noise, 1000.0, 1, 1.0, tr(" mm"));
    m_noiseSpeed = spin(noise, 5.0, 3, 0.01, tr(" km/h"));
    m_noiseHeading = spin(noise, 10.0, 2, 0.01, tr(" °"));
    nf->addRow(tr("Position σ per axis"), m_noisePosition);
    nf->addRow(tr("Height σ"), m_noiseUp);
    nf->addRow(tr("Speed σ"), m_noiseSpeed);
    nf->addRow(tr("Heading σ"), m_noiseHeading);
    v->addWidget(noise);
    // A group box's size hint ignores its title: make room for it (both languages).
    for (QGroupBox *g : { cert, noise })
        g->setMinimumWidth(g->fontMetrics().horizontalAdvance(g->title()) + 48);

    auto *defaults = new QPushButton(tr("Table 1 values"), page);
    defaults->setToolTip(tr("The maximum permissible errors of GB/T 44415-2024 Table 1 and the "
                            "pedal delay of 5.4.2.3; noise estimated from the data."));
    auto *row = new QHBoxLayout;
    row->addWidget(defaults);
    row->addStretch();
    v->addLayout(row);
    v->addStretch();
    m_tabs->addTab(page, tr("Measurement uncertainty"));

    setBudget(u.budget);
    connect(defaults, &QPushButton::clicked, this, [this] { setBudget(core::UncertaintyBudget()); });
    connect(m_noiseFromData, &QCheckBox::toggled, this, [this](bool fromData) {
        for (QWidget *w : { static_cast<QWidget *>(m_noisePosition), static_cast<QWidget *>(m_noiseUp),
                            static_cast<QWidget *>(m_noiseSpeed), static_cast<QWidget *>(m_noiseHeading) })
            w->setEnabled(!fromData);
    });
    connect(m_method, &QComboBox::currentIndexChanged, this, [this] {
        m_trials->setEnabled(method() == core::UncertaintyMethod::MonteCarlo);
    });
    m_trials->setEnabled(u.method == core::UncertaintyMethod::MonteCarlo);
    m_noisePosition->setEnabled(!u.budget.noiseFromData);
    m_noiseUp->setEnabled(!u.budget.noiseFromData);
    m_noiseSpeed->setEnabled(!u.budget.noiseFromData);
    m_noiseHeading->setEnabled(!u.budget.noiseFromData);
}

core::UncertaintyMethod SettingsDialog::method() const
{
    return core::parseUncertaintyMethod(m_method->currentData().toString())
        .value_or(core::UncertaintyMethod::Gum);
}

void SettingsDialog::setBudget(const core::UncertaintyBudget &b)
{
    m_speedMpe->setValue(b.speedMpeMps * 3.6);
    m_positionMpe->setValue(b.positionMpeM * 1000.0);
    m_headingMpe->setValue(b.headingMpeDeg);
    m_timeMpe->setValue(b.timeMpeS * 1e6);
    m_pedalMin->setValue(b.pedalDelayMinS * 1000.0);
    m_pedalMax->setValue(b.pedalDelayMaxS * 1000.0);
    m_noiseFromData->setChecked(b.noiseFromData);
    m_noisePosition->setValue(b.noisePositionM * 1000.0);
    m_noiseUp->setValue(b.noiseUpM * 1000.0);
    m_noiseSpeed->setValue(b.noiseSpeedMps * 3.6);
    m_noiseHeading->setValue(b.noiseHeadingDeg);
}

core::UncertaintyBudget SettingsDialog::budget() const
{
    core::UncertaintyBudget b;
    b.speedMpeMps = m_speedMpe->value() / 3.6;
    b.positionMpeM = m_positionMpe->value() / 1000.0;
    b.headingMpeDeg = m_headingMpe->value();
    b.timeMpeS = m_timeMpe->value() * 1e-6;
    b.pedalDelayMinS = std::min(m_pedalMin->value(), m_pedalMax->value()) / 1000.0;
    b.pedalDelayMaxS = std::max(m_pedalMin->value(), m_pedalMax->value()) / 1000.0;
    b.noiseFromData = m_noiseFromData->isChecked();
    b.noisePositionM = m_noisePosition->value() / 1000.0;
    b.noiseUpM = m_noiseUp->value() / 1000.0;
    b.noiseSpeedMps = m_noiseSpeed->value() / 3.6;
    b.noiseHeadingDeg = m_noiseHeading->value();
    return b;
}

void SettingsDialog::showUncertaintyPage()
{
    m_tabs->setCurrentIndex(1);
}

void SettingsDialog::buildReceiversPage()
{
    // Receivers described as data (docs/receiver-profile.md): the station's own sentences
    // (a brake box's pedal sentence, a receiver's proprietary output) read through profiles.
    auto *page = new QWidget(m_tabs);
    auto *v = new QVBoxLayout(page);
    auto *intro = new QLabel(tr("A receiver profile tells BrakeLab how to read a sentence of the "
                                "station's own instrument: which field holds the pedal event's "
                                "time, and optionally position, speed, heading and fix quality. "
                                "The profiles listed here are used whenever a log is opened and "
                                "while recording live."),
                             page);
    intro->setWordWrap(true);
    v->addWidget(intro);
    m_profileList = new QListWidget(page);
    m_profileList->setMinimumHeight(m_profileList->fontMetrics().height() * 6);
    v->addWidget(m_profileList, 1);
    m_profileError = new QLabel(page);
    m_profileError->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_profileError->setWordWrap(true);
    v->addWidget(m_profileError);
    auto *row = new QHBoxLayout;
    auto *import = new QPushButton(tr("Import…"), page);
    import->setToolTip(tr("Add a receiver profile (a JSON file, docs/receiver-profile.md); it is "
                          "kept in this station's settings."));
    m_removeProfile = new QPushButton(tr("Remove"), page);
    row->addWidget(import);
    row->addWidget(m_removeProfile);
    row->addStretch();
    v->addLayout(row);
    m_tabs->addTab(page, tr("Receivers"));
    connect(import, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Import receiver profile"), QString(), tr("Receiver profiles (*.json)"));
        if (!path.isEmpty())
            importReceiverProfile(path);
    });
    connect(m_removeProfile, &QPushButton::clicked, this,
            [this] { removeReceiverProfile(m_profileList->currentRow()); });
    connect(m_profileList, &QListWidget::currentRowChanged, this,
            [this](int r) { m_removeProfile->setEnabled(r >= 0); });
    refreshReceivers();
}

void SettingsDialog::buildArchivePage(const AppSettings &s)
{
    auto *page = new QWidget(m_tabs);
    auto *v = new QVBoxLayout(page);
    auto *af = new QFormLayout;
    v->addLayout(af);
    m_archive = new QLineEdit(s.archiveLocation, page);
    m_archive->setPlaceholderText(QDir::toNativeSeparators(archive::ArchiveLocation::defaultFolder()));
    m_archive->setToolTip(tr("The folder of the station archive (its database and the store of "
                             "logs and records), or the station's archive server as "
                             "postgresql://LOGIN@HOST:PORT/DATABASE. Empty: the folder shown. The "
                             "environment variable BRAKELAB_ARCHIVE takes precedence."));
    af->addRow(tr("Archive folder or server"), m_archive);
    m_server = new QLineEdit(s.archiveServer, page);
    m_server->setPlaceholderText(QStringLiteral("postgresql://LOGIN@HOST:5432/DATABASE"));
    m_server->setToolTip(tr("The station's archive server that this computer's archive folder is "
                            "uploaded to with Sync in the Archive window. The password is not "
                            "kept here: BrakeLab asks for it (or finds it in ~/.pgpass)."));
    af->addRow(tr("Station server for sync"), m_server);
    m_key = new QLineEdit(s.archiveKey, page);
    m_key->setPlaceholderText(tr("none: tests are archived unsigned"));
    m_key->setToolTip(tr("The station's key file (made with 'brakelab-cli keygen -o FILE'): "
                         "every test saved to the archive is signed with it. It must be readable "
                         "by its owner only."));
    af->addRow(tr("Station key file"), m_key);
    m_keyInfo = new QLabel(page);
    m_keyInfo->setWordWrap(true);
    // Protect a key of the earlier, unencrypted kind, or change the passphrase of a protected
    // one (docs/archive.md, "The station key at rest").
    m_keyPassphrase = new QPushButton(page);
    m_keyPassphrase->setVisible(false);
    connect(m_keyPassphrase, &QPushButton::clicked, this, [this] {
        const QString path = m_key->text().trimmed();
        PassphraseDialog dlg(archive::StationKey::isProtected(path)
                                 ? PassphraseDialog::Mode::Change
                                 : PassphraseDialog::Mode::Protect,
                             path, this);
        dlg.exec();
        validate();
    });
    {
        auto *row = new QHBoxLayout;
        row->setContentsMargins(0, 0, 0, 0);
        row->addWidget(m_keyInfo, 1);
        row->addWidget(m_keyPassphrase, 0, Qt::AlignTop);
        af->addRow(QString(), row);
    }
    m_serverError = new QLabel(page);
    m_serverError->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_serverError->setWordWrap(true);
    af->addRow(QString(), m_serverError);


    // The connection to the station server (docs/archive.md, "The connection to the server"):
    // three files, kept as parameters of the server addresses (ISO/IEC 17025:2017 7.11.3).
    TlsFiles files;
    const QString archiveShown = withoutTls(m_archive->text(), &files);
    const QString serverShown = withoutTls(m_server->text(), &files);
    m_archive->setText(archiveShown);
    m_server->setText(serverShown);
    auto *box = new QGroupBox(tr("Connection to the station server"), page);
    auto *bf = new QFormLayout(box);
    auto fileRow = [&](const QString &label, const QString &value, const QString &title,
                       const QString &filter, const QString &tip) {
        auto *edit = new QLineEdit(value, box);
        edit->setToolTip(tip);
        edit->setClearButtonEnabled(true);
        auto *choose = new QPushButton(tr("Choose…"), box);
        auto *row = new QHBoxLayout;
        row->addWidget(edit, 1);
        row->addWidget(choose);
        bf->addRow(label, row);
        connect(choose, &QPushButton::clicked, this, [this, edit, title, filter] {
            const QString path = QFileDialog::getOpenFileName(this, title, edit->text(), filter);
            if (!path.isEmpty())
                edit->setText(QDir::toNativeSeparators(path));
        });
        return edit;
    };
    const QString certificates = tr("Certificates (*.crt *.pem);;All files (*)");
    m_caFile = fileRow(tr("Station's CA certificate"), files.ca, tr("The station's CA certificate"),
                       certificates,
                       tr("The certificate of the station's own certificate authority "
                          "(sslrootcert): the server must show a certificate it signed, for the "
                          "host name of the address."));
    m_clientCert = fileRow(tr("This computer's certificate"), files.cert,
                           tr("This computer's certificate"), certificates,
                           tr("A certificate the station issued to this computer's login "
                              "(sslcert); optional."));
    m_clientKey = fileRow(tr("Its key"), files.key, tr("The key of this computer's certificate"),
                          tr("Keys (*.key *.pem);;All files (*)"),
                          tr("The private key of that certificate (sslkey), readable by its "
                             "owner only."));
    m_caFile->setObjectName(QStringLiteral("sslrootcert"));
    m_clientCert->setObjectName(QStringLiteral("sslcert"));
    m_clientKey->setObjectName(QStringLiteral("sslkey"));
    auto *explain = new QLabel(
        tr("The station's CA certificate protects against a machine that pretends to be the "
           "station's server (on the Wi-Fi of the test track, say): BrakeLab connects only to the "
           "server whose certificate the station signed, and the connection is encrypted, so "
           "nobody on the network reads the password or the tests, or changes them on the way. "
           "A server on another computer is not connected to without it. This computer's "
           "certificate and its key log in instead of a password; whoever copies the key can "
           "log in as this computer, so it must be readable by you only. A server on this "
           "computer needs none of them."),
        box);
    explain->setWordWrap(true);
    bf->addRow(explain);
    m_tlsProblem = new QLabel(box);
    m_tlsProblem->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_tlsProblem->setWordWrap(true);
    bf->addRow(m_tlsProblem);
    v->addWidget(box);
    v->addStretch();
    m_tabs->addTab(page, tr("Archive"));
}

void SettingsDialog::refreshReceivers()
{
    m_profileList->clear();
    for (const QString &json : m_profiles) {
        const auto p = core::formats::parseReceiverProfile(json.toUtf8());
        if (!p) {
            m_profileList->addItem(tr("(a profile this version cannot read)"));
            continue;
        }
        QStringList tags;
        for (const core::formats::ProfileSentence &s : p->sentences)
            tags.append(s.tag);
        QString who = p->vendor;
        if (!p->model.isEmpty())
            who += (who.isEmpty() ? QString() : QStringLiteral(" ")) + p->model;
        const QString text = who.isEmpty()
            ? tr("%1 — sentences %2").arg(p->name, tags.join(tr(", ")))
            : tr("%1 (%2) — sentences %3").arg(p->name, who, tags.join(tr(", ")));
        m_profileList->addItem(text);
        m_profileList->item(m_profileList->count() - 1)->setData(Qt::UserRole, p->name);
    }
    m_removeProfile->setEnabled(m_profileList->currentRow() >= 0);
}

void SettingsDialog::showReceiversPage()
{
    m_tabs->setCurrentIndex(2);
}

void SettingsDialog::showArchivePage()
{
    m_tabs->setCurrentIndex(m_tabs->count() - 1);
}

void SettingsDialog::showInstrumentsPage()
{
    m_tabs->setCurrentWidget(m_instruments);
}

bool SettingsDialog::importReceiverProfile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        m_profileError->setText(tr("%1 cannot be read: %2")
                                    .arg(QDir::toNativeSeparators(path), f.errorString()));
        return false;
    }
    const QByteArray json = f.readAll();
    const auto p = core::formats::parseReceiverProfile(json);
    if (!p) {
        m_profileError->setText(
            tr("%1: %2").arg(QFileInfo(path).fileName(), Labels::errorDetail(p.error())));
        return false;
    }
    m_profileError->clear();
    // A profile of the same name replaces the one imported before.
    for (int i = 0; i < m_profiles.size(); ++i) {
        const auto old = core::formats::parseReceiverProfile(m_profiles[i].toUtf8());
        if (old && old->name == p->name) {
            m_profiles.removeAt(i);
            break;
        }
    }
    m_profiles.append(QString::fromUtf8(json));
    refreshReceivers();
    m_profileList->setCurrentRow(m_profileList->count() - 1);
    return true;
}

QString SettingsDialog::importError() const
{
    return m_profileError->text();
}

QStringList SettingsDialog::receiverProfileNames() const
{
    QStringList names;
    for (int i = 0; i < m_profileList->count(); ++i)
        names.append(m_profileList->item(i)->data(Qt::UserRole).toString());
    return names;
}

void SettingsDialog::removeReceiverProfile(int row)
{
    if (row < 0 || row >= m_profiles.size())
        return;
    m_profiles.removeAt(row);
    refreshReceivers();
}

void SettingsDialog::validate()
{
    const QString t = m_base->text().trimmed();
    m_baseError->setText(t.isEmpty() || core::formats::parseGeodeticOrigin(t)
                             ? QString()
                             : tr("Give latitude, longitude (degrees) and height (m), separated "
                                  "by commas."));
    // A server address must be complete and hold no password.
    QString serverProblem;
    for (const QString &text : { m_archive->text().trimmed(), m_server->text().trimmed() }) {
        if (!archive::ServerAddress::isServer(text))
            continue;
        auto a = archive::ServerAddress::parse(text);
        if (!a && a.error().message == core::MessageCode::ArchiveAddressParameter)
            serverProblem = Labels::message(a.error().message, a.error().args);
        else if (!a && a.error().detail.contains(QLatin1String("password")))
            serverProblem = tr("Do not write the password into the address: BrakeLab asks for it "
                               "when the server wants it.");
        else if (!a)
            serverProblem = tr("Write the server as postgresql://LOGIN@HOST:PORT/DATABASE.");
    }
    if (!m_server->text().trimmed().isEmpty() && !archive::ServerAddress::isServer(m_server->text()))
        serverProblem = tr("Write the server as postgresql://LOGIN@HOST:PORT/DATABASE.");
    m_serverError->setText(serverProblem);
    // The connection's rules, as BrakeLab will check them before connecting (not blocking: a
    // certificate on a stick not mounted yet, say).
    QString tlsProblem;
    if (serverProblem.isEmpty())
        for (const QLineEdit *e : { m_archive, m_server }) {
            auto a = archive::ServerAddress::parse(withTls(e->text().trimmed(), tlsFiles()));
            if (!a)
                continue;
            if (auto problem = a->checkSecurity()) {
                tlsProblem = Labels::message(problem->message, problem->args);
                break;
            }
        }
    m_tlsProblem->setText(tlsProblem);
    // The key file: its fingerprint and whether a passphrase protects it, or why it cannot be
    // used (not blocking: it may be fixed).
    const QString keyPath = m_key->text().trimmed();
    m_keyPassphrase->setVisible(false);
    if (keyPath.isEmpty()) {
        m_keyInfo->clear();
    } else if (auto k = archive::StationKey::inspect(keyPath)) {
        m_keyInfo->setStyleSheet(k->isProtected ? QString() : QStringLiteral("color: #8a5a00;"));
        m_keyInfo->setText(k->isProtected
                               ? tr("Fingerprint %1. Protected by a passphrase.")
                                     .arg(k->fingerprint)
                               : tr("Fingerprint %1. Stored without a passphrase: whoever copies "
                                    "the file can seal records.")
                                     .arg(k->fingerprint));
        m_keyPassphrase->setText(k->isProtected ? tr("Change passphrase…")
                                                : tr("Protect with a passphrase…"));
        m_keyPassphrase->setVisible(true);
    } else {
        m_keyInfo->setStyleSheet(QStringLiteral("color: #b00020;"));
        m_keyInfo->setText(Labels::message(k.error().message, k.error().args));
    }
}

QString SettingsDialog::stationKeyInfo() const
{
    return m_keyInfo->text();
}

TlsFiles SettingsDialog::tlsFiles() const
{
    return { m_caFile->text().trimmed(), m_clientCert->text().trimmed(),
             m_clientKey->text().trimmed() };
}

AppSettings SettingsDialog::settings() const
{
    AppSettings s = m_settings;
    s.language = m_language->currentData().toString();
    s.defaultPreset = m_preset->currentData().toString();
    s.filter = core::parseFilterMode(m_filter->currentData().toString())
                   .value_or(core::FilterMode::Iso15037);
    s.speedUnit = m_speedUnit->currentData().toString() == QLatin1String("m/s") ? SpeedUnit::Mps
                                                                                : SpeedUnit::Kmh;
    s.base = core::formats::parseGeodeticOrigin(m_base->text().trimmed());
    s.embedLimitMb = m_embed->value();
    s.archiveLocation = withTls(m_archive->text().trimmed(), tlsFiles());
    s.uncertainty.method = method();
    s.uncertainty.rule = core::parseDecisionRule(m_rule->currentData().toString())
                             .value_or(core::DecisionRule::Simple);
    s.uncertainty.trials = m_trials->value();
    if (!core::validMonteCarloTrials(s.uncertainty.trials))
        s.uncertainty.trials = core::kMinMonteCarloTrials; // 1 to 99, typed and not left
    s.uncertainty.budget = budget();
    s.archiveServer = withTls(m_server->text().trimmed(), tlsFiles());
    s.archiveKey = m_key->text().trimmed();
    s.receiverProfiles = m_profiles;
    s.instrumentRegister = m_instruments->registerJson();
    return s;
}

} // namespace brakelab::ui
