// SPDX-License-Identifier: BSD-3-Clause
// Swept regions of rigid motion pieces against dense sampling: the swept hull contains every
// sample of the moving polygon (≥ 10⁴ seeded cases: straights, arcs with |ψ| near π/2,
// tiny ψ, pure rotations, several turns, negative speeds, lateral velocity), the swept box
// contains the samples and is attained, the arc–segment distance matches a dense minimum,
// the exact verdicts never clear a piece that comes within the threshold and never block
// one that stays beyond it, and CollisionChecker::sweep agrees with the dense reference
// clearance in random worlds with bounds.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "TestSeed.h"
#include "WorldFixtures.h"
#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/collision/Geometry2.h"
#include "kinosteer/collision/PathTraversal.h"
#include "kinosteer/collision/ResourceResolver.h"

using namespace kinosteer;
using namespace kinosteer::collision;

namespace
{
    /// Containment tolerance: rounding of coordinates of magnitude ≤ ~100 m (a few ulps
    /// through a handful of operations), far below every margin used.
    constexpr double kContainTol = 1e-10;

    /// A random convex polygon in the robot frame: the hull of 3–9 random points on an
    /// ellipse-ish blob of size 0.1–3 m, offset up to 2 m from the reference point.
    std::vector<Vec2> randomConvex(std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
        while (true)
        {
            const int n = 3 + static_cast<int>(7 * unit(rng));
            const double sx = 0.1 + 2.9 * unit(rng), sy = 0.1 + 2.9 * unit(rng);
            const Vec2 off{2.0 * sym(rng), 2.0 * sym(rng)};
            std::vector<Vec2> pts;
            for (int i = 0; i < n; ++i)
            {
                const double a = kTwoPi * unit(rng), r = std::sqrt(unit(rng));
                pts.push_back({off.x + sx * r * std::cos(a), off.y + sy * r * std::sin(a)});
            }
            try
            {
                return makeConvexPolygon(convexHull(pts), "random polygon");
            }
            catch (const GeometryError &)
            {
                continue;  // degenerate draw
            }
        }
    }

    enum class Kind
    {
        Straight,
        Arc,
        NearQuarter,
        Tiny,
        PureRotation,
        ManyTurns,
        Lateral
    };

    /// A random motion piece of the given kind; speeds of both signs.
    RigidSweep2 randomMotion(std::mt19937_64 &rng, Kind kind)
    {
        std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0), ang(-kPi, kPi);
        RigidSweep2 m;
        m.start = Pose2{20.0 * sym(rng), 20.0 * sym(rng), ang(rng)};
        const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
        const double speed = sign * (0.2 + 3.0 * unit(rng));
        m.duration = 0.05 + 3.0 * unit(rng);
        double psi = 0.0;
        switch (kind)
        {
            case Kind::Straight:
                m.vx = speed;
                break;
            case Kind::Lateral:
                m.vx = speed * sym(rng);
                m.vy = speed * sym(rng);
                psi = unit(rng) < 0.5 ? 0.0 : 2.0 * sym(rng);
                break;
            case Kind::Arc:
                m.vx = speed;
                psi = 1.5 * sym(rng);
                break;
            case Kind::NearQuarter:
                m.vx = speed;
                // just below, at and just above π/2 (one or two sub-arcs)
                psi = (unit(rng) < 0.5 ? -1.0 : 1.0) * (kMaxHullArc + 1e-9 * std::round(4.0 * sym(rng)));
                break;
            case Kind::Tiny:
                m.vx = speed;
                psi = (unit(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -12.0 + 9.0 * unit(rng));
                break;
            case Kind::PureRotation:
                psi = (unit(rng) < 0.5 ? -1.0 : 1.0) * (0.01 + 3.0 * unit(rng));
                break;
            case Kind::ManyTurns:
                m.vx = speed * unit(rng);
                psi = sign * (kPi + 3.0 * kTwoPi * unit(rng));
                break;
        }
        m.omega = psi / m.duration;
        return m;
    }

