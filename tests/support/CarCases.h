// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file CarCases.h
/// Seeded random and structured pose pairs for the car steering tests, and conversions of
/// OMPL 1.5.2's Dubins / Reeds–Shepp paths into CarPath so their ends can be checked.

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kinosteer/ompl/OmplCompat.h"
#include "kinosteer/steering/Angle.h"
#include "kinosteer/steering/CarPath.h"
#include "kinosteer/steering/Pose2.h"

namespace kinosteer::test
{
    struct PosePair
    {
        Pose2 from, to;
        std::string kind;
    };

    /// Distance between two poses as the tests measure end errors: ‖Δp‖ + ρ·|Δθ| (Δθ wrapped).
    inline double poseError(const Pose2 &a, const Pose2 &b, double rho)
    {
        return std::hypot(a.x - b.x, a.y - b.y) + rho * std::fabs(angleDiff(a.theta, b.theta));
    }

    /// The scale the 1e-9 tolerances are relative to: ρ + the distance between the poses.
    inline double scale(const PosePair &p, double rho)
    {
        return rho + std::hypot(p.to.x - p.from.x, p.to.y - p.from.y);
    }

    inline Pose2 randomPose(std::mt19937_64 &rng, double halfWidth)
    {
        std::uniform_real_distribution<double> u(-halfWidth, halfWidth);
        std::uniform_real_distribution<double> a(-kPi, kPi);
        return Pose2{u(rng), u(rng), a(rng)};
    }

    /// Uniform pairs in a square of half width @p halfWidth.
    inline std::vector<PosePair> randomPairs(std::mt19937_64 &rng, std::size_t n, double halfWidth)
    {
        std::vector<PosePair> out;
        out.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            out.push_back({randomPose(rng, halfWidth), randomPose(rng, halfWidth), "random"});
        return out;
    }

    /// Moves @p local (expressed in @p start's frame) into the world frame, heading wrapped.
    inline Pose2 fromLocal(const Pose2 &start, const Pose2 &local)
    {
        Pose2 p = fromLocalFrame(start, local);
        p.theta = wrapPi(p.theta);
        return p;
    }

    /// The hard cases: near pairs, collinear poses, goals on the start's turning circles,
    /// pure rotations, short straight moves, far pairs — each from random start poses.
    inline std::vector<PosePair> structuredPairs(std::mt19937_64 &rng, std::size_t perKind, double rho)
    {
        std::vector<PosePair> out;
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::uniform_real_distribution<double> ang(-kPi, kPi);
        auto start = [&] { return randomPose(rng, 10.0 * rho); };
        auto logUniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
        auto sign = [&] { return unit(rng) < 0.5 ? -1.0 : 1.0; };
        for (std::size_t i = 0; i < perKind; ++i)
        {
            const Pose2 s = start();
            // near pairs: separation 1e-9…1 (·ρ), nearly equal headings
            {
                const double d = logUniform(1e-9, 1.0) * rho;
                const double dir = ang(rng);
                const double dth = sign() * logUniform(1e-12, 1e-1);
                out.push_back({s, fromLocal(s, Pose2{d * std::cos(dir), d * std::sin(dir), dth}), "near"});
            }
            // collinear: ahead or behind on the heading line, same or opposite heading
            {
                const double d = sign() * logUniform(1e-6, 20.0) * rho;
                const double th = unit(rng) < 0.5 ? 0.0 : kPi;
                out.push_back({s, fromLocal(s, Pose2{d, 0.0, th}), "collinear"});
            }
            // on the start's left or right turning circle, tangent heading or random heading
            {
                const double side = sign();
                const double a = ang(rng);
                const Pose2 local{rho * std::sin(a), side * rho * (1.0 - std::cos(a)),
                                  unit(rng) < 0.5 ? side * a : ang(rng)};
                out.push_back({s, fromLocal(s, local), "turning-circle"});
            }
            // pure rotation
            out.push_back({s, Pose2{s.x, s.y, wrapPi(s.theta + ang(rng))}, "rotation"});
            // short straight-ahead moves (OMPL 1.5.2 Reeds–Shepp returns ≈ 2.414·L on these)
            for (double l : {0.003, 0.01, 0.05})
                out.push_back({s, fromLocal(s, Pose2{l * rho, 0.0, 0.0}), "short-straight"});
            // far pairs, 10⁴·ρ
            {
                const double dir = ang(rng);
                out.push_back({s, fromLocal(s, Pose2{1e4 * rho * std::cos(dir), 1e4 * rho * std::sin(dir), ang(rng)}),
                               "far"});
            }
        }
        return out;
    }

