// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/model/recorded_run.h"

#include <algorithm>
#include <numeric>

namespace brakelab::core::formats {

/// Keeps the columns of a row-oriented log that a decoder does not read into epochs (a VBOX
/// analogue or CAN column, a CSV column BrakeLab does not otherwise read) as
/// RecordedRun::channels, for a trigger by channel (core/analysis/run_trigger.h). All kept
/// columns share the rows' times.
class ChannelCollector {
public:
    /// Column `column` of every row becomes the channel `name` (unit as the log gives it).
    void addColumn(int column, QString name, QString unit)
    {
        m_columns.push_back(column);
        m_channels.push_back(LoggedChannel{std::move(name), std::move(unit), {}, {}});
    }
    void clear()
    {
        m_columns.clear();
        m_channels.clear();
    }
    bool empty() const { return m_columns.empty(); }
    /// One row at `timeS` (the epoch's time); `valueOf(column)` gives NaN where unreadable.
    template<typename F>
    void row(double timeS, F &&valueOf)
    {
        for (std::size_t i = 0; i < m_columns.size(); ++i) {
            m_channels[i].timeS.push_back(timeS);
            m_channels[i].values.push_back(valueOf(m_columns[i]));
        }
    }
    /// The channels, their samples in time order (a log's rows may not be).
    std::vector<LoggedChannel> take()
    {
        if (!m_channels.empty() && !std::is_sorted(m_channels[0].timeS.begin(),
                                                   m_channels[0].timeS.end())) {
            const std::vector<double> &t = m_channels[0].timeS;
            std::vector<std::size_t> order(t.size());
            std::iota(order.begin(), order.end(), std::size_t(0));
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b) { return t[a] < t[b]; });
            std::vector<double> tmp(order.size());
            for (LoggedChannel &ch : m_channels)
                for (std::vector<double> *v : {&ch.timeS, &ch.values}) {
                    for (std::size_t k = 0; k < order.size(); ++k)
                        tmp[k] = (*v)[order[k]];
                    v->swap(tmp);
                }
        }
        // A long log's vectors grew by doubling: give back what they do not use.
        for (LoggedChannel &ch : m_channels) {
            ch.timeS.shrink_to_fit();
            ch.values.shrink_to_fit();
        }
        m_columns.clear();
        return std::move(m_channels);
    }

private:
    std::vector<int> m_columns;
    std::vector<LoggedChannel> m_channels;
};

} // namespace brakelab::core::formats