    /// Dense samples of the moving polygon: its vertices and 8 points per edge at 400 (or
    /// more, for several turns) parameter steps.
    template <class F>
    void forEachSample(const std::vector<Vec2> &body, const RigidSweep2 &m, F f)
    {
        const int steps = std::max(400, static_cast<int>(100.0 * std::fabs(m.angle())));
        for (int k = 0; k <= steps; ++k)
        {
            const double tau = m.duration * k / steps;
            const Pose2 p = m.poseAt(tau);
            for (std::size_t i = 0, n = body.size(); i < n; ++i)
                for (int e = 0; e < 8; ++e)
                {
                    const double s = e / 8.0;
                    f(transformPoint(p, (1.0 - s) * body[i] + s * body[(i + 1) % n]), tau);
                }
        }
    }

    const Kind kKinds[] = {Kind::Straight, Kind::Arc,          Kind::NearQuarter, Kind::Tiny,
                           Kind::PureRotation, Kind::ManyTurns, Kind::Lateral};
    const char *kindName(Kind k)
    {
        static const char *names[] = {"straight", "arc", "near-quarter", "tiny", "pure rotation", "many turns",
                                      "lateral"};
        return names[static_cast<int>(k)];
    }
}  // namespace

TEST(SweptRegion, PoseAtMatchesTheTraversals)
{
    std::mt19937_64 rng(test::seed(6101));
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i)
    {
        const RigidSweep2 m = randomMotion(rng, kKinds[i % 6]);
        const TwistTraversal tr(m.start, m.vx, m.omega, m.duration);
        const auto piece = tr.twistPiece(0.0);
        ASSERT_TRUE(piece.has_value());
        EXPECT_EQ(piece->vx, m.vx);
        EXPECT_EQ(piece->omega, m.omega);
        for (double f : {0.0, 0.3, 0.77, 1.0})
        {
            const Pose2 a = m.poseAt(f * m.duration), b = tr.pose(f * m.duration);
            worst = std::max({worst, std::hypot(a.x - b.x, a.y - b.y), std::fabs(a.theta - b.theta)});
        }
    }
    EXPECT_LT(worst, 1e-11);
    // car paths: every segment is a constant twist (±1, 0, ±κ) agreeing with pose()
    CarPath path;
    path.radius = 2.0;
    path.count = 3;
    path.segments[0] = {SegmentType::Left, 1.3};
    path.segments[1] = {SegmentType::Straight, -0.7};
    path.segments[2] = {SegmentType::Right, -2.1};
    const Pose2 s0{1.0, -2.0, 0.4};
    const CarPathTraversal car(s0, path);
    for (double s = 0.0; s < car.duration(); s += 0.05)
    {
        const auto p = car.twistPiece(s);
        ASSERT_TRUE(p.has_value());
        const double tau = std::min(0.3, p->end - s);
        const Pose2 a = RigidSweep2{car.pose(s), p->vx, p->vy, p->omega, tau}.poseAt(tau), b = car.pose(s + tau);
        EXPECT_LT(std::hypot(a.x - b.x, a.y - b.y) + std::fabs(a.theta - b.theta), 1e-12) << "s = " << s;
    }
    EXPECT_FALSE(FunctionTraversal(1.0, [](double) { return Pose2{}; }, 1.0, 0.0).twistPiece(0.0).has_value());
}

