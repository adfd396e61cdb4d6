// SPDX-License-Identifier: BSD-3-Clause
// Property tests of the Dubins solver: ends at the goal, never longer than OMPL 1.5.2's
// path (where OMPL's reaches the goal), optimal sub-paths, candidate ordering, bad input.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include <array>
#include <limits>
#include <map>
#include <random>

#include "CarCases.h"
#include "OmplIsolation.h"
#include "TestSeed.h"
#include "kinosteer/steering/DubinsSteering.h"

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
    constexpr double kReach = 1e-12;  // relative end / length tolerance of the issue

    struct Stats
    {
        std::size_t cases = 0, omplMisses = 0, shorterThanOmpl = 0, omplAborts = 0;
        double worstEnd = 0.0;
        std::map<std::string, std::size_t> omplMissKinds;
    };

    void checkPair(const DubinsSteering &dub, const test::ReferencePath &ref, const PosePair &p, Stats &st)
    {
        const double rho = dub.turningRadius();
        const double tol = kRel * test::scale(p, rho);
        const DubinsPath path = dub.solve(p.from, p.to);
        ASSERT_TRUE(std::isfinite(path.length())) << p.kind << " " << toString(p.from) << " -> " << toString(p.to);
        for (std::size_t i = 0; i < path.path.count; ++i)
            ASSERT_GE(path.path.segments[i].length, 0.0) << "Dubins segments are driven forward";
        const double end = test::poseError(endPose(p.from, path.path), p.to, rho);
        st.worstEnd = std::max(st.worstEnd, end / test::scale(p, rho));
        ASSERT_LE(end, tol) << p.kind << " " << toString(p.from) << " -> " << toString(p.to) << " word "
                            << toString(path.word);

        if (ref.aborted)
        {
            ++st.omplAborts;
            std::cout << "[ OMPL     ] aborts on " << toString(p.from) << " -> " << toString(p.to) << "\n";
        }
        const CarPath &op = ref.path;
        const double omplEnd = ref.aborted ? 1e300 : test::poseError(endPose(p.from, op), p.to, rho);
        if (omplEnd > kReach * test::scale(p, rho))
        {
            ++st.omplMisses;
            ++st.omplMissKinds[p.kind];
            if (p.kind == "random" && !ref.aborted)  // rare on random pairs: list each one
                std::cout << "[ OMPL     ] misses the goal by " << omplEnd << " on " << toString(p.from) << " -> "
                          << toString(p.to) << "\n";
        }
        else
            ASSERT_LE(path.length(), op.length() + tol)
                << p.kind << " " << toString(p.from) << " -> " << toString(p.to) << " ours " << toString(path.word);
        if (path.length() < op.length() - tol)
            ++st.shorterThanOmpl;

        // Sub-paths of an optimal path are optimal: d(a, s) + d(s, b) = d(a, b).
        // Sub-paths of an optimal path are optimal: d(a, s) + d(s, b) = d(a, b). Checked in
        // a's frame: a world pose 250 m from the origin is only known to ~3e-14 m, and near
        // the diagonal the distance grows like √ of the offset, which would amplify that
        // representation noise past 1e-9; the identity itself is frame-independent.
        {
            const Pose2 origin{0.0, 0.0, 0.0};
            const Pose2 goal = toLocalFrame(p.from, p.to);
            const auto local = dub.solve(origin, goal);
            for (double f : {0.25, 0.5, 0.75})
            {
                const Pose2 mid = dub.sample(origin, local, f);
                const double split = dub.distance(origin, mid) + dub.distance(mid, goal);
                ASSERT_NEAR(split, local.length(), tol) << "f=" << f << " " << p.kind << " " << toString(p.from) << " -> "
                                                        << toString(p.to);
            }
        }
        ++st.cases;
    }

    void report(const char *what, const Stats &st)
    {
        std::cout << "[ " << what << " ] " << st.cases << " cases, worst relative end error " << st.worstEnd
                  << ", shorter than OMPL in " << st.shorterThanOmpl << ", OMPL aborts in " << st.omplAborts
                  << ", OMPL's path misses the goal in " << st.omplMisses << ":";
        for (const auto &[k, n] : st.omplMissKinds)
            std::cout << " " << k << "=" << n;
        std::cout << "\n";
    }
}  // namespace

