// Property tests of the Reeds–Shepp solver: ends at the goal, never longer than OMPL
// 1.5.2's path (where OMPL's reaches the goal), ≤ Dubins (where Dubins' reaches it),
// symmetric, optimal sub-paths, the short-straight-move bug of OMPL fixed, weighted costs,
// candidates, bad input.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include <limits>
#include <map>
#include <random>
#include <vector>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/dubins/DubinsSteering.h"
#include "kinosteer/reeds_shepp/ReedsSheppSteering.h"

using namespace kinosteer;
using kinosteer::test::PosePair;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kRel = 1e-9;
    // OMPL's path counts as reaching the goal when its end is within rounding of it
    // (1e-12 relative; exact paths here end within ~4e-15). OMPL snaps near pairs to a
    // straight line, which misses the goal by up to ~1e-6 — such a path is no
    // connection to the goal, so it is listed, not compared.
    constexpr double kReach = 1e-12;
    // RS ≤ Dubins on every pair. DubinsSteering once admitted circles 1e-12 ρ² from touching
    // whatever the problem's size: on a 3.4e-8 m problem at ρ = 25 its R+ S(0) L+ then missed
    // the goal by 3e-5 of the problem and undercut every path that reaches it, so RS ≤ Dubins
    // failed (NearPairWhereDubinsMissedTheGoal); its contact slack now scales with the
    // problem. For information the pairs are counted where the Dubins path ends beyond 1e-12
    // of the problem's own size |x| + |y| + ρ|φ| plus 1e-14 of its length, in the start's
    // frame: rounding on small problems (2.9e-16 on a 1.3e-4 problem at ρ = 1, seen), within
    // Dubins' own 1e-9 guarantee, which its tests check.
    constexpr double kDubinsReach = 1e-12, kDubinsRound = 1e-14;

    struct Stats
    {
        std::size_t cases = 0, omplMisses = 0, omplLonger = 0, dubinsOffProblemScale = 0;
        double worstEnd = 0.0, worstOmplRatio = 1.0;
        std::map<std::string, std::size_t> omplMissKinds, omplLongerKinds;
    };

    void checkPair(const ReedsSheppSteering &rs, const DubinsSteering &dub, const ompl::base::ReedsSheppStateSpace &ompl,
                   const PosePair &p, Stats &st)
    {
        const double rho = rs.turningRadius();
        const double tol = kRel * test::scale(p, rho);
        const ReedsSheppPath path = rs.solve(p.from, p.to);
        const auto where = [&] { return p.kind + " " + toString(p.from) + " -> " + toString(p.to) + " " + path.path.word(); };
        ASSERT_TRUE(std::isfinite(path.cost)) << where();
        ASSERT_NEAR(path.cost, path.length(), 1e-12 * test::scale(p, rho)) << "default weights: cost is length";
        const double end = test::poseError(endPose(p.from, path.path), p.to, rho);
        st.worstEnd = std::max(st.worstEnd, end / test::scale(p, rho));
        ASSERT_LE(end, tol) << where();

        const CarPath op = test::omplReedsSheppPath(ompl, p.from, p.to, rho);
        const double omplEnd = test::poseError(endPose(p.from, op), p.to, rho);
        if (omplEnd > kReach * test::scale(p, rho))
        {
            ++st.omplMisses;
            ++st.omplMissKinds[p.kind];
            if (p.kind == "random")  // rare on random pairs: list each one
                std::cout << "[ OMPL     ] misses the goal by " << omplEnd << " on " << toString(p.from) << " -> "
                          << toString(p.to) << "\n";
        }
        else
            ASSERT_LE(path.length(), op.length() + tol) << where() << " OMPL " << op.word();
        if (path.length() < op.length() - tol)
        {
            ++st.omplLonger;
            ++st.omplLongerKinds[p.kind];
            st.worstOmplRatio = std::max(st.worstOmplRatio, op.length() / path.length());
        }

        ASSERT_NEAR(rs.distance(p.to, p.from), path.length(), tol) << "symmetry: " << where();
        // A Dubins path is a Reeds–Shepp path: RS ≤ Dubins (checked in a's frame, see
        // kDubinsReach).
        {
            const Pose2 origin{0.0, 0.0, 0.0};
            const Pose2 goal = toLocalFrame(p.from, p.to);
            const DubinsPath dp = dub.solve(origin, goal);
            const double size = std::fabs(goal.x) + std::fabs(goal.y) + rho * std::fabs(goal.theta);
            if (test::poseError(endPose(origin, dp.path), goal, rho) > kDubinsReach * size + kDubinsRound * dp.length())
                ++st.dubinsOffProblemScale;
            ASSERT_LE(rs.distance(origin, goal), dp.length() + tol) << "Reeds-Shepp <= Dubins: " << where();
        }
        // Sub-paths of an optimal path are optimal: d(a, s) + d(s, b) = d(a, b). Checked in
        // a's frame: a world pose 250 m from the origin is only known to ~3e-14 m, and near
        // the diagonal the distance grows like √ of the offset, which would amplify that
        // representation noise past 1e-9; the identity itself is frame-independent.
        {
            const Pose2 origin{0.0, 0.0, 0.0};
            const Pose2 goal = toLocalFrame(p.from, p.to);
            const auto local = rs.solve(origin, goal);
            for (double f : {0.25, 0.5, 0.75})
            {
                const Pose2 mid = rs.sample(origin, local, f);
                const double split = rs.distance(origin, mid) + rs.distance(mid, goal);
                ASSERT_NEAR(split, local.length(), tol) << "f=" << f << " " << p.kind << " " << toString(p.from) << " -> "
                                                        << toString(p.to);
            }
        }
        ++st.cases;
    }

    void report(const std::string &what, const Stats &st)
    {
        std::cout << "[ " << what << " ] " << st.cases << " cases, worst relative end error " << st.worstEnd
                  << "; OMPL's path misses the goal in " << st.omplMisses << ":";
        for (const auto &[k, n] : st.omplMissKinds)
            std::cout << " " << k << "=" << n;
        std::cout << "; OMPL's path is longer in " << st.omplLonger << ":";
        for (const auto &[k, n] : st.omplLongerKinds)
            std::cout << " " << k << "=" << n;
        std::cout << " (worst ratio " << st.worstOmplRatio << "); Dubins' path ends beyond 1e-12 of the problem in "
                  << st.dubinsOffProblemScale << "\n";
    }
}  // namespace

