// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/steering/UnicycleSinusoidSteering.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "kinosteer/steering/Angle.h"
#include "detail/Pose2Fast.h"

namespace kinosteer
{
    namespace
    {
        std::string number(double v)
        {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.17g", v);
            return buf;
        }

        void requireBound(double v, const char *name)
        {
            if (!std::isfinite(v))
                throw std::invalid_argument(std::string(name) + " must be finite and > 0, got " + number(v));
            if (!(v > 0.0))
                throw std::invalid_argument(std::string(name) + " must be > 0, got " + number(v));
        }

        /// Number of samples of v(φ) over one period used to bracket its sign changes.
        constexpr int kSignSamples = 32;
        /// Bisection steps per sign change: the bracket 2π/32 shrinks to ~2e-10 rad. The arc
        /// length error is second order in the root error (|v| vanishes there): ~1e-20 m.
        constexpr int kBisections = 30;
        /// Golden-section steps for a dip of |v| between samples: the bracket shrinks by
        /// 0.618^40 ≈ 4e-9 of 2·2π/32.
        constexpr int kGoldenSteps = 40;
        /// Amplitude splits tried by solve(): the balance with L, then two refinements with
        /// the phase-2 bound of |z3| (the third changes T2 by < 1 % on random pairs).
        constexpr int kAmplitudeCandidates = 3;

        /// z2 of the goal in the chart.
        inline double goalZ2(const SinusoidManeuver &p) { return p.z0.z2 + p.dz2; }

        /// Phase-2 z3 at phase φ (see the header): z3m + z2g α (1 − cos φ) + αβ (φ/2 − sin 2φ/4),
        /// with αβ = Δz3/π.
        inline double z3Phase2(const SinusoidManeuver &p, double phi, double c, double s)
        {
            const double ab = p.dz3 / kPi;
            return p.z3m + goalZ2(p) * p.alpha * (1.0 - c) + ab * (0.5 * phi - 0.5 * s * c);
        }

        /// Phase-1 speed polynomial: v·T1 = c0 + c1 s + c2 s² with z3(s) = z3⁰ + Δz1 z2⁰ s + Δz1Δz2 s²/2.
        struct Phase1Speed
        {
            double c0, c1, c2;
            explicit Phase1Speed(const SinusoidManeuver &p)
              : c0(p.dz2 + p.dz1 * p.z0.z3), c1(p.dz1 * p.dz1 * p.z0.z2), c2(0.5 * p.dz1 * p.dz1 * p.dz2)
            {
            }
            double at(double s) const { return c0 + s * (c1 + s * c2); }
            double integral(double s) const { return s * (c0 + s * (0.5 * c1 + s * c2 / 3.0)); }
            /// max over s ∈ [0, 1] of |v·T1|: the end points and the vertex.
            double peak() const
            {
                double m = std::max(std::fabs(c0), std::fabs(at(1.0)));
                if (c2 != 0.0)
                {
                    const double v = -c1 / (2.0 * c2);
                    if (v > 0.0 && v < 1.0)
                        m = std::max(m, std::fabs(at(v)));
                }
                return m;
            }
            /// ∫₀¹ |c0 + c1 s + c2 s²| ds between the real roots in (0, 1).
            double absIntegral() const
            {
                double roots[2];
                int n = 0;
                if (c2 == 0.0)
                {
                    if (c1 != 0.0)
                        roots[n++] = -c0 / c1;
                }
                else
                {
                    const double disc = c1 * c1 - 4.0 * c2 * c0;
                    if (disc > 0.0)
                    {
                        // Stable quadratic roots: q = −(c1 + sign(c1)√disc)/2, r = q/c2, c0/q.
                        const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
                        roots[n++] = q / c2;
                        if (q != 0.0)
                            roots[n++] = c0 / q;
                        if (n == 2 && roots[0] > roots[1])
                            std::swap(roots[0], roots[1]);
                    }
                }
                double total = 0.0;
                double previous = 0.0;
                double prevF = 0.0;
                for (int i = 0; i < n; ++i)
                    if (roots[i] > previous && roots[i] < 1.0)
                    {
                        const double f = integral(roots[i]);
                        total += std::fabs(f - prevF);
                        prevF = f;
                        previous = roots[i];
                    }
                return total + std::fabs(integral(1.0) - prevF);
            }
        };