TEST(DubinsSteering, RandomPairsAgainstOmpl)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(20261212));
    for (double rho : {1.0, 0.35, 4.0})
    {
        DubinsSteering dub(rho);
        ompl::base::DubinsStateSpace ompl(rho);
        Stats st;
        const auto pairs = test::randomPairs(rng, test::scaled(40000), 10.0 * rho);
        const auto refs = test::isolatedReference(
            pairs.size(), [&](std::size_t i) { return test::omplDubinsPath(ompl, pairs[i].from, pairs[i].to, rho); });
        for (std::size_t i = 0; i < pairs.size(); ++i)
        {
            checkPair(dub, refs[i], pairs[i], st);
            if (HasFatalFailure())
                return;
        }
        report(("random rho=" + std::to_string(rho)).c_str(), st);
    }
}

TEST(DubinsSteering, StructuredHardCases)
{
    std::mt19937_64 rng(test::seed(7));
    for (double rho : {1.0, 0.1, 3.7, 25.0})
    {
        DubinsSteering dub(rho);
        ompl::base::DubinsStateSpace ompl(rho);
        Stats st;
        const auto pairs = test::structuredPairs(rng, test::scaled(1500), rho);
        const auto refs = test::isolatedReference(
            pairs.size(), [&](std::size_t i) { return test::omplDubinsPath(ompl, pairs[i].from, pairs[i].to, rho); });
        for (std::size_t i = 0; i < pairs.size(); ++i)
        {
            checkPair(dub, refs[i], pairs[i], st);
            if (HasFatalFailure())
                return;
        }
        report(("structured rho=" + std::to_string(rho)).c_str(), st);
    }
}

namespace
{
    // Issue 17: the radii of the other car tests (steering, fast selection, OMPL spaces).
    constexpr double kNanoRadii[] = {1.0, 0.5, 3.7, 25.0, 0.1, 0.3, 0.35, 0.8, 1.3, 1.5, 2.5, 3.0, 4.0, 40.0};
    // A returned path ends within this share of the problem's own size |x| + |y| + ρ|φ| (in
    // the start's frame) of the goal. The snaps now scale with the problem (its size in ρ,
    // capped at 1): an arc snapped by ≤ 4e-10 of it at each end and the tiny-straight snap
    // (≤ 2π·1e-11 of it) move the end by < 1e-9 of the problem. Before, they were 4e-10 rad
    // and 1e-11·ρ whatever the size: an LSL of 9.4e-12 m "reached" a goal 1.9e-10 m behind
    // the start (ρ = 1) by missing it by 3.8e-10 m, twice the problem.
    constexpr double kOwnReach = 1e-9;
    // Plus the rounding of driving the path itself: 1e-14 of its length (a 2πρ loop ends
    // ~1e-15·ρ off, however small the problem).
    constexpr double kLengthRound = 1e-14;
    // Plus the snaps' floor (kSnapFloor in DubinsSteering.cpp): below 1e-3·ρ they stop
    // shrinking with the problem, at 1e-14·ρ for a tiny straight (end moved ≤ 2π·1e-14·ρ)
    // and 4e-13 rad for an arc, so inputs built 10ρ from the origin (rounding ~2e-15·ρ) keep
    // their snaps: 5e-13·ρ.
    constexpr double kPrecisionFloor = 5e-13;

    double ownSize(const Pose2 &goal, double rho)
    {
        return std::fabs(goal.x) + std::fabs(goal.y) + rho * std::fabs(goal.theta);
    }

    struct NanoStats
    {
        std::size_t pairs = 0, loops = 0;
        double worstSplit = 0.0, worstOwnEnd = 0.0;
    };