TEST(SweptRegion, HullContainsEveryDenseSample)
{
    std::mt19937_64 rng(test::seed(6102));
    const std::size_t n = test::scaled(14000);
    std::size_t cases = 0, samples = 0, outside = 0;
    double worst = -INFINITY;
    std::size_t perKind[7] = {};
    for (std::size_t i = 0; i < n; ++i)
    {
        const Kind kind = kKinds[i % 7];
        const std::vector<Vec2> body = randomConvex(rng);
        const RigidSweep2 m = randomMotion(rng, kind);
        const std::vector<Vec2> hull = sweptHull(body, m);
        ASSERT_GE(hull.size(), 3u) << kindName(kind);
        ASSERT_GT(signedArea(hull), 0.0) << kindName(kind);
        ++cases;
        ++perKind[static_cast<int>(kind)];
        double far = -INFINITY;
        forEachSample(body, m, [&](Vec2 x, double tau) {
            ++samples;
            const double d = signedDistance(x, hull);
            far = std::max(far, d);
            if (d > kContainTol)
            {
                ++outside;
                if (outside < 10)
                    ADD_FAILURE() << kindName(kind) << " case " << i << ": sample at τ = " << tau << " is " << d
                                  << " m outside the hull (ψ = " << m.angle() << ")";
            }
        });
        worst = std::max(worst, far);
    }
    std::cout << "[ hulls    ] " << cases << " cases, " << samples << " samples, " << outside
              << " outside; largest signed distance of a sample " << worst << " m\n";
    for (int k = 0; k < 7; ++k)
        EXPECT_GT(perKind[k], n / 8) << kindName(kKinds[k]);
    EXPECT_GE(cases, 10000u);
    EXPECT_EQ(outside, 0u);
    // the hull is not vacuous: some sample touches its boundary in every case (the hull's
    // vertices include the end poses' vertices)
    EXPECT_GT(worst, -kContainTol);
}

TEST(SweptRegion, TranslationHullIsTheSweptRegion)
{
    // For a translation the hull's vertices are vertices of the end polygons, and every hull
    // point is within the swept region: test by the distance of random hull points to the
    // nearest dense sample polygon.
    std::mt19937_64 rng(test::seed(6103));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 300; ++i)
    {
        const std::vector<Vec2> body = randomConvex(rng);
        const RigidSweep2 m = randomMotion(rng, Kind::Straight);
        const std::vector<Vec2> hull = sweptHull(body, m);
        // a random point of the hull lies in some intermediate polygon P + λΔ
        for (int k = 0; k < 20; ++k)
        {
            const std::size_t a = static_cast<std::size_t>(unit(rng) * hull.size()) % hull.size();
            const std::size_t b = (a + 1 + static_cast<std::size_t>(unit(rng) * (hull.size() - 1))) % hull.size();
            const double s = unit(rng);
            const Vec2 x = (1.0 - s) * hull[a] + s * hull[b];
            double best = INFINITY;
            const int steps = 2000;
            for (int j = 0; j <= steps; ++j)
            {
                const Pose2 p = m.poseAt(m.duration * j / steps);
                std::vector<Vec2> placed;
                for (const Vec2 &v : body)
                    placed.push_back(transformPoint(p, v));
                best = std::min(best, std::max(0.0, signedDistance(x, placed)));
            }
            const double step = std::fabs(m.vx) * m.duration / steps;
            EXPECT_LE(best, step + 1e-12) << "case " << i;
        }
    }
}

TEST(SweptRegion, SweptBoxContainsTheSamplesAndIsAttained)
{
    std::mt19937_64 rng(test::seed(6104));
    std::size_t loose = 0, cases = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const Kind kind = kKinds[i % 7];
        const std::vector<Vec2> body = randomConvex(rng);
        const RigidSweep2 m = randomMotion(rng, kind);
        bool exact = false;
        const Bounds2 box = sweptBox(body, m, &exact);
        // exact unless the centre is beyond kMaxArcRadius (only tiny angles get there)
        if (kind != Kind::Tiny)
        {
            EXPECT_TRUE(exact) << kindName(kind);
        }
        Bounds2 seen{INFINITY, INFINITY, -INFINITY, -INFINITY};
        double maxSpeed = 0.0;
        for (const Vec2 &v : body)
            maxSpeed = std::max(maxSpeed, norm(m.velocityAt(v, 0.0)));
        forEachSample(body, m, [&](Vec2 x, double) {
            EXPECT_GE(x.x, box.xmin - kContainTol);
            EXPECT_LE(x.x, box.xmax + kContainTol);
            EXPECT_GE(x.y, box.ymin - kContainTol);
            EXPECT_LE(x.y, box.ymax + kContainTol);
            seen = {std::min(seen.xmin, x.x), std::min(seen.ymin, x.y), std::max(seen.xmax, x.x),
                    std::max(seen.ymax, x.y)};
        });
        // attained up to the sampling step (each extreme lies on a sampled vertex path)
        const int steps = std::max(400, static_cast<int>(100.0 * std::fabs(m.angle())));
        const double step = maxSpeed * m.duration / steps + 1e-12;
        ++cases;
        if (seen.xmin - box.xmin > step || box.xmax - seen.xmax > step || seen.ymin - box.ymin > step ||
            box.ymax - seen.ymax > step)
            ++loose;
    }
    EXPECT_EQ(loose, 0u) << "of " << cases;
}

