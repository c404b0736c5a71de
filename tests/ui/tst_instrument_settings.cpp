// SPDX-License-Identifier: GPL-3.0-or-later
// Preferences > Instruments: the station's instrument register (ISO/IEC 17025 6.4) added, edited,
// retired, imported and exported through the page and its dialog, kept in the settings as the
// register file's JSON; the status of each certificate on a given day; an import that the register
// reader refuses names the key (in the interface's language); every text fits in both languages.
// With BRAKELAB_SHOT_DIR set, the page and the dialog are saved as PNG for review.
#include "core/model/instruments.h"
#include "layout_audit.h"
#include "ui/app_settings.h"
#include "ui/fonts.h"
#include "ui/instruments_page.h"
#include "ui/language.h"
#include "ui/settings_dialog.h"

#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace brakelab;
using core::Instrument;
using core::InstrumentRole;

namespace {

QString write(const QTemporaryDir &dir, const char *name, const QByteArray &bytes)
{
    QFile f(dir.filePath(QString::fromLatin1(name)));
    f.open(QIODevice::WriteOnly);
    f.write(bytes);
    return f.fileName();
}

/// The register file of docs/report.md, as a station would write it by hand.
const QByteArray kRegisterFile = R"({"instruments": [
  {"role": "receiver", "vendor": "Hi-Target", "model": "V200", "serial": "RX-2041",
   "firmware": "3.1", "constellations": ["GPS", "BDS"], "frequencies": ["L1", "L5", "B1I", "B3I"],
   "certificate": "JL-2026-0301", "laboratory": "NIM Guangzhou", "calibrated": "2026-03-01",
   "valid_until": "2027-02-28",
   "mpe": {"time_s": 1e-6, "speed_kmh": 0.1, "position_m": 0.02, "heading_deg": 0.2}},
  {"role": "pedal_switch", "model": "PS-10", "serial": "PS-77", "certificate": "JL-2025-1102",
   "valid_until": "2026-06-20", "trigger_force_n": 8, "delay_ms": 3},
  {"role": "force_meter", "model": "FM-500", "serial": "FM-5", "mpe": {"force_n": 3}},
  {"role": "base_station", "model": "B1", "serial": "BS-1", "certificate": "JL-2024-0001",
   "valid_until": "2026-05-31"}
]})";

void settle()
{
    for (int i = 0; i < 4; ++i) {
        QCoreApplication::processEvents();
        QTest::qWait(20);
    }
}

QString cell(const ui::InstrumentsPage &page, int row, int col)
{
    return page.table()->item(row, col)->text();
}

} // namespace

