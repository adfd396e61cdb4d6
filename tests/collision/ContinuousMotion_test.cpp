// SPDX-License-Identifier: BSD-3-Clause
// The continuous validator against dense 1 mm sampling with the exact reference: random arc
// and straight segments through cluttered worlds (0 missed collisions, 0 false collisions
// beyond the documented margin), exact Dubins and Reeds–Shepp motions through OMPL's
// MotionValidator interface, a generic FunctionTraversal, lastValid, threads, the
// obstacle-aware car connector and bad input.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <atomic>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include "CarCases.h"
#include "TestSeed.h"
#include "WorldFixtures.h"
#include "kinosteer/collision/CarConnector.h"
#include "kinosteer/collision/CollisionStateValidityChecker.h"
#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

using namespace kinosteer;
using namespace kinosteer::collision;
namespace ob = ompl::base;

namespace
{
    /// The piece tests compared: the default (exact sweeps), the hull-only variants and the
    /// advancement-only algorithm that came before (the "before" figures).
    constexpr PieceTest kTests[] = {PieceTest::Sweep, PieceTest::HullThenAdvancement, PieceTest::HullSplit,
                                    PieceTest::Advancement};
    constexpr std::size_t kTestCount = 4;
    const char *kTestNames[kTestCount] = {"sweep", "hull+advance", "hull+split", "advancement (before)"};

    struct Tally
    {
        std::size_t segments{0}, colliding{0}, missed{0}, falseBeyondMargin{0}, nearMisses{0};
        // per piece test: queries in forward and bisection order, and the sweeps among them
        std::size_t queries[kTestCount]{}, bisectQueries[kTestCount]{}, bisectSweeps[kTestCount]{};
    };

    struct Both
    {
        ContinuousCheckResult forward, bisection;
    };

    /// Compares one traversal in both check orders, with every piece test, with the dense
    /// truth; returns the default (PieceTest::Sweep) results.
    Both compare(const test::RefWorld &w, const CollisionChecker &checker, const PathTraversal &tr, Tally &tally,
                 const std::string &what)
    {
        std::vector<ContinuousCheckResult> results;
        for (std::size_t k = 0; k < kTestCount; ++k)
        {
            results.push_back(checkTraversal(checker, tr, kDefaultContactMargin, CheckOrder::Forward, kTests[k]));
            results.push_back(checkTraversal(checker, tr, kDefaultContactMargin, CheckOrder::Bisection, kTests[k]));
            tally.queries[k] += results[2 * k].queries;
            tally.bisectQueries[k] += results[2 * k + 1].queries;
            tally.bisectSweeps[k] += results[2 * k + 1].sweepQueries;
            EXPECT_EQ(results[2 * k].queries, results[2 * k].distanceQueries + results[2 * k].sweepQueries);
        }
        const Both out{results[0], results[1]};
        const test::Truth truth = test::denseTruth(w, checker.footprint(), tr, false);
        ++tally.segments;
        tally.colliding += truth.collides ? 1 : 0;
        std::optional<test::Truth> full;
        for (std::size_t i = 0; i < results.size(); ++i)
        {
            const ContinuousCheckResult *r = &results[i];
            const std::string order = std::string(i % 2 == 0 ? " (forward, " : " (bisection, ") + kTestNames[i / 2] + ")";
            if (r->valid && truth.collides)
            {
                ++tally.missed;
                ADD_FAILURE() << what << order << ": missed collision at parameter " << truth.firstCollision;
            }
            if (!r->valid && !truth.collides)
            {
                // Rejected but no dense sample overlaps: allowed only within the margin, plus
                // the distance a point moves between samples.
                if (!full)
                    full = test::denseTruth(w, checker.footprint(), tr, true);
                const double allowed = kDefaultContactMargin + 0.5 * test::kTruthStep + 1e-6;
                if (full->minClearance > allowed)
                {
                    ++tally.falseBeyondMargin;
                    ADD_FAILURE() << what << order << ": rejected with exact clearance " << full->minClearance
                                  << " > " << allowed;
                }
                else
                    ++tally.nearMisses;
            }
        }
        for (std::size_t k = 0; k < kTestCount; ++k)
        {
            const ContinuousCheckResult &f = results[2 * k];
            if (!f.valid && truth.collides && f.collision > 0.0)
            {
                // the reported last valid parameter lies before the first collision, and is free
                EXPECT_LE(f.lastValid, truth.firstCollision + 1e-12) << what << " " << kTestNames[k];
                EXPECT_GT(test::refClearance(w, checker.footprint(), tr.pose(f.lastValid)), 0.0)
                    << what << " " << kTestNames[k];
            }
        }
        return out;
    }