TEST(SweptRegion, ArcSegmentDistanceMatchesDenseMinimum)
{
    std::mt19937_64 rng(test::seed(6105));
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    std::size_t zeros = 0;
    for (int i = 0; i < 20000; ++i)
    {
        const Vec2 c{5.0 * sym(rng), 5.0 * sym(rng)};
        const double r = i % 10 == 0 ? 0.0 : 0.05 + 4.0 * unit(rng), a0 = kTwoPi * unit(rng);
        const Vec2 u0{r * std::cos(a0), r * std::sin(a0)};
        const double psi = i % 7 == 0 ? sym(rng) * 1e-6 : kPi * sym(rng);
        Vec2 a{c.x + 6.0 * sym(rng), c.y + 6.0 * sym(rng)};
        Vec2 b = i % 5 == 0 ? a : Vec2{a.x + 4.0 * sym(rng), a.y + 4.0 * sym(rng)};
        if (i % 11 == 0)
        {
            // a segment through the circle, tangent-ish or across
            const double t = kTwoPi * unit(rng);
            a = c + Vec2{(r + 0.01 * sym(rng)) * std::cos(t), (r + 0.01 * sym(rng)) * std::sin(t)};
            b = a + Vec2{-std::sin(t) * 3.0 * sym(rng), std::cos(t) * 3.0 * sym(rng)};
        }
        const double exact = arcSegmentDistance(c, u0, psi, a, b);
        const int steps = 4000;
        double dense = INFINITY;
        for (int k = 0; k <= steps; ++k)
        {
            const double t = psi * k / steps;
            const Vec2 x = c + Vec2{std::cos(t) * u0.x - std::sin(t) * u0.y, std::sin(t) * u0.x + std::cos(t) * u0.y};
            dense = std::min(dense, pointSegmentDistance(x, a, b));
        }
        const double step = r * std::fabs(psi) / steps;
        EXPECT_LE(exact, dense + 1e-12) << "case " << i;            // never above a sampled distance
        EXPECT_GE(exact, dense - step - 1e-12) << "case " << i;     // and not below the true minimum
        zeros += exact == 0.0 ? 1 : 0;
    }
    EXPECT_GT(zeros, 100u);  // crossings occur and are found
}

namespace
{
    /// An obstacle for the verdict tests: a random convex polygon or a disc near the motion.
    struct TestObstacle
    {
        bool disc{false};
        std::vector<Vec2> poly;
        Vec2 c;
        double r{0.0};
    };

    double distanceTo(const TestObstacle &o, const std::vector<Vec2> &placed)
    {
        return o.disc ? signedDistance(placed, o.c, o.r) : signedDistance(placed, o.poly);
    }

    /// The reference clearance of motion @p m sampled at @p steps + 1 evenly spaced poses, and
    /// half the distance any footprint point moves between two samples (so the true minimum
    /// is at least least − halfStep).
    struct SampledClearance
    {
        double least{INFINITY};
        double halfStep{0.0};
    };

    SampledClearance sampledClearance(const test::RefWorld &w, const Footprint &f, const RigidSweep2 &m, int steps)
    {
        SampledClearance out;
        for (int j = 0; j <= steps; ++j)
            out.least = std::min(out.least, test::refClearance(w, f, m.poseAt(m.duration * j / steps)));
        const double speed = std::hypot(m.vx, m.vy) + std::fabs(m.omega) * f.radius();
        out.halfStep = 0.5 * speed * m.duration / steps;
        return out;
    }
}  // namespace

