// SPDX-License-Identifier: GPL-3.0-or-later
// The inspection form's test-condition fields (transverse slope, antenna position) and the
// collapsible ISO 15037-2 Annex A/B section: what the operator types reaches core::InspectionForm
// and back, an edit re-evaluates the session, and the section is built from the schema in both
// languages; the page "Preparation" (GB/T 44415-2024 clause 6, 5.2.1, 5.2.3) fills
// InspectionForm::preparation, re-evaluates like the other edits, and is kept by the session file.
// With BRAKELAB_SCREENSHOT_DIR set, the expanded form and the preparation page are saved as PNG.
#include "core/report/annex_data.h"
#include "core/report/session.h"
#include "ui/fonts.h"
#include "ui/heavy_vehicle_form.h"
#include "ui/inspection_form.h"
#include "ui/language.h"
#include "ui/preparation_form.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QtTest>

using namespace brakelab;
using namespace brakelab::core;

class TstInspectionForm : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        ui::Fonts::install();
    }
    void cleanupTestCase() { ui::Language::set(QStringLiteral("en")); }

    void conditionsRoundTrip()
    {
        ui::InspectionFormWidget w;
        InspectionForm f;
        f.plate = QStringLiteral("粤B12345");
        f.transverseSlope = 0.012;
        f.antennaForwardM = 2.1;
        f.antennaLeftM = -0.3;
        f.heavyVehicle.values[QLatin1String("manufacturer")] = QStringLiteral("东风");
        f.heavyVehicle.values[QLatin1String("abs")] = true;
        f.heavyVehicle.values[QLatin1String("cog_height_m")] = 1.35;
        f.heavyVehicle.axles.append(QJsonObject{{QStringLiteral("track_m"), 2.04}});
        f.heavyVehicle.axles.append(QJsonObject{{QStringLiteral("pressure_cold_kpa"), 830}});
        w.setForm(f);
        QVERIFY(w.form() == f);
        QCOMPARE(w.transverseSlopeEdit()->value(), 1.2);
        QVERIFY(w.heavyVehicleForm()->isExpanded()); // filled data opens the section

        // The antenna position enters the evaluation: re-evaluate.
        QSignalSpy conditions(&w, &ui::InspectionFormWidget::conditionsChanged);
        w.antennaForwardEdit()->setValue(1.5);
        QCOMPARE(conditions.count(), 1);
        QCOMPARE(w.form().antennaForwardM, 1.5);
        // So do the environment values (they change the deviations).
        w.transverseSlopeEdit()->setValue(2.5);
        QCOMPARE(conditions.count(), 2);
        QCOMPARE(w.form().transverseSlope, 0.025);
        QVERIFY(w.flaggedIds().contains(QStringLiteral("transverse_slope")));
        // "not given" is the spin box minimum.
        w.transverseSlopeEdit()->setValue(w.transverseSlopeEdit()->minimum());
        QVERIFY(std::isnan(w.form().transverseSlope));

        // Heavy-vehicle data: a vehicle field, then axle 2's field, then a third axle.
        ui::HeavyVehicleForm *h = w.heavyVehicleForm();
        QSignalSpy changed(&w, &ui::InspectionFormWidget::formChanged);
        auto *model = qobject_cast<QLineEdit *>(h->editor(QStringLiteral("model")));
        QVERIFY(model);
        model->setText(QStringLiteral("DFH4250"));
        emit model->textEdited(model->text());
        QVERIFY(changed.count() >= 1);
        QCOMPARE(w.form().heavyVehicle.values[QLatin1String("model")].toString(),
                 QStringLiteral("DFH4250"));
        h->axleEdit()->setCurrentIndex(1);
        auto *pressure = qobject_cast<QLineEdit *>(h->editor(QStringLiteral("pressure_cold_kpa")));
        QCOMPARE(pressure->text(), QStringLiteral("830")); // axle 2's value is shown
        pressure->setText(QStringLiteral("845.5"));
        emit pressure->textEdited(pressure->text());
        QCOMPARE(w.form().heavyVehicle.axles[1].toObject()[QLatin1String("pressure_cold_kpa")].toDouble(),
                 845.5);
        h->axleEdit()->setCurrentIndex(0);
        QCOMPARE(qobject_cast<QLineEdit *>(h->editor(QStringLiteral("track_m")))->text(),
                 QStringLiteral("2.04"));
        QVERIFY(qobject_cast<QLineEdit *>(h->editor(QStringLiteral("pressure_cold_kpa")))->text().isEmpty());
        h->axleCountEdit()->setValue(3);
        QCOMPARE(h->axleEdit()->count(), 3);
        QCOMPARE(int(w.form().heavyVehicle.axles.size()), 3);
        // A yes/no field.
        auto *abs = qobject_cast<QComboBox *>(h->editor(QStringLiteral("abs")));
        QCOMPARE(abs->currentIndex(), 1);
        abs->setCurrentIndex(2);
        QCOMPARE(w.form().heavyVehicle.values[QLatin1String("abs")].toBool(), false);
        // A number field refuses text that is not a number.
        auto *cog = qobject_cast<QLineEdit *>(h->editor(QStringLiteral("cog_height_m")));
        QTest::keyClicks(cog, QStringLiteral("abc"));
        QCOMPARE(cog->text(), QStringLiteral("1.35"));
    }

    void fieldsTakeNoMoreThanTheArchive()
    {
        // docs/archive.md, "Limits": the line edits stop where the archive and META.json do.
        ui::InspectionFormWidget w;
        QCOMPARE(w.plateEdit()->maxLength(), 20);
        QTest::keyClicks(w.plateEdit(), QString(25, u'A'));
        QCOMPARE(w.plateEdit()->text(), QString(20, u'A'));
        QCOMPARE(w.form().plate.size(), 20);
        int vin = 0, make = 0, site = 0;
        for (const QLineEdit *e : w.findChildren<QLineEdit *>()) {
            vin += e->maxLength() == 17;
            make += e->maxLength() == 100;
            site += e->maxLength() == 200;
        }
        QCOMPARE(vin, 1);
        QCOMPARE(make, 2); // make and model, operator
        QCOMPARE(site, 1);
        auto *model = qobject_cast<QLineEdit *>(w.heavyVehicleForm()->editor(QStringLiteral("model")));
        QVERIFY(model);
        QCOMPARE(model->maxLength(), 500);
        // A longer plate an earlier BrakeLab archived is shown whole, not cut, and the limit
        // comes back with the next form.
        InspectionForm old;
        old.plate = QString(24, u'B');
        w.setForm(old);
        QCOMPARE(w.form().plate, QString(24, u'B'));
        w.setForm(InspectionForm {});
        QCOMPARE(w.plateEdit()->maxLength(), 20);
    }

    void labelsFollowTheLanguage_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
        QTest::newRow("en") << QStringLiteral("en");
    }

    void labelsFollowTheLanguage()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        const bool zh = lang == QLatin1String("zh_CN");
        ui::InspectionFormWidget w;
        InspectionForm f;
        f.heavyVehicle.values[QLatin1String("manufacturer")] = QStringLiteral("东风");
        f.heavyVehicle.axles.append(QJsonObject{{QStringLiteral("track_m"), 2.04}});
        w.setForm(f);
        QStringList labels;
        for (const QLabel *l : w.findChildren<QLabel *>())
            labels << l->text();
        const QString track = zh ? QStringLiteral("轮距 (m)") : QStringLiteral("Track (m)");
        const QString cog = zh ? QStringLiteral("重心相对于地面的高度 (m)")
                               : QStringLiteral("Height of the centre of gravity above ground (m)");
        const QString slope = zh ? QStringLiteral("试验道路横向坡度") : QStringLiteral("Transverse slope of the road");
        for (const QString &l : {track, cog, slope})
            QVERIFY2(labels.contains(l), qPrintable(l));
        // Every field of the schema has its editor and label.
        int fields = 0;
        for (const AnnexSection &s : annexSections())
            fields += int(s.fields.size());
        int editors = 0;
        for (const AnnexSection &s : annexSections())
            for (const AnnexField &fl : s.fields)
                editors += w.heavyVehicleForm()->editor(QString::fromLatin1(fl.key)) ? 1 : 0;
        QCOMPARE(editors, fields);

        if (const QByteArray dir = qgetenv("BRAKELAB_SCREENSHOT_DIR"); !dir.isEmpty()) {
            QScrollArea area;
            area.setWidget(&w);
            area.setWidgetResizable(true);
            area.resize(400, w.sizeHint().height());
            area.show();
            QCoreApplication::processEvents();
            w.grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/form_%1.png").arg(lang));
            area.takeWidget();
        }
    }

    void preparationPage()
    {
        ui::Language::set(QStringLiteral("en"));
        ui::InspectionFormWidget w;
        w.setForm(InspectionForm());
        ui::PreparationFormWidget *p = w.preparationForm();
        QVERIFY(p);
        QCOMPARE(w.pages()->count(), 2);
        QCOMPARE(w.pages()->tabText(1), QStringLiteral("Preparation"));
        // Every item of the table, with its wording; "not applicable" only where it may be.
        for (const PreparationItem &item : preparationItems()) {
            const QString id = QString::fromLatin1(item.id);
            QVERIFY2(p->answerEdit(id), item.id);
            QCOMPARE(p->answerEdit(id)->count(), item.mayBeNotApplicable ? 4 : 3);
            QCOMPARE(p->itemText(id)->text(), QString::fromUtf8(item.en));
        }
        QVERIFY(w.form().preparation.isEmpty());
        QCOMPARE(p->summary(), QStringLiteral("0 of 12 items answered."));

        QSignalSpy conditions(&w, &ui::InspectionFormWidget::conditionsChanged);
        QSignalSpy changed(&w, &ui::InspectionFormWidget::formChanged);
        const auto answer = [p](const char *id, PreparationAnswer a) {
            QComboBox *c = p->answerEdit(QString::fromLatin1(id));
            c->setCurrentIndex(c->findData(int(a)));
        };
        answer("tyres", PreparationAnswer::Yes);
        QCOMPARE(conditions.count(), 1);
        QCOMPARE(changed.count(), 1);
        answer("air_reservoir", PreparationAnswer::NotApplicable);
        answer("coast_gear", PreparationAnswer::No);
        QCOMPARE(conditions.count(), 3);
        PreparationRecord got = w.form().preparation;
        QCOMPARE(got.answer(QStringLiteral("tyres")), PreparationAnswer::Yes);
        QCOMPARE(got.answer(QStringLiteral("air_reservoir")), PreparationAnswer::NotApplicable);
        QCOMPARE(got.answer(QStringLiteral("coast_gear")), PreparationAnswer::No);
        QCOMPARE(got.answer(QStringLiteral("open_site")), PreparationAnswer::Unanswered);
        QCOMPARE(int(got.answers.size()), 3);
        QCOMPARE(p->summary(),
                 QStringLiteral("3 of 12 items answered. Not met: 6.3.3. The result is not issued."));

        // A note: typing modifies the session; finishing it re-evaluates once.
        QLineEdit *note = p->noteEdit(QStringLiteral("base_station_site"));
        note->setText(QStringLiteral("  CORS network, no local base  "));
        emit note->textEdited(note->text());
        QCOMPARE(changed.count(), 4);
        QCOMPARE(conditions.count(), 3);
        emit note->editingFinished();
        QCOMPARE(conditions.count(), 4);
        emit note->editingFinished(); // unchanged: no second evaluation
        QCOMPARE(conditions.count(), 4);
        got = w.form().preparation;
        QCOMPARE(got.notes.at(QStringLiteral("base_station_site")),
                 QStringLiteral("CORS network, no local base"));
        QCOMPARE(got.answer(QStringLiteral("base_station_site")), PreparationAnswer::Unanswered);

        // The session file keeps the answers and the note; a form is shown again as saved.
        Session s;
        s.form = w.form();
        const QJsonObject json = s.toJson(QString(), 0);
        const QJsonObject prep = json.value(QLatin1String("form")).toObject()
                                     .value(QLatin1String("preparation")).toObject();
        QCOMPARE(prep.value(QLatin1String("tyres")).toString(), QStringLiteral("yes"));
        QCOMPARE(prep.value(QLatin1String("air_reservoir")).toString(), QStringLiteral("na"));
        QCOMPARE(prep.value(QLatin1String("coast_gear")).toString(), QStringLiteral("no"));
        QCOMPARE(prep.value(QLatin1String("base_station_site")).toObject()
                     .value(QLatin1String("note")).toString(),
                 QStringLiteral("CORS network, no local base"));
        const Result<SessionFileContent> back = parseSessionJson(QJsonDocument(json).toJson());
        QVERIFY(back);
        QVERIFY(back->form.preparation == s.form.preparation);
        QVERIFY(back->form == s.form);
        // The evaluation gets them.
        QVERIFY(s.conditions().station.preparation == s.form.preparation);

        ui::InspectionFormWidget shown;
        QSignalSpy quiet(&shown, &ui::InspectionFormWidget::conditionsChanged);
        shown.setForm(back->form);
        QCOMPARE(quiet.count(), 0);
        QVERIFY(shown.form() == back->form);
        QCOMPARE(shown.preparationForm()->answerEdit(QStringLiteral("coast_gear"))->currentText(),
                 QStringLiteral("No"));
        QCOMPARE(shown.preparationForm()->noteEdit(QStringLiteral("base_station_site"))->text(),
                 QStringLiteral("CORS network, no local base"));
        // Answered back to "not answered": gone from the record.
        shown.preparationForm()->answerEdit(QStringLiteral("coast_gear"))->setCurrentIndex(0);
        QCOMPARE(quiet.count(), 1);
        QCOMPARE(shown.form().preparation.answer(QStringLiteral("coast_gear")),
                 PreparationAnswer::Unanswered);
        QVERIFY(!shown.preparationForm()->summary().contains(QLatin1String("Not met")));
    }

    void instrumentChoice()
    {
        ui::Language::set(QStringLiteral("en"));
        ui::PreparationFormWidget p;
        // No register: only the default, disabled.
        QCOMPARE(p.receiverEdit()->count(), 1);
        QVERIFY(!p.receiverEdit()->isEnabled());
        QVERIFY(p.receiverSerial().isEmpty());
        const Result<InstrumentRegister> reg = InstrumentRegister::fromJson(R"({"instruments": [
            {"role": "receiver", "model": "V200", "serial": "RX-A"},
            {"role": "force_meter", "model": "FM-500", "serial": "FM-5"},
            {"role": "pedal_switch", "serial": "PS-1"},
            {"role": "receiver", "serial": "RX-OLD", "retired": "2025-12-31"},
            {"role": "base_station", "serial": "BS-1"}]})");
        QVERIFY(reg);
        QSignalSpy chosen(&p, &ui::PreparationFormWidget::instrumentsChosen);
        p.setInstruments(*reg);
        QCOMPARE(chosen.count(), 0); // the default stays
        QVERIFY(p.receiverEdit()->isEnabled());
        QCOMPARE(p.receiverEdit()->count(), 2); // default, RX-A (RX-OLD is retired)
        QCOMPARE(p.pedalEdit()->count(), 3);    // default, the force meter, the switch
        QCOMPARE(p.receiverEdit()->itemText(1), QStringLiteral("Receiver V200, serial number RX-A"));
        p.pedalEdit()->setCurrentIndex(p.pedalEdit()->findData(QStringLiteral("PS-1")));
        QCOMPARE(chosen.count(), 1);
        QCOMPARE(p.pedalSerial(), QStringLiteral("PS-1"));
        // Shown without a signal.
        p.setSerials(QStringLiteral("RX-A"), QStringLiteral("FM-5"));
        QCOMPARE(chosen.count(), 1);
        QCOMPARE(p.receiverSerial(), QStringLiteral("RX-A"));
        QCOMPARE(p.pedalSerial(), QStringLiteral("FM-5"));
        // The register without the chosen force meter: back to the default, and re-evaluated.
        InstrumentRegister fewer = *reg;
        fewer.instruments.erase(fewer.instruments.begin() + 1);
        p.setInstruments(fewer);
        QCOMPARE(chosen.count(), 2);
        QVERIFY(p.pedalSerial().isEmpty());
        QCOMPARE(p.receiverSerial(), QStringLiteral("RX-A"));
    }

    void preparationFollowsTheLanguage_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
        QTest::newRow("en") << QStringLiteral("en");
    }

    void preparationFollowsTheLanguage()
    {
        QFETCH(QString, lang);
        ui::Language::set(lang);
        const bool zh = lang == QLatin1String("zh_CN");
        ui::InspectionFormWidget w;
        PreparationRecord r;
        r.answers[QStringLiteral("tyres")] = PreparationAnswer::Yes;
        r.answers[QStringLiteral("regeneration_mode")] = PreparationAnswer::NotApplicable;
        r.answers[QStringLiteral("open_site")] = PreparationAnswer::No;
        r.notes[QStringLiteral("open_site")] = QStringLiteral("高压线 80 m");
        InspectionForm f;
        f.preparation = r;
        w.setForm(f);
        ui::PreparationFormWidget *p = w.preparationForm();
        const Result<InstrumentRegister> reg = InstrumentRegister::fromJson(R"({"instruments": [
            {"role": "receiver", "model": "V200", "serial": "RX-2041"},
            {"role": "pedal_switch", "model": "PS-10", "serial": "PS-77"}]})");
        QVERIFY(reg);
        p->setInstruments(*reg);
        p->setSerials(QStringLiteral("RX-2041"), QString());
        QCOMPARE(p->receiverEdit()->currentText(),
                 zh ? QStringLiteral("接收机 V200，出厂编号 RX-2041")
                    : QStringLiteral("Receiver V200, serial number RX-2041"));
        const PreparationItem *tyres = preparationItem(QStringLiteral("tyres"));
        QCOMPARE(p->itemText(QStringLiteral("tyres"))->text(),
                 QString::fromUtf8(zh ? tyres->zh : tyres->en));
        QCOMPARE(p->answerEdit(QStringLiteral("regeneration_mode"))->currentText(),
                 zh ? QStringLiteral("不适用") : QStringLiteral("Not applicable"));
        QCOMPARE(w.pages()->tabText(1), zh ? QStringLiteral("试验准备") : QStringLiteral("Preparation"));
        QVERIFY(p->summary().contains(QLatin1String("5.2.3")));
        // Switching the language retranslates the page in place.
        ui::Language::set(zh ? QStringLiteral("en") : QStringLiteral("zh_CN"));
        QCoreApplication::processEvents(); // the posted QEvent::LanguageChange
        QCOMPARE(p->itemText(QStringLiteral("tyres"))->text(),
                 QString::fromUtf8(zh ? tyres->en : tyres->zh));
        QVERIFY(w.form().preparation == r);
        ui::Language::set(lang);

        if (const QByteArray dir = qgetenv("BRAKELAB_SCREENSHOT_DIR"); !dir.isEmpty()) {
            QScrollArea area;
            area.setWidget(&w);
            area.setWidgetResizable(true);
            w.pages()->setCurrentIndex(1);
            area.resize(400, 900);
            area.show();
            for (int i = 0; i < 4; ++i) {
                QCoreApplication::processEvents();
                QTest::qWait(20);
            }
            area.grab().save(QString::fromLocal8Bit(dir)
                             + QStringLiteral("/preparation_%1.png").arg(lang));
            area.takeWidget();
        }
    }
};

QTEST_MAIN(TstInspectionForm)
#include "tst_inspection_form.moc"
