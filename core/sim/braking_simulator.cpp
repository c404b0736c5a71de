// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/sim/braking_simulator.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <QString>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace brakelab::core::sim {

namespace {

    constexpr double kPi = std::numbers::pi;
    constexpr double kDegToRad = kPi / 180.0;
    constexpr double kRadToDeg = 180.0 / kPi;

    using Piece = TruthTrajectory::Piece;

    // Ramp fraction r(u) in [0, 1] and its first and second integrals over [0, u].
    double rampFraction(RampShape shape, double u, double rise)
    {
        const double x = std::clamp(u / rise, 0.0, 1.0);
        return shape == RampShape::Linear ? x : 0.5 * (1.0 - std::cos(kPi * x));
    }

    double rampIntegral1(RampShape shape, double u, double rise)
    {
        if (shape == RampShape::Linear)
            return u * u / (2.0 * rise);
        return 0.5 * u - rise / (2.0 * kPi) * std::sin(kPi * u / rise);
    }

    double rampIntegral2(RampShape shape, double u, double rise)
    {
        if (shape == RampShape::Linear)
            return u * u * u / (6.0 * rise);
        // u^2/4 - T^2/(2 pi^2) (1 - cos(pi u / T)), with 1 - cos x = 2 sin^2(x/2) against
        // cancellation.
        const double sh = std::sin(0.5 * kPi * u / rise);
        return 0.25 * u * u - rise * rise / (kPi * kPi) * sh * sh;
    }

    struct Kinematics {
        double decel, speed, distance, yawRate, psiDeg, slipDeg;
    };

    Kinematics evaluate(const Piece &p, double t)
    {
        const double u = t - p.t0;
        Kinematics k {};
        switch (p.kind) {
        case Piece::Kind::Constant:
            k.decel = p.c;
            k.speed = p.v0 - p.c * u;
            k.distance = p.s0 + p.v0 * u - 0.5 * p.c * u * u;
            k.yawRate = p.preYawDegS;
            k.psiDeg = p.psi0Deg + p.preYawDegS * u;
            k.slipDeg = p.slipDeg;
            break;
        case Piece::Kind::Ramp: {
            const double r = rampFraction(p.shape, u, p.rise);
            const double d = p.full - p.c;
            k.decel = p.c + d * r;
            k.speed = p.v0 - p.c * u - d * rampIntegral1(p.shape, u, p.rise);
            k.distance
                = p.s0 + p.v0 * u - 0.5 * p.c * u * u - d * rampIntegral2(p.shape, u, p.rise);
            k.yawRate = p.preYawDegS + p.brakeYawDegS * r;
            k.psiDeg
                = p.psi0Deg + p.preYawDegS * u + p.brakeYawDegS * rampIntegral1(p.shape, u, p.rise);
            k.slipDeg = p.slipDeg * r;
            break;
        }
        case Piece::Kind::Full: {
            const double w = p.omega;
            // The modulation a = F + R sin(w (u - u0)) from u0 = rippleDelay on.
            const double ur = u - p.rippleDelay;
            const bool ripple = p.ripple != 0.0 && w > 0.0 && ur > 0.0;
            k.decel = p.full + (ripple ? p.ripple * std::sin(w * ur) : 0.0);
            k.speed = p.v0 - p.full * u - (ripple ? p.ripple / w * (1.0 - std::cos(w * ur)) : 0.0);
            k.distance = p.s0 + p.v0 * u - 0.5 * p.full * u * u
                - (ripple ? p.ripple / w * (ur - std::sin(w * ur) / w) : 0.0);
            k.yawRate = p.preYawDegS + p.brakeYawDegS;
            k.psiDeg = p.psi0Deg + (p.preYawDegS + p.brakeYawDegS) * u;
            k.slipDeg = p.slipDeg;
            break;
        }
        }
        k.speed = std::max(k.speed, 0.0); // rounding at the exact stop
        return k;
    }