TEST(SweptRegion, VerdictsAgreeWithDenseSampling)
{
    std::mt19937_64 rng(test::seed(6106));
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    const std::size_t n = test::scaled(12000);
    std::size_t clear = 0, blocked = 0, unknown = 0, wrongClear = 0, wrongBlocked = 0, hullDecided = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Kind kind = kKinds[i % 7];
        const std::vector<Vec2> body = randomConvex(rng);
        const RigidSweep2 m = randomMotion(rng, kind == Kind::ManyTurns ? Kind::Arc : kind);
        const std::vector<Vec2> hull = sweptHull(body, m);
        // an obstacle near a random sample of the motion
        const Pose2 p = m.poseAt(m.duration * unit(rng));
        const Vec2 near = transformPoint(p, body[0]) + Vec2{1.5 * sym(rng), 1.5 * sym(rng)};
        TestObstacle o;
        if (unit(rng) < 0.3)
        {
            o.disc = true;
            o.c = near;
            o.r = 0.05 + 0.8 * unit(rng);
        }
        else
        {
            std::vector<Vec2> local = randomConvex(rng);
            for (Vec2 &v : local)
                v = near + 0.3 * v;
            o.poly = local;
        }
        const double threshold = unit(rng) < 0.5 ? kDefaultContactMargin : 0.05 * unit(rng);
        const double tol = kDistanceMargin;
        const SweepVerdict v = o.disc ? sweptVerdict(body, hull, m, o.c, o.r, threshold, tol, true)
                                      : sweptVerdict(body, hull, m, o.poly, threshold, tol, true);
        const SweepVerdict hv = o.disc ? sweptVerdict(body, hull, m, o.c, o.r, threshold, tol, false)
                                       : sweptVerdict(body, hull, m, o.poly, threshold, tol, false);
        // the hull-only verdict never contradicts the exact one
        if (hv != SweepVerdict::Unknown)
        {
            EXPECT_EQ(hv, v) << kindName(kind) << " case " << i;
            ++hullDecided;
        }
        // dense minimum of the exact distance over the piece
        const int steps = 3000;
        double dense = INFINITY, maxSpeed = 0.0;
        for (const Vec2 &b : body)
            maxSpeed = std::max(maxSpeed, norm(m.velocityAt(b, 0.0)));
        for (int k = 0; k <= steps; ++k)
        {
            const Pose2 q = m.poseAt(m.duration * k / steps);
            std::vector<Vec2> placed;
            for (const Vec2 &b : body)
                placed.push_back(transformPoint(q, b));
            dense = std::min(dense, distanceTo(o, placed));
        }
        const double step = 0.5 * maxSpeed * m.duration / steps;
        switch (v)
        {
            case SweepVerdict::Clear:
                ++clear;
                if (dense < threshold)
                {
                    ++wrongClear;
                    ADD_FAILURE() << kindName(kind) << " case " << i << ": Clear but a sample is at " << dense
                                  << " < threshold " << threshold;
                }
                break;
            case SweepVerdict::Blocked:
                ++blocked;
                if (dense - step > threshold + tol + 1e-12)
                {
                    ++wrongBlocked;
                    ADD_FAILURE() << kindName(kind) << " case " << i << ": Blocked but every sample is at ≥ "
                                  << dense << " (threshold " << threshold << ", sample step " << step << ")";
                }
                break;
            case SweepVerdict::Unknown:
                // only nearly straight arcs (centre beyond kMaxArcRadius) may stay undecided
                if (kind != Kind::Tiny)
                    ++unknown;
                break;
        }
    }
    std::cout << "[ verdicts ] " << n << " cases: " << clear << " clear, " << blocked << " blocked, " << unknown
              << " unknown; hull alone decided " << hullDecided << "\n";
    EXPECT_EQ(wrongClear, 0u);
    EXPECT_EQ(wrongBlocked, 0u);
    EXPECT_EQ(unknown, 0u);  // every other radius is below kMaxArcRadius
    EXPECT_GT(clear, n / 10);
    EXPECT_GT(blocked, n / 10);
}

