// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/speed_chart.h"

#include "ui/plots/chart_style.h"
#include "ui/plots/decimator.h"

#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace brakelab::ui {

struct SpeedChart::Parts {
    QChart *chart = nullptr;
    QValueAxis *x = nullptr, *ySpeed = nullptr, *yDecel = nullptr;
    QLineSeries *speed = nullptr, *decel = nullptr;
    QLineSeries *threshold = nullptr;             ///< 75 % MFDD, horizontal
    QLineSeries *pedal = nullptr, *tr = nullptr, *e0 = nullptr; ///< vertical lines
    QScatterSeries *va0 = nullptr, *b = nullptr, *e = nullptr;
    std::vector<QLineSeries *> events;            ///< log mode
    /// The markers' labels, drawn as items of the chart and placed by layoutLabels(): Qt Charts
    /// only centres a point label over its point, where it crosses the falling curve.
    struct Label {
        QXYSeries *series = nullptr; ///< the marker; its labelled point is the last one
        QGraphicsSimpleTextItem *item = nullptr;
    };
    std::vector<Label> labels;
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
    s->setVisible(true);
}

void placePoint(QScatterSeries *s, double x, double y, const QString &label)
{
    if (!std::isfinite(x) || !std::isfinite(y)) {
        s->clear();
        s->setVisible(false);
        return;
    }
    s->replace(QList<QPointF>{QPointF(x, y)});
    s->setPointLabelsFormat(label);
    s->setVisible(true);
}

/// True when the segment a-b touches the rectangle.
bool segmentHits(const QPointF &a, const QPointF &b, const QRectF &r)
{
    if (r.contains(a) || r.contains(b))
        return true;
    if (std::max(a.x(), b.x()) < r.left() || std::min(a.x(), b.x()) > r.right()
        || std::max(a.y(), b.y()) < r.top() || std::min(a.y(), b.y()) > r.bottom())
        return false;
    const QLineF seg(a, b);
    const QLineF edges[] = {QLineF(r.topLeft(), r.topRight()), QLineF(r.topRight(), r.bottomRight()),
                            QLineF(r.bottomRight(), r.bottomLeft()),
                            QLineF(r.bottomLeft(), r.topLeft())};
    for (const QLineF &e : edges)
        if (seg.intersects(e, nullptr) == QLineF::BoundedIntersection)
            return true;
    return false;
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
    connect(m_screen->ySpeed, &QValueAxis::rangeChanged, this, &SpeedChart::onRangeChanged);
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
    for (QXYSeries *s : {static_cast<QXYSeries *>(p.pedal), static_cast<QXYSeries *>(p.tr),
                         static_cast<QXYSeries *>(p.e0), static_cast<QXYSeries *>(p.va0),
                         static_cast<QXYSeries *>(p.b), static_cast<QXYSeries *>(p.e)}) {
        auto *item = new QGraphicsSimpleTextItem(chart);
        item->setBrush(s->pointLabelsColor());
        item->setFont(s->pointLabelsFont());
        item->setZValue(1000); // over the series
        item->setVisible(false);
        p.labels.push_back({s, item});
    }
}

