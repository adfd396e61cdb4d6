// Property tests of the Dubins solver: ends at the goal, never longer than OMPL 1.5.2's
// path (where OMPL's reaches the goal), optimal sub-paths, candidate ordering, bad input.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include <limits>
#include <map>
#include <random>

#include "CarCases.h"
#include "OmplIsolation.h"
#include "TestSeed.h"
#include "kinosteer/dubins/DubinsSteering.h"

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