TEST(SweptRegion, CheckerSweepAgreesWithReferenceClearance)
{
    std::mt19937_64 rng(test::seed(6107));
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    std::size_t clear = 0, blocked = 0, cases = 0;
    for (int worldIndex = 0; worldIndex < 6; ++worldIndex)
    {
        const test::RefWorld w = test::randomWorld(rng, 22, 12, 12.0);
        const Footprint f = worldIndex % 2 == 0 ? Footprint::box(2.0, 1.0, 0.6) : Footprint::box(1.2, 0.6);
        const CollisionChecker checker(w.world, f);
        for (int k = 0; k < 300; ++k, ++cases)
        {
            const Kind kind = kKinds[k % 6];
            RigidSweep2 m = randomMotion(rng, kind);
            m.start = test::randomValidPose(rng, w, f, 11.0);
            const SweepVerdict v = checker.sweep(m, kDefaultContactMargin);
            if (v == SweepVerdict::Unknown)
            {
                // only nearly straight arcs (centre beyond kMaxArcRadius) in contact
                EXPECT_EQ(kind, Kind::Tiny);
                EXPECT_GT(std::fabs(m.vx / m.omega), 0.5 * kMaxArcRadius);
                continue;
            }
            EXPECT_NE(checker.sweep(m, kDefaultContactMargin, SweepTest::HullOnly),
                      v == SweepVerdict::Clear ? SweepVerdict::Blocked : SweepVerdict::Clear);
            const SampledClearance sc = sampledClearance(w, f, m, 2000);
            const double dense = sc.least, step = sc.halfStep;
            if (v == SweepVerdict::Clear)
            {
                ++clear;
                EXPECT_GE(dense, kDefaultContactMargin) << "world " << worldIndex << " case " << k;
            }
            else
            {
                ++blocked;
                EXPECT_LT(dense - step, kDefaultContactMargin + 2.0 * kDistanceMargin)
                    << "world " << worldIndex << " case " << k;
            }
        }
    }
    std::cout << "[ checker  ] " << cases << " pieces: " << clear << " clear, " << blocked << " blocked\n";
    EXPECT_GT(clear, cases / 10);
    EXPECT_GT(blocked, cases / 10);
    // bad input
    World empty;
    const CollisionChecker free(empty, Footprint::box(1.0, 1.0), std::nullopt);
    EXPECT_EQ(free.sweep(RigidSweep2{Pose2{}, 1.0, 0.0, 0.0, 5.0}, kDefaultContactMargin), SweepVerdict::Clear);
    EXPECT_EQ(free.sweep(RigidSweep2{Pose2{NAN, 0, 0}, 1.0, 0.0, 0.0, 5.0}, kDefaultContactMargin),
              SweepVerdict::Blocked);
    EXPECT_THROW(free.sweep(RigidSweep2{Pose2{}, 1.0, 0.0, 0.0, -1.0}, kDefaultContactMargin), std::invalid_argument);
    EXPECT_THROW(free.sweep(RigidSweep2{Pose2{}, 1.0, 0.0, 0.0, 1.0}, NAN), std::invalid_argument);
}