    void report(const Tally &t, const char *what)
    {
        std::cout << "[ motions  ] " << what << ": " << t.segments << " segments, " << t.colliding << " colliding, "
                  << t.missed << " missed, " << t.falseBeyondMargin << " false beyond margin, " << t.nearMisses
                  << " rejected within margin (all orders and piece tests)\n";
        for (std::size_t k = 0; k < kTestCount; ++k)
            std::cout << "[ queries  ]   " << kTestNames[k] << ": queries/segment forward "
                      << static_cast<double>(t.queries[k]) / t.segments << ", bisection "
                      << static_cast<double>(t.bisectQueries[k]) / t.segments << " (of which sweeps "
                      << static_cast<double>(t.bisectSweeps[k]) / t.segments << ")\n";
    }

}  // namespace

TEST(ContinuousMotion, RandomArcsAndStraightsAgainstDenseSampling)
{
    std::mt19937_64 rng(test::seed(5201));
    const std::size_t n = test::scaled(3000);
    Tally tally;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t made = 0;
    for (int worldIndex = 0; made < n; ++worldIndex)
    {
        const test::RefWorld w = test::randomWorld(rng, 22, 12, 12.0);
        const Footprint f = worldIndex % 2 == 0 ? Footprint::box(2.0, 1.0, 0.6) : Footprint::box(1.2, 0.6);
        const CollisionChecker checker(w.world, f);
        for (int k = 0; k < 500 && made < n; ++k, ++made)
        {
            const Pose2 start = test::randomValidPose(rng, w, f, 11.0);
            const double u = unit(rng);
            const double rho = 0.5 + 4.5 * unit(rng);
            // a third straight, a third full-lock arcs, a third any curvature; forward or reverse
            const double kappa = u < 1.0 / 3 ? 0.0 : (u < 2.0 / 3 ? (unit(rng) < 0.5 ? 1 : -1) / rho
                                                                  : (2.0 * unit(rng) - 1.0) / rho);
            const double speed = unit(rng) < 0.7 ? 1.0 : -1.0;
            const double length = 0.2 + 5.8 * unit(rng);
            const TwistTraversal tr(start, speed, speed * kappa, length);
            compare(w, checker, tr, tally, "segment " + std::to_string(made) + " from " + toString(start));
        }
    }
    report(tally, "arcs and straights");
    EXPECT_EQ(tally.missed, 0u);
    EXPECT_EQ(tally.falseBeyondMargin, 0u);
    EXPECT_GT(tally.colliding, n / 10);  // the worlds are cluttered enough to matter
    EXPECT_LT(tally.colliding, n - n / 10);
}

