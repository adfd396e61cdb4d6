// SPDX-License-Identifier: BSD-3-Clause
// Property tests of the Reeds–Shepp solver: ends at the goal, never longer than OMPL
// 1.5.2's path (where OMPL's reaches the goal), ≤ Dubins (where Dubins' reaches it),
// symmetric, optimal sub-paths, the short-straight-move bug of OMPL fixed, weighted costs,
// candidates, bad input.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include <array>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/steering/DubinsSteering.h"
#include "kinosteer/steering/ReedsSheppSteering.h"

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

namespace
{
    // Issue 17: the radii of the other car tests (steering, fast selection, OMPL spaces).
    constexpr double kNanoRadii[] = {1.0, 0.5, 3.7, 25.0, 0.1, 0.3, 0.35, 0.8, 1.3, 1.5, 2.5, 3.0, 4.0, 40.0};
    // A returned path ends within this share of the problem's own size |x| + |y| + ρ|φ| (in
    // the start's frame) of the goal. The 1e-9·(ρ + ‖Δp‖) end check says nothing on a
    // 1e-8 m problem; this one does: the tiny-straight snap of 8.1 (now ≤ 1e-11 of the
    // problem) and the contact slack of 8.2 (≤ 1e-15 of it) stay far inside, while the
    // R− "path" of the issue missed its goal by 2.1e-11 m on a 5.5e-6 m problem (3.8e-6).
    constexpr double kOwnReach = 1e-9;
    // Plus the rounding of driving the path itself: 1e-14 of its length (a 2πρ loop ends
    // ~1e-15·ρ off, however small the problem).
    constexpr double kLengthRound = 1e-14;
    // Plus the working precision of the solver on numbers of order ρ (circle centres 2ρ
    // apart): 1e-18·ρ, ten long-double ulps (Reeds–Shepp solves problems below 1e-3·ρ in
    // long double; seen: an L−R+L+R− of ~1e-6·ρ arcs ended 2e-19·ρ off a 1.4e-10·ρ goal).
    constexpr double kPrecisionFloor = 1e-18;

    struct NanoStats
    {
        std::size_t pairs = 0, splits = 0;
        double worstSplit = 0.0, worstOwnEnd = 0.0;
        std::map<std::string, std::size_t> words;
    };

    /// The start-frame problem of a pair and its own size (see kOwnReach).
    double ownSize(const Pose2 &goal, double rho)
    {
        return std::fabs(goal.x) + std::fabs(goal.y) + rho * std::fabs(goal.theta);
    }

    /// One near pair: distance() = solve() = the brute force candidates()[0] (plain and
    /// weighted), the path ends at the goal (world frame at 1e-9 of the scale, start frame at
    /// kOwnReach of the problem), and d(a, m) + d(m, b) = d(a, b) at 1e-9 of the scale for
    /// m at a quarter, half and three quarters of the path, in the start's frame (see
    /// checkPair), with every sub-path ending at its own goal too.
    void checkNanoPair(const ReedsSheppSteering &rs, const ReedsSheppSteering &weighted, const PosePair &p, bool withWeighted,
                       NanoStats &st, std::array<ReedsSheppPath, kReedsSheppMaxCandidates> &all)
    {
        const double rho = rs.turningRadius();
        const double tol = kRel * test::scale(p, rho);
        const auto where = [&] {
            return p.kind + " rho=" + std::to_string(rho) + " " + toString(p.from) + " -> " + toString(p.to);
        };
        const double d = rs.distance(p.from, p.to);
        ASSERT_TRUE(std::isfinite(d)) << where();
        const std::size_t n = rs.candidates(p.from, p.to, all);
        ASSERT_GE(n, 1u) << where();
        ASSERT_NEAR(d, all[0].cost, tol) << "brute force " << all[0].path.word() << ": " << where();
        const ReedsSheppPath path = rs.solve(p.from, p.to);
        ASSERT_NEAR(path.cost, d, 1e-14 * test::scale(p, rho)) << where();
        ASSERT_LE(test::poseError(endPose(p.from, path.path), p.to, rho), tol) << where() << " " << path.path.word();
        if (withWeighted)
        {
            weighted.candidates(p.from, p.to, all);
            ASSERT_NEAR(weighted.distance(p.from, p.to), all[0].cost, tol) << "weighted " << where();
            const ReedsSheppPath w = weighted.solve(p.from, p.to);
            ASSERT_LE(test::poseError(endPose(p.from, w.path), p.to, rho), tol) << "weighted " << where();
        }

        const Pose2 origin{0.0, 0.0, 0.0};
        const Pose2 goal = toLocalFrame(p.from, p.to);
        // The end error over what it may be (kOwnReach): ≤ 1 passes.
        const auto ownEnd = [&](const Pose2 &s, const Pose2 &g, const ReedsSheppPath &q) {
            const double limit =
                kOwnReach * ownSize(toLocalFrame(s, g), rho) + kLengthRound * q.length() + kPrecisionFloor * rho;
            const double e = test::poseError(endPose(s, q.path), g, rho) / limit;
            st.worstOwnEnd = std::max(st.worstOwnEnd, e);
            return e;
        };
        const ReedsSheppPath local = rs.solve(origin, goal);
        ++st.words[local.path.word()];
        ASSERT_LE(ownEnd(origin, goal, local), 1.0) << where() << " " << local.path.word();
        for (double f : {0.25, 0.5, 0.75})
        {
            const Pose2 mid = rs.sample(origin, local, f);
            const ReedsSheppPath first = rs.solve(origin, mid), second = rs.solve(mid, goal);
            ASSERT_LE(ownEnd(origin, mid, first), 1.0) << "f=" << f << " first half " << first.path.word() << " " << where();
            ASSERT_LE(ownEnd(mid, goal, second), 1.0) << "f=" << f << " second half " << second.path.word() << " " << where();
            const double split = rs.distance(origin, mid) + rs.distance(mid, goal);
            st.worstSplit = std::max(st.worstSplit, std::fabs(split - local.length()) / tol);
            ++st.splits;
            ASSERT_NEAR(split, local.length(), tol) << "f=" << f << " " << local.path.word() << " = " << first.path.word()
                                                    << " + " << second.path.word() << " " << where();
        }
        ++st.pairs;
    }
}  // namespace