    // 5-point Gauss-Legendre on [a, b] of the horizontal velocity vector (order 10).
    std::array<double, 2> integrateVelocity(const Piece &p, double a, double b)
    {
        static constexpr std::array<double, 5> kX { 0.0, -0.5384693101056831, 0.5384693101056831,
            -0.9061798459386640, 0.9061798459386640 };
        static constexpr std::array<double, 5> kW { 0.5688888888888889, 0.4786286704993665,
            0.4786286704993665, 0.2369268850561891, 0.2369268850561891 };
        const double half = 0.5 * (b - a);
        const double mid = 0.5 * (a + b);
        double e = 0.0, n = 0.0;
        for (size_t i = 0; i < kX.size(); ++i) {
            const Kinematics k = evaluate(p, mid + half * kX[i]);
            const double course = (k.psiDeg + k.slipDeg) * kDegToRad;
            e += kW[i] * k.speed * std::sin(course);
            n += kW[i] * k.speed * std::cos(course);
        }
        return { e * half, n * half };
    }

    // First u in [0, upper] with speed(u) <= target, for a monotonically decreasing speed.
    double solveSpeed(const Piece &p, double upper, double target)
    {
        double lo = p.t0, hi = p.t0 + upper;
        for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
            const double mid = 0.5 * (lo + hi);
            // The speed is clamped at 0; treat 0 as below any target so the stop root is found.
            const Kinematics k = evaluate(p, mid);
            const double vRaw = k.speed > 0.0 ? k.speed : -1.0;
            if (vRaw > target)
                lo = mid;
            else
                hi = mid;
        }
        return 0.5 * (lo + hi);
    }

    bool inWindows(
        const std::vector<SimWindow> &windows, double tRel, const std::vector<double> &pedalRel)
    {
        for (const SimWindow &w : windows) {
            double base = 0.0;
            if (w.run >= 0) {
                if (w.run >= int(pedalRel.size()))
                    continue;
                base = pedalRel[size_t(w.run)];
            }
            if (tRel >= base + w.fromS && tRel <= base + w.toS)
                return true;
        }
        return false;
    }

} // namespace

double wrapDeg360(double deg)
{
    double w = std::fmod(deg, 360.0);
    if (w < 0.0)
        w += 360.0;
    if (w >= 360.0)
        w -= 360.0;
    return w;
}

double yawFormula9Deg(double psiA0Deg, double psiDDeg)
{
    const double d = psiDDeg - psiA0Deg;
    if (d > -180.0 && d < 180.0)
        return d;
    if (d >= 180.0)
        return d - 360.0;
    return 360.0 - (psiA0Deg - psiDDeg);
}

TruthTrajectory::TruthTrajectory(std::vector<Piece> pieces, double startGpsTimeS, double upAtStartM,
    double gradePercent, double stepS)
    : m_pieces(std::move(pieces))
    , m_startGpsS(startGpsTimeS)
    , m_up0M(upAtStartM)
    , m_grade(gradePercent / 100.0)
    , m_stepS(stepS > 0.0 ? stepS : 1e-3)
{
    integratePositions();
}

void TruthTrajectory::integratePositions()
{
    double e = m_pieces.empty() ? 0.0 : m_pieces.front().e0;
    double n = m_pieces.empty() ? 0.0 : m_pieces.front().n0;
    for (Piece &p : m_pieces) {
        p.e0 = e;
        p.n0 = n;
        const double len = p.t1 - p.t0;
        const int steps = std::max(1, int(std::ceil(len / m_stepS - 1e-9)));
        p.h = len / steps;
        p.nodesE.assign(size_t(steps) + 1, 0.0);
        p.nodesN.assign(size_t(steps) + 1, 0.0);
        p.nodesE[0] = e;
        p.nodesN[0] = n;
        for (int k = 0; k < steps; ++k) {
            const double a = p.t0 + k * p.h;
            const double b = (k + 1 == steps) ? p.t1 : a + p.h;
            const auto d = integrateVelocity(p, a, b);
            p.nodesE[size_t(k) + 1] = p.nodesE[size_t(k)] + d[0];
            p.nodesN[size_t(k) + 1] = p.nodesN[size_t(k)] + d[1];
        }
        e = p.nodesE.back();
        n = p.nodesN.back();
    }
}

