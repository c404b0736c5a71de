// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Finds texts that do not fit (tests/ui/tst_layout.cpp; docs/gui.md, "Small screens"): walks every
// visible widget under a window and compares the space each text needs, in its own font, with the
// space it gets: labels (plain, wrapped and rich text), buttons and tool buttons, check boxes,
// group box titles, line edits (spin boxes, date edits and editable combo boxes have one), combo
// boxes, dock titles, menu bar and tool bar entries, item view header sections and cells (tables
// and trees, wrapped or not), and every text a chart draws (legend entries, titles, axis titles:
// Qt Charts cuts what does not fit with "..."). A text is also cut when an ancestor clips its
// widget (outside a scroll area, where scrolling reaches it), or when a view's columns need more
// width than the view has. Nothing here knows the application's widgets: what others add later is
// checked the same way.

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractScrollArea>
#include <QApplication>
#include <QCheckBox>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDockWidget>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollBar>
#include <QStyle>
#include <QStyleOption>
#include <QTextDocument>
#include <QToolBar>
#include <QToolButton>
#include <QTreeView>

#include <algorithm>
#include <functional>

namespace brakelab::test {

class LayoutAudit
{
public:
    /// Smallest font accepted anywhere (points; charts' tick labels are 8.5 pt).
    double minPointSize = 8.0;

    /// Checks `root` and every visible widget under it.
    void audit(QWidget *root)
    {
        m_root = root;
        checkWidget(root);
        for (QWidget *w : root->findChildren<QWidget *>())
            checkWidget(w);
    }

    QStringList failures() const { return m_failures; }
    int textsChecked() const { return m_texts; }

private:
    QWidget *m_root = nullptr;
    QStringList m_failures;
    int m_texts = 0;

    static QString plain(QString s)
    {
        // Mnemonics: "&Open" shows "Open", "&&" shows "&".
        s.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
        s.remove(u'&');
        s.replace(u'\x01', u'&');
        return s;
    }

    QString where(const QWidget *w) const
    {
        QStringList chain;
        for (const QWidget *p = w; p && p != m_root->parentWidget(); p = p->parentWidget()) {
            QString n = QString::fromLatin1(p->metaObject()->className());
            if (!p->objectName().isEmpty() && !p->objectName().startsWith(QLatin1String("qt_")))
                n += u'#' + p->objectName();
            chain.prepend(n);
            if (chain.size() >= 4)
                break;
        }
        return chain.join(QStringLiteral(" > "));
    }

    void fail(const QWidget *w, const QString &text, const QString &why)
    {
        m_failures << QStringLiteral("%1 \"%2\": %3").arg(where(w), text.left(80), why);
    }

    bool fontOk(const QWidget *w, const QString &text, const QFont &f)
    {
        ++m_texts;
        const double pt = f.pointSizeF() > 0 ? f.pointSizeF() : f.pixelSize() * 72.0 / 96.0;
        if (pt + 1e-6 < minPointSize) {
            fail(w, text, QStringLiteral("font %1 pt is smaller than %2 pt").arg(pt).arg(minPointSize));
            return false;
        }
        return true;
    }

    static bool shown(const QWidget *w)
    {
        return w->isVisible() && w->width() > 0 && w->height() > 0;
    }

    /// The part of `w` its ancestors let show, up to the window or a scroll area's viewport
    /// (scrolling reaches the rest): empty/short when cut.
    bool clippedByAncestors(const QWidget *w, QString *why) const
    {
        QRect r = w->rect();
        const QWidget *child = w;
        for (const QWidget *p = w->parentWidget(); p; child = p, p = p->parentWidget()) {
            r.translate(child->pos());
            const QRect visible = r.intersected(p->rect());
            if (visible != r) {
                if (qobject_cast<const QAbstractScrollArea *>(p->parentWidget())
                    && static_cast<const QAbstractScrollArea *>(p->parentWidget())->viewport() == p)
                    return false; // inside a scroll area: scrolling shows it
                *why = QStringLiteral("cut by %1 (%2×%3 of %4×%5 shown)")
                           .arg(QString::fromLatin1(p->metaObject()->className()))
                           .arg(visible.width()).arg(visible.height())
                           .arg(r.width()).arg(r.height());
                return true;
            }
            if (p->isWindow())
                break;
        }
        return false;
    }

