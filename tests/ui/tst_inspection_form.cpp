// SPDX-License-Identifier: GPL-3.0-or-later
// The inspection form's test-condition fields (transverse slope, antenna position) and the
// collapsible ISO 15037-2 Annex A/B section: what the operator types reaches core::InspectionForm
// and back, an edit re-evaluates the session, and the section is built from the schema in both
// languages. With BRAKELAB_SCREENSHOT_DIR set, the expanded form is saved as PNG for review.
#include "core/report/annex_data.h"
#include "core/report/session.h"
#include "ui/fonts.h"
#include "ui/heavy_vehicle_form.h"
#include "ui/inspection_form.h"
#include "ui/language.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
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
};

QTEST_MAIN(TstInspectionForm)
#include "tst_inspection_form.moc"