const Piece &TruthTrajectory::pieceAt(double t) const
{
    auto it = std::upper_bound(
        m_pieces.begin(), m_pieces.end(), t, [](double x, const Piece &p) { return x < p.t0; });
    if (it == m_pieces.begin())
        return m_pieces.front();
    return *(it - 1);
}

TruthState TruthTrajectory::stateAtRelative(double tRelS) const
{
    TruthState s;
    if (m_pieces.empty())
        return s;
    const double t = std::clamp(tRelS, m_pieces.front().t0, m_pieces.back().t1);
    const Piece &p = pieceAt(t);
    const Kinematics k = evaluate(p, t);
    const int steps = int(p.nodesE.size()) - 1;
    const int idx = std::clamp(int(std::floor((t - p.t0) / p.h)), 0, steps - 1);
    const double a = p.t0 + idx * p.h;
    const auto d = integrateVelocity(p, a, t);
    s.eastM = p.nodesE[size_t(idx)] + d[0];
    s.northM = p.nodesN[size_t(idx)] + d[1];
    s.upM = m_up0M + m_grade * k.distance;
    s.speedMps = k.speed;
    s.decelMps2 = k.decel;
    s.distanceM = k.distance;
    s.headingDeg = k.psiDeg;
    s.courseDeg = k.psiDeg + k.slipDeg;
    s.yawRateDegS = k.yawRate;
    return s;
}

double RunTruth::coordinationTimeS(double thresholdMps2) const
{
    if (!trajectory)
        return kNaN;
    const double t0 = pedalRelativeS;
    const double t1 = stopRelativeS;
    auto decel = [&](double t) { return trajectory->stateAtRelative(t).decelMps2; };
    if (decel(t0) >= thresholdMps2)
        return 0.0;
    constexpr double kScan = 1e-4;
    double prev = t0;
    for (double t = t0 + kScan; prev < t1; t += kScan) {
        const double tt = std::min(t, t1);
        if (decel(tt) >= thresholdMps2) {
            double lo = prev, hi = tt;
            for (int i = 0; i < 100 && hi - lo > 1e-12; ++i) {
                const double mid = 0.5 * (lo + hi);
                (decel(mid) >= thresholdMps2 ? hi : lo) = mid;
            }
            return 0.5 * (lo + hi) - t0;
        }
        prev = tt;
    }
    return kNaN;
}

double RunTruth::laneDepartureM(
    double vehicleWidthM, double vehicleLengthM, double laneWidthM) const
{
    const double yaw = std::abs(yawDeg) * kDegToRad;
    return stopOffsetM + 0.5 * vehicleWidthM * std::cos(yaw) + 0.5 * vehicleLengthM * std::sin(yaw)
        - 0.5 * laneWidthM;
}

