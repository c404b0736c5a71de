// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/archive/archive_list_model.h"

#include "ui/labels.h"
#include "ui/verdict_style.h"

#include <QColor>
#include <QFont>

namespace brakelab::ui {

ArchiveListModel::ArchiveListModel(QObject *parent)
    : QAbstractTableModel(parent)
{
}

void ArchiveListModel::setTests(std::vector<archive::TestSummary> tests)
{
    beginResetModel();
    m_tests = std::move(tests);
    endResetModel();
}

const archive::TestSummary *ArchiveListModel::testAt(int row) const
{
    return row >= 0 && row < int(m_tests.size()) ? &m_tests[std::size_t(row)] : nullptr;
}

int ArchiveListModel::rowOfId(qint64 id) const
{
    for (int i = 0; i < int(m_tests.size()); ++i)
        if (m_tests[std::size_t(i)].id == id)
            return i;
    return -1;
}

QString ArchiveListModel::verdictText(const QString &key)
{
    if (key == QLatin1String("pass"))
        return tr("Pass");
    if (key == QLatin1String("fail"))
        return tr("Fail");
    if (key == QLatin1String("invalid"))
        return tr("Invalid");
    if (key == QLatin1String("conditional_pass"))
        return Labels::status(core::CheckStatus::ConditionalPass);
    if (key == QLatin1String("conditional_fail"))
        return Labels::status(core::CheckStatus::ConditionalFail);
    return tr("Not judged");
}

int ArchiveListModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_tests.size());
}

int ArchiveListModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColCount;
}

QVariant ArchiveListModel::data(const QModelIndex &index, int role) const
{
    const archive::TestSummary *t = testAt(index.row());
    if (!t)
        return {};
    if (role == IdRole)
        return t->id;
    if (role == Qt::DecorationRole && index.column() == ColVerdict)
        return t->voided ? VerdictStyle::badge(VerdictStyle::voidColor())
                         : VerdictStyle::badge(t->verdict);
    if (role == Qt::FontRole && t->voided) {
        QFont f;
        f.setStrikeOut(index.column() != ColStatus);
        f.setBold(index.column() == ColStatus);
        return f;
    }
    if (role == Qt::ForegroundRole && t->voided)
        return index.column() == ColStatus ? QColor(0xb0, 0x00, 0x20) : QColor(0x80, 0x80, 0x80);
    if (role == Qt::ToolTipRole) {
        if (t->voided)
            return tr("Test %1 is void (see its details)").arg(t->id);
        return tr("Test %1, version %2").arg(t->id).arg(t->version);
    }
    if (role == Qt::TextAlignmentRole && (index.column() == ColRuns || index.column() == ColVersion))
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case ColDate:
        return t->date.left(16).replace(u'T', u' ');
    case ColPlate:
        return t->plate;
    case ColVin:
        return t->vin;
    case ColMake:
        return t->makeModel;
    case ColOperator:
        return t->operatorName;
    case ColSite:
        return t->site;
    case ColRuns:
        return t->runs;
    case ColVerdict:
        return verdictText(t->verdict);
    case ColVersion:
        return t->version;
    case ColStatus:
    {
        QString status = t->voided ? tr("Void") : t->version > 1 ? tr("Amended") : QString();
        // A laptop's test uploaded to the station's server (archive sync).
        if (t->synced)
            status = status.isEmpty() ? tr("Synced") : tr("%1, synced").arg(status);
        return status;
    }
    default:
        return {};
    }
}

QVariant ArchiveListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case ColDate:
        return tr("Test date");
    case ColPlate:
        return tr("Plate");
    case ColVin:
        return tr("VIN");
    case ColMake:
        return tr("Make and model");
    case ColOperator:
        return tr("Operator");
    case ColSite:
        return tr("Site");
    case ColRuns:
        return tr("Runs");
    case ColVerdict:
        return tr("Verdict");
    case ColVersion:
        return tr("Version");
    case ColStatus:
        return tr("Status");
    default:
        return {};
    }
}

void ArchiveListModel::retranslate()
{
    emit headerDataChanged(Qt::Horizontal, 0, ColCount - 1);
    if (!m_tests.empty())
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColCount - 1));
}

} // namespace brakelab::ui
