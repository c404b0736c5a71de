// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/speed_chart.h"

#include "ui/plots/chart_style.h"
#include "ui/plots/decimator.h"

#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace brakelab::ui {

struct SpeedChart::Parts {
    QChart *chart = nullptr;
    QValueAxis *x = nullptr, *ySpeed = nullptr, *yDecel = nullptr;
    QLineSeries *speed = nullptr, *decel = nullptr;
    QLineSeries *threshold = nullptr;             ///< 75 % MFDD, horizontal
    QLineSeries *pedal = nullptr, *tr = nullptr, *e0 = nullptr; ///< vertical lines
    QScatterSeries *va0 = nullptr, *b = nullptr, *e = nullptr;
    std::vector<QLineSeries *> events;            ///< log mode
};

namespace {

QLineSeries *verticalLine(QChart *chart, const QColor &color, Qt::PenStyle style)
{
    auto *s = new QLineSeries(chart);
    QPen pen(color, 1.2, style);
    s->setPen(pen);
    s->setPointLabelsClipping(false);
    s->setPointLabelsColor(color);
    return s;
}

QScatterSeries *markerSeries(QChart *chart, const QColor &color)
{
    auto *s = new QScatterSeries(chart);
    s->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    s->setMarkerSize(9);
    s->setColor(color);
    s->setBorderColor(Qt::white);
    s->setPointLabelsClipping(false);
    s->setPointLabelsColor(color.darker(130));
    return s;
}

void hideLegend(QChart *chart, QAbstractSeries *s)
{
    for (QLegendMarker *m : chart->legend()->markers(s))
        m->setVisible(false);
}

/// Places a two-point vertical line at x over [0, top] with its label at the top point.
void placeVertical(QLineSeries *s, double x, double top, const QString &label)
{
    if (!std::isfinite(x)) {
        s->clear();
        s->setVisible(false);
        return;
    }
    s->replace(QList<QPointF>{QPointF(x, 0.0), QPointF(x, top)});
    s->setPointLabelsFormat(label);
    s->setPointLabelsVisible(true);
    s->setPointConfiguration(0, QXYSeries::PointConfiguration::LabelVisibility, false);
    s->setPointConfiguration(1, QXYSeries::PointConfiguration::LabelVisibility, true);
    s->setVisible(true);
}

/// Where a point's label goes: centred above it, or above and to its right (Qt Charts centres
/// point labels; the braking curve falls to the right of b and e, so a label there clears it).
enum class LabelSide { Above, AboveRight };

/// Qt Charts draws a point label centred over its point: spaces as wide as the label (and a
/// gap) before it put the visible text to the right of the point.
QString labelRightOfPoint(const QString &label, const QFont &font)
{
    const QFontMetricsF fm(font);
    const double space = fm.horizontalAdvance(u' ');
    const int n = int(std::ceil((fm.horizontalAdvance(label) + 2 * fm.horizontalAdvance(u'x'))
                                / std::max(space, 1.0)));
    return QString(n, u' ') + label;
}

void placePoint(QScatterSeries *s, double x, double y, const QString &label,
                LabelSide side = LabelSide::Above)
{
    if (!std::isfinite(x) || !std::isfinite(y)) {
        s->clear();
        s->setVisible(false);
        return;
    }
    s->replace(QList<QPointF>{QPointF(x, y)});
    s->setPointLabelsFormat(side == LabelSide::AboveRight
                                ? labelRightOfPoint(label, s->pointLabelsFont())
                                : label);
    s->setPointLabelsVisible(true);
    s->setVisible(true);
}

/// A "nice" upper bound for an axis.
double niceCeil(double v)
{
    if (!(v > 0))
        return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (v <= m * p)
            return m * p;
    return 10 * p;
}

} // namespace

SpeedChart::SpeedChart(QObject *parent) : QObject(parent)
{
    m_chart = new QChart();
    m_screen = std::make_unique<Parts>();
    build(m_chart, *m_screen);
    m_speed = m_screen->speed;
    m_decel = m_screen->decel;
    connect(m_screen->x, &QValueAxis::rangeChanged, this, &SpeedChart::onRangeChanged);
    connect(m_chart, &QChart::plotAreaChanged, this, &SpeedChart::onRangeChanged);
    retranslate();
}