        /// The chart pose of the maneuver started at @p from: F in world coordinates.
        inline Pose2 chartOrigin(const Pose2 &from, const SinusoidManeuver &p) { return fromLocalFrame(from, p.frame); }

        /// v·dt/dφ in phase 2: β cos φ + α sin φ · z3(φ), metres per radian of phase.
        inline double speedPerPhase(const SinusoidManeuver &p, double phi)
        {
            const double c = std::cos(phi);
            const double s = std::sin(phi);
            return p.beta * c + p.alpha * s * z3Phase2(p, phi, c, s);
        }

        /// Antiderivative G(φ) of speedPerPhase: β sin φ + α H(φ) with, for K = z3m + z2g α,
        /// H = −K cos φ − (z2g α/2) sin²φ + (αβ/2)(sin φ − φ cos φ) − (αβ/6) sin³φ.
        inline double speedAntiderivative(const SinusoidManeuver &p, double phi)
        {
            const double c = std::cos(phi);
            const double s = std::sin(phi);
            const double ab = p.dz3 / kPi;
            const double z2g = goalZ2(p);
            const double k = p.z3m + z2g * p.alpha;
            const double h = -k * c - 0.5 * z2g * p.alpha * s * s + 0.5 * ab * (s - phi * c) -
                             ab / 6.0 * s * s * s;
            return p.beta * s + p.alpha * h;
        }
    }  // namespace

    ChainedInput SinusoidManeuver::phase1Input() const
    {
        if (!(t1 > 0.0))
            return ChainedInput{};
        return ChainedInput{dz1 / t1, dz2 / t1};
    }

    double SinusoidManeuver::frequency() const { return t2 > 0.0 ? kTwoPi / t2 : 0.0; }

    UnicycleSinusoidSteering::UnicycleSinusoidSteering(double vMax, double omegaMax)
      : vMax_(vMax), omegaMax_(omegaMax)
    {
        requireBound(vMax, "v_max");
        requireBound(omegaMax, "omega_max");
    }

    double UnicycleSinusoidSteering::phase2Z3Bound(double alpha, double z2g, double z3m, double dz3)
    {
        // z3 over phase 2 = z3m + (term in [0, 2 z2g α]) + (monotone term from 0 to Δz3).
        const double a = 2.0 * z2g * alpha;
        const double lo = z3m + std::min(0.0, a) + std::min(0.0, dz3);
        const double hi = z3m + std::max(0.0, a) + std::max(0.0, dz3);
        return std::max(std::fabs(lo), std::fabs(hi));
    }

    double UnicycleSinusoidSteering::phase2Duration(double alpha, double beta, double z2g, double z3m,
                                                    double dz3) const
    {
        const double zMax = phase2Z3Bound(alpha, z2g, z3m, dz3);
        // |β cos φ + α sin φ z3| ≤ √(β² + α² z3²) (Cauchy–Schwarz).
        const double vPeak = std::sqrt(beta * beta + alpha * alpha * zMax * zMax);
        return kTwoPi * std::max(std::fabs(alpha) / omegaMax_, vPeak / vMax_);
    }

    SinusoidManeuver UnicycleSinusoidSteering::solve(const Pose2 &from, const Pose2 &to) const
    {
        requireFinite(from, "start");
        requireFinite(to, "goal");
        Pose2 goal = detail::toLocalFrame(from, to);
        goal.theta = angleDiff(from.theta, to.theta);  // the shorter turn
        // Frames: the start, the goal, the midpoint with the mean heading (see the header).
        // Their cos/sin come from two sincos pairs, shared by the three charts.
        const double cg = std::cos(goal.theta);
        const double sg = std::sin(goal.theta);
        SinusoidManeuver best = solveInFrame(Pose2{}, 1.0, 0.0, goal, cg, sg);
        if (!(best.duration() > 0.0))
            return best;
        const SinusoidManeuver atGoal = solveInFrame(goal, cg, sg, goal, cg, sg);
        if (atGoal.duration() < best.duration())
            best = atGoal;
        const double half = 0.5 * goal.theta;
        const SinusoidManeuver atMid = solveInFrame(Pose2{0.5 * goal.x, 0.5 * goal.y, half}, std::cos(half),
                                                    std::sin(half), goal, cg, sg);
        if (atMid.duration() < best.duration())
            best = atMid;
        return best;
    }