class TstInstrumentSettings : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BrakeLabTestInstruments"));
        QSettings().clear();
        ui::Fonts::install();
        QVERIFY(m_dir.isValid());
    }
    void cleanupTestCase() { ui::Language::set(QStringLiteral("en")); }

    void dialogEntersEveryField()
    {
        ui::Language::set(QStringLiteral("en"));
        ui::InstrumentDialog d(Instrument(), {QStringLiteral("RX-1")});
        // No serial yet: OK is disabled and the dialog says why.
        QVERIFY(!d.problem().isEmpty());
        d.roleEdit()->setCurrentIndex(d.roleEdit()->findData(QStringLiteral("receiver")));
        d.textEdit("vendor")->setText(QStringLiteral("Hi-Target"));
        d.textEdit("model")->setText(QStringLiteral("V200"));
        d.textEdit("serial")->setText(QStringLiteral("RX-1"));
        // Another instrument in service has this serial (InstrumentRegister::fromJson refuses it).
        QVERIFY2(d.problem().contains(QLatin1String("RX-1")), qPrintable(d.problem()));
        QVERIFY(!d.instrument());
        d.textEdit("serial")->setText(QStringLiteral("RX-2"));
        QVERIFY2(d.problem().isEmpty(), qPrintable(d.problem()));
        d.textEdit("constellations")->setText(QStringLiteral("GPS, BDS;GLO"));
        d.textEdit("frequencies")->setText(QStringLiteral("L1 B1I"));
        d.textEdit("certificate")->setText(QStringLiteral("JL-2026-0301"));
        d.textEdit("laboratory")->setText(QStringLiteral("NIM"));
        d.dateEdit("calibrated")->setDate(QDate(2026, 3, 1));
        d.dateEdit("valid_until")->setDate(QDate(2027, 2, 28));
        d.numberEdit("time_s")->setValue(0.5);      // µs
        d.numberEdit("speed_kmh")->setValue(0.1);   // km/h
        d.numberEdit("position_m")->setValue(20.0); // mm
        d.numberEdit("heading_deg")->setValue(0.2);
        d.numberEdit("trigger_force_n")->setValue(0.0); // 0 is a value, not "not given"
        d.numberEdit("delay_ms")->setValue(3.0);
        d.textEdit("notes")->setText(QStringLiteral("on the roof rack"));
        QVERIFY2(d.problem().isEmpty(), qPrintable(d.problem()));
        const core::Result<Instrument> i = d.instrument();
        QVERIFY(i);
        QCOMPARE(i->role, InstrumentRole::Receiver);
        QCOMPARE(i->serial, QStringLiteral("RX-2"));
        QCOMPARE(i->constellations,
                 (QStringList{QStringLiteral("GPS"), QStringLiteral("BDS"), QStringLiteral("GLO")}));
        QCOMPARE(i->frequencies, (QStringList{QStringLiteral("L1"), QStringLiteral("B1I")}));
        QCOMPARE(i->calibrated, QDate(2026, 3, 1));
        QCOMPARE(i->validUntil, QDate(2027, 2, 28));
        QCOMPARE(i->mpe.timeS, 5e-7);
        QCOMPARE(i->mpe.speedMps, 0.1 / 3.6);
        QCOMPARE(i->mpe.positionM, 0.02);
        QCOMPARE(i->mpe.headingDeg, 0.2);
        QVERIFY(std::isnan(i->mpe.forceN)); // left "not given"
        QCOMPARE(i->triggerForceN, 0.0);
        QCOMPARE(i->delayS, 0.003);
        QCOMPARE(i->notes, QStringLiteral("on the roof rack"));
        QVERIFY(!i->retired.isValid());

        // Validated as the register file is read: a frequency name longer than 40 characters.
        d.textEdit("frequencies")->setText(QString(41, u'L'));
        QVERIFY2(d.problem().contains(QLatin1String("frequencies[0]")), qPrintable(d.problem()));
        QVERIFY(!d.instrument());

        // Opened on that instrument, unchanged: exactly it again (the editors round the values
        // they show; the file's values stay).
        Instrument precise = *i;
        precise.mpe.timeS = 1.23456e-6; // more digits than the editor shows
        ui::InstrumentDialog again(precise, {});
        QCOMPARE(again.numberEdit("time_s")->value(), 1.235);
        QVERIFY(again.instrument());
        QVERIFY(*again.instrument() == precise);
        QCOMPARE(again.instrument()->mpe.timeS, 1.23456e-6);
        // A changed value is taken from the editor.
        again.numberEdit("time_s")->setValue(2.0);
        QCOMPARE(again.instrument()->mpe.timeS, 2e-6);
        // Back to "not given".
        again.numberEdit("delay_ms")->setValue(again.numberEdit("delay_ms")->minimum());
        QVERIFY(std::isnan(again.instrument()->delayS));
    }

    void registerRoundTrip()
    {
        ui::Language::set(QStringLiteral("en"));
        ui::AppSettings s;
        ui::SettingsDialog dlg(s);
        ui::InstrumentsPage *page = dlg.instrumentsPage();
        QVERIFY(page);
        page->setToday(QDate(2026, 6, 1));
        QSignalSpy changed(page, &ui::InstrumentsPage::changed);
        // Nothing changed: nothing is kept.
        QVERIFY(dlg.settings().instrumentRegister.isEmpty());
        QVERIFY(!dlg.settings().instruments());

        // Import the register file: four instruments, the status of each on 2026-06-01.
        QVERIFY2(page->importRegister(write(m_dir, "register.json", kRegisterFile)),
                 qPrintable(page->error()));
        QCOMPARE(changed.count(), 1);
        QCOMPARE(page->table()->rowCount(), 4);
        QCOMPARE(cell(*page, 0, ui::InstrumentsPage::ColRole), QStringLiteral("Receiver"));
        QCOMPARE(cell(*page, 0, ui::InstrumentsPage::ColModel), QStringLiteral("Hi-Target V200"));
        QCOMPARE(cell(*page, 0, ui::InstrumentsPage::ColSerial), QStringLiteral("RX-2041"));
        QCOMPARE(cell(*page, 0, ui::InstrumentsPage::ColLaboratory), QStringLiteral("NIM Guangzhou"));
        QCOMPARE(cell(*page, 0, ui::InstrumentsPage::ColCalibrated), QStringLiteral("2026-03-01"));
        QCOMPARE(cell(*page, 0, ui::InstrumentsPage::ColValidUntil), QStringLiteral("2027-02-28"));
        // 272 days left: valid. The pedal switch's 2026-06-20 is 19 days away (<= 30): expires
        // soon. The force meter has no certificate. The base station's ended on 2026-05-31.
        QCOMPARE(cell(*page, 0, ui::InstrumentsPage::ColStatus), QStringLiteral("valid"));
        QCOMPARE(cell(*page, 1, ui::InstrumentsPage::ColStatus), QStringLiteral("expires soon"));
        QCOMPARE(cell(*page, 2, ui::InstrumentsPage::ColStatus), QStringLiteral("no certificate"));
        QCOMPARE(cell(*page, 3, ui::InstrumentsPage::ColStatus), QStringLiteral("expired"));
        const auto colour = [page](int row) {
            return page->table()->item(row, ui::InstrumentsPage::ColStatus)->background().color();
        };
        QCOMPARE(colour(0), ui::InstrumentLabels::statusColour(core::CalibrationStatus::Valid));
        QCOMPARE(colour(1), ui::InstrumentLabels::statusColour(core::CalibrationStatus::ExpiresSoon));
        QVERIFY(colour(0) != colour(1));
        QVERIFY(colour(1) != colour(3));
        QVERIFY(page->table()->item(1, ui::InstrumentsPage::ColStatus)
                    ->toolTip()
                    .contains(QLatin1String("19")));
        // A day later the pedal switch's certificate still holds; on 2026-06-21 it has expired.
        page->setToday(QDate(2026, 6, 21));
        QCOMPARE(cell(*page, 1, ui::InstrumentsPage::ColStatus), QStringLiteral("expired"));
        page->setToday(QDate(2026, 6, 1));

        // Add: a second receiver; its serial may not be one in service.
        Instrument rx;
        rx.role = InstrumentRole::Receiver;
        rx.model = QStringLiteral("V300");
        rx.serial = QStringLiteral("RX-2041");
        QVERIFY(!page->addInstrument(rx));
        QVERIFY2(page->error().contains(QLatin1String("RX-2041")), qPrintable(page->error()));
        QCOMPARE(page->table()->rowCount(), 4);
        rx.serial = QStringLiteral("RX-3000");
        QVERIFY(page->addInstrument(rx));
        QVERIFY(page->error().isEmpty());
        QCOMPARE(page->table()->rowCount(), 5);
        QCOMPARE(cell(*page, 4, ui::InstrumentsPage::ColStatus), QStringLiteral("no certificate"));

        // Edit: the force meter gets its certificate through the dialog.
        ui::InstrumentDialog edit(page->instrumentRegister().instruments[2], {});
        QCOMPARE(edit.roleEdit()->currentData().toString(), QStringLiteral("force_meter"));
        QCOMPARE(edit.numberEdit("force_n")->value(), 3.0);
        edit.textEdit("certificate")->setText(QStringLiteral("JL-2026-0404"));
        edit.dateEdit("valid_until")->setDate(QDate(2027, 4, 3));
        QVERIFY(edit.instrument());
        QVERIFY(page->replaceInstrument(2, *edit.instrument()));
        QCOMPARE(cell(*page, 2, ui::InstrumentsPage::ColCertificate), QStringLiteral("JL-2026-0404"));
        QCOMPARE(cell(*page, 2, ui::InstrumentsPage::ColStatus), QStringLiteral("valid"));
        QCOMPARE(page->instrumentRegister().instruments[2].mpe.forceN, 3.0);

        // Retire the expired base station: kept, greyed, no longer in service.
        QVERIFY(page->retireInstrument(3, QDate(2026, 6, 1)));
        QCOMPARE(page->table()->rowCount(), 5);
        QCOMPARE(cell(*page, 3, ui::InstrumentsPage::ColStatus),
                 QStringLiteral("retired on 2026-06-01"));
        QVERIFY(page->table()->item(3, 0)->foreground().color()
                != page->table()->item(0, 0)->foreground().color());
        QVERIFY(!page->instrumentRegister().inService(QStringLiteral("BS-1")));
        // Its serial may now be given to a new base station in service.
        Instrument bs;
        bs.role = InstrumentRole::BaseStation;
        bs.serial = QStringLiteral("BS-1");
        bs.certificate = QStringLiteral("JL-2026-0601");
        bs.validUntil = QDate(2027, 5, 31);
        QVERIFY(page->addInstrument(bs));
        QCOMPARE(page->table()->rowCount(), 6);

        // Kept in the settings as the register file and read back.
        const ui::AppSettings out = dlg.settings();
        QCOMPARE(out.instrumentRegister, page->instrumentRegister().toJsonBytes());
        out.save();
        const ui::AppSettings back = ui::AppSettings::load();
        QCOMPARE(back.instrumentRegister, out.instrumentRegister);
        const std::optional<core::InstrumentRegister> reg = back.instruments();
        QVERIFY(reg);
        QCOMPARE(int(reg->instruments.size()), 6);
        QCOMPARE(reg->instruments[3].retired, QDate(2026, 6, 1));
        QCOMPARE(reg->instruments[0].mpe.timeS, 1e-6);
        QCOMPARE(reg->instruments[1].delayS, 0.003);
        QCOMPARE(reg->inService(QStringLiteral("BS-1"))->certificate, QStringLiteral("JL-2026-0601"));

        // Export: the file is the register; a fresh page imports it to the same register.
        const QString exported = m_dir.filePath(QStringLiteral("exported.json"));
        ui::SettingsDialog reopened(back);
        QCOMPARE(reopened.instrumentsPage()->table()->rowCount(), 6);
        QVERIFY(reopened.instrumentsPage()->exportRegister(exported));
        QFile f(exported);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        QCOMPARE(bytes, reg->toJsonBytes());
        ui::InstrumentsPage fresh(QByteArray{});
        QVERIFY(fresh.importRegister(exported));
        QCOMPARE(fresh.instrumentRegister().toJson(), reg->toJson());
        // Unchanged, the reopened dialog keeps the settings' bytes as they were.
        QCOMPARE(reopened.settings().instrumentRegister, back.instrumentRegister);
    }

    void invalidImportNamesTheKey_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::addColumn<QByteArray>("file");
        QTest::addColumn<QString>("key");
        QTest::addColumn<QString>("words");
        const QByteArray unknown
            = R"({"instruments": [{"role": "receiver", "serial": "A"}, {"role": "receiver", "serial": "B", "colour": "red"}]})";
        const QByteArray badDate
            = R"({"instruments": [{"role": "pedal_switch", "serial": "P", "valid_until": "2027-2-28"}]})";
        const QByteArray badType
            = R"({"instruments": [{"role": "receiver", "serial": "R", "mpe": {"speed_kmh": "0.1"}}]})";
        QTest::newRow("en unknown") << QStringLiteral("en") << unknown
                                    << QStringLiteral("instruments[1]") << QStringLiteral("unknown key 'colour'");
        QTest::newRow("zh unknown") << QStringLiteral("zh_CN") << unknown
                                    << QStringLiteral("instruments[1]") << QStringLiteral("未知的键“colour”");
        QTest::newRow("en date") << QStringLiteral("en") << badDate
                                 << QStringLiteral("instruments[0].valid_until") << QStringLiteral("YYYY-MM-DD");
        QTest::newRow("zh date") << QStringLiteral("zh_CN") << badDate
                                 << QStringLiteral("instruments[0].valid_until") << QStringLiteral("年-月-日");
        QTest::newRow("en type") << QStringLiteral("en") << badType
                                 << QStringLiteral("instruments[0].mpe.speed_kmh") << QStringLiteral("number");
        QTest::newRow("zh type") << QStringLiteral("zh_CN") << badType
                                 << QStringLiteral("instruments[0].mpe.speed_kmh") << QStringLiteral("数");
    }

    void invalidImportNamesTheKey()
    {
        QFETCH(QString, lang);
        QFETCH(QByteArray, file);
        QFETCH(QString, key);
        QFETCH(QString, words);
        ui::Language::set(lang);
        ui::InstrumentsPage page(kRegisterFile);
        QSignalSpy changed(&page, &ui::InstrumentsPage::changed);
        QVERIFY(!page.importRegister(write(m_dir, "bad.json", file)));
        const QString e = page.error();
        QVERIFY2(e.startsWith(QLatin1String("bad.json")), qPrintable(e));
        QVERIFY2(e.contains(key), qPrintable(e));
        QVERIFY2(e.contains(words), qPrintable(e));
        // The register is as it was.
        QCOMPARE(changed.count(), 0);
        QCOMPARE(page.table()->rowCount(), 4);
        QCOMPARE(page.registerJson(), kRegisterFile);
    }

    void textsFit_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
    }

    void textsFit()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        const bool zh = lang == QLatin1String("zh_CN");
        ui::AppSettings s;
        s.instrumentRegister = kRegisterFile;
        ui::SettingsDialog dlg(s);
        dlg.instrumentsPage()->setToday(QDate(2026, 6, 1));
        dlg.instrumentsPage()->retireInstrument(3, QDate(2026, 6, 1));
        dlg.showInstrumentsPage();
        dlg.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dlg));
        settle();
        QCOMPARE(cell(*dlg.instrumentsPage(), 0, ui::InstrumentsPage::ColRole),
                 zh ? QStringLiteral("接收机") : QStringLiteral("Receiver"));
        QCOMPARE(cell(*dlg.instrumentsPage(), 1, ui::InstrumentsPage::ColStatus),
                 zh ? QStringLiteral("即将到期") : QStringLiteral("expires soon"));
        test::LayoutAudit audit;
        audit.audit(&dlg);
        for (const QString &f : audit.failures())
            qInfo("%s", qPrintable(f));
        const QString shots = qEnvironmentVariable("BRAKELAB_SHOT_DIR");
        if (!shots.isEmpty())
            dlg.grab().save(QStringLiteral("%1/preferences_instruments_%2.png").arg(shots, lang));
        QVERIFY2(audit.failures().isEmpty(), "texts cut off (listed above)");

        ui::InstrumentDialog edit(dlg.instrumentsPage()->instrumentRegister().instruments[0], {});
        edit.show();
        QVERIFY(QTest::qWaitForWindowExposed(&edit));
        settle();
        test::LayoutAudit dialogAudit;
        dialogAudit.audit(&edit);
        for (const QString &f : dialogAudit.failures())
            qInfo("%s", qPrintable(f));
        if (!shots.isEmpty())
            edit.grab().save(QStringLiteral("%1/instrument_dialog_%2.png").arg(shots, lang));
        QVERIFY2(dialogAudit.failures().isEmpty(), "texts cut off (listed above)");
        QVERIFY(dialogAudit.textsChecked() > 20);
        // The problem line, shown when the serial is cleared.
        edit.textEdit("serial")->clear();
        settle();
        QVERIFY(!edit.problem().isEmpty());
        if (!shots.isEmpty())
            edit.grab().save(QStringLiteral("%1/instrument_dialog_problem_%2.png").arg(shots, lang));
    }
};

int main(int argc, char *argv[])
{
    // One laptop screen (1366 × 768) for the offscreen platform, as tests/ui/tst_layout.cpp: a
    // window is at most 2/3 of the screen when it opens.
    QTemporaryDir config;
    const QString path = config.filePath(QStringLiteral("screen.json"));
    QFile f(path);
    if (!config.isValid() || !f.open(QIODevice::WriteOnly))
        return 2;
    f.write(R"({"screens": [{"name": "laptop", "x": 0, "y": 0, "width": 1366, "height": 768,
        "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]})");
    f.close();
    qputenv("QT_QPA_PLATFORM", QByteArray("offscreen:configfile=") + QFile::encodeName(path));
    QApplication app(argc, argv);
    TstInstrumentSettings test;
    return QTest::qExec(&test, argc, argv);
}
#include "tst_instrument_settings.moc"