    /// One near pair: distance() = solve() = the brute force candidates()[0], the path ends
    /// at the goal (world frame at 1e-9 of the scale, start frame at kOwnReach of the
    /// problem), and d(a, m) + d(m, b) = d(a, b) at 1e-9 of the scale for m at a quarter, half
    /// and three quarters of the path, in the start's frame (see checkPair), every sub-path
    /// ending at its own goal.
    void checkNanoPair(const DubinsSteering &dub, const PosePair &p, NanoStats &st, std::array<DubinsPath, 6> &all)
    {
        const double rho = dub.turningRadius();
        const double tol = kRel * test::scale(p, rho);
        const auto where = [&] {
            return p.kind + " rho=" + std::to_string(rho) + " " + toString(p.from) + " -> " + toString(p.to);
        };
        const double d = dub.distance(p.from, p.to);
        ASSERT_TRUE(std::isfinite(d)) << where();
        const std::size_t n = dub.candidates(p.from, p.to, all);
        ASSERT_GE(n, 1u) << where();
        ASSERT_NEAR(d, all[0].length(), tol) << "brute force " << toString(all[0].word) << ": " << where();
        const DubinsPath path = dub.solve(p.from, p.to);
        ASSERT_NEAR(path.length(), d, 1e-14 * test::scale(p, rho)) << where();
        ASSERT_LE(test::poseError(endPose(p.from, path.path), p.to, rho), tol) << where() << " " << toString(path.word);
        if (d > kPi * rho)
            ++st.loops;

        const Pose2 origin{0.0, 0.0, 0.0};
        const Pose2 goal = toLocalFrame(p.from, p.to);
        // The end error over what it may be (kOwnReach): ≤ 1 passes.
        const auto ownEnd = [&](const Pose2 &s, const Pose2 &g, const DubinsPath &q) {
            const double limit =
                kOwnReach * ownSize(toLocalFrame(s, g), rho) + kLengthRound * q.length() + kPrecisionFloor * rho;
            const double e = test::poseError(endPose(s, q.path), g, rho) / limit;
            st.worstOwnEnd = std::max(st.worstOwnEnd, e);
            return e;
        };
        const DubinsPath local = dub.solve(origin, goal);
        ASSERT_LE(ownEnd(origin, goal, local), 1.0) << where() << " " << toString(local.word);
        for (double f : {0.25, 0.5, 0.75})
        {
            const Pose2 mid = dub.sample(origin, local, f);
            const DubinsPath first = dub.solve(origin, mid), second = dub.solve(mid, goal);
            ASSERT_LE(ownEnd(origin, mid, first), 1.0) << "f=" << f << " first part " << toString(first.word) << " " << where();
            ASSERT_LE(ownEnd(mid, goal, second), 1.0) << "f=" << f << " second part " << toString(second.word) << " " << where();
            // Every kind, "nano-path" included: its goals (the end of unit-radius forward arcs,
            // built up to 1e3 m out) lie ~1e-14 m off the arc, which the solver takes as a single
            // arc (tiny straight). It once drove that straight forward whatever its direction,
            // so the path missed by up to twice the offset and from m the rest was a loop (21
            // of the 1333 default pairs at ρ = 1); see kTinyStraight in DubinsSteering.cpp. And
            // an LSR whose circles overlap by u² = −9.5e-19 was admitted from a (slack 1e-12 of
            // the goal's size) and refused from m (a smaller goal): see innerSlack.
            const double split = dub.distance(origin, mid) + dub.distance(mid, goal);
            st.worstSplit = std::max(st.worstSplit, std::fabs(split - local.length()) / tol);
            ASSERT_NEAR(split, local.length(), tol) << "f=" << f << " " << toString(local.word) << " = "
                                                    << toString(first.word) << " + " << toString(second.word) << " " << where();
        }
        ++st.pairs;
    }
}  // namespace

TEST(DubinsSteering, NanometrePairsFarFromTheOrigin)
{
    // Issue 17 (the same regime as ReedsSheppSteering.NanometrePairsFarFromTheOrigin): poses
    // 1e-10 … 1e-6 m (and rad) apart at coordinates up to 1e3 m, every radius of the other
    // tests. 4000 pairs per radius (5.6e4 in all; 1.1e7 with KINOSTEER_TEST_SCALE=200).
    std::mt19937_64 rng(test::seed(1717));
    std::array<DubinsPath, 6> all;
    for (double rho : kNanoRadii)
    {
        const DubinsSteering dub(rho);
        NanoStats st;
        for (const auto &p : test::nanoPairs(rng, test::scaled(4000)))
        {
            checkNanoPair(dub, p, st, all);
            if (HasFatalFailure())
                return;
        }
        std::cout << "[ nano     ] rho=" << rho << ": " << st.pairs << " pairs (" << st.loops
                  << " need a loop), worst split error " << st.worstSplit << " of the tolerance, worst end "
                  << st.worstOwnEnd << " of its bound\n";
    }
}