    void needWidth(const QWidget *w, const QString &text, int need, int have)
    {
        if (need > have)
            fail(w, text, QStringLiteral("needs %1 px wide, has %2").arg(need).arg(have));
    }

    void needHeight(const QWidget *w, const QString &text, int need, int have)
    {
        // One pixel of a line's height is leading or rounding of fractional font sizes, not ink.
        if (need > have + 1)
            fail(w, text, QStringLiteral("needs %1 px high, has %2").arg(need).arg(have));
    }

    static QSize textSize(const QFontMetrics &fm, const QString &text)
    {
        const QStringList lines = text.split(u'\n');
        int wide = 0;
        for (const QString &l : lines)
            wide = std::max(wide, fm.horizontalAdvance(l));
        return {wide, int(lines.size()) * fm.lineSpacing() - fm.leading()};
    }

    void checkWidget(QWidget *w)
    {
        if (!shown(w))
            return;
        if (auto *l = qobject_cast<QLabel *>(w))
            checkLabel(l);
        else if (auto *b = qobject_cast<QAbstractButton *>(w))
            checkButton(b);
        else if (auto *g = qobject_cast<QGroupBox *>(w))
            checkGroupBox(g);
        else if (auto *e = qobject_cast<QLineEdit *>(w))
            checkLineEdit(e);
        else if (auto *c = qobject_cast<QComboBox *>(w))
            checkCombo(c);
        else if (auto *d = qobject_cast<QDockWidget *>(w))
            checkDock(d);
        else if (auto *m = qobject_cast<QMenuBar *>(w))
            checkMenuBar(m);
        else if (auto *t = qobject_cast<QToolBar *>(w))
            checkToolBar(t);
        if (auto *v = qobject_cast<QAbstractItemView *>(w))
            checkItemView(v);
        if (auto *cv = qobject_cast<QChartView *>(w))
            checkChart(cv);
    }

    void checkClip(QWidget *w, const QString &text)
    {
        QString why;
        if (clippedByAncestors(w, &why))
            fail(w, text, why);
    }

    void checkLabel(QLabel *l)
    {
        const QString text = l->text();
        if (text.trimmed().isEmpty() || !l->pixmap().isNull())
            return;
        if (!fontOk(l, text, l->font()))
            return;
        checkClip(l, text);
        const QRect cr = l->contentsRect().adjusted(l->margin(), l->margin(), -l->margin(),
                                                    -l->margin());
        const int indent = l->indent() > 0 ? l->indent() : 0;
        const bool rich = l->textFormat() == Qt::RichText
            || (l->textFormat() == Qt::AutoText && Qt::mightBeRichText(text));
        if (rich) {
            QTextDocument doc;
            doc.setDefaultFont(l->font());
            doc.setDocumentMargin(0);
            doc.setHtml(text);
            if (l->wordWrap()) {
                doc.setTextWidth(cr.width() - indent);
                needHeight(l, text, int(std::ceil(doc.size().height())), cr.height());
            } else {
                needWidth(l, text, int(std::ceil(doc.idealWidth())) + indent, cr.width());
                needHeight(l, text, int(std::ceil(doc.size().height())), cr.height());
            }
            return;
        }
        const QFontMetrics fm(l->font());
        if (l->wordWrap()) {
            const QRect need = fm.boundingRect(QRect(0, 0, cr.width() - indent, 1 << 20),
                                               int(l->alignment()) | Qt::TextWordWrap, text);
            needHeight(l, text, need.height(), cr.height());
            // A single word longer than the line runs out of the label.
            needWidth(l, text, need.width(), cr.width() - indent);
        } else {
            const QSize need = textSize(fm, text);
            needWidth(l, text, need.width() + indent, cr.width());
            needHeight(l, text, need.height(), cr.height());
        }
    }