TEST(ReedsSheppSteering, RandomPairsAgainstOmpl)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(424242));
    for (double rho : {1.0, 0.35, 4.0})
    {
        const ReedsSheppSteering rs(rho);
        const DubinsSteering dub(rho);
        ompl::base::ReedsSheppStateSpace ompl(rho);
        Stats st;
        for (const auto &p : test::randomPairs(rng, test::scaled(40000), 10.0 * rho))
        {
            checkPair(rs, dub, ompl, p, st);
            if (HasFatalFailure())
                return;
        }
        report("random rho=" + std::to_string(rho), st);
    }
}

TEST(ReedsSheppSteering, StructuredHardCases)
{
    std::mt19937_64 rng(test::seed(8));
    for (double rho : {1.0, 0.1, 3.7, 25.0})
    {
        const ReedsSheppSteering rs(rho);
        const DubinsSteering dub(rho);
        ompl::base::ReedsSheppStateSpace ompl(rho);
        Stats st;
        for (const auto &p : test::structuredPairs(rng, test::scaled(1500), rho))
        {
            checkPair(rs, dub, ompl, p, st);
            if (HasFatalFailure())
                return;
        }
        report("structured rho=" + std::to_string(rho), st);
    }
}

TEST(ReedsSheppSteering, NearPairWhereDubinsMissedTheGoal)
{
    // Found by the 10⁷-pair long run (StructuredHardCases, ρ = 25): Dubins returned
    // R+ S(0) L+ of 3.42e-8 m, which missed the goal by 1.1e-12 m (its contact slack then
    // admitted circles 1e-12 ρ² from touching whatever the problem's size) and undercut
    // Reeds–Shepp's L− R+ L+ R− of 1.5e-5 m, which reaches it. With the slack scaled to the
    // problem, Dubins reaches the goal here and RS ≤ Dubins holds (checkPair). The pair, its
    // reflections (y → −y, x → −x, both) and the swapped order, as given and with the local
    // offset scaled by ρ/25, at several radii: exact end, symmetry, split identity,
    // distance() = solve() = candidates()[0], plain and weighted.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Pose2 a{4.520415975282674, 6.3537333272872161, 1.2597574706731534};
    const Pose2 b{4.5204159857473742, 6.3537333598358465, 1.2597574706133867};
    const Pose2 offset = toLocalFrame(a, b);
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    for (double rho : {1.0, 0.1, 3.7, 25.0})
    {
        const ReedsSheppSteering rs(rho);
        const ReedsSheppSteering weighted(rho, ReedsSheppCost{2.5, 0.7 * rho});
        const DubinsSteering dub(rho);
        ompl::base::ReedsSheppStateSpace ompl(rho);
        const double k = rho / 25.0;
        const Pose2 bScaled = test::fromLocal(a, Pose2{offset.x * k, offset.y * k, offset.theta * k});
        std::vector<PosePair> pairs;
        for (const Pose2 &goal : {b, bScaled})
        {
            const auto reflectY = [](const Pose2 &q) { return Pose2{q.x, -q.y, -q.theta}; };
            const auto reflectX = [](const Pose2 &q) { return Pose2{-q.x, q.y, wrapPi(kPi - q.theta)}; };
            for (const PosePair &p : {PosePair{a, goal, "near-dubins"},
                                      PosePair{reflectY(a), reflectY(goal), "near-dubins reflect-y"},
                                      PosePair{reflectX(a), reflectX(goal), "near-dubins reflect-x"},
                                      PosePair{reflectX(reflectY(a)), reflectX(reflectY(goal)), "near-dubins both"}})
            {
                pairs.push_back(p);
                pairs.push_back({p.to, p.from, p.kind + " swapped"});
            }
        }
        Stats st;
        for (const auto &p : pairs)
        {
            const double tol = kRel * test::scale(p, rho);
            checkPair(rs, dub, ompl, p, st);
            if (HasFatalFailure())
                return;
            const std::string where = p.kind + " rho=" + std::to_string(rho);
            const double d = rs.distance(p.from, p.to);
            ASSERT_NEAR(d, rs.solve(p.from, p.to).cost, 1e-14 * test::scale(p, rho)) << where;
            const std::size_t n = rs.candidates(p.from, p.to, all);
            ASSERT_GE(n, 1u) << where;
            ASSERT_NEAR(all[0].cost, d, 1e-14 * test::scale(p, rho)) << where;
            for (std::size_t i = 0; i < n; ++i)
            {
                if (i > 0)
                {
                    ASSERT_LE(all[i - 1].cost, all[i].cost) << where;
                }
                ASSERT_LE(test::poseError(endPose(p.from, all[i].path), p.to, rho), tol) << where << " " << all[i].path.word();
            }
            const ReedsSheppPath w = weighted.solve(p.from, p.to);
            ASSERT_LE(test::poseError(endPose(p.from, w.path), p.to, rho), tol) << "weighted " << where;
            ASSERT_NEAR(w.cost, weighted.pathCost(w.path), 1e-12 * test::scale(p, rho)) << "weighted " << where;
            ASSERT_NEAR(weighted.distance(p.from, p.to), w.cost, 1e-12 * test::scale(p, rho)) << "weighted " << where;
            ASSERT_GE(w.length(), d - tol) << "weighted " << where;
        }
        report("near-dubins rho=" + std::to_string(rho), st);
        EXPECT_EQ(st.dubinsOffProblemScale, 0u) << "the long run's pair: Dubins reaches the goal now";
    }
}