SpeedChart::~SpeedChart()
{
    // A QChartView takes ownership of the chart it shows (its scene deletes it); a chart never
    // shown is ours to delete.
    if (m_chart && !m_chart->scene())
        delete m_chart.data();
    m_print.reset();
    m_printScene.reset(); // deletes m_printChart
}

void SpeedChart::build(QChart *chart, Parts &p)
{
    p.chart = chart;
    chartstyle::apply(chart);
    p.x = new QValueAxis(chart);
    p.ySpeed = new QValueAxis(chart);
    p.yDecel = new QValueAxis(chart);
    for (QValueAxis *a : {p.x, p.ySpeed, p.yDecel}) {
        a->setLabelFormat(QStringLiteral("%.3g"));
        chartstyle::styleAxis(a);
    }
    chartstyle::keepNiceTicks(p.x, 8);
    chartstyle::keepNiceTicks(p.ySpeed, 5);
    chartstyle::keepNiceTicks(p.yDecel, 5);
    chart->addAxis(p.x, Qt::AlignBottom);
    chart->addAxis(p.ySpeed, Qt::AlignLeft);
    chart->addAxis(p.yDecel, Qt::AlignRight);

    p.speed = new QLineSeries(chart);
    p.speed->setPen(QPen(chartstyle::kSpeedColor, 2.0));
    p.decel = new QLineSeries(chart);
    p.decel->setPen(QPen(chartstyle::kDecelColor, 1.5));
    p.threshold = verticalLine(chart, chartstyle::kThresholdColor, Qt::DashLine);
    p.pedal = verticalLine(chart, chartstyle::kMarkerColor, Qt::SolidLine);
    p.tr = verticalLine(chart, chartstyle::kThresholdColor, Qt::DotLine);
    p.e0 = verticalLine(chart, chartstyle::kMarkerColor, Qt::DashLine);
    p.va0 = markerSeries(chart, chartstyle::kMarkerColor);
    p.b = markerSeries(chart, chartstyle::kMfddColor);
    p.e = markerSeries(chart, chartstyle::kMfddColor);

    auto add = [&](QAbstractSeries *s, QValueAxis *y) {
        chart->addSeries(s);
        s->attachAxis(p.x);
        s->attachAxis(y);
    };
    add(p.speed, p.ySpeed);
    add(p.decel, p.yDecel);
    add(p.threshold, p.yDecel);
    add(p.pedal, p.ySpeed);
    add(p.tr, p.ySpeed);
    add(p.e0, p.ySpeed);
    add(p.va0, p.ySpeed);
    add(p.b, p.ySpeed);
    add(p.e, p.ySpeed);
    for (QAbstractSeries *s : {static_cast<QAbstractSeries *>(p.pedal),
                               static_cast<QAbstractSeries *>(p.tr),
                               static_cast<QAbstractSeries *>(p.e0),
                               static_cast<QAbstractSeries *>(p.va0),
                               static_cast<QAbstractSeries *>(p.b),
                               static_cast<QAbstractSeries *>(p.e)})
        hideLegend(chart, s);
}

void SpeedChart::retranslate()
{
    for (Parts *p : {m_screen.get(), m_print.get()}) {
        if (!p)
            continue;
        p->speed->setName(tr("Speed"));
        p->decel->setName(tr("Deceleration (filtered)"));
        p->threshold->setName(tr("75 % MFDD"));
        p->x->setTitleText(m_mode == Mode::Run ? tr("Time after pedal (s)")
                                               : tr("Time since first epoch (s)"));
        p->ySpeed->setTitleText(tr("Speed (%1)").arg(m_units.speedSymbol()));
        p->yDecel->setTitleText(tr("Deceleration (m/s²)"));
    }
    m_printDirty = true;
}

