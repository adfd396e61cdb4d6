// SPDX-License-Identifier: BSD-3-Clause
// poseAlong (heading cos/sin carried from segment to segment, one sin/(1 − cos) per arc)
// against segment-by-segment advanceArc and against long double integration of the same path;
// the library's one arc closed form (detail::advanceTwist) against the exact integral.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "TestSeed.h"
#include "detail/Pose2Fast.h"
#include "kinosteer/steering/CarPath.h"

using namespace kinosteer;

namespace
{
    /// The pose after @p s along @p path in long double, by the closed form of each segment.
    Pose2 referencePose(const Pose2 &start, const CarPath &path, double s)
    {
        long double x = start.x, y = start.y, th = start.theta, rest = s;
        for (std::size_t i = 0; i < path.count && rest > 0; ++i)
        {
            const long double l = path.segments[i].length, al = std::fabs(l);
            const long double ls = rest < al ? (l < 0 ? -rest : rest) : l;
            const long double k = path.curvature(i);
            if (k == 0)
            {
                x += ls * std::cos(th);
                y += ls * std::sin(th);
            }
            else
            {
                const long double d = k * ls;
                x += (std::sin(th + d) - std::sin(th)) / k;
                y += (std::cos(th) - std::cos(th + d)) / k;
                th += d;
            }
            rest -= al;
        }
        return Pose2{static_cast<double>(x), static_cast<double>(y), static_cast<double>(th)};
    }

    Pose2 chainedAdvance(const Pose2 &start, const CarPath &path, double s)
    {
        Pose2 p = start;
        for (std::size_t i = 0; i < path.count && s > 0; ++i)
        {
            const double l = path.segments[i].length, al = std::fabs(l);
            p = advanceArc(p, path.curvature(i), s < al ? (l < 0 ? -s : s) : l);
            s -= al;
        }
        return p;
    }
}  // namespace

TEST(CarPath, PoseAlongMatchesClosedFormReference)
{
    std::mt19937_64 rng(test::seed(105));
    std::uniform_real_distribution<double> u(0.0, 1.0), pos(-50.0, 50.0), ang(-kPi, kPi), e(-12.0, 1.0);
    for (std::size_t i = 0; i < test::scaled(200000); ++i)
    {
        CarPath path;
        path.radius = std::pow(10.0, 2.0 * u(rng) - 1.0);  // 0.1 … 10
        path.count = static_cast<std::uint8_t>(1 + (i % 5));
        for (std::size_t k = 0; k < path.count; ++k)
        {
            const auto type = static_cast<SegmentType>(static_cast<int>(3.0 * u(rng)) % 3);
            // arcs up to 2.5 turns (beyond ±π the reduction path is used), down to 1e-12·ρ
            const double mag = (i % 7 == 0 ? std::pow(10.0, e(rng)) : 5.0 * kPi * u(rng)) * path.radius;
            path.segments[k] = CarSegment{type, u(rng) < 0.3 ? -mag : mag};
        }
        // a start heading beyond ±π now and then (fastSinCos reduces it)
        const Pose2 start{pos(rng), pos(rng), i % 11 == 0 ? 7.0 * ang(rng) : ang(rng)};
        const double total = path.length();
        for (double f : {0.0, 0.37, 1.0, u(rng), 1.5})
        {
            const double s = f * total;
            const Pose2 got = poseAlong(start, path, s);
            const Pose2 ref = referencePose(start, path, s);
            const Pose2 old = chainedAdvance(start, path, std::min(s, total));
            const double tol = 1e-12 * (path.radius + total + std::hypot(start.x, start.y));
            ASSERT_NEAR(got.x, ref.x, tol) << "i=" << i << " f=" << f;
            ASSERT_NEAR(got.y, ref.y, tol) << "i=" << i << " f=" << f;
            ASSERT_NEAR(got.theta, ref.theta, 1e-12 * (1.0 + std::fabs(ref.theta))) << "i=" << i << " f=" << f;
            ASSERT_NEAR(got.x, old.x, tol) << "i=" << i << " f=" << f;
            ASSERT_NEAR(got.y, old.y, tol) << "i=" << i << " f=" << f;
        }
    }
}

TEST(CarPath, PoseAlongClampsAndKeepsTinyArcsExact)
{
    CarPath path;
    path.radius = 2.0;
    path.count = 2;
    path.segments[0] = CarSegment{SegmentType::Left, 1e-13};
    path.segments[1] = CarSegment{SegmentType::Right, -3.0};
    const Pose2 start{1.0, -2.0, 0.5};
    const Pose2 a = poseAlong(start, path, -1.0);
    EXPECT_EQ(a.x, start.x);
    EXPECT_EQ(a.y, start.y);
    EXPECT_EQ(a.theta, start.theta);
    // From the origin, so that the tiny displacement is not lost to the coordinates' ulp.
    const Pose2 tiny = poseAlong(Pose2{0.0, 0.0, 0.5}, path, 1e-13);
    // chord of length 1e-13 (to 1e-40) in direction θ + d/2, d = 1e-13 / ρ
    EXPECT_NEAR(tiny.x, 1e-13 * std::cos(0.5 + 0.25e-13), 1e-28);
    EXPECT_NEAR(tiny.y, 1e-13 * std::sin(0.5 + 0.25e-13), 1e-28);
    EXPECT_NEAR(tiny.theta, 0.5 + 0.5e-13, 1e-16);
    const Pose2 end = poseAlong(start, path, 100.0);
    const Pose2 ref = referencePose(start, path, path.length());
    EXPECT_NEAR(end.x, ref.x, 1e-14);
    EXPECT_NEAR(end.y, ref.y, 1e-14);
    EXPECT_NEAR(end.theta, ref.theta, 1e-15);
}

