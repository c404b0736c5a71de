// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/archive/archive_types.h"

#include <QAbstractTableModel>

#include <vector>

namespace brakelab::ui {

/// The tests the Archive window lists (their current versions), newest first: date, plate, VIN,
/// make and model, operator, site, runs, verdict (badge), version, and a void test marked.
class ArchiveListModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { ColDate, ColPlate, ColVin, ColMake, ColOperator, ColSite, ColRuns, ColVerdict,
                  ColVersion, ColStatus, ColCount };
    /// Qt::UserRole: the version id of the row (qint64).
    static constexpr int IdRole = Qt::UserRole;

    explicit ArchiveListModel(QObject *parent = nullptr);

    void setTests(std::vector<archive::TestSummary> tests);
    const std::vector<archive::TestSummary> &tests() const { return m_tests; }
    const archive::TestSummary *testAt(int row) const;
    int rowOfId(qint64 id) const;

    /// "Pass", "Fail", "Invalid", "Conditional pass", "Conditional fail", "Not judged"
    /// (translated) for a verdict key.
    static QString verdictText(const QString &key);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    void retranslate();

private:
    std::vector<archive::TestSummary> m_tests;
};

} // namespace brakelab::ui