TEST(ContinuousMotion, GrazingPassesAtTheMargin)
{
    // A unit square robot driving along y = 1 + g past a unit square at the origin: its
    // exact clearance is g over |x| ≤ 1.
    World w;
    w.addBox(0.0, 0.0, 1.0, 1.0);
    const CollisionChecker checker(w, Footprint::box(1.0, 1.0));
    auto pass = [&](double g) { return checkTwist(checker, Pose2{-5.0, 1.0 + g, 0.0}, 1.0, 0.0, 10.0); };
    for (double g : {1.0, 0.1, 1e-2, 1e-3, 2.0 * kDefaultContactMargin})
    {
        const auto r = pass(g);
        EXPECT_TRUE(r.valid) << "clearance " << g;
        // conservative advancement needs few queries: ~log(distance / clearance) per approach
        // approaching and leaving cost ~log(distance/clearance) queries each; sliding along
        // the 2 m of the edge at clearance g costs ≈ 2/g, in either order
        EXPECT_LT(r.queries, 40u + static_cast<std::size_t>(8.0 * std::log(10.0 / g) + 1.1 * 2.0 / g))
            << "clearance " << g;
        const auto rb = checkTraversal(checker, TwistTraversal(Pose2{-5.0, 1.0 + g, 0.0}, 1.0, 0.0, 10.0),
                                       kDefaultContactMargin, CheckOrder::Bisection);
        EXPECT_TRUE(rb.valid);
        EXPECT_LT(rb.queries, 40u + static_cast<std::size_t>(8.0 * std::log(10.0 / g) + 1.1 * 2.0 / g))
            << "clearance " << g;
    }
    // closer than the margin: rejected (the documented margin); penetrating by 1 µm: rejected
    EXPECT_FALSE(pass(0.5 * kDefaultContactMargin).valid);
    EXPECT_FALSE(checkTraversal(checker, TwistTraversal(Pose2{-5.0, 1.0 - 1e-6, 0.0}, 1.0, 0.0, 10.0),
                                kDefaultContactMargin, CheckOrder::Bisection)
                     .valid);
    const auto hit = pass(-1e-6);
    EXPECT_FALSE(hit.valid);
    EXPECT_LT(hit.lastValid, 4.0 + 1e-9);  // before the first contact at x = −1
    EXPECT_GT(hit.collision, 3.99);
}

TEST(ContinuousMotion, PureRotationAndStandingStill)
{
    World w;
    w.addBox(2.0, 0.0, 1.0, 1.0);  // x ∈ [1.5, 2.5]
    const CollisionChecker checker(w, Footprint::box(2.0, 0.4));  // reaches x = 1 ahead, sweeps r ≈ 1.02
    // turning on the spot never reaches the box (r_max < 1.5) …
    EXPECT_TRUE(checkTwist(checker, Pose2{0, 0, 0}, 0.0, 1.0, kTwoPi).valid);
    // … a longer robot does
    const CollisionChecker longer(w, Footprint::box(3.4, 0.4));
    const auto r = checkTwist(longer, Pose2{0, 0, kHalfPi}, 0.0, 1.0, kTwoPi);
    EXPECT_FALSE(r.valid);
    EXPECT_LT(r.lastValid, kHalfPi);
    // standing still: one query, valid
    const auto s = checkTwist(checker, Pose2{0, 0, 0}, 0.0, 0.0, 10.0);
    EXPECT_TRUE(s.valid);
    EXPECT_LE(s.queries, 2u);
}