TEST(DubinsSteering, NanometrePairsWhereSnapsFakedAPath)
{
    // Found with the regime of issue 17 before the snaps scaled with the problem: Dubins took
    // goals behind the start (or turned the wrong way) by less than 4e-10 rad or 1e-11·ρ as
    // reached by an LSL of the pair's size, missing them by up to twice the problem, while
    // every path that reaches them is a loop; from a state on such a "path" the rest needed
    // the loop, so d(a, m) + d(m, b) exceeded d(a, b) by 2πρ. Each pair, swapped, and
    // rescaled about its start at every radius (offset·ρ'/ρ), and the Reeds–Shepp pair of
    // issue 17.
    struct Case
    {
        double rho;
        Pose2 a, b;
    };
    const Case cases[] = {
        {1.0, {-8.0753330229372953, 552.84826361403884, -2.8305820161387687},
         {-8.0753330227644575, 552.84826361410421, -2.830582016324322}},
        {4.0, {612.45657322239902, -384.55863784284247, 2.9215712906519213},
         {612.45657322178624, -384.55863784270639, 2.9215712908142297}},
        {3.7, {-10.477274292842965, -28.309231108725573, -0.59329491888008934},
         {-10.477274297959523, -28.309231105294771, -0.5932949122221074}},
    };
    std::array<DubinsPath, 6> all;
    for (const Case &c : cases)
    {
        const Pose2 offset = toLocalFrame(c.a, c.b);
        {
            const DubinsSteering dub(c.rho);
            // In the world frame the end is known to the rounding of ~500 m (1e-13 m): the
            // path ends within kReach of the scale (the snapped LSL missed by 3.8e-10 m).
            const DubinsPath p = dub.solve(c.a, c.b);
            EXPECT_LE(test::poseError(endPose(c.a, p.path), c.b, c.rho), kReach * test::scale(PosePair{c.a, c.b, ""}, c.rho))
                << toString(c.a) << " -> " << toString(c.b) << " " << toString(p.word);
        }
        for (double rho : kNanoRadii)
        {
            const DubinsSteering dub(rho);
            const double k = rho / c.rho;
            const Pose2 goal = test::fromLocal(c.a, Pose2{offset.x * k, offset.y * k, offset.theta * k});
            NanoStats st;
            for (const PosePair &p : {PosePair{c.a, goal, "snap"}, PosePair{goal, c.a, "snap swapped"}})
            {
                checkNanoPair(dub, p, st, all);
                if (HasFatalFailure())
                    return;
            }
        }
    }
}

TEST(DubinsSteering, TinyStraightSnapIsOneArc)
{
    // Two "nano-path" pairs of NanometrePairsFarFromTheOrigin (ρ = 1): b ends a left (right)
    // arc of 1.69e-9 (2.20e-7) rad, built ~1e3 m out, and in a's frame lies off the arc's
    // circle by A = (−5.0e-15, 2.8e-15) (|A| = 5.7e-15) and (−6.9e-15, …) (|A| = 7.2e-15),
    // below the tiny-straight threshold 1e-14 of these problems: the word is one arc. It used to
    // keep u = |A| as a straight driven forward, against A, so the path ended 2|A| = 1.1e-14 and
    // 1.4e-14 from b; from m on it the offset was that, above the threshold, and d(m, b) a full
    // loop (RSR of 2π + 1.1e-6): d(a, m) + d(m, b) exceeded d(a, b) by 2πρ.
    const PosePair pairs[] = {
        {{26.983802767832429, 926.56167971126206, -1.7334523270657836},
         {26.983802767559187, 926.561679709597, -1.73345232537845}, "tiny straight"},
        {{-109.04806200576508, -46.539411603705219, 0.18329221423285214},
         {-109.04806178975308, -46.53941156366249, 0.18329199454078071}, "tiny straight"},
    };
    const DubinsSteering dub(1.0);
    std::array<DubinsPath, 6> all;
    for (const PosePair &p : pairs)
    {
        const Pose2 goal = toLocalFrame(p.from, p.to);
        const DubinsPath local = dub.solve(Pose2{0.0, 0.0, 0.0}, goal);
        EXPECT_EQ(local.path.segments[0].length, 0.0) << toString(p.from) << " -> " << toString(p.to);
        EXPECT_EQ(local.path.segments[1].length, 0.0) << toString(p.from) << " -> " << toString(p.to);
        // The single arc ends |A| < 1e-14 from the goal (heading: rounding only).
        EXPECT_LE(test::poseError(endPose(Pose2{0.0, 0.0, 0.0}, local.path), goal, 1.0), 1e-14);
        NanoStats st;
        for (const PosePair &q : {p, PosePair{p.to, p.from, "tiny straight swapped"}})
        {
            checkNanoPair(dub, q, st, all);
            if (HasFatalFailure())
                return;
        }
    }
}