    void checkButton(QAbstractButton *b)
    {
        const QString text = plain(b->text());
        if (text.trimmed().isEmpty())
            return;
        if (!fontOk(b, text, b->font()))
            return;
        checkClip(b, text);
        const QFontMetrics fm(b->font());
        const int tw = textSize(fm, text).width();
        if (auto *tb = qobject_cast<QToolButton *>(b)) {
            if (tb->toolButtonStyle() == Qt::ToolButtonIconOnly)
                return;
            needWidth(b, text, tb->sizeHint().width(), tb->width());
            return;
        }
        QStyleOptionButton opt;
        opt.initFrom(b);
        opt.text = b->text();
        opt.icon = b->icon();
        opt.iconSize = b->iconSize();
        QStyle::SubElement contents = QStyle::SE_PushButtonContents;
        if (qobject_cast<QCheckBox *>(b))
            contents = QStyle::SE_CheckBoxContents;
        else if (qobject_cast<QRadioButton *>(b))
            contents = QStyle::SE_RadioButtonContents;
        const QRect cr = b->style()->subElementRect(contents, &opt, b);
        int need = tw;
        if (contents == QStyle::SE_PushButtonContents && !b->icon().isNull())
            need += b->iconSize().width() + 4;
        needWidth(b, text, need, cr.width());
        needHeight(b, text, textSize(fm, text).height(), b->height());
    }

    void checkGroupBox(QGroupBox *g)
    {
        const QString text = plain(g->title());
        if (text.isEmpty() || !fontOk(g, text, g->font()))
            return;
        checkClip(g, text);
        QStyleOptionGroupBox opt;
        opt.initFrom(g);
        opt.text = g->title();
        opt.subControls = QStyle::SC_GroupBoxLabel | QStyle::SC_GroupBoxFrame;
        if (g->isCheckable())
            opt.subControls |= QStyle::SC_GroupBoxCheckBox;
        const QRect label = g->style()->subControlRect(QStyle::CC_GroupBox, &opt,
                                                       QStyle::SC_GroupBoxLabel, g);
        // The label's rect is laid out for the whole title: it must lie inside the box.
        needWidth(g, text, label.right() + 1, g->width());
        needWidth(g, text, QFontMetrics(g->font()).horizontalAdvance(text), label.width());
    }

    void checkLineEdit(QLineEdit *e)
    {
        const QString text = e->text();
        if (text.isEmpty() || !fontOk(e, text, e->font()))
            return;
        checkClip(e, text);
        const QMargins m = e->textMargins();
        const int frame = e->hasFrame() ? e->style()->pixelMetric(QStyle::PM_DefaultFrameWidth, nullptr, e) : 0;
        // QLineEdit keeps 2 px on each side of the text inside its frame.
        const int have = e->width() - 2 * frame - 4 - m.left() - m.right();
        needWidth(e, text, QFontMetrics(e->font()).horizontalAdvance(text), have);
    }

    void checkCombo(QComboBox *c)
    {
        if (c->isEditable())
            return; // its QLineEdit is checked
        const QString text = c->currentText();
        if (text.isEmpty() || !fontOk(c, text, c->font()))
            return;
        checkClip(c, text);
        QStyleOptionComboBox opt;
        opt.initFrom(c);
        opt.editable = false;
        opt.frame = c->hasFrame();
        opt.currentText = text;
        opt.subControls = QStyle::SC_All;
        const QRect field = c->style()->subControlRect(QStyle::CC_ComboBox, &opt,
                                                       QStyle::SC_ComboBoxEditField, c);
        int need = QFontMetrics(c->font()).horizontalAdvance(text);
        if (!c->itemIcon(c->currentIndex()).isNull())
            need += c->iconSize().width() + 4;
        needWidth(c, text, need, field.width());
    }