namespace
{
    template <class Space>
    void omplCarMotions(std::uint64_t seedValue, const char *name)
    {
        std::mt19937_64 rng(test::seed(seedValue));
        const test::RefWorld w = test::randomWorld(rng, 18, 10, 12.0);
        const Footprint f = Footprint::box(1.6, 0.8, 0.5);
        auto checker = std::make_shared<CollisionChecker>(w.world, f);
        auto space = std::make_shared<Space>(1.5);
        ob::RealVectorBounds b(2);
        b.setLow(-12.0);
        b.setHigh(12.0);
        space->setBounds(b);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<CollisionStateValidityChecker>(si, checker));
        auto mv = std::make_shared<ContinuousMotionValidator>(si, checker);
        si->setMotionValidator(mv);
        si->setup();
        ob::ScopedState<ob::SE2StateSpace> s1(space), s2(space), last(space);
        Tally tally;
        const std::size_t n = test::scaled(400);
        std::uniform_real_distribution<double> off(-6.0, 6.0), ang(-kPi, kPi);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Pose2 a = test::randomValidPose(rng, w, f, 11.0);
            Pose2 c{std::clamp(a.x + off(rng), -11.0, 11.0), std::clamp(a.y + off(rng), -11.0, 11.0), ang(rng)};
            setPose(s1.get(), a);
            setPose(s2.get(), c);
            const auto path = space->path(s1.get(), s2.get());
            const CarPathTraversal tr(a, path.path);
            const auto both = compare(w, *checker, tr, tally, std::string(name) + " motion " + std::to_string(i));
            const auto &r = both.forward;
            // the OMPL interface answers the same, and lastValid is the interpolated state
            EXPECT_EQ(si->checkMotion(s1.get(), s2.get()), both.bisection.valid);
            std::pair<ob::State *, double> lv{last.get(), -1.0};
            EXPECT_EQ(mv->checkMotion(s1.get(), s2.get(), lv), r.valid);
            if (!r.valid && r.collision > 0.0)
            {
                EXPECT_NEAR(lv.second * tr.duration(), r.lastValid, 1e-9 * (1.0 + tr.duration()));
                EXPECT_LT(test::poseError(poseOf(last.get()), tr.pose(r.lastValid), 1.0), 1e-9);
                EXPECT_TRUE(si->isValid(last.get()));
            }
        }
        report(tally, name);
        EXPECT_EQ(tally.missed, 0u);
        EXPECT_EQ(tally.falseBeyondMargin, 0u);
        EXPECT_GT(tally.colliding, n / 10);
        EXPECT_EQ(mv->validMotions() + mv->invalidMotions(), 2 * n);  // si->checkMotion and the lastValid overload
        EXPECT_GT(mv->distanceQueries(), 0u);
    }
}  // namespace

TEST(ContinuousMotion, DubinsStateSpaceMotions) { omplCarMotions<DubinsStateSpace>(5202, "Dubins"); }
TEST(ContinuousMotion, ReedsSheppStateSpaceMotions) { omplCarMotions<ReedsSheppStateSpace>(5203, "Reeds-Shepp"); }

TEST(ContinuousMotion, FunctionTraversalForOtherSteering)
{
    // A sinusoidal path p(t) = (x₀ + t, y₀ + A sin ωt), θ = atan(Aω cos ωt):
    // |ṗ| ≤ √(1 + A²ω²), |θ̇| ≤ Aω² (|d/dt atan(g)| = |ġ|/(1+g²) ≤ |ġ|).
    std::mt19937_64 rng(test::seed(5204));
    const test::RefWorld w = test::randomWorld(rng, 20, 10, 12.0);
    const Footprint f = Footprint::box(1.0, 0.5, 0.2);
    const CollisionChecker checker(w.world, f);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Tally tally;
    const std::size_t n = test::scaled(300);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double A = 2.0 * unit(rng), om = 0.5 + 1.5 * unit(rng), T = 1.0 + 5.0 * unit(rng);
        const double dir = unit(rng) < 0.5 ? 1.0 : -1.0;
        Pose2 s = test::randomValidPose(rng, w, f, 10.0);
        s.theta = std::atan(dir * A * om);  // the heading the path starts with
        if (!test::refValid(w, f, s))
        {
            --i;
            continue;
        }
        const FunctionTraversal tr(
            T,
            [=](double t) {
                return Pose2{s.x + dir * t, s.y + A * std::sin(om * t), std::atan(dir * A * om * std::cos(om * t))};
            },
            std::sqrt(1.0 + A * A * om * om), A * om * om);
        compare(w, checker, tr, tally, "sinusoid " + std::to_string(i));
    }
    report(tally, "sinusoids");
    EXPECT_EQ(tally.missed, 0u);
    EXPECT_EQ(tally.falseBeyondMargin, 0u);
    EXPECT_GT(tally.colliding, 0u);

    // A double integrator carries a footprint without turning it: p(t) = p₀ + v₀t + ½at²,
    // θ fixed, so |ṗ| ≤ |v₀| + |a|·T and the angular bound is 0.
    Tally di;
    std::uniform_real_distribution<double> sym(-1.0, 1.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const Pose2 s = test::randomValidPose(rng, w, f, 10.0);
        const Vec2 v0{2.0 * sym(rng), 2.0 * sym(rng)}, acc{sym(rng), sym(rng)};
        const double T = 0.5 + 3.0 * unit(rng);
        const FunctionTraversal tr(
            T, [=](double t) { return Pose2{s.x + v0.x * t + 0.5 * acc.x * t * t, s.y + v0.y * t + 0.5 * acc.y * t * t, s.theta}; },
            norm(v0) + norm(acc) * T, 0.0);
        compare(w, checker, tr, di, "double integrator " + std::to_string(i));
    }
    report(di, "double-integrator translations");
    EXPECT_EQ(di.missed, 0u);
    EXPECT_EQ(di.falseBeyondMargin, 0u);
    EXPECT_GT(di.colliding, 0u);
}