TEST(ReedsSheppSteering, ShortStraightMovesAreStraight)
{
    // OMPL 1.5.2 returns ≈ 2.414·L on a large share of these; the straight line is optimal.
    std::mt19937_64 rng(test::seed(3));
    const ReedsSheppSteering rs(1.0);
    for (double l : {0.003, 0.01, 0.05})
        for (int i = 0; i < 20000; ++i)
        {
            const Pose2 s = test::randomPose(rng, 50.0);
            const Pose2 g = test::fromLocal(s, Pose2{l, 0.0, 0.0});
            ASSERT_NEAR(rs.distance(s, g), l, 1e-12) << toString(s) << " L=" << l;
            const Pose2 back = test::fromLocal(s, Pose2{-l, 0.0, 0.0});
            ASSERT_NEAR(rs.distance(s, back), l, 1e-12) << "reverse " << toString(s) << " L=" << l;
        }
}

TEST(ReedsSheppSteering, KnownAnswers)
{
    const ReedsSheppSteering rs(1.0);
    EXPECT_NEAR(rs.distance({0, 0, 0}, {-3, 0, 0}), 3.0, 1e-15);
    EXPECT_EQ(rs.solve({0, 0, 0}, {-3, 0, 0}).path.word(), "S-");
    EXPECT_NEAR(rs.distance({0, 0, 0}, {1, 1, kHalfPi}), kHalfPi, 1e-14);
    // Backing into the quarter turn: L− of π/2.
    EXPECT_NEAR(rs.distance({0, 0, 0}, {-1, 1, -kHalfPi}), kHalfPi, 1e-14);
    EXPECT_EQ(rs.distance({4, -2, 1}, {4, -2, 1}), 0.0);
}