// --- The one arc closed form (detail::advanceTwist): every arc and twist of the library goes
// through it (advanceArc, poseAlong, the collision traversals and swept regions, the propagators).

namespace
{
    /// ∫₀¹ R(θ + d·u)·(bx, by) du in long double, from the product forms
    /// sin(θ + d) − sin θ = 2 cos(θ + d/2) sin(d/2) and cos θ − cos(θ + d) = 2 sin(θ + d/2) sin(d/2)
    /// (no cancellation for small d).
    Pose2 referenceTwist(const Pose2 &p, double bx, double by, double d)
    {
        const long double th = p.theta, half = 0.5L * d;
        long double ci, si;  // ∫ cos(θ + d u) du, ∫ sin(θ + d u) du
        if (d == 0.0)
        {
            ci = std::cos(th);
            si = std::sin(th);
        }
        else
        {
            const long double k = std::sin(half) / half;
            ci = std::cos(th + half) * k;
            si = std::sin(th + half) * k;
        }
        const long double x = p.x + ci * bx - si * by;
        const long double y = p.y + si * bx + ci * by;
        return Pose2{static_cast<double>(x), static_cast<double>(y), p.theta + d};
    }
}  // namespace

TEST(ArcClosedForm, TwistMatchesTheExactIntegral)
{
    std::mt19937_64 rng(test::seed(106));
    std::uniform_real_distribution<double> pos(-50.0, 50.0), ang(-kPi, kPi), body(-5.0, 5.0), turn(-8.0, 8.0),
        e(-15.0, 0.0);
    const double special[] = {0.0, 1e-300, 1e-12, -1e-9, 1e-5, -1e-3, kPi, -kPi, 2.0 * kPi, 7.5};
    double worst = 0.0;
    for (std::size_t i = 0; i < test::scaled(100000); ++i)
    {
        const Pose2 p{pos(rng), pos(rng), ang(rng)};
        const double bx = body(rng), by = i % 3 == 0 ? 0.0 : body(rng);
        double d = i % 4 == 0 ? special[i / 4 % 10] : (i % 4 == 1 ? std::pow(10.0, e(rng)) : turn(rng));
        const Pose2 got = detail::advanceTwist(p, bx, by, d);
        const Pose2 ref = referenceTwist(p, bx, by, d);
        const double err = std::hypot(got.x - ref.x, got.y - ref.y);
        worst = std::max(worst, err);
        ASSERT_LT(err, 1e-13 * (1.0 + std::fabs(p.x) + std::fabs(p.y) + std::hypot(bx, by)))
            << "start " << toString(p) << " twist (" << bx << ", " << by << ", " << d << ")";
        ASSERT_EQ(got.theta, p.theta + d);
    }
    std::cout << "[ twist    ] largest position error " << worst << " m\n";
}

TEST(ArcClosedForm, AdvanceArcIsTheTwistAndFramesCarryTheHeading)
{
    std::mt19937_64 rng(test::seed(107));
    std::uniform_real_distribution<double> pos(-20.0, 20.0), ang(-kPi, kPi), len(-6.0, 6.0), curv(-2.0, 2.0);
    for (std::size_t i = 0; i < test::scaled(20000); ++i)
    {
        const Pose2 p{pos(rng), pos(rng), ang(rng)};
        const double k = i % 5 == 0 ? 0.0 : curv(rng), s1 = len(rng), s2 = len(rng);
        // advanceArc is the twist (s, 0, κs), bitwise
        const Pose2 a = advanceArc(p, k, s1), t = detail::advanceTwist(p, s1, 0.0, k * s1);
        ASSERT_EQ(a.x, t.x);
        ASSERT_EQ(a.y, t.y);
        ASSERT_EQ(a.theta, t.theta);
        // two arcs of one circle compose (a group action), through a carried frame
        detail::Frame2 f = detail::frameOf(p);
        detail::advanceTwist(f, s1, 0.0, k * s1);
        detail::advanceTwist(f, s2, 0.0, k * s2);
        const Pose2 once = advanceArc(p, k, s1 + s2);
        ASSERT_LT(std::hypot(f.x - once.x, f.y - once.y), 1e-12) << "κ = " << k << ", s = " << s1 << " + " << s2;
        ASSERT_NEAR(f.theta, once.theta, 1e-14);
        // the carried frame is the heading's cos and sin
        ASSERT_NEAR(f.c, std::cos(f.theta), 1e-14);  // θ itself is rounded to ~1e-15 at |θ| ≈ 25
        ASSERT_NEAR(f.s, std::sin(f.theta), 1e-14);
        // poseAlong of a one-arc path is the same closed form
        CarPath path;
        path.radius = 1.0 / 1.5;
        path.count = 1;
        path.segments[0] = CarSegment{SegmentType::Left, s1};
        const Pose2 along = poseAlong(p, path, std::fabs(s1));
        const Pose2 arc = advanceArc(p, 1.5, s1);
        ASSERT_LT(std::hypot(along.x - arc.x, along.y - arc.y), 1e-14 * (1.0 + std::fabs(p.x) + std::fabs(p.y)));
    }
}