TEST(ContinuousMotion, ConcurrentCheckMotionMatchesSerial)
{
    std::mt19937_64 rng(test::seed(5205));
    const test::RefWorld w = test::randomWorld(rng, 20, 10, 12.0);
    auto checker = std::make_shared<CollisionChecker>(w.world, Footprint::box(1.6, 0.8, 0.5));
    auto space = std::make_shared<ReedsSheppStateSpace>(1.5);
    ob::RealVectorBounds b(2);
    b.setLow(-12.0);
    b.setHigh(12.0);
    space->setBounds(b);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto mv = std::make_shared<ContinuousMotionValidator>(si, checker);
    const std::size_t n = test::scaled(400);
    std::vector<ob::State *> a(n), c(n);
    std::uniform_real_distribution<double> pos(-11.0, 11.0), ang(-kPi, kPi);
    for (std::size_t i = 0; i < n; ++i)
    {
        a[i] = space->allocState();
        c[i] = space->allocState();
        setPose(a[i], Pose2{pos(rng), pos(rng), ang(rng)});
        setPose(c[i], Pose2{pos(rng), pos(rng), ang(rng)});
    }
    std::vector<char> serial(n);
    for (std::size_t i = 0; i < n; ++i)
        serial[i] = mv->checkMotion(a[i], c[i]);
    std::atomic<std::size_t> wrong{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (std::size_t k = 0; k < n; ++k)
            {
                const std::size_t i = (k + t * 97) % n;
                if (mv->checkMotion(a[i], c[i]) != (serial[i] != 0))
                    ++wrong;
            }
        });
    for (auto &th : threads)
        th.join();
    EXPECT_EQ(wrong.load(), 0u);
    EXPECT_EQ(mv->validMotions() + mv->invalidMotions(), 5 * n);
    for (std::size_t i = 0; i < n; ++i)
    {
        space->freeState(a[i]);
        space->freeState(c[i]);
    }
}

namespace
{
    template <class Steering, class Array>
    void connectorCase(const Steering &steering, std::uint64_t seedValue, const char *name)
    {
        std::mt19937_64 rng(test::seed(seedValue));
        const test::RefWorld w = test::randomWorld(rng, 25, 12, 12.0);
        const Footprint f = Footprint::box(1.6, 0.8, 0.5);
        const CollisionChecker checker(w.world, f);
        std::size_t rescued = 0, blockedBest = 0;
        const std::size_t n = test::scaled(300);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Pose2 a = test::randomValidPose(rng, w, f, 11.0), b = test::randomValidPose(rng, w, f, 11.0);
            ConnectStats stats;
            const auto best = connectAvoiding(steering, checker, a, b, ConnectOptions{false}, &stats);
            EXPECT_LE(stats.wordsTried, 1u);
            if (best)
                continue;
            ++blockedBest;
            const auto alt = connectAvoiding(steering, checker, a, b, ConnectOptions{}, &stats);
            if (!alt)
                continue;
            ++rescued;
            EXPECT_GT(stats.rank, 0u);
            EXPECT_EQ(stats.wordsTried, stats.rank + 1);
            // a real connection: it ends at the goal and is free by dense sampling
            EXPECT_LT(test::poseError(endPose(a, alt->path), b, steering.turningRadius()), 1e-8);
            EXPECT_FALSE(test::denseTruth(w, f, CarPathTraversal(a, alt->path), false).collides);
            // it is the cheapest free word: every cheaper candidate is rejected
            Array all;
            const std::size_t count = steering.candidates(a, b, all);
            ASSERT_GT(count, stats.rank);
            for (std::size_t k = 0; k < stats.rank; ++k)
                EXPECT_FALSE(checkTraversal(checker, CarPathTraversal(a, all[k].path)).valid);
            EXPECT_GE(steering.cost(*alt), steering.cost(all[0]));
        }
        std::cout << "[ connect  ] " << name << ": " << blockedBest << " of " << n
                  << " shortest words collide, " << rescued << " connected by a longer word\n";
        EXPECT_GT(rescued, 0u);
        EXPECT_THROW(connectAvoiding(steering, checker, Pose2{NAN, 0, 0}, Pose2{}, ConnectOptions{}),
                     std::invalid_argument);
    }
}  // namespace