    void checkDock(QDockWidget *d)
    {
        const QString text = plain(d->windowTitle());
        if (text.isEmpty() || d->titleBarWidget() || !fontOk(d, text, d->font()))
            return;
        QStyleOptionDockWidget opt;
        opt.initFrom(d);
        opt.title = d->windowTitle();
        opt.closable = d->features() & QDockWidget::DockWidgetClosable;
        opt.movable = d->features() & QDockWidget::DockWidgetMovable;
        opt.floatable = d->features() & QDockWidget::DockWidgetFloatable;
        const int h = d->widget() ? d->widget()->y() : 20;
        opt.rect = QRect(0, 0, d->width(), h);
        const QRect title = d->style()->subElementRect(QStyle::SE_DockWidgetTitleBarText, &opt, d);
        needWidth(d, text, QFontMetrics(d->font()).horizontalAdvance(text), title.width());
    }

    void checkMenuBar(QMenuBar *m)
    {
        for (QAction *a : m->actions()) {
            if (!a->isVisible() || a->isSeparator())
                continue;
            const QString text = plain(a->text());
            if (!fontOk(m, text, m->font()))
                continue;
            const QRect g = m->actionGeometry(a);
            if (g.isEmpty() || !m->rect().contains(g))
                fail(m, text, QStringLiteral("menu not shown in the menu bar (%1 px wide)").arg(m->width()));
        }
    }

    void checkToolBar(QToolBar *t)
    {
        for (QAction *a : t->actions()) {
            if (!a->isVisible() || a->isSeparator())
                continue;
            QWidget *w = t->widgetForAction(a);
            if (!w || !w->isVisible())
                fail(t, plain(a->text()), QStringLiteral("moved out of the tool bar (%1 px wide)").arg(t->width()));
        }
    }

    void checkHeader(QAbstractItemView *v, QHeaderView *h)
    {
        if (!h || !shown(h) || !v->model())
            return;
        const QAbstractItemModel *m = v->model();
        const Qt::Orientation o = h->orientation();
        const int n = o == Qt::Horizontal ? m->columnCount() : m->rowCount();
        for (int i = 0; i < n; ++i) {
            if (h->isSectionHidden(i))
                continue;
            const QString text = m->headerData(i, o, Qt::DisplayRole).toString();
            if (text.isEmpty())
                continue;
            QFont f = h->font();
            const QVariant fv = m->headerData(i, o, Qt::FontRole);
            if (fv.canConvert<QFont>())
                f = fv.value<QFont>();
            if (!fontOk(h, text, f))
                continue;
            const QSize need = textSize(QFontMetrics(f), text);
            const int margin = h->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, h);
            if (o == Qt::Horizontal) {
                needWidth(h, text, need.width() + 2 * margin, h->sectionSize(i));
                needHeight(h, text, need.height(), h->height());
                const int right = h->sectionViewportPosition(i) + h->sectionSize(i);
                if (h->sectionViewportPosition(i) < 0 || right > h->viewport()->width() + 1) {
                    QStringList sizes;
                    for (int j = 0; j < n; ++j)
                        sizes << QString::number(h->isSectionHidden(j) ? 0 : h->sectionSize(j));
                    fail(h, text, QStringLiteral("column outside the view (%1..%2 of %3 px; "
                                                 "columns %4): scrolled away")
                                      .arg(h->sectionViewportPosition(i)).arg(right)
                                      .arg(h->viewport()->width()).arg(sizes.join(u',')));
                }
            }
        }
    }