TEST(ReedsSheppSteering, NanometrePairsFarFromTheOrigin)
{
    // Issue 17: poses 1e-10 … 1e-6 m (and rad) apart at coordinates up to 1e3 m, every radius
    // of the other tests. 4000 pairs per radius (5.6e4 in all; 1.1e7 with
    // KINOSTEER_TEST_SCALE=200), every eighth also with a weighted cost.
    std::mt19937_64 rng(test::seed(17));
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    for (double rho : kNanoRadii)
    {
        const ReedsSheppSteering rs(rho);
        const ReedsSheppSteering weighted(rho, ReedsSheppCost{2.5, 0.7 * rho});
        NanoStats st;
        std::size_t k = 0;
        for (const auto &p : test::nanoPairs(rng, test::scaled(4000)))
        {
            checkNanoPair(rs, weighted, p, ++k % 8 == 0, st, all);
            if (HasFatalFailure())
                return;
        }
        std::cout << "[ nano     ] rho=" << rho << ": " << st.pairs << " pairs, " << st.splits
                  << " splits, worst split error " << st.worstSplit << " of the tolerance, worst end "
                  << st.worstOwnEnd << " of its bound; words:";
        for (const auto &[w, c] : st.words)
            std::cout << " " << w << "=" << c;
        std::cout << "\n";
    }
}

TEST(ReedsSheppSteering, NanometrePairOfIssue17)
{
    // The long run's pair (ρ = 3.7, 6.2e-9 m and 6.7e-9 rad apart, ~30 m from the origin).
    // d(a, b) = 2.1845e-5 (R+L+R−L−) was right; from the state m at a quarter of that path
    // (just past the first arc) 8.1 took the goal's circle, 4.4e-12·ρ from m's, as the same
    // circle (the tiny-straight snap was 1e-11·ρ whatever the problem's size) and returned
    // a one-arc R− of 5.47e-6 that missed the goal by 2.1e-11 m, so d(a, m) + d(m, b) came
    // out 1.09e-5 below d(a, b). Checked in the world frame as reported (m = sample(a, path,
    // t), as interpolate() does) and in a's frame for t = 0.01 … 0.99, at ρ = 3.7 and the
    // pair rescaled about a (offset·ρ/3.7) at every radius.
    const Pose2 a{-10.477274292842965, -28.309231108725573, -0.59329491888008934};
    const Pose2 b{-10.477274297959523, -28.309231105294771, -0.5932949122221074};
    {
        const ReedsSheppSteering rs(3.7);
        const PosePair p{a, b, "issue-17"};
        const double tol = kRel * test::scale(p, 3.7);
        const ReedsSheppPath path = rs.solve(a, b);
        EXPECT_EQ(path.path.word(), "R+L+R-L-");
        EXPECT_NEAR(path.length(), 2.1845e-5, 1e-9);
        for (double t : {0.25, 0.5, 0.75})
        {
            const Pose2 m = rs.sample(a, path, t);
            EXPECT_NEAR(rs.distance(a, m) + rs.distance(m, b), path.length(), tol) << "world frame, t=" << t;
            // m → b ends within rounding of b (the R− missed it by 2.1e-11 m).
            EXPECT_LE(test::poseError(endPose(m, rs.solve(m, b).path), b, 3.7), kReach * test::scale(p, 3.7)) << "t=" << t;
        }
    }
    const Pose2 offset = toLocalFrame(a, b);
    std::array<ReedsSheppPath, kReedsSheppMaxCandidates> all;
    for (double rho : kNanoRadii)
    {
        const ReedsSheppSteering rs(rho);
        const ReedsSheppSteering weighted(rho, ReedsSheppCost{2.5, 0.7 * rho});
        const double k = rho / 3.7;
        const Pose2 goal = test::fromLocal(a, Pose2{offset.x * k, offset.y * k, offset.theta * k});
        NanoStats st;
        for (const PosePair &p : {PosePair{a, goal, "issue-17"}, PosePair{goal, a, "issue-17 swapped"}})
        {
            checkNanoPair(rs, weighted, p, true, st, all);
            if (HasFatalFailure())
                return;
            const PosePair q{Pose2{0.0, 0.0, 0.0}, toLocalFrame(p.from, p.to), p.kind + " local"};
            const ReedsSheppPath local = rs.solve(q.from, q.to);
            for (int i = 1; i < 100; ++i)
            {
                const Pose2 mid = rs.sample(q.from, local, 0.01 * i);
                ASSERT_NEAR(rs.distance(q.from, mid) + rs.distance(mid, q.to), local.length(), kRel * test::scale(q, rho))
                    << q.kind << " rho=" << rho << " t=" << 0.01 * i;
            }
        }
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