TEST(DubinsSteering, InnerTangentExistsAlongItsPath)
{
    // A "nano-path" pair (ρ = 1, KINOSTEER_TEST_SCALE=30): in a's frame the circles of LSR
    // overlap by u² = −9.5e-19 (the goal 2.0e-6·ρ away, built 0.3 m out). The existence slack
    // was 1e-12 of the goal's size: 2.0e-18 from a admitted LSR(1.0e-6, 0, 1.9e-7), 8.1e-19
    // from m at half of it refused it, and d(m, b) was a loop. With only u²'s rounding admitted,
    // the answer is a loop from a and from every state on it.
    const PosePair p{{0.17567420547050283, 0.30032597265012484, -0.11645018625050874},
                     {0.1756753896611766, 0.30032583412484465, -0.11644937893639752}, "inner contact"};
    const DubinsSteering dub(1.0);
    std::array<DubinsPath, 6> all;
    NanoStats st;
    for (const PosePair &q : {p, PosePair{p.to, p.from, "inner contact swapped"}})
    {
        checkNanoPair(dub, q, st, all);
        if (HasFatalFailure())
            return;
    }
}

TEST(DubinsSteering, KnownAnswers)
{
    const DubinsSteering dub(1.0);
    // Straight ahead.
    EXPECT_NEAR(dub.distance({0, 0, 0}, {5, 0, 0}), 5.0, 1e-15);
    // Quarter turn left on the unit circle: the arc π/2.
    EXPECT_NEAR(dub.distance({0, 0, 0}, {1, 1, kHalfPi}), kHalfPi, 1e-14);
    // U-turn to the left neighbour lane 2ρ away: a half circle.
    EXPECT_NEAR(dub.distance({0, 0, 0}, {0, 2, kPi}), kPi, 1e-14);
    // L(π/2) S(1) R(π/2), worked out by hand.
    const DubinsPath p = dub.solve({0, 0, 0}, {2, 3, 0});
    EXPECT_EQ(p.word, DubinsWord::LSR);
    EXPECT_NEAR(p.length(), kPi + 1.0, 1e-14);
    // Straight move backwards: the car must loop, 2πρ-ish, never 0.
    EXPECT_GT(dub.distance({0, 0, 0}, {-0.01, 0, 0}), 4.0);
    // Scaling: lengths scale with ρ.
    const DubinsSteering big(2.5);
    EXPECT_NEAR(big.distance({0, 0, 0}, {5, 7.5, kHalfPi}), 2.5 * dub.distance({0, 0, 0}, {2, 3, kHalfPi}), 1e-12);
    // Coincident poses.
    EXPECT_EQ(dub.distance({1, 2, 3}, {1, 2, 3}), 0.0);
}

TEST(DubinsSteering, CandidatesAreSortedAndStartWithTheOptimum)
{
    std::mt19937_64 rng(test::seed(99));
    const DubinsSteering dub(1.3);
    std::array<DubinsPath, 6> all;
    for (const auto &p : test::randomPairs(rng, test::scaled(20000), 8.0))
    {
        const std::size_t n = dub.candidates(p.from, p.to, all);
        ASSERT_GE(n, 4u) << "LSL and RSR always exist; at least one of LSR/RSL or CCC too";
        ASSERT_NEAR(all[0].length(), dub.distance(p.from, p.to), 1e-12);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (i > 0)
            {
                ASSERT_LE(all[i - 1].length(), all[i].length());
            }
            ASSERT_LE(test::poseError(endPose(p.from, all[i].path), p.to, 1.3), 1e-9 * test::scale(p, 1.3))
                << "candidate " << toString(all[i].word);
        }
    }
}

TEST(DubinsSteering, BadInput)
{
    EXPECT_THROW(DubinsSteering{0.0}, std::invalid_argument);
    EXPECT_THROW(DubinsSteering{-1.0}, std::invalid_argument);
    EXPECT_THROW(DubinsSteering{std::nan("")}, std::invalid_argument);
    EXPECT_THROW(DubinsSteering{kInf}, std::invalid_argument);
    const DubinsSteering dub(1.0);
    for (double bad : {std::nan(""), kInf, -kInf})
    {
        EXPECT_THROW(dub.solve({bad, 0, 0}, {1, 1, 1}), std::invalid_argument);
        EXPECT_THROW(dub.solve({0, 0, 0}, {1, bad, 1}), std::invalid_argument);
        EXPECT_THROW(dub.solve({0, 0, 0}, {1, 1, bad}), std::invalid_argument);
    }
    try
    {
        dub.solve({0, 0, 0}, {1, std::nan(""), 0});
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
    }
}