TEST(CarConnector, DubinsTriesLongerWords)
{
    connectorCase<DubinsSteering, std::array<DubinsPath, 6>>(DubinsSteering(1.5), 5206, "Dubins");
}

TEST(CarConnector, ReedsSheppTriesLongerWords)
{
    connectorCase<ReedsSheppSteering, std::array<ReedsSheppPath, kReedsSheppMaxCandidates>>(ReedsSheppSteering(1.5),
                                                                                         5207, "Reeds-Shepp");
}

TEST(ContinuousMotion, BadInput)
{
    World w;
    w.addCircle(0, 0, 1);
    auto checker = std::make_shared<CollisionChecker>(w, Footprint::box(1, 1));
    const TwistTraversal tr(Pose2{3, 0, 0}, 1.0, 0.0, 1.0);
    EXPECT_THROW(checkTraversal(*checker, tr, 0.0), std::invalid_argument);
    EXPECT_THROW(checkTraversal(*checker, tr, NAN), std::invalid_argument);
    EXPECT_THROW(TwistTraversal(Pose2{NAN, 0, 0}, 1, 0, 1), std::invalid_argument);
    EXPECT_THROW(TwistTraversal(Pose2{}, 1, INFINITY, 1), std::invalid_argument);
    EXPECT_THROW(TwistTraversal(Pose2{}, 1, 0, -1), std::invalid_argument);
    EXPECT_THROW(FunctionTraversal(1.0, [](double) { return Pose2{}; }, -1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(FunctionTraversal(1.0, nullptr, 1.0, 0.0), std::invalid_argument);
    auto plain = std::make_shared<ob::SE2StateSpace>();
    auto si = std::make_shared<ob::SpaceInformation>(plain);
    EXPECT_THROW(ContinuousMotionValidator(si, checker), std::invalid_argument);  // not a steering space
    auto dubins = std::make_shared<DubinsStateSpace>(1.0);
    auto dsi = std::make_shared<ob::SpaceInformation>(dubins);
    EXPECT_THROW(ContinuousMotionValidator(dsi, nullptr), std::invalid_argument);
    EXPECT_THROW(ContinuousMotionValidator(dsi, checker, -1.0), std::invalid_argument);
}

TEST(ContinuousMotion, SweepQueriesPerPiece)
{
    // A free car path costs one sweep per non-empty segment and no distance query; a
    // FunctionTraversal (no twist structure) costs distance queries only; the grazing pass
    // is decided by one sweep each way, for every piece test that is exact on straights.
    World w;
    w.setBounds({-20.0, -20.0, 20.0, 20.0});
    w.addBox(0.0, 0.0, 1.0, 1.0);
    const CollisionChecker checker(w, Footprint::box(1.0, 1.0));
    CarPath path;
    path.radius = 2.0;
    path.count = 3;
    path.segments[0] = {SegmentType::Left, 2.0};
    path.segments[1] = {SegmentType::Straight, 3.0};
    path.segments[2] = {SegmentType::Right, -1.5};
    const CarPathTraversal car(Pose2{-10.0, 5.0, 0.0}, path);
    for (const CheckOrder order : {CheckOrder::Forward, CheckOrder::Bisection})
    {
        const auto r = checkTraversal(checker, car, kDefaultContactMargin, order);
        EXPECT_TRUE(r.valid);
        EXPECT_EQ(r.sweepQueries, 3u);
        EXPECT_EQ(r.distanceQueries, 0u);
        EXPECT_EQ(r.queries, 3u);
    }
    const FunctionTraversal fn(
        4.0, [](double t) { return Pose2{-10.0 + t, 5.0, 0.0}; }, 1.0, 0.0);
    const auto rf = checkTraversal(checker, fn, kDefaultContactMargin, CheckOrder::Bisection);
    EXPECT_TRUE(rf.valid);
    EXPECT_EQ(rf.sweepQueries, 0u);
    EXPECT_GT(rf.distanceQueries, 0u);
    // grazing along the box at 2·margin: one sweep, valid; at margin/2: one sweep, rejected
    for (const PieceTest test : {PieceTest::Sweep, PieceTest::HullThenAdvancement, PieceTest::HullSplit})
    {
        const auto ok = checkTraversal(checker, TwistTraversal(Pose2{-5.0, 1.0 + 2.0 * kDefaultContactMargin, 0.0},
                                                               1.0, 0.0, 10.0),
                                       kDefaultContactMargin, CheckOrder::Bisection, test);
        EXPECT_TRUE(ok.valid);
        EXPECT_EQ(ok.queries, 1u);
        const auto no = checkTraversal(checker, TwistTraversal(Pose2{-5.0, 1.0 + 0.5 * kDefaultContactMargin, 0.0},
                                                               1.0, 0.0, 10.0),
                                       kDefaultContactMargin, CheckOrder::Bisection, test);
        EXPECT_FALSE(no.valid);
        EXPECT_EQ(no.queries, 1u);
    }
    // a pure rotation grazing the box corner: the exact sweep decides it in one query
    const CollisionChecker longer(w, Footprint::box(3.4, 0.4));
    const auto spin = checkTraversal(longer, TwistTraversal(Pose2{0.0, -3.0, 0.0}, 0.0, 1.0, kTwoPi),
                                     kDefaultContactMargin, CheckOrder::Bisection);
    EXPECT_TRUE(spin.valid);  // reaches 1.72 m from its centre, the box is 2.5 m away
    EXPECT_EQ(spin.queries, 1u);
    const auto hit = checkTraversal(longer, TwistTraversal(Pose2{0.0, -2.0, 0.0}, 0.0, 1.0, kTwoPi),
                                    kDefaultContactMargin, CheckOrder::Bisection);
    EXPECT_FALSE(hit.valid);  // 1.72 m > 1.5 m to the box's lower edge
    EXPECT_EQ(hit.queries, 1u);
}

TEST(CarConnector, SpacesListTheirCarPaths)
{
    // The collision layer asks the space (CarPathSpace) instead of naming Dubins or
    // Reeds–Shepp: the space-level connector gives the steering-level answer on the forward
    // Dubins and the Reeds–Shepp spaces, and the symmetric Dubins space lists the b→a words
    // driven backwards too.
    std::mt19937_64 rng(test::seed(5208));
    const test::RefWorld w = test::randomWorld(rng, 25, 12, 12.0);
    const Footprint f = Footprint::box(1.6, 0.8, 0.5);
    const CollisionChecker checker(w.world, f);
    const double rho = 1.5;
    const DubinsStateSpace dub(rho), sym(rho, true);
    const ReedsSheppStateSpace rs(rho);
    const auto sameSegments = [](const CarPath &p, const CarPath &q) {
        if (p.count != q.count || p.radius != q.radius)
            return false;
        for (std::size_t k = 0; k < p.count; ++k)
            if (p.segments[k].type != q.segments[k].type || p.segments[k].length != q.segments[k].length)
                return false;
        return true;
    };
    std::size_t symmetricConnected = 0;
    const std::size_t n = test::scaled(150);
    for (std::size_t i = 0; i < n; ++i)
    {
        const Pose2 a = test::randomValidPose(rng, w, f, 11.0), b = test::randomValidPose(rng, w, f, 11.0);
        ConnectStats s1, s2;
        const auto bySteering = connectAvoiding(dub.steering().forward(), checker, a, b, ConnectOptions{}, &s1);
        const auto bySpace = connectAvoiding(static_cast<const CarPathSpace &>(dub), checker, a, b, ConnectOptions{}, &s2);
        ASSERT_EQ(bySteering.has_value(), bySpace.has_value());
        EXPECT_EQ(s1.wordsTried, s2.wordsTried);
        if (bySteering)
            EXPECT_TRUE(sameSegments(bySteering->path, *bySpace));
        const auto rsSteering = connectAvoiding(rs.steering(), checker, a, b, ConnectOptions{}, &s1);
        const auto rsSpace = connectAvoiding(static_cast<const CarPathSpace &>(rs), checker, a, b, ConnectOptions{}, &s2);
        ASSERT_EQ(rsSteering.has_value(), rsSpace.has_value());
        EXPECT_EQ(s1.wordsTried, s2.wordsTried);
        if (rsSteering)
            EXPECT_TRUE(sameSegments(rsSteering->path, *rsSpace));

        // symmetric Dubins: both directions' words, by length, each from a to b
        CarPathAlternatives all;
        const std::size_t count = sym.carPathAlternatives(a, b, all);
        std::array<DubinsPath, DubinsSteering::kMaxCandidates> ab, ba;
        EXPECT_EQ(count, dub.steering().forward().candidates(a, b, ab) + dub.steering().forward().candidates(b, a, ba));
        for (std::size_t k = 0; k < count; ++k)
        {
            EXPECT_LT(test::poseError(endPose(a, all[k]), b, rho), 1e-8) << "alternative " << k;
            if (k > 0)
                EXPECT_LE(all[k - 1].length(), all[k].length());
        }
        EXPECT_NEAR(all[0].length(), sym.steering().distance(a, b), 1e-8 * rho);
        const auto symSpace = connectAvoiding(static_cast<const CarPathSpace &>(sym), checker, a, b);
        if (symSpace)
        {
            ++symmetricConnected;
            EXPECT_LT(test::poseError(endPose(a, *symSpace), b, rho), 1e-8);
            EXPECT_FALSE(test::denseTruth(w, f, CarPathTraversal(a, *symSpace), false).collides);
        }
    }
    EXPECT_GT(symmetricConnected, 0u);
}

TEST(ContinuousMotionValidator, SpacesWithoutCarPathsNeedAFactory)
{
    // The default traversals come from CarPathSpace, which the car spaces implement: a
    // Kinosteer space without car paths is refused with a message that names it (a
    // TraversalFactory serves it instead), the car spaces are accepted.
    World w;
    w.addCircle(0, 0, 1);
    auto checker = std::make_shared<CollisionChecker>(w, Footprint::box(1, 1));
    auto uni = std::make_shared<UnicycleSinusoidStateSpace>(1.0, 1.0);
    auto usi = std::make_shared<ob::SpaceInformation>(uni);
    try
    {
        ContinuousMotionValidator mv(usi, checker);
        ADD_FAILURE() << "a unicycle space has no car paths";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find(uni->getName()), std::string::npos) << e.what();
    }
    for (const ob::StateSpacePtr &car : {ob::StateSpacePtr(std::make_shared<DubinsStateSpace>(1.0, true)),
                                         ob::StateSpacePtr(std::make_shared<ReedsSheppStateSpace>(1.0))})
        EXPECT_NO_THROW(ContinuousMotionValidator(std::make_shared<ob::SpaceInformation>(car), checker));
}