void SpeedChart::setUnits(const Units &units)
{
    m_units = units;
    retranslate();
    if (m_screen)
        fill(*m_screen, false);
    m_printDirty = true;
}

void SpeedChart::clear()
{
    m_x.clear();
    m_speed_mps.clear();
    m_decel_mps2.clear();
    m_speedIndex.clear();
    m_decelIndex.clear();
    m_events.clear();
    m_markers = Markers();
    m_mode = Mode::Run;
    m_xMin = 0;
    m_xMax = 1;
    retranslate();
    fill(*m_screen, true);
}

void SpeedChart::setSeries(std::vector<double> xS, std::vector<double> speedMps,
                           std::vector<double> decelMps2)
{
    m_x = std::move(xS);
    m_speed_mps = std::move(speedMps);
    m_decel_mps2 = std::move(decelMps2);
    m_speedIndex.setData(m_x, m_speed_mps);
    m_decelIndex.setData(m_x, m_decel_mps2);
    m_events.clear();
    m_markers = Markers();
    m_mode = Mode::Run;
    m_xMin = m_x.empty() ? 0.0 : m_x.front();
    m_xMax = m_x.empty() ? 1.0 : std::max(m_x.back(), m_xMin + 1e-3);
    retranslate();
    fill(*m_screen, true);
}