    SinusoidManeuver UnicycleSinusoidSteering::solveInFrame(const Pose2 &frame, double cf, double sf,
                                                            const Pose2 &goal, double cg, double sg) const
    {
        SinusoidManeuver p;
        p.frame = frame;
        // The start (origin) in the chart: toChained(toLocalFrame(frame, 0)), with
        // cos(−θF) = cf, sin(−θF) = −sf.
        const double sx = -cf * frame.x - sf * frame.y;
        const double sy = sf * frame.x - cf * frame.y;
        p.z0 = ChainedState{-frame.theta, sx * cf - sy * sf, -sx * sf - sy * cf};
        // The goal in the chart, heading θg − θF: cos = cg cf + sg sf, sin = sg cf − cg sf.
        const double dx = goal.x - frame.x;
        const double dy = goal.y - frame.y;
        const double gx = cf * dx + sf * dy;
        const double gy = -sf * dx + cf * dy;
        const double c = cg * cf + sg * sf;
        const double s = sg * cf - cg * sf;
        const ChainedState zg{goal.theta - frame.theta, gx * c + gy * s, gx * s - gy * c};
        p.dz1 = goal.theta;
        p.dz2 = zg.z2 - p.z0.z2;
        p.z3m = p.z0.z3 + p.dz1 * (p.z0.z2 + 0.5 * p.dz2);
        p.dz3 = zg.z3 - p.z3m;
        // Phase 1: |ω| = |Δz1|/T1 and |v| = |c0 + c1 s + c2 s²|/T1.
        p.t1 = std::max(std::fabs(p.dz1) / omegaMax_, Phase1Speed(p).peak() / vMax_);
        if (p.dz3 != 0.0)
        {
            // Amplitude split: |α|·|β| = |Δz3|/π is fixed. v ≤ (2π/T2)·√(β² + α²Z²) and
            // ω ≤ (2π/T2)·|α| are balanced by |β| = L_eff·|α|, L_eff = max(L, Z), with Z the
            // bound of |z3| on phase 2, which itself depends on α: start from L_eff = L and
            // refine twice. Every candidate, with both signs of α, is scored by its T2.
            const double magnitude = std::fabs(p.dz3);
            const double betaSign = p.dz3 > 0.0 ? 1.0 : -1.0;
            const double z2g = zg.z2;
            double scale = lengthScale();
            p.t2 = HUGE_VAL;
            for (int k = 0; k < kAmplitudeCandidates; ++k)
            {
                const double amp = std::min(std::sqrt(magnitude / (kPi * scale)), kMaxHeadingAmplitude);
                const double betaMag = magnitude / (kPi * amp);
                double zMax = 0.0;
                for (const double sign : {1.0, -1.0})
                {
                    const double alpha = sign * amp;
                    const double beta = sign * betaSign * betaMag;
                    const double t2 = phase2Duration(alpha, beta, z2g, p.z3m, p.dz3);
                    if (t2 < p.t2)
                    {
                        p.t2 = t2;
                        p.alpha = alpha;
                        p.beta = beta;
                    }
                    zMax = std::max(zMax, phase2Z3Bound(alpha, z2g, p.z3m, p.dz3));
                }
                scale = std::max(lengthScale(), zMax);
            }
        }
        return p;
    }

    ChainedState UnicycleSinusoidSteering::chainedAt(const SinusoidManeuver &p, double t) const
    {
        const double total = p.duration();
        if (p.t1 > 0.0 && t < p.t1)
        {
            const double s = t > 0.0 ? t / p.t1 : 0.0;
            return ChainedState{p.z0.z1 + p.dz1 * s, p.z0.z2 + p.dz2 * s,
                                p.z0.z3 + p.dz1 * s * (p.z0.z2 + 0.5 * p.dz2 * s)};
        }
        const ChainedState end1 = p.phase1End();
        if (!(p.t2 > 0.0))
            return end1;
        const double phi = t >= total ? kTwoPi : kTwoPi * ((t - p.t1) / p.t2);
        const double c = std::cos(phi);
        const double s = std::sin(phi);
        return ChainedState{end1.z1 + p.alpha * (1.0 - c), end1.z2 + p.beta * s, z3Phase2(p, phi, c, s)};
    }

    Pose2 UnicycleSinusoidSteering::poseAt(const Pose2 &from, const SinusoidManeuver &p, double t) const
    {
        return fromLocalFrame(chartOrigin(from, p), fromChained(chainedAt(p, t)));
    }

