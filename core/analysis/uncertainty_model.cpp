// SPDX-License-Identifier: GPL-3.0-or-later
// The model of docs/uncertainty.md U1: the intermediate quantities of a run's figures, the final
// figures as functions of them with their Jacobian beside them, and the copy of the channels
// around a run that both methods perturb.
#include "core/analysis/uncertainty_internal.h"

#include "core/analysis/brake_analysis.h"
#include "core/analysis/clause7_formulas.h"

#include <algorithm>
#include <cmath>

namespace brakelab::core::uncertainty_internal {

using namespace clause7;

QVector quantities(const RunFigures &f, const Channels &c)
{
    QVector q;
    q.setConstant(kNaN);
    if (!f.window.inside)
        return q;
    q[QVa0] = f.initial.vA0Mps;
    q[QS] = f.brakingDistanceM;
    q[QMfdd] = f.mfdd.mfddMps2;
    q[QTr] = f.coordination.timeS;
    q[QYaw] = f.yawDeg;
    if (f.line.ok && f.stopped) {
        q[QX] = f.offset.signedM;
        if (f.offset.lateralEpoch >= 0) {
            const std::size_t k = std::size_t(f.offset.lateralEpoch);
            q[QLat] = f.line.offset(c.e[k], c.n[k]);
        } else {
            q[QLat] = f.line.offset(f.initial.eastM, f.initial.northM);
        }
    }
    return q;
}

std::array<double, kUncertainFigureCount> finalFigures(const QVector &q, const RunFigures &f)
{
    std::array<double, kUncertainFigureCount> y{};
    y[0] = q[QVa0];
    y[1] = q[QS];
    y[2] = q[QMfdd];
    y[3] = q[QTr];
    y[4] = f.nominalSpeedOutOfRange // no S_norm far from v'_0 (R14), as the figure itself
        ? kNaN
        : q[QS] + distanceCorrection(q[QTr], f.nominalSpeedMps, q[QVa0], q[QMfdd]);
    y[5] = q[QYaw];
    y[6] = std::abs(q[QX]);
    y[7] = std::max(std::abs(q[QLat]), std::abs(q[QX]));
    y[8] = laneDepartureFormula(std::abs(q[QX]), q[QYaw], f.vehicleWidthM, f.vehicleLengthM,
                                f.laneWidthM);
    return y;
}

std::array<QVector, kUncertainFigureCount> jacobians(const QVector &q, const RunFigures &f)
{
    std::array<QVector, kUncertainFigureCount> j;
    for (QVector &x : j)
        x.setZero();
    j[0][QVa0] = 1.0;
    j[1][QS] = 1.0;
    j[2][QMfdd] = 1.0;
    j[3][QTr] = 1.0;
    // S_norm = S + delta S of formula (8).
    DistanceCorrectionPartials dc;
    distanceCorrectionWithPartials(q[QTr], f.nominalSpeedMps, q[QVa0], q[QMfdd], &dc);
    j[4][QS] = 1.0;
    j[4][QTr] = dc.tr;
    j[4][QVa0] = dc.vA0;
    j[4][QMfdd] = dc.mfdd;
    j[5][QYaw] = 1.0;
    // d = |X|; the lateral deviation max(|Lat|, |X|) (7.7.1).
    const double sx = q[QX] >= 0 ? 1.0 : -1.0;
    j[6][QX] = sx;
    if (std::abs(q[QLat]) > std::abs(q[QX]))
        j[7][QLat] = q[QLat] >= 0 ? 1.0 : -1.0;
    else
        j[7][QX] = sx;
    // delta d of formula (10) at d = |X|.
    LaneDeparturePartials ld;
    laneDepartureWithPartials(std::abs(q[QX]), q[QYaw], f.vehicleWidthM, f.vehicleLengthM,
                              f.laneWidthM, &ld);
    j[8][QX] = sx * ld.stopOffset;
    j[8][QYaw] = ld.yawDeg;
    return j;
}

QVector unitQuantity(Q i)
{
    QVector e = QVector::Zero();
    e[i] = 1.0;
    return e;
}

// ---- A copy of the channels around one run -----------------------------------------------

void makeRawCopy(const RawChannels &src, std::size_t from, std::size_t to, RawChannels &dst)
{
    auto cut = [&](const auto &v, auto &out) {
        out.assign(v.begin() + std::ptrdiff_t(from), v.begin() + std::ptrdiff_t(to));
    };
    cut(src.epoch, dst.epoch);
    cut(src.t, dst.t);
    cut(src.e, dst.e);
    cut(src.n, dst.n);
    cut(src.u, dst.u);
    cut(src.v, dst.v);
    cut(src.psi, dst.psi);
    cut(src.psiSource, dst.psiSource);
    cut(src.fix, dst.fix);
}

void copyFromLog(const RawChannels &raw, const Channels &c, CopyRange range, RunCopy &out)
{
    const std::size_t from = range.from, to = range.to;
    makeRawCopy(raw, from, to, out.raw);
    const std::size_t n = to - from;
    Channels &d = out.ch;
    d.t = out.raw.t;
    d.rawE = out.raw.e;
    d.rawN = out.raw.n;
    d.rawU = out.raw.u;
    d.rawV = out.raw.v;
    d.epoch = out.raw.epoch;
    d.psiSource = out.raw.psiSource;
    d.fix = out.raw.fix;
    Channels::Channel *own[] = {&d.e, &d.n, &d.u, &d.v, &d.psi, &d.rawPsi, &d.fv, &d.decel};
    const std::span<const double> src[] = {c.e, c.n, c.u, c.v, c.psi, c.rawPsi, c.fv, c.decel};
    d.storage.resize(n * std::size(own));
    for (std::size_t k = 0; k < std::size(own); ++k) {
        *own[k] = Channels::Channel(d.storage.data() + k * n, n);
        std::copy(src[k].begin() + std::ptrdiff_t(from), src[k].begin() + std::ptrdiff_t(to),
                  own[k]->begin());
    }
    d.block.assign(c.block.begin() + std::ptrdiff_t(from), c.block.begin() + std::ptrdiff_t(to));
    d.leverArmApplied = c.leverArmApplied;
    d.leverArmMissingHeading = c.leverArmMissingHeading;
    out.from = from;
    out.span = {0, n};
}

ProcessOptions processOptions(const TestConditions &cond, double nominalDtS)
{
    ProcessOptions po;
    po.filter = cond.filter;
    po.nominalDtS = nominalDtS;
    po.antennaForwardM = cond.antennaForwardM;
    po.antennaLeftM = cond.antennaLeftM;
    return po;
}

} // namespace brakelab::core::uncertainty_internal
