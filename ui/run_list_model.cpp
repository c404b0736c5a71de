// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/run_list_model.h"

#include "ui/labels.h"
#include "ui/verdict_style.h"

#include <QColor>
#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace brakelab::ui {

RunListModel::RunListModel(QObject *parent) : QAbstractTableModel(parent) {}

QString RunListModel::fileLabel(int source) const
{
    // Live recordings name their runs run-001.csv, run-002.csv ... in a folder per recording: a
    // name that two files of the session share is told apart by its folder.
    const std::vector<core::SessionSource> &sources = m_session->sources();
    const QFileInfo info(sources[std::size_t(source)].path);
    const QString name = info.fileName();
    for (int i = 0; i < int(sources.size()); ++i)
        if (i != source && QFileInfo(sources[std::size_t(i)].path).fileName() == name)
            return info.dir().dirName() + u'/' + name;
    return name;
}

void RunListModel::setSession(const core::Session *session)
{
    beginResetModel();
    m_session = session;
    m_rows = session ? session->runs() : std::vector<core::RunRef>();
    endResetModel();
}

void RunListModel::insertRuns(int source, int firstRun, int count)
{
    if (!m_session || count <= 0)
        return;
    const core::RunRef at{source, firstRun};
    const auto pos = std::lower_bound(m_rows.begin(), m_rows.end(), at,
                                      [](const core::RunRef &a, const core::RunRef &b) {
                                          return a.source != b.source ? a.source < b.source
                                                                      : a.run < b.run;
                                      });
    const int row = int(pos - m_rows.begin());
    beginInsertRows(QModelIndex(), row, row + count - 1);
    std::vector<core::RunRef> added;
    added.reserve(std::size_t(count));
    for (int k = 0; k < count; ++k)
        added.push_back({source, firstRun + k});
    m_rows.insert(m_rows.begin() + row, added.begin(), added.end());
    endInsertRows();
}

void RunListModel::setUnits(const Units &units)
{
    m_units = units;
    refresh();
}

void RunListModel::refresh()
{
    const std::vector<core::RunRef> rows = m_session ? m_session->runs()
                                                     : std::vector<core::RunRef>();
    if (rows != m_rows) {
        setSession(m_session);
        return;
    }
    if (!m_rows.empty())
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColCount - 1));
    emit headerDataChanged(Qt::Horizontal, 0, ColCount - 1);
}

core::RunRef RunListModel::runAt(int row) const
{
    return row >= 0 && row < int(m_rows.size()) ? m_rows[std::size_t(row)] : core::RunRef{};
}

int RunListModel::rowOf(core::RunRef ref) const
{
    for (int i = 0; i < int(m_rows.size()); ++i)
        if (m_rows[std::size_t(i)] == ref)
            return i;
    return -1;
}

int RunListModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

int RunListModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColCount;
}

QString RunListModel::statusKey(const core::BrakeRunResult &r)
{
    return VerdictStyle::key(r);
}

QVariant RunListModel::data(const QModelIndex &index, int role) const
{
    if (!m_session || !index.isValid())
        return {};
    const core::RunRef ref = runAt(index.row());
    const core::BrakeRunResult *r = m_session->run(ref);
    if (!r)
        return {};
    if (role == StatusKeyRole)
        return statusKey(*r);
    if (role == Qt::DecorationRole && index.column() == ColStatus)
        return VerdictStyle::badge(statusKey(*r));
    if (role == Qt::TextAlignmentRole)
        return index.column() >= ColSpeed && index.column() <= ColLane
            ? QVariant(int(Qt::AlignRight | Qt::AlignVCenter)) : QVariant();
    if (role == Qt::ToolTipRole) {
        const QString &path = m_session->sources()[std::size_t(ref.source)].path;
        return tr("%1, run %2 of this file").arg(path).arg(r->index + 1);
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case ColRun:
        return index.row() + 1;
    case ColFile:
        return fileLabel(ref.source);
    case ColSpeed:
        return m_units.formatNumber(m_units.speed(r->vA0Mps), 2);
    case ColDistance:
        return m_units.formatNumber(r->brakingDistanceM, 2);
    case ColMfdd:
        return m_units.formatNumber(r->mfddMps2, 2);
    case ColTr:
        return m_units.formatNumber(r->coordinationTimeS, 3);
    case ColLane:
        return m_units.formatNumber(r->laneDepartureM, Labels::laneDecimals());
    case ColStatus:
        return Labels::runStatus(*r);
    default:
        return {};
    }
}

QVariant RunListModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (o != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, o, role);
    switch (section) {
    case ColRun:
        return tr("#");
    case ColFile:
        return tr("File");
    case ColSpeed:
        return tr("v_a0 (%1)").arg(m_units.speedSymbol());
    case ColDistance:
        return tr("S (m)");
    case ColMfdd:
        return tr("MFDD (m/s²)");
    case ColTr:
        return tr("t_r (s)");
    case ColLane:
        return tr("Δd (m)");
    case ColStatus:
        return tr("Result");
    default:
        return {};
    }
}

} // namespace brakelab::ui
