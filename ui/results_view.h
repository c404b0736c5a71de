// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/analysis/brake_analysis.h"
#include "core/model/recorded_run.h"
#include "ui/units.h"

#include <QWidget>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace brakelab::ui {

/// The results of one run, as the core computed them: every clause 7 figure with its unit, the
/// GB 7258 limit and verdict of the chosen preset, every validity check with its value and
/// limit, the processing used, and the core's notes (translated from their codes). A banner at the top says at once whether
/// the run is valid and passes, and why not.
class ResultsView : public QWidget
{
    Q_OBJECT

public:
    explicit ResultsView(QWidget *parent = nullptr);

    /// Shows a run (copied into the view; the arguments need not outlive the call). `number`:
    /// the run's 1-based number in the session's run list (the banner's "Run N"); 0 = its
    /// number within its log.
    void setRun(const core::RecordedRun &log, const core::BrakeRunResult &run,
                const core::LimitPreset *preset, const QString &presetName, int number = 0);
    void clear();
    void setUnits(const Units &units);

    /// Value / limit / verdict text of a row by key, for tests: figure keys "v_a0",
    /// "braking_distance", "mfdd", "coordination_time", "corrected_distance", "yaw", "stop_offset",
    /// "lateral_deviation", "lane_departure"; "check:<id>"; "verdict:<id>"; "overall".
    QString valueText(const QString &key) const;
    QString limitText(const QString &key) const;
    QString verdictText(const QString &key) const;
    /// The explanation of a row (its tooltip): why a check did not pass, in the current language.
    QString detailText(const QString &key) const;
    /// The lines of "Notes from the evaluation": the reasons of the checks that did not pass,
    /// then the core's notes, translated.
    QStringList noteTexts() const;
    /// The deviations section's lines (ISO 15037-2 5.1).
    QStringList deviationTexts() const;
    /// The lines of "Messages from reading the log", in order (for tests).
    QStringList decodingTexts() const;
    QString bannerText() const;
    QTreeWidget *tree() const { return m_tree; }

protected:
    void changeEvent(QEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    /// The banner, then the tree's sections top to bottom: each function adds one section.
    void rebuild();
    /// The limits' and clauses' columns as wide as their texts, or together at most half of a
    /// narrow view's width beside the verdicts, their texts wrapped.
    void fitNarrowColumns();
    void showBanner();
    void addFigures();
    void addBrakingFigures(QTreeWidgetItem *section);
    void addCorrectedDistance(QTreeWidgetItem *section);
    void addPathFigures(QTreeWidgetItem *section);
    void addVerdicts();
    void addJudgementRows(QTreeWidgetItem *section);
    void markUnjudgedVerdicts();
    void addValidityChecks();
    void addTestConditions();
    void addProcessing();
    void addReceiverRows(QTreeWidgetItem *section);
    void addNotes();
    void addDeviations();
    void addDecodingMessages();
    QTreeWidgetItem *find(const QString &key) const;

    QLabel *m_banner;
    QTreeWidget *m_tree;
    Units m_units;
    bool m_hasRun = false;
    bool m_fitting = false; ///< fitNarrowColumns() running (its resize comes back to it)
    core::BrakeRunResult m_run;
    int m_number = 0; ///< banner number, 1-based
    QString m_format;
    core::OriginSource m_originSource = core::OriginSource::Unknown;
    core::ReceiverIdentity m_receiver; ///< what the log says of its receiver
    qint64 m_rejected = 0;
    std::vector<core::Warning> m_warnings; ///< the decoder's, as the log has them
    bool m_absoluteTime = false;
    std::optional<core::LimitPreset> m_preset;
    QString m_presetName;
};

} // namespace brakelab::ui