    /// Pose pairs a fraction of a micrometre apart far from the origin (issue 17). The start
    /// has coordinates of magnitude log-uniform in [0.1, @p maxCoord] metres (either sign)
    /// and a uniform heading; the goal is @p minSep … @p maxSep metres away and its heading
    /// differs by ±(@p minSep … @p maxSep) rad, both log-uniform (one pair in eight keeps the
    /// heading). A third of the goals ("nano") lie in a random direction, a third
    /// ("nano-axial") nearly on the start's heading line, ahead or behind, with a lateral
    /// share log-uniform in [1e-6, 1e-1]: there the shortest Reeds–Shepp words are CC|CC and
    /// C|CC|C with arcs down to ~1e-6·ρ, and nearly every Dubins word a full loop. The last
    /// third ("nano-path") end a forward path of three segments (L, S or R, unit radius:
    /// arcs of minSep … maxSep rad), which Dubins reaches without a loop. The pair is the doubles built here: b's coordinates carry the
    /// rounding of numbers up to 1e3, far above the last bits of the separation.
    inline std::vector<PosePair> nanoPairs(std::mt19937_64 &rng, std::size_t n, double minSep = 1e-10,
                                           double maxSep = 1e-6, double maxCoord = 1e3)
    {
        std::vector<PosePair> out;
        out.reserve(n);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::uniform_real_distribution<double> ang(-kPi, kPi);
        auto logUniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
        auto signed_ = [&](double magnitude) { return unit(rng) < 0.5 ? -magnitude : magnitude; };
        for (std::size_t i = 0; i < n; ++i)
        {
            const double ax = signed_(logUniform(0.1, maxCoord));
            const double ay = signed_(logUniform(0.1, maxCoord));
            const Pose2 a{ax, ay, ang(rng)};
            const double d = logUniform(minSep, maxSep);
            const double dth = unit(rng) < 0.125 ? 0.0 : signed_(logUniform(minSep, maxSep));
            if (i % 3 == 2)
            {
                // The end of a forward path of three segments (each L, S or R) of such lengths.
                CarPath path;
                path.radius = 1.0;
                path.count = 3;
                for (std::size_t k = 0; k < 3; ++k)
                {
                    const double pick = unit(rng);
                    const SegmentType t = pick < 1.0 / 3 ? SegmentType::Left
                                                         : (pick < 2.0 / 3 ? SegmentType::Straight : SegmentType::Right);
                    path.segments[k] = CarSegment{t, logUniform(minSep, maxSep)};
                }
                Pose2 b = endPose(a, path);
                b.theta = wrapPi(b.theta);
                out.push_back({a, b, "nano-path"});
                continue;
            }
            const bool axial = i % 3 == 1;
            double dir = ang(rng);
            if (axial)
            {
                const double back = unit(rng) < 0.5 ? 0.0 : kPi;
                dir = a.theta + back + signed_(logUniform(1e-6, 1e-1));
            }
            const Pose2 b{a.x + d * std::cos(dir), a.y + d * std::sin(dir), wrapPi(a.theta + dth)};
            out.push_back({a, b, axial ? "nano-axial" : "nano"});
        }
        return out;
    }

    /// Calls @p solve on two OMPL states holding @p a and @p b (allocated from @p space).
    template <class Space, class Solve>
    auto withOmplStates(const Space &space, const Pose2 &a, const Pose2 &b, Solve solve)
    {
        ompl::base::State *s1 = space.allocState();
        ompl::base::State *s2 = space.allocState();
        for (auto [s, p] : {std::pair<ompl::base::State *, const Pose2 *>{s1, &a}, {s2, &b}})
        {
            auto *se2 = s->template as<ompl::base::SE2StateSpace::StateType>();
            se2->setXY(p->x, p->y);
            se2->setYaw(p->theta);
        }
        const auto result = solve(s1, s2);
        space.freeState(s1);
        space.freeState(s2);
        return result;
    }

    /// An OMPL reference path (compat::OmplCarPath, radius units) as a CarPath.
    inline CarPath fromOmplPath(const compat::OmplCarPath &op, double rho)
    {
        static constexpr SegmentType kKinds[3] = {SegmentType::Left, SegmentType::Straight, SegmentType::Right};
        CarPath p;
        p.radius = rho;
        for (std::size_t i = 0; i < op.count; ++i)
            p.segments[p.count++] = CarSegment{kKinds[op.kind[i]], op.length[i] * rho};
        return p;
    }

    /// OMPL's Dubins path between two poses, as a CarPath (for its length and its end).
    inline CarPath omplDubinsPath(const ompl::base::DubinsStateSpace &space, const Pose2 &a, const Pose2 &b,
                                  double rho)
    {
        return fromOmplPath(
            withOmplStates(space, a, b, [&](auto *s1, auto *s2) { return compat::dubinsPath(space, s1, s2); }), rho);
    }

    /// OMPL's Reeds–Shepp path between two poses, as a CarPath.
    inline CarPath omplReedsSheppPath(const ompl::base::ReedsSheppStateSpace &space, const Pose2 &a,
                                      const Pose2 &b, double rho)
    {
        return fromOmplPath(
            withOmplStates(space, a, b, [&](auto *s1, auto *s2) { return compat::reedsSheppPath(space, s1, s2); }),
            rho);
    }
}  // namespace kinosteer::test