TEST(ReedsSheppSteering, WeightedCostPenalizesReverseAndCusps)
{
    std::mt19937_64 rng(test::seed(5));
    const ReedsSheppSteering plain(1.0);
    const ReedsSheppSteering rev(1.0, ReedsSheppCost{3.0, 0.0});
    const ReedsSheppSteering cusp(1.0, ReedsSheppCost{1.0, 2.0});
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    for (const auto &p : test::randomPairs(rng, test::scaled(20000), 6.0))
    {
        const double tol = kRel * test::scale(p, 1.0);
        const ReedsSheppPath a = plain.solve(p.from, p.to);
        for (const ReedsSheppSteering *w : {&rev, &cusp})
        {
            const ReedsSheppPath b = w->solve(p.from, p.to);
            ASSERT_LE(test::poseError(endPose(p.from, b.path), p.to, 1.0), tol);
            ASSERT_NEAR(b.cost, w->pathCost(b.path), 1e-12 * test::scale(p, 1.0));
            // Weighted optimum: never costlier than the shortest path under the same weights,
            // never shorter than the shortest path.
            ASSERT_LE(b.cost, w->pathCost(a.path) + tol);
            ASSERT_GE(b.length(), a.length() - tol);
            // It is the cheapest of all candidates.
            const std::size_t n = w->candidates(p.from, p.to, all);
            ASSERT_GT(n, 0u);
            ASSERT_NEAR(all[0].cost, b.cost, 1e-12 * test::scale(p, 1.0));
        }
        ASSERT_LE(rev.solve(p.from, p.to).path.reverseLength(), a.path.reverseLength() + tol);
        ASSERT_LE(cusp.solve(p.from, p.to).path.cusps(), a.path.cusps());
    }
    // A pure backwards move: with w_rev = 3 it still reverses if that is cheapest overall.
    EXPECT_NEAR(rev.distance({0, 0, 0}, {-0.5, 0, 0}), 1.5, 1e-12);
    EXPECT_FALSE(rev.symmetric());
    EXPECT_TRUE(cusp.symmetric());
    EXPECT_FALSE(cusp.metric());
    EXPECT_TRUE(plain.metric());
}

TEST(ReedsSheppSteering, CandidatesSortedAllReachTheGoal)
{
    std::mt19937_64 rng(test::seed(6));
    const ReedsSheppSteering rs(0.8);
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    std::size_t total = 0;
    for (const auto &p : test::randomPairs(rng, test::scaled(10000), 5.0))
    {
        const std::size_t n = rs.candidates(p.from, p.to, all);
        ASSERT_GE(n, 1u);
        total += n;
        ASSERT_NEAR(all[0].cost, rs.distance(p.from, p.to), 1e-12);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (i > 0)
            {
                ASSERT_LE(all[i - 1].cost, all[i].cost);
            }
            ASSERT_LE(test::poseError(endPose(p.from, all[i].path), p.to, 0.8), kRel * test::scale(p, 0.8))
                << all[i].path.word();
        }
    }
    std::cout << "[ candidates ] " << double(total) / double(test::scaled(10000)) << " valid words per pair\n";
}

TEST(ReedsSheppSteering, BadInput)
{
    EXPECT_THROW(ReedsSheppSteering{0.0}, std::invalid_argument);
    EXPECT_THROW(ReedsSheppSteering{-2.0}, std::invalid_argument);
    EXPECT_THROW(ReedsSheppSteering{kInf}, std::invalid_argument);
    EXPECT_THROW(ReedsSheppSteering{std::nan("")}, std::invalid_argument);
    EXPECT_THROW((ReedsSheppSteering{1.0, ReedsSheppCost{-1.0, 0.0}}), std::invalid_argument);
    EXPECT_THROW((ReedsSheppSteering{1.0, ReedsSheppCost{1.0, -0.1}}), std::invalid_argument);
    EXPECT_THROW((ReedsSheppSteering{1.0, ReedsSheppCost{std::nan(""), 0.0}}), std::invalid_argument);
    const ReedsSheppSteering rs(1.0);
    for (double bad : {std::nan(""), kInf, -kInf})
    {
        EXPECT_THROW(rs.solve({bad, 0, 0}, {1, 1, 1}), std::invalid_argument);
        EXPECT_THROW(rs.solve({0, 0, 0}, {1, 1, bad}), std::invalid_argument);
    }
}