void SpeedChart::layoutLabels(Parts &p) const
{
    QChart *chart = p.chart;
    const QRectF plot = chart->plotArea();
    // What a label must not cross: the curves as drawn, the marker lines, the threshold.
    std::vector<std::vector<QPointF>> obstacles;
    for (QXYSeries *s : {static_cast<QXYSeries *>(p.speed), static_cast<QXYSeries *>(p.decel),
                         static_cast<QXYSeries *>(p.threshold), static_cast<QXYSeries *>(p.pedal),
                         static_cast<QXYSeries *>(p.tr), static_cast<QXYSeries *>(p.e0)}) {
        if (!s->isVisible() || s->count() == 0)
            continue;
        std::vector<QPointF> pts;
        pts.reserve(std::size_t(s->count()));
        for (int i = 0; i < s->count(); ++i)
            pts.push_back(chart->mapToPosition(s->at(i), s));
        obstacles.push_back(std::move(pts));
    }
    std::vector<QRectF> taken;
    // Marker points (v_a0, b, e) are dots to keep clear of too.
    for (QXYSeries *s : {static_cast<QXYSeries *>(p.va0), static_cast<QXYSeries *>(p.b),
                         static_cast<QXYSeries *>(p.e)})
        if (s->isVisible() && s->count() > 0) {
            const QPointF c = chart->mapToPosition(s->at(0), s);
            taken.emplace_back(c.x() - 5, c.y() - 5, 10, 10);
        }
    auto conflicts = [&](const QRectF &r) {
        int n = 0;
        for (const std::vector<QPointF> &pts : obstacles)
            for (std::size_t i = 0; i + 1 < pts.size(); ++i)
                if (segmentHits(pts[i], pts[i + 1], r)) {
                    ++n;
                    break;
                }
        for (const QRectF &t : taken)
            if (t.intersects(r))
                ++n;
        return n;
    };
    for (const Parts::Label &l : p.labels) {
        const bool shown = l.series->isVisible() && l.series->count() > 0;
        l.item->setVisible(shown);
        if (!shown)
            continue;
        l.item->setText(l.series->pointLabelsFormat());
        const QRectF box = l.item->boundingRect();
        const double w = box.width(), h = box.height(), gap = 4;
        const QPointF at = chart->mapToPosition(l.series->at(l.series->count() - 1), l.series);
        // Candidates by preference: beside the point, then further out along the axes.
        std::vector<QPointF> tops;
        for (double dy : {0.0, 1.0, 2.0, 3.0, 4.0})
            for (double dx : {0.0, 1.0, 2.0}) {
                const double ox = gap + dx * w * 0.5, oy = gap + dy * h;
                tops.emplace_back(at.x() + ox, at.y() - oy - h);     // above right
                tops.emplace_back(at.x() - ox - w, at.y() - oy - h); // above left
                tops.emplace_back(at.x() + ox, at.y() + oy);         // below right
                tops.emplace_back(at.x() - ox - w, at.y() + oy);     // below left
            }
        QRectF best;
        int bestN = std::numeric_limits<int>::max();
        for (const QPointF &tl : tops) {
            QRectF r(tl, QSizeF(w, h));
            // Inside the plot: move it in rather than drop it.
            r.moveLeft(std::clamp(r.left(), plot.left() + 1, std::max(plot.left() + 1,
                                                                       plot.right() - w - 1)));
            r.moveTop(std::clamp(r.top(), plot.top() + 1, std::max(plot.top() + 1,
                                                                    plot.bottom() - h - 1)));
            const int n = conflicts(r);
            if (n < bestN) {
                bestN = n;
                best = r;
                if (n == 0)
                    break;
            }
        }
        l.item->setPos(best.topLeft() - box.topLeft());
        taken.push_back(best);
    }
}

QList<SpeedChart::LabelBox> SpeedChart::labelBoxes(bool print) const
{
    QList<LabelBox> out;
    const Parts *p = print ? m_print.get() : m_screen.get();
    if (!p)
        return out;
    for (const Parts::Label &l : p->labels)
        if (l.item->isVisible())
            out.push_back({l.item->text(), l.item->mapRectToParent(l.item->boundingRect())});
    return out;
}

QRectF SpeedChart::plotArea(bool print) const
{
    const Parts *p = print ? m_print.get() : m_screen.get();
    return p ? p->chart->plotArea() : QRectF();
}

QChart *SpeedChart::printChart() const
{
    return m_printChart;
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
    placePoint(p.b, m.bX, m_units.speed(m.vBMps), QStringLiteral("b (0.8 v_a0)"));
    placePoint(p.e, m.eX, m_units.speed(m.vEMps), QStringLiteral("e (0.1 v_a0)"));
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
        // A run's name over its pedal line (log mode has no other labels to keep clear of).
        s->setPointLabelsVisible(true);
        s->setPointConfiguration(0, QXYSeries::PointConfiguration::LabelVisibility, false);
        s->setPointConfiguration(1, QXYSeries::PointConfiguration::LabelVisibility, true);
        hideLegend(p.chart, s);
        p.events.push_back(s);
    }
    const int columns = std::max(50, int(p.chart->plotArea().width()));
    decimateInto(p, p.x->min(), p.x->max(), columns);
    layoutLabels(p);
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
    layoutLabels(*m_screen);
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
    layoutLabels(*m_print);
    m_printScene->setSceneRect(local);
    m_printScene->render(&painter, target, local, Qt::IgnoreAspectRatio);
}

} // namespace brakelab::ui