SimulatedSession simulate(const SimConfig &config)
{
    const SimConfig &c = config;
    const double rate = c.rateHz > 0.0 ? c.rateHz : 100.0;
    const int runs = std::max(1, c.runs);
    std::mt19937_64 paramRng(c.seed);
    std::mt19937_64 noiseRng(c.seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull);
    // Streams of their own, so that adding them left every other draw of a seed unchanged.
    std::mt19937_64 onsetRng(c.seed * 0xD1B54A32D192ED03ull + 0x8CB92BA72F3D8DD7ull);
    auto uniform = [&](double lo, double hi) {
        return lo == hi ? lo : std::uniform_real_distribution<double>(lo, hi)(paramRng);
    };
    auto sign = [&]() {
        const double s
            = std::uniform_real_distribution<double>(0.0, 1.0)(paramRng) < 0.5 ? -1.0 : 1.0;
        return c.randomSigns ? s : 1.0;
    };

    struct RunPlan {
        double pedal, decelStart, rampEnd, stop, full;
    };
    std::vector<Piece> pieces;
    std::vector<RunPlan> plans;
    double t = 0.0, s = 0.0, psi = c.initialHeadingDeg, v = 0.0;

    auto push = [&](Piece p) {
        p.t0 = t;
        p.v0 = v;
        p.s0 = s;
        p.psi0Deg = psi;
        const Kinematics k = evaluate(p, p.t1);
        v = k.speed;
        s = k.distance;
        psi = k.psiDeg;
        t = p.t1;
        pieces.push_back(std::move(p));
    };

    for (int run = 0; run < runs; ++run) {
        // Per-run draws, always in the same order so a run's parameters depend only on the seed.
        const double vPedal = std::max(
            1.0, (c.nominalSpeedKmh + uniform(-c.speedSpreadKmh, c.speedSpreadKmh)) / 3.6);
        const double dead
            = std::max(0.0, c.deadTimeS + uniform(-c.deadTimeSpreadS, c.deadTimeSpreadS));
        const double full = std::max(
            0.5, c.fullDecelMps2 + uniform(-c.fullDecelSpreadMps2, c.fullDecelSpreadMps2));
        const double yawRate
            = c.brakeYawRateDegS * uniform(1.0 - c.yawSpread, 1.0 + c.yawSpread) * sign();
        const double preYaw = c.preYawRateDegS * sign();
        const double slip = c.slipAngleDeg * sign();
        const double phase = uniform(0.1, 0.9); // sub-epoch phase of the pedal

        const double coastNominal = std::max(c.coastS, 0.0);
        const double vCoastStart = vPedal + c.coastDecelMps2 * coastNominal;
        if (run == 0) {
            v = vCoastStart;
        } else {
            // Re-acceleration on the same straight, from standstill to the coast-start speed.
            const double accel = c.reaccelMps2 > 0.0 ? c.reaccelMps2 : 2.5;
            Piece acc;
            acc.kind = Piece::Kind::Constant;
            acc.c = -accel;
            acc.preYawDegS = preYaw;
            acc.t1 = t + vCoastStart / accel;
            push(acc);
        }
        // Coast until an off-grid pedal instant at least coastS after the coast start.
        const double pedal = (std::ceil((t + coastNominal) * rate) + phase) / rate;
        Piece coast;
        coast.kind = Piece::Kind::Constant;
        coast.c = c.coastDecelMps2;
        coast.preYawDegS = preYaw;
        coast.t1 = pedal;
        push(coast);

        RunPlan plan { pedal, pedal + dead, pedal + dead + std::max(c.riseTimeS, 1e-6), kNaN,
            full };
        if (dead > 0.0) {
            Piece d = coast;
            d.t1 = plan.decelStart;
            push(d);
        }
        Piece ramp;
        ramp.kind = Piece::Kind::Ramp;
        ramp.c = c.coastDecelMps2;
        ramp.full = full;
        ramp.rise = std::max(c.riseTimeS, 1e-6);
        ramp.shape = c.rampShape;
        ramp.preYawDegS = preYaw;
        ramp.brakeYawDegS = yawRate;
        ramp.slipDeg = slip;
        ramp.t0 = t;
        ramp.v0 = v;
        ramp.s0 = s;
        ramp.psi0Deg = psi;
        ramp.t1 = t + ramp.rise;
        bool stopped = false;
        {
            const Kinematics end = evaluate(ramp, ramp.t1);
            if (end.speed <= 0.0) {
                ramp.t1 = solveSpeed(ramp, ramp.rise, 0.0);
                stopped = true;
            }
        }
        push(ramp);
        if (!stopped) {
            Piece fullPiece;
            fullPiece.kind = Piece::Kind::Full;
            fullPiece.full = full;
            fullPiece.ripple = std::min(std::abs(c.absRippleMps2), 0.9 * full);
            fullPiece.omega = 2.0 * kPi * std::max(c.absRippleHz, 0.0);
            if (c.absRippleRandomOnset && c.absRippleHz > 0.0)
                fullPiece.rippleDelay
                    = std::uniform_real_distribution<double>(0.0, 1.0 / c.absRippleHz)(onsetRng);
            fullPiece.preYawDegS = preYaw;
            fullPiece.brakeYawDegS = yawRate;
            fullPiece.slipDeg = slip;
            fullPiece.t0 = t;
            fullPiece.v0 = v;
            fullPiece.s0 = s;
            fullPiece.psi0Deg = psi;
            const double upper = v / (full - fullPiece.ripple) + fullPiece.rippleDelay + 1.0;
            fullPiece.t1 = solveSpeed(fullPiece, upper, 0.0);
            push(fullPiece);
        }
        v = 0.0;
        plan.stop = t;
        plans.push_back(plan);

        Piece stand;
        stand.kind = Piece::Kind::Constant;
        stand.t1 = t + std::max(c.standstillS, 0.0);
        push(stand);
        v = 0.0;
    }

    const double upStart = c.startUpM;
    // The first piece carries the start position.
    pieces.front().e0 = c.startEastM;
    pieces.front().n0 = c.startNorthM;
    auto traj = std::make_shared<TruthTrajectory>(
        std::move(pieces), c.startGpsTimeS, upStart, c.gradePercent, c.truthStepS);

    SimulatedSession session;
    session.trajectory = traj;
    session.endTimeS = c.startGpsTimeS + traj->endRelativeS();
    const double slopeFactor = std::sqrt(1.0 + std::pow(c.gradePercent / 100.0, 2));

    // Truth per run.
    std::vector<double> pedalRel;
    for (const RunPlan &plan : plans) {
        pedalRel.push_back(plan.pedal);
        RunTruth rt;
        rt.trajectory = traj;
        const TruthState a0 = traj->stateAtRelative(plan.pedal);
        const TruthState stop = traj->stateAtRelative(plan.stop);
        rt.pedalTimeS = c.startGpsTimeS + plan.pedal;
        rt.pedalRelativeS = plan.pedal;
        rt.stopRelativeS = plan.stop;
        rt.vA0Mps = a0.speedMps;
        rt.eastA0M = a0.eastM;
        rt.northA0M = a0.northM;
        rt.upA0M = a0.upM;
        rt.decelStartTimeS = c.startGpsTimeS + plan.decelStart;
        rt.rampEndTimeS = c.startGpsTimeS + plan.rampEnd;
        rt.fullDecelMps2 = plan.full;
        rt.stopTimeS = c.startGpsTimeS + plan.stop;
        rt.eastStopM = stop.eastM;
        rt.northStopM = stop.northM;
        rt.upStopM = stop.upM;
        rt.horizontalDistanceM = stop.distanceM - a0.distanceM;
        rt.brakingDistanceM = rt.horizontalDistanceM * slopeFactor;

        // Exact crossings of 0.8 and 0.1 vA0 (speed decreases monotonically after the pedal).
        auto crossing = [&](double target) {
            for (const Piece &p : traj->pieces()) {
                if (p.t1 <= plan.pedal || p.t0 >= plan.stop)
                    continue;
                const double from = std::max(p.t0, plan.pedal);
                if (evaluate(p, p.t1).speed <= target && evaluate(p, from).speed > target)
                    return solveSpeed(p, p.t1 - p.t0, target);
            }
            return kNaN;
        };
        const double tb = crossing(0.8 * rt.vA0Mps);
        const double te = crossing(0.1 * rt.vA0Mps);
        const TruthState sb = traj->stateAtRelative(tb);
        const TruthState se = traj->stateAtRelative(te);
        const double vb = 0.8 * rt.vA0Mps, ve = 0.1 * rt.vA0Mps;
        rt.vbTimeS = c.startGpsTimeS + tb;
        rt.veTimeS = c.startGpsTimeS + te;
        rt.sbM = sb.distanceM - a0.distanceM;
        rt.seM = se.distanceM - a0.distanceM;
        rt.mfddMps2 = (vb * vb - ve * ve) / (2.0 * (rt.seM - rt.sbM));

        rt.headingA0Deg = wrapDeg360(a0.headingDeg);
        rt.headingStopDeg = wrapDeg360(stop.headingDeg);
        rt.yawDeg = yawFormula9Deg(rt.headingA0Deg, rt.headingStopDeg);

        // Total least-squares baseline (clause 7.7.1) on a 1 ms grid of the true path.
        constexpr int kBaselineSamples = 1500;
        double me = 0, mn = 0;
        std::vector<std::array<double, 2>> pts;
        pts.reserve(kBaselineSamples + 1);
        for (int i = 0; i <= kBaselineSamples; ++i) {
            const TruthState st
                = traj->stateAtRelative(plan.pedal - 1.5 + i * (1.5 / kBaselineSamples));
            pts.push_back({ st.eastM, st.northM });
            me += st.eastM;
            mn += st.northM;
        }
        me /= double(pts.size());
        mn /= double(pts.size());
        double see = 0, snn = 0, sen = 0;
        for (const auto &pt : pts) {
            see += (pt[0] - me) * (pt[0] - me);
            snn += (pt[1] - mn) * (pt[1] - mn);
            sen += (pt[0] - me) * (pt[1] - mn);
        }
        const double theta = 0.5 * std::atan2(2.0 * sen, see - snn); // from east, CCW
        double de = std::cos(theta), dn = std::sin(theta);
        const double courseA0 = a0.courseDeg * kDegToRad;
        if (de * std::sin(courseA0) + dn * std::cos(courseA0) < 0.0) {
            de = -de;
            dn = -dn;
        }
        rt.baselineE = me;
        rt.baselineN = mn;
        rt.baselineDirE = de;
        rt.baselineDirN = dn;
        auto signedOffset = [&](double e, double n) { return de * (n - mn) - dn * (e - me); };
        rt.stopOffsetSignedM = signedOffset(stop.eastM, stop.northM);
        rt.stopOffsetM = std::abs(rt.stopOffsetSignedM);
        double lateral = 0.0;
        for (double tt = plan.pedal; tt < plan.stop; tt += 1e-3) {
            const TruthState st = traj->stateAtRelative(tt);
            lateral = std::max(lateral, std::abs(signedOffset(st.eastM, st.northM)));
        }
        rt.lateralDeviationM = std::max(lateral, rt.stopOffsetM);
        session.truths.push_back(rt);
    }

    // Epochs: the continuous truth sampled on the receiver grid, plus white Gaussian noise.
    RecordedRun &out = session.run;
    out.format = QStringLiteral("sim");
    out.origin = c.origin;
    out.originSource = OriginSource::BaseStationMessage;
    out.absoluteTime = true;
    out.comments.push_back(QStringLiteral("simulated session, seed %1, %2 Hz, %3 run(s)")
                               .arg(c.seed)
                               .arg(rate)
                               .arg(runs));
    GeographicLib::LocalCartesian local(c.origin.latDeg, c.origin.lonDeg, c.origin.heightM);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::mt19937_64 gmRng(c.seed * 0x94D049BB133111EBull + 0xBF58476D1CE4E5B9ull);
    std::normal_distribution<double> gmGauss(0.0, 1.0);
    const bool gm = c.gmSigmaHorizM > 0 || c.gmSigmaVertM > 0 || c.gmSigmaSpeedMps > 0
        || c.gmSigmaHeadingDeg > 0;
    const double gmRho = gm ? std::exp(-1.0 / (rate * std::max(c.gmTauS, 1e-6))) : 0.0;
    const double gmSigmas[5] = {c.gmSigmaHorizM, c.gmSigmaHorizM, c.gmSigmaVertM,
                                c.gmSigmaSpeedMps, c.gmSigmaHeadingDeg};
    std::array<double, 5> gmState{};
    if (gm)
        for (int j = 0; j < 5; ++j)
            gmState[std::size_t(j)] = gmSigmas[j] * gmGauss(gmRng); // stationary start
    const qint64 count = qint64(std::floor(traj->endRelativeS() * rate + 1e-9)) + 1;
    out.epochs.reserve(size_t(count));
    for (qint64 i = 0; i < count; ++i) {
        const double tRel = double(i) / rate;
        // Always draw the same numbers per epoch, so faults do not shift the noise sequence.
        std::array<double, 6> z;
        for (double &x : z)
            x = gauss(noiseRng);
        if (gm)
            for (int j = 0; j < 5; ++j)
                gmState[std::size_t(j)] = gmRho * gmState[std::size_t(j)]
                    + std::sqrt(1.0 - gmRho * gmRho) * gmSigmas[j] * gmGauss(gmRng);
        if (inWindows(c.dropoutWindows, tRel, pedalRel))
            continue;
        const bool isFloat = inWindows(c.floatWindows, tRel, pedalRel);
        const double scale = isFloat ? c.floatSigmaScale : 1.0;
        const TruthState st = traj->stateAtRelative(tRel);
        GnssEpoch ep;
        ep.timeS = c.startGpsTimeS + tRel;
        double antE = st.eastM, antN = st.northM, antSpeed = st.speedMps, antCourse = st.courseDeg;
        if (c.antennaForwardM != 0.0 || c.antennaLeftM != 0.0) {
            // r = X f + Y l with f = (sin psi, cos psi), l = (-cos psi, sin psi) (east, north);
            // dr/dt = psi' (-X l + Y f).
            const double yaw = st.headingDeg * kDegToRad, w = st.yawRateDegS * kDegToRad;
            const double fe = std::sin(yaw), fn = std::cos(yaw), le = -std::cos(yaw), ln = std::sin(yaw);
            antE += c.antennaForwardM * fe + c.antennaLeftM * le;
            antN += c.antennaForwardM * fn + c.antennaLeftM * ln;
            const double course = st.courseDeg * kDegToRad;
            const double ve = st.speedMps * std::sin(course) + w * (-c.antennaForwardM * le + c.antennaLeftM * fe);
            const double vn = st.speedMps * std::cos(course) + w * (-c.antennaForwardM * ln + c.antennaLeftM * fn);
            antSpeed = std::hypot(ve, vn);
            if (antSpeed > 0.0)
                antCourse = std::atan2(ve, vn) * kRadToDeg;
        }
        ep.eastM = antE + scale * (c.sigmaHorizM * z[0] + gmState[0]);
        ep.northM = antN + scale * (c.sigmaHorizM * z[1] + gmState[1]);
        ep.upM = st.upM + scale * (c.sigmaVertM * z[2] + gmState[2]);
        const double along = antSpeed + c.sigmaSpeedMps * z[3] + gmState[3];
        const double cross = c.sigmaSpeedMps * z[4];
        ep.speedMps = std::max(0.0, along);
        if (c.dualAntennaHeading) {
            ep.headingDeg = wrapDeg360(st.headingDeg + c.sigmaHeadingDeg * z[5] + gmState[4]);
            ep.headingSource = HeadingSource::DualAntenna;
        } else {
            ep.headingSource = HeadingSource::CourseOverGround;
            if (std::hypot(along, cross) >= c.cogMinSpeedMps)
                ep.headingDeg = wrapDeg360(antCourse + std::atan2(cross, along) * kRadToDeg);
        }
        ep.fixQuality = qint8(isFloat ? fix::kRtkFloat : fix::kRtkFixed);
        ep.satellites = qint16(c.satellites);
        ep.hAccM = float(scale * c.sigmaHorizM);
        ep.vAccM = float(scale * c.sigmaVertM);
        ep.correctionAgeS = c.correctionAgeS;
        local.Reverse(ep.eastM, ep.northM, ep.upM, ep.latDeg, ep.lonDeg, ep.heightM);
        out.epochs.push_back(ep);
    }
    for (size_t r = 0; r < plans.size(); ++r) {
        if (std::find(c.missingPedalRuns.begin(), c.missingPedalRuns.end(), int(r))
            != c.missingPedalRuns.end())
            continue;
        EventMark mark;
        mark.timeS = c.startGpsTimeS + plans[r].pedal;
        mark.channel = 1;
        out.pedalEvents.push_back(mark);
    }
    return session;
}

} // namespace brakelab::core::sim