TEST(SweptRegion, NearlyStraightArcsOfHugeRadius)
{
    // ω so small that the centre is beyond kMaxArcRadius: the box is the chord inflated by
    // the sagitta (still containing every sample), and a contact is Unknown, never Clear.
    World w;
    w.addBox(5.0, 0.0, 1.0, 1.0);
    const CollisionChecker checker(w, Footprint::box(1.0, 0.5), std::nullopt);
    const RigidSweep2 far{Pose2{0.0, 3.0, 0.0}, 1.0, 0.0, 1e-9, 10.0};
    EXPECT_EQ(checker.sweep(far, kDefaultContactMargin), SweepVerdict::Clear);
    const RigidSweep2 hit{Pose2{0.0, 0.0, 0.0}, 1.0, 0.0, 1e-9, 10.0};
    EXPECT_NE(checker.sweep(hit, kDefaultContactMargin), SweepVerdict::Clear);
    bool exact = true;
    const std::vector<Vec2> body = Footprint::box(1.0, 0.5).allVertices();
    const Bounds2 box = sweptBox(body, hit, &exact);
    EXPECT_FALSE(exact);
    forEachSample(body, hit, [&](Vec2 x, double) {
        EXPECT_GE(x.x, box.xmin - kContainTol);
        EXPECT_LE(x.x, box.xmax + kContainTol);
        EXPECT_GE(x.y, box.ymin - kContainTol);
        EXPECT_LE(x.y, box.ymax + kContainTol);
    });
    // the validator falls back to advancement there and still finds the collision
    const TwistTraversal tr(hit.start, 1.0, 1e-9, 10.0);
    EXPECT_FALSE(checkTraversal(checker, tr, kDefaultContactMargin, CheckOrder::Bisection).valid);
    EXPECT_FALSE(checkTraversal(checker, tr, kDefaultContactMargin, CheckOrder::Forward).valid);
}

TEST(SweptRegion, MultiPartFootprintAgreesWithReferenceClearance)
{
    // A mesh footprint kept as its triangles (one convex part each): every part is swept and
    // tested in the same query. OMPL.app's car1 robot is found through KINOSTEER_RESOURCE_PATH
    // (set by ctest); the shared data folder otherwise.
    std::string mesh;
    try
    {
        mesh = ResourceResolver().resolve("car1_planar_robot.dae");
    }
    catch (const ResourceNotFoundError &)
    {
        mesh = "/work/shared/data/omplapp/car1_planar_robot.dae";
    }
    const Footprint parts = Footprint::fromMesh(mesh, Footprint::MeshMode::Triangles);
    ASSERT_GT(parts.parts().size(), 1u);
    // The car is far larger than the tests' 1–2 m robots: scale the random world (and the
    // speeds) up by s = r_max / 1.2 m instead of scaling the footprint.
    std::mt19937_64 rng(test::seed(6108));
    const double s = parts.radius() / 1.2;
    test::RefWorld w;
    {
        std::mt19937_64 wr(6109);
        test::RefWorld base = test::randomWorld(wr, 22, 12, 12.0);
        w.bounds = {base.bounds.xmin * s, base.bounds.ymin * s, base.bounds.xmax * s, base.bounds.ymax * s};
        w.world.setBounds(w.bounds);
        for (const auto &r : base.rects)
            test::addRect(w, test::ref::Rect{r.cx * s, r.cy * s, r.hl * s, r.hw * s, r.yaw});
        for (const auto &d : base.discs)
            test::addDisc(w, test::ref::Disc{d.cx * s, d.cy * s, d.r * s});
    }
    const CollisionChecker checker(w.world, parts);
    std::size_t clear = 0, blocked = 0;
    for (int k = 0; k < 400; ++k)
    {
        RigidSweep2 m = randomMotion(rng, kKinds[k % 6 == 3 ? 1 : k % 6]);
        m.start = test::randomValidPose(rng, w, parts, 11.0 * s);
        m.vx *= s;
        m.vy *= s;
        const SweepVerdict v = checker.sweep(m, kDefaultContactMargin);
        ASSERT_NE(v, SweepVerdict::Unknown);
        const SampledClearance sc = sampledClearance(w, parts, m, 1500);
        const double dense = sc.least, step = sc.halfStep;
        if (v == SweepVerdict::Clear)
        {
            ++clear;
            EXPECT_GE(dense, kDefaultContactMargin) << "case " << k;
        }
        else
        {
            ++blocked;
            EXPECT_LT(dense - step, kDefaultContactMargin + 1e-8) << "case " << k;
        }
    }
    std::cout << "[ parts    ] " << parts.parts().size() << "-part footprint, 400 pieces: " << clear << " clear, "
              << blocked << " blocked\n";
    EXPECT_GT(clear, 40u);
    EXPECT_GT(blocked, 40u);
}
