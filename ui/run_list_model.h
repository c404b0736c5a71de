// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/report/session.h"
#include "ui/units.h"

#include <QAbstractTableModel>

#include <vector>

namespace brakelab::ui {

/// The session's runs, one row each: number, file, key clause 7 figures and a pass / fail /
/// invalid badge (Qt::DecorationRole colour chip, Qt::DisplayRole text).
class RunListModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { ColRun, ColFile, ColSpeed, ColDistance, ColMfdd, ColTr, ColLane, ColStatus,
                  ColCount };
    /// Data role holding the run's overall key: "pass", "fail", "invalid", "not_judged".
    static constexpr int StatusKeyRole = Qt::UserRole + 1;

    explicit RunListModel(QObject *parent = nullptr);

    /// Rebuilds the rows from the session (the session must outlive the model's use of it).
    void setSession(const core::Session *session);
    void setUnits(const Units &units);
    /// Call after the session's results changed (re-evaluation): same rows, new values.
    void refresh();
    /// Rows for runs [firstRun, firstRun + count) of `source`, just appended to its analysis (a
    /// log's runs evaluated in the background): inserted, the other rows and the selection
    /// stay.
    void insertRuns(int source, int firstRun, int count);

    core::RunRef runAt(int row) const;
    int rowOf(core::RunRef ref) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;

    static QString statusKey(const core::BrakeRunResult &r);
    /// The file column of a source: its file name, with its folder where another file of the
    /// session has the same name (two live recordings' run-001.csv).
    QString fileLabel(int source) const;

private:
    const core::Session *m_session = nullptr;
    std::vector<core::RunRef> m_rows;
    Units m_units;
};

} // namespace brakelab::ui