void SpeedChart::setRun(const core::RecordedRun &log, const core::BrakeRunResult &run)
{
    const core::RunSeries &s = run.series;
    const double t0 = std::isfinite(run.pedalTimeS) ? run.pedalTimeS
                                                    : (s.timeS.empty() ? 0.0 : s.timeS.front());
    std::vector<double> x(s.timeS.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = s.timeS[i] - t0;
    setSeries(std::move(x), s.speedMps, s.decelMps2);

    auto epochTime = [&](int idx) {
        return idx >= 0 && idx < int(log.epochs.size()) ? log.epochs[std::size_t(idx)].timeS - t0
                                                        : qQNaN();
    };
    Markers m;
    m.pedalX = std::isfinite(run.pedalTimeS) ? 0.0 : qQNaN();
    m.vA0Mps = run.vA0Mps;
    m.bX = epochTime(run.epochB);
    m.vBMps = run.vBMps;
    m.eX = epochTime(run.epochE);
    m.vEMps = run.vEMps;
    m.e0X = epochTime(run.epochE0);
    m.trX = run.coordinationTimeS; // seconds after t_a0
    m.thresholdMps2 = run.coordinationThresholdMps2;
    m_markers = m;
    fill(*m_screen, true);
}

void SpeedChart::setLog(const core::RecordedRun &log, const core::LogAnalysis &analysis)
{
    std::vector<double> x, v;
    x.reserve(log.epochs.size());
    v.reserve(log.epochs.size());
    const double t0 = log.epochs.empty() ? 0.0 : log.epochs.front().timeS;
    for (const core::GnssEpoch &e : log.epochs) {
        if (!std::isfinite(e.timeS))
            continue;
        x.push_back(e.timeS - t0);
        v.push_back(e.speedMps);
    }
    setSeries(std::move(x), std::move(v), {});
    m_mode = Mode::Log;
    for (const core::BrakeRunResult &r : analysis.runs)
        if (std::isfinite(r.pedalTimeS))
            m_events.emplace_back(r.pedalTimeS - t0, tr("Run %1").arg(r.index + 1));
    retranslate();
    fill(*m_screen, true);
}

void SpeedChart::fill(Parts &p, bool resetRange)
{
    double vMax = 0, dMax = 0, dMin = 0;
    for (double v : m_speed_mps)
        if (std::isfinite(v))
            vMax = std::max(vMax, v);
    for (double d : m_decel_mps2)
        if (std::isfinite(d)) {
            dMax = std::max(dMax, d);
            dMin = std::min(dMin, d);
        }
    const double top = niceCeil(m_units.speed(vMax) * 1.12);
    chartstyle::setNiceRange(p.ySpeed, 0.0, top);
    const double dTop = niceCeil(std::max({dMax, m_markers.thresholdMps2, 1.0}) * 1.12);
    const double dBottom = dMin < -0.5 ? -niceCeil(-dMin) : 0.0;
    chartstyle::setNiceRange(p.yDecel, dBottom, dTop);
    if (resetRange) {
        const bool was = m_inRefresh;
        m_inRefresh = true;
        chartstyle::setNiceRange(p.x, m_xMin, m_xMax);
        m_inRefresh = was;
    }

    const Markers &m = m_markers;
    // The lines' labels sit above their top points: the highest stays a label's height under the
    // top of the plot, which would cut it.
    placeVertical(p.pedal, m.pedalX, top * 0.92, QStringLiteral("t_a0"));
    placeVertical(p.tr, std::isfinite(m.trX) ? m.trX : qQNaN(), top * 0.84, QStringLiteral("t_r"));
    placeVertical(p.e0, m.e0X, top * 0.76, QStringLiteral("e0"));
    placePoint(p.va0, m.pedalX, m_units.speed(m.vA0Mps), QStringLiteral("v_a0"));
    placePoint(p.b, m.bX, m_units.speed(m.vBMps), QStringLiteral("b (0.8 v_a0)"),
               LabelSide::AboveRight);
    placePoint(p.e, m.eX, m_units.speed(m.vEMps), QStringLiteral("e (0.1 v_a0)"),
               LabelSide::AboveRight);
    if (std::isfinite(m.thresholdMps2) && m_mode == Mode::Run) {
        p.threshold->replace(QList<QPointF>{QPointF(m_xMin, m.thresholdMps2),
                                            QPointF(m_xMax, m.thresholdMps2)});
        p.threshold->setVisible(true);
    } else {
        p.threshold->clear();
        p.threshold->setVisible(false);
    }
    // Changing a series' visibility shows its legend marker again: hide the unnamed ones.
    for (QAbstractSeries *s : {static_cast<QAbstractSeries *>(p.pedal),
                               static_cast<QAbstractSeries *>(p.tr),
                               static_cast<QAbstractSeries *>(p.e0),
                               static_cast<QAbstractSeries *>(p.va0),
                               static_cast<QAbstractSeries *>(p.b),
                               static_cast<QAbstractSeries *>(p.e)})
        hideLegend(p.chart, s);
    p.decel->setVisible(!m_decel_mps2.empty());
    for (QLegendMarker *lm : p.chart->legend()->markers(p.decel))
        lm->setVisible(!m_decel_mps2.empty());
    for (QLegendMarker *lm : p.chart->legend()->markers(p.threshold))
        lm->setVisible(p.threshold->isVisible());
    p.yDecel->setVisible(!m_decel_mps2.empty());

    // Log mode: one vertical line per pedal event.
    for (QLineSeries *s : p.events) {
        p.chart->removeSeries(s);
        delete s;
    }
    p.events.clear();
    for (const auto &[x, label] : m_events) {
        QLineSeries *s = verticalLine(p.chart, chartstyle::kMarkerColor, Qt::SolidLine);
        p.chart->addSeries(s);
        s->attachAxis(p.x);
        s->attachAxis(p.ySpeed);
        placeVertical(s, x, top, label);
        hideLegend(p.chart, s);
        p.events.push_back(s);
    }
    const int columns = std::max(50, int(p.chart->plotArea().width()));
    decimateInto(p, p.x->min(), p.x->max(), columns);
    if (&p == m_screen.get())
        m_printDirty = true;
}

void SpeedChart::decimateInto(Parts &p, double x0, double x1, int columns) const
{
    p.speed->replace(m_speedIndex.decimate(x0, x1, columns, m_units.speed(1.0)));
    if (!m_decel_mps2.empty())
        p.decel->replace(m_decelIndex.decimate(x0, x1, columns));
    else
        p.decel->clear();
}

void SpeedChart::refreshDecimation()
{
    if (m_inRefresh)
        return;
    m_inRefresh = true;
    const int columns = std::max(50, int(m_chart->plotArea().width()));
    decimateInto(*m_screen, m_screen->x->min(), m_screen->x->max(), columns);
    m_inRefresh = false;
}

void SpeedChart::onRangeChanged()
{
    refreshDecimation();
}

double SpeedChart::visibleXMin() const
{
    return m_screen->x->min();
}

double SpeedChart::visibleXMax() const
{
    return m_screen->x->max();
}

void SpeedChart::zoomBy(double factor, QPointF anchorValue, Qt::KeyboardModifiers mods)
{
    if (!(factor > 0))
        return;
    if (mods & Qt::ControlModifier) {
        for (QValueAxis *a : {m_screen->ySpeed, m_screen->yDecel}) {
            const double lo = a->min(), hi = a->max();
            const double mid = (lo + hi) / 2, half = (hi - lo) / 2 / factor;
            chartstyle::setNiceRange(a, mid - half, mid + half);
        }
        return;
    }
    const double x0 = m_screen->x->min(), x1 = m_screen->x->max();
    const double ax = std::clamp(anchorValue.x(), x0, x1);
    double n0 = ax - (ax - x0) / factor;
    double n1 = ax + (x1 - ax) / factor;
    const double full = m_xMax - m_xMin;
    if (n1 - n0 >= full) { // zoomed out past the data: show it all
        n0 = m_xMin;
        n1 = m_xMax;
    }
    if (n1 - n0 < 1e-3)
        return;
    chartstyle::setNiceRange(m_screen->x, n0, n1);
}

void SpeedChart::panBy(QPointF pixels)
{
    const double w = m_chart->plotArea().width();
    if (w <= 0)
        return;
    const double span = m_screen->x->max() - m_screen->x->min();
    const double dx = -pixels.x() / w * span;
    chartstyle::setNiceRange(m_screen->x, m_screen->x->min() + dx, m_screen->x->max() + dx);
}

void SpeedChart::resetView()
{
    fill(*m_screen, true);
}

QString SpeedChart::readout(QPointF value) const
{
    const double x = value.x();
    if (m_x.empty())
        return {};
    auto it = std::lower_bound(m_x.begin(), m_x.end(), x);
    std::size_t i = std::size_t(it - m_x.begin());
    if (i >= m_x.size())
        i = m_x.size() - 1;
    else if (i > 0 && std::abs(m_x[i - 1] - x) < std::abs(m_x[i] - x))
        --i;
    QString text = tr("t = %1   v = %2").arg(m_units.formatTime(m_x[i]),
                                              m_units.formatSpeed(m_speed_mps[i]));
    if (i < m_decel_mps2.size())
        text += tr("   a = %1").arg(m_units.formatDecel(m_decel_mps2[i]));
    return text;
}

void SpeedChart::render(QPainter &painter, const QRectF &target)
{
    if (!m_printScene) {
        m_printScene = std::make_unique<QGraphicsScene>();
        m_printChart = new QChart();
        m_print = std::make_unique<Parts>();
        build(m_printChart, *m_print);
        m_printChart->setAnimationOptions(QChart::NoAnimation);
        m_printScene->addItem(m_printChart);
        m_printDirty = true;
    }
    const QRectF local(QPointF(0, 0), target.size());
    if (m_printChart->geometry() != local) {
        m_printChart->setGeometry(local);
        m_printDirty = true;
    }
    if (m_printDirty) {
        retranslate();
        fill(*m_print, true);
        m_printDirty = false;
    }
    // Same visible range as the screen chart when it is zoomed; layout must be current to know
    // the plot width in device pixels.
    chartstyle::setNiceRange(m_print->x, m_screen->x->min(), m_screen->x->max());
    m_printChart->layout()->activate();
    const double scale = painter.device() ? painter.device()->devicePixelRatioF() : 1.0;
    const int columns = std::max(50, int(m_printChart->plotArea().width() * scale));
    decimateInto(*m_print, m_print->x->min(), m_print->x->max(), columns);
    m_printScene->setSceneRect(local);
    m_printScene->render(&painter, target, local, Qt::IgnoreAspectRatio);
}

} // namespace brakelab::ui