    Pose2 UnicycleSinusoidSteering::sample(const Pose2 &from, const SinusoidManeuver &p, double fraction) const
    {
        const double f = fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction);
        return poseAt(from, p, f >= 1.0 ? p.duration() : f * p.duration());
    }

    UnicycleInput UnicycleSinusoidSteering::inputsAt(const SinusoidManeuver &p, double t) const
    {
        const double total = p.duration();
        if (!(total > 0.0))
            return UnicycleInput{};
        t = t < 0.0 ? 0.0 : (t > total ? total : t);
        if (p.t1 > 0.0 && (t < p.t1 || !(p.t2 > 0.0)))
        {
            // ω = Δz1/T1, v = u2 + z3 u1 = (c0 + c1 s + c2 s²)/T1
            return UnicycleInput{Phase1Speed(p).at(t / p.t1) / p.t1, p.dz1 / p.t1};
        }
        const double w = kTwoPi / p.t2;
        const double phi = w * (t - p.t1);
        const double c = std::cos(phi);
        const double s = std::sin(phi);
        // u1 = a sin φ, u2 = b cos φ, v = u2 + z3 u1
        return UnicycleInput{w * (p.beta * c + p.alpha * s * z3Phase2(p, phi, c, s)), w * p.alpha * s};
    }

    double UnicycleSinusoidSteering::length(const SinusoidManeuver &p) const
    {
        double total = p.t1 > 0.0 ? Phase1Speed(p).absIntegral() : 0.0;
        if (!(p.t2 > 0.0))
            return total;
        // Sign changes of v(φ): on each sample interval with a sign change, bisection; at each
        // sample where |v| has a local minimum without a sign change, a golden-section search
        // for the dip's extremum, which finds a pair of close sign changes between samples.
        auto bisect = [&p](double lo, double hi) {
            const bool loNegative = speedPerPhase(p, lo) < 0.0;
            for (int k = 0; k < kBisections; ++k)
            {
                const double mid = 0.5 * (lo + hi);
                if ((speedPerPhase(p, mid) < 0.0) == loNegative)
                    lo = mid;
                else
                    hi = mid;
            }
            return 0.5 * (lo + hi);
        };
        double g[kSignSamples + 1];
        for (int i = 0; i <= kSignSamples; ++i)
            g[i] = speedPerPhase(p, kTwoPi * i / kSignSamples);
        const double step = kTwoPi / kSignSamples;
        double roots[2 * kSignSamples + 2];
        int count = 0;
        for (int i = 1; i <= kSignSamples; ++i)
        {
            const double a = step * (i - 1);
            if ((g[i - 1] < 0.0) != (g[i] < 0.0))
                roots[count++] = bisect(a, step * i);
            else if (i < kSignSamples && (g[i] < 0.0) == (g[i + 1] < 0.0) && std::fabs(g[i]) <= std::fabs(g[i - 1]) &&
                     std::fabs(g[i]) <= std::fabs(g[i + 1]))
            {
                // Minimise σ·v over [φ_{i−1}, φ_{i+1}], σ = sign of the samples.
                const double sigma = g[i] < 0.0 ? -1.0 : 1.0;
                const double r = 0.6180339887498949;
                double lo = a;
                double hi = step * (i + 1);
                double x1 = hi - r * (hi - lo);
                double x2 = lo + r * (hi - lo);
                double f1 = sigma * speedPerPhase(p, x1);
                double f2 = sigma * speedPerPhase(p, x2);
                for (int k = 0; k < kGoldenSteps; ++k)
                {
                    if (f1 < f2)
                    {
                        hi = x2;
                        x2 = x1;
                        f2 = f1;
                        x1 = hi - r * (hi - lo);
                        f1 = sigma * speedPerPhase(p, x1);
                    }
                    else
                    {
                        lo = x1;
                        x1 = x2;
                        f1 = f2;
                        x2 = lo + r * (hi - lo);
                        f2 = sigma * speedPerPhase(p, x2);
                    }
                }
                const double xm = f1 < f2 ? x1 : x2;
                if (std::min(f1, f2) < 0.0)
                {
                    roots[count++] = bisect(a, xm);
                    roots[count++] = bisect(xm, step * (i + 1));
                }
            }
        }
        double previous = speedAntiderivative(p, 0.0);
        for (int k = 0; k < count; ++k)
        {
            const double gk = speedAntiderivative(p, roots[k]);
            total += std::fabs(gk - previous);
            previous = gk;
        }
        total += std::fabs(speedAntiderivative(p, kTwoPi) - previous);
        return total;
    }

    double UnicycleSinusoidSteering::timeOf(const Pose2 &from, const SinusoidManeuver &p, const Pose2 &pose,
                                            double *error) const
    {
        const double total = p.duration();
        double candidates[4] = {0.0, total, 0.0, 0.0};
        int count = 2;
        const Pose2 local = detail::toLocalFrame(chartOrigin(from, p), pose);  // the pose in the chart
        const double c = std::cos(local.theta);
        const double s = std::sin(local.theta);
        const double z2 = local.x * c + local.y * s;
        if (p.t1 > 0.0)
        {
            // z1 lies between z1⁰ and z1⁰ + Δz1 (|Δz1| ≤ π): unwrap around the middle.
            const double centre = p.z0.z1 + 0.5 * p.dz1;
            const double z1 = centre + wrapPi(local.theta - centre);
            const double den = p.dz1 * p.dz1 + p.dz2 * p.dz2;
            double u = den > 0.0 ? (p.dz1 * (z1 - p.z0.z1) + p.dz2 * (z2 - p.z0.z2)) / den : 0.0;
            u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
            candidates[count++] = u * p.t1;
        }
        if (p.t2 > 0.0)
        {
            // z1 − z1^g = α(1 − cos φ) lies between 0 and 2α (|α| ≤ π/2): unwrap around α.
            const ChainedState end1 = p.phase1End();
            const double d1 = p.alpha + wrapPi(local.theta - end1.z1 - p.alpha);
            double phi = std::atan2((z2 - end1.z2) / p.beta, 1.0 - d1 / p.alpha);
            if (phi < 0.0)
                phi += kTwoPi;
            candidates[count++] = p.t1 + phi / kTwoPi * p.t2;
        }
        double errors[4];
        double best = 0.0;
        for (int i = 0; i < count; ++i)
        {
            const Pose2 q = poseAt(from, p, candidates[i]);
            errors[i] = std::hypot(q.x - pose.x, q.y - pose.y) + std::fabs(angleDiff(q.theta, pose.theta));
            if (i == 0 || errors[i] < best)
                best = errors[i];
        }
        double chosen = -1.0;
        double chosenError = 0.0;
        for (int i = 0; i < count; ++i)
            if (errors[i] <= best + kOnManeuverTolerance && candidates[i] > chosen)
            {
                chosen = candidates[i];
                chosenError = errors[i];
            }
        if (error)
            *error = chosenError;
        return chosen;
    }

    SinusoidManeuver UnicycleSinusoidSteering::retimed(const SinusoidManeuver &p, double newDuration) const
    {
        if (!(std::isfinite(newDuration) && newDuration > 0.0))
            throw std::invalid_argument("new maneuver duration must be finite and > 0, got " + number(newDuration));
        const double total = p.duration();
        if (!(total > 0.0))
            return p;
        SinusoidManeuver q = p;
        const double k = newDuration / total;
        q.t1 = p.t1 * k;
        q.t2 = p.t2 * k;
        return q;
    }

    double UnicycleSinusoidSteering::costBound(double diagonal) const
    {
        const double d = std::fabs(diagonal);
        // solve() returns the shortest of several candidates, one of which is the start-frame
        // chart (z⁰ = 0) with the first amplitude split; that one is bounded here, using
        // |Δz1| ≤ π, |Δz2| ≤ d, |z3 goal| ≤ d, |z3m| ≤ πd/2, |Δz3| ≤ d(1 + π/2).
        const double z3m = 0.5 * kPi * d;
        const double dz3 = d * (1.0 + 0.5 * kPi);
        const double t1 = std::max(kPi / omegaMax_, d * (1.0 + 0.5 * kPi * kPi) / vMax_);
        const double alpha = std::min(std::sqrt(dz3 / (kPi * lengthScale())), kMaxHeadingAmplitude);
        const double beta = std::max(lengthScale() * alpha, dz3 / (kPi * kMaxHeadingAmplitude));
        const double zMax = z3m + 2.0 * d * alpha + dz3;
        const double vPeak = std::sqrt(beta * beta + alpha * alpha * zMax * zMax);
        const double t2 = kTwoPi * std::max(alpha / omegaMax_, vPeak / vMax_);
        return t1 + t2;
    }
}  // namespace kinosteer