    void checkCells(QAbstractItemView *v, const QModelIndex &parent, int &budget)
    {
        const QAbstractItemModel *m = v->model();
        auto *tree = qobject_cast<QTreeView *>(v);
        const bool wrap = v->property("wordWrap").toBool();
        const int margin = v->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, v) + 1;
        for (int row = 0; row < m->rowCount(parent) && budget > 0; ++row, --budget) {
            for (int col = 0; col < m->columnCount(parent); ++col) {
                if (tree && tree->isColumnHidden(col))
                    continue;
                const QModelIndex idx = m->index(row, col, parent);
                const QString text = idx.data(Qt::DisplayRole).toString();
                if (text.isEmpty())
                    continue;
                QFont f = v->font();
                const QVariant fv = idx.data(Qt::FontRole);
                if (fv.canConvert<QFont>())
                    f = fv.value<QFont>();
                if (!fontOk(v, text, f))
                    continue;
                const QRect r = v->visualRect(idx);
                if (r.isEmpty())
                    continue;
                int have = r.width() - 2 * margin;
                const QVariant deco = idx.data(Qt::DecorationRole);
                if (deco.isValid() && !deco.isNull()) {
                    // A pixmap or image is drawn at its own size, an icon at the view's.
                    int icon = v->iconSize().isValid() ? v->iconSize().width()
                        : v->style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, v);
                    if (deco.typeId() == QMetaType::QPixmap)
                        icon = int(deco.value<QPixmap>().deviceIndependentSize().width());
                    else if (deco.typeId() == QMetaType::QImage)
                        icon = int(deco.value<QImage>().deviceIndependentSize().width());
                    have -= icon + 2 * margin;
                }
                if (idx.data(Qt::CheckStateRole).isValid())
                    have -= v->style()->pixelMetric(QStyle::PM_IndicatorWidth, nullptr, v) + 2 * margin;
                const QFontMetrics fm(f);
                if (wrap) {
                    const QRect need = fm.boundingRect(QRect(0, 0, have, 1 << 20),
                                                       Qt::TextWordWrap, text);
                    needHeight(v, text, need.height(), r.height());
                    needWidth(v, text, need.width(), have);
                } else {
                    const QSize need = textSize(fm, text);
                    needWidth(v, text, need.width(), have);
                    needHeight(v, text, need.height(), r.height());
                }
            }
            if (tree) {
                const QModelIndex first = m->index(row, 0, parent);
                if (m->hasChildren(first) && tree->isExpanded(first))
                    checkCells(v, first, budget);
            }
        }
    }

    void checkItemView(QAbstractItemView *v)
    {
        if (!v->model())
            return;
        checkClip(v, QStringLiteral("(item view)"));
        if (auto *tree = qobject_cast<QTreeView *>(v))
            checkHeader(v, tree->header());
        if (auto *table = qobject_cast<QAbstractItemView *>(v)) {
            if (auto *h = table->findChild<QHeaderView *>(); h && !qobject_cast<QTreeView *>(v))
                for (QHeaderView *hv : table->findChildren<QHeaderView *>())
                    if (hv->parentWidget() == table)
                        checkHeader(v, hv);
        }
        int budget = 300;
        checkCells(v, QModelIndex(), budget);
    }

    void checkChart(QChartView *cv)
    {
        QChart *chart = cv->chart();
        if (!chart || !cv->scene())
            return;
        checkClip(cv, QStringLiteral("(chart)"));
        const QRectF shownArea = cv->mapToScene(cv->viewport()->rect()).boundingRect();
        QStringList drawn;
        for (QGraphicsItem *item : cv->scene()->items()) {
            if (!item->isVisible())
                continue;
            QString text;
            QFont font;
            if (auto *t = dynamic_cast<QGraphicsTextItem *>(item)) {
                text = t->toPlainText();
                font = t->font();
            } else if (auto *s = dynamic_cast<QGraphicsSimpleTextItem *>(item)) {
                text = s->text();
                font = s->font();
            } else {
                continue;
            }
            if (text.trimmed().isEmpty())
                continue;
            drawn << text;
            if (!fontOk(cv, text, font))
                continue;
            if (text.endsWith(QLatin1String("...")) || text.endsWith(u'…'))
                fail(cv, text, QStringLiteral("cut by the chart (no room for it)"));
            const QRectF r = item->sceneBoundingRect();
            if (!shownArea.adjusted(-1, -1, 1, 1).contains(r))
                fail(cv, text, QStringLiteral("drawn outside the visible chart"));
        }
        // Every visible legend entry is drawn in full.
        for (QLegendMarker *marker : chart->legend()->markers()) {
            if (!marker->isVisible() || marker->label().isEmpty() || !chart->legend()->isVisible())
                continue;
            if (!drawn.contains(marker->label()))
                fail(cv, marker->label(), QStringLiteral("legend entry not drawn in full"));
        }
    }
};

} // namespace brakelab::test
