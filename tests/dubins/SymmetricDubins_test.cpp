// SPDX-License-Identifier: BSD-3-Clause
// The symmetric Dubins space (OMPL's DubinsStateSpace(ρ, true), OMPL.app's
// `dubinssymmetric`): distance = min of both forward directions, equal to OMPL's; exact
// symmetry; the path (forward a→b, or b→a driven backwards) starts at a, ends at b, is
// continuous and is the curve OMPL's interpolate() follows; what fails and is declared so:
// the triangle inequality (isMetricSpace() false) and the midpoint identity / continued
// interpolation (geodesic() false); sanityChecks() with the checks that hold.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <map>
#include <random>

#include "CarCases.h"
#include "OmplIsolation.h"
#include "TestSeed.h"
#include "kinosteer/collision/PathTraversal.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/steering/SymmetricDubinsSteering.h"
#include "kinosteer/ompl/MakeSteeringMotionValidator.h"

using namespace kinosteer;
using kinosteer::test::PosePair;
namespace ob = ompl::base;

namespace
{
    /// Tolerance relative to test::scale (ρ + distance), as the forward Dubins tests use.
    constexpr double kRel = 1e-9;
    /// OMPL's path reaches its goal when it ends within rounding of it (1e-12 relative, as
    /// in DubinsSteering_test); OMPL snaps near pairs and then misses by up to ~1e-6, and its
    /// length is then no connection's length: such cases are listed, not compared.
    constexpr double kReach = 1e-12;
    /// How far a path's length may be from distance() (two roundings of a sum of ≤ 3 terms).
    constexpr double kLengthRound = 1e-14;

    /// OMPL's answers for one pair, computed in a child process (OmplIsolation.h streams
    /// CarPaths): the forward paths a→b and b→a, and OMPL's symmetric distance() with its
    /// interpolate(a, b, ½) packed into the lengths of a four-segment CarPath.
    struct OmplAnswer
    {
        test::ReferencePath ab, ba, packed;

        bool aborted() const { return ab.aborted || ba.aborted || packed.aborted; }
        double distance() const { return packed.path.segments[0].length; }
        Pose2 midpoint() const
        {
            return Pose2{packed.path.segments[1].length, packed.path.segments[2].length,
                         packed.path.segments[3].length};
        }
    };

    std::vector<OmplAnswer> omplAnswers(const std::vector<PosePair> &pairs, double rho)
    {
        const ob::DubinsStateSpace forward(rho);
        const auto symmetric = std::make_shared<ob::DubinsStateSpace>(rho, true);
        const auto ab = test::isolatedReference(
            pairs.size(), [&](std::size_t i) { return test::omplDubinsPath(forward, pairs[i].from, pairs[i].to, rho); });
        const auto ba = test::isolatedReference(
            pairs.size(), [&](std::size_t i) { return test::omplDubinsPath(forward, pairs[i].to, pairs[i].from, rho); });
        const auto packed = test::isolatedReference(pairs.size(), [&](std::size_t i) {
            ob::ScopedState<ob::SE2StateSpace> a(symmetric), b(symmetric), m(symmetric);
            a->setXY(pairs[i].from.x, pairs[i].from.y);
            a->setYaw(pairs[i].from.theta);
            b->setXY(pairs[i].to.x, pairs[i].to.y);
            b->setYaw(pairs[i].to.theta);
            CarPath p;
            p.count = 4;
            p.segments[0].length = symmetric->distance(a.get(), b.get());
            symmetric->interpolate(a.get(), b.get(), 0.5, m.get());
            p.segments[1].length = m->getX();
            p.segments[2].length = m->getY();
            p.segments[3].length = m->getYaw();
            return p;
        });
        std::vector<OmplAnswer> out(pairs.size());
        for (std::size_t i = 0; i < pairs.size(); ++i)
            out[i] = OmplAnswer{ab[i], ba[i], packed[i]};
        return out;
    }

    struct Stats
    {
        std::size_t cases = 0, reversed = 0, omplAborts = 0, omplMisses = 0, midpointComparisons = 0;
        std::size_t midpointShortcuts = 0;  ///< d(a, m) + d(m, b) < d(a, b) − tol (geodesic fails)
        double worstOmplDistance = 0.0, worstOmplMidpoint = 0.0, worstEnd = 0.0;
        std::map<std::string, std::size_t> omplMissKinds;
    };

    std::string where(const PosePair &p)
    {
        return p.kind + " " + toString(p.from) + " -> " + toString(p.to);
    }

    void checkPair(const SymmetricDubinsSteering &sym, const OmplAnswer &ref, const PosePair &p, Stats &st)
    {
        const double rho = sym.turningRadius();
        const double sc = test::scale(p, rho);
        const double tol = kRel * sc;
        const DubinsSteering &fwd = sym.forward();

        // distance = min of both directions, symmetric bitwise.
        const double d = sym.distance(p.from, p.to);
        const double fab = fwd.distance(p.from, p.to), fba = fwd.distance(p.to, p.from);
        ASSERT_EQ(d, std::min(fab, fba)) << where(p);
        ASSERT_EQ(d, sym.distance(p.to, p.from)) << where(p);

        // The path: one gear throughout, the right length, from a to b.
        const DubinsPath path = sym.solve(p.from, p.to);
        const bool reversed = SymmetricDubinsSteering::isReversed(path);
        st.reversed += reversed ? 1 : 0;
        for (std::size_t i = 0; i < path.path.count; ++i)
            ASSERT_TRUE(reversed ? path.path.segments[i].length <= 0.0 : path.path.segments[i].length >= 0.0)
                << where(p) << " " << path.path.word();
        ASSERT_LE(std::fabs(path.length() - d), kLengthRound * sc) << where(p);
        if (fab < fba - tol)
        {
            ASSERT_FALSE(reversed) << where(p);
        }
        if (fba < fab - tol)
        {
            ASSERT_TRUE(reversed) << where(p);
        }
        const double end = test::poseError(endPose(p.from, path.path), p.to, rho);
        st.worstEnd = std::max(st.worstEnd, end / sc);
        ASSERT_LE(end, tol) << where(p) << " " << path.path.word();
        ASSERT_LE(test::poseError(sym.sample(p.from, path, 0.0), p.from, rho), tol) << where(p);

        // interpolate(a, b, t) and interpolate(b, a, 1 − t) are the same curve; it is
        // continuous: no step of 1/64 of the path moves further than 1/64 of its length (and
        // turns more than that over ρ).
        const DubinsPath back = sym.solve(p.to, p.from);
        constexpr int kSteps = 64;
        Pose2 prev = p.from;
        for (int k = 1; k <= kSteps; ++k)
        {
            const double t = static_cast<double>(k) / kSteps;
            const Pose2 q = sym.sample(p.from, path, t);
            ASSERT_LE(test::poseError(q, sym.sample(p.to, back, 1.0 - t), rho), tol) << where(p) << " t=" << t;
            const double step = path.length() / kSteps;
            ASSERT_LE(std::hypot(q.x - prev.x, q.y - prev.y), step + 1e-12 * sc) << where(p) << " t=" << t;
            ASSERT_LE(std::fabs(angleDiff(prev.theta, q.theta)), step / rho + 1e-12) << where(p) << " t=" << t;
            prev = q;
        }

        // Sub-paths are connections, so d(a, m) + d(m, b) ≤ d(a, b); equality (the geodesic
        // identity) fails on some pairs, which is why geodesic() is false. In a's frame, as
        // DubinsSteering_test does (world poses far out carry representation noise).
        {
            const Pose2 origin{0.0, 0.0, 0.0};
            const Pose2 goal = toLocalFrame(p.from, p.to);
            const DubinsPath local = sym.solve(origin, goal);
            const Pose2 m = sym.sample(origin, local, 0.5);
            const double split = sym.distance(origin, m) + sym.distance(m, goal);
            ASSERT_LE(split, local.length() + tol) << where(p);
            if (split < local.length() - tol)
                ++st.midpointShortcuts;
        }

        // OMPL's DubinsStateSpace(ρ, true), where both of its forward paths reach their goals.
        if (ref.aborted())
        {
            ++st.omplAborts;
            std::cout << "[ OMPL     ] aborts on " << where(p) << "\n";
        }
        else
        {
            const double missAB = test::poseError(endPose(p.from, ref.ab.path), p.to, rho);
            const double missBA = test::poseError(endPose(p.to, ref.ba.path), p.from, rho);
            if (missAB > kReach * sc || missBA > kReach * sc)
            {
                ++st.omplMisses;
                ++st.omplMissKinds[p.kind];
            }
            else
            {
                // OMPL's distance() is the min of its two paths, and ours equals it.
                ASSERT_NEAR(ref.distance(), std::min(ref.ab.path.length(), ref.ba.path.length()), kLengthRound * sc)
                    << where(p);
                st.worstOmplDistance = std::max(st.worstOmplDistance, std::fabs(d - ref.distance()) / sc);
                ASSERT_NEAR(d, ref.distance(), tol) << where(p);
                // Where the shorter direction is clear, OMPL's interpolate(a, b, ½) — the b→a
                // path traversed backwards when it is the shorter — is our midpoint.
                if (std::fabs(ref.ab.path.length() - ref.ba.path.length()) > 2.0 * tol)
                {
                    const double e = test::poseError(sym.sample(p.from, path, 0.5), ref.midpoint(), rho);
                    st.worstOmplMidpoint = std::max(st.worstOmplMidpoint, e / sc);
                    ASSERT_LE(e, tol) << where(p) << " reversed " << reversed;
                    ++st.midpointComparisons;
                }
            }
        }
        ++st.cases;
    }

    void report(const std::string &what, const Stats &st)
    {
        std::cout << "[ " << what << " ] " << st.cases << " pairs, " << st.reversed << " driven backwards, worst end "
                  << st.worstEnd << ", |d - OMPL| <= " << st.worstOmplDistance << ", OMPL midpoint compared on "
                  << st.midpointComparisons << " (worst " << st.worstOmplMidpoint << "), midpoint shortcuts "
                  << st.midpointShortcuts << ", OMPL aborts " << st.omplAborts << ", OMPL misses its goal in "
                  << st.omplMisses << ":";
        for (const auto &[k, n] : st.omplMissKinds)
            std::cout << " " << k << "=" << n;
        std::cout << " (relative to rho + distance)\n";
    }

    void runPairs(const std::string &what, const std::vector<PosePair> &pairs, double rho, Stats &st)
    {
        const SymmetricDubinsSteering sym(rho);
        const auto refs = omplAnswers(pairs, rho);
        for (std::size_t i = 0; i < pairs.size(); ++i)
        {
            checkPair(sym, refs[i], pairs[i], st);
            if (::testing::Test::HasFatalFailure())
                return;
        }
        report(what, st);
    }

    ob::StateSpacePtr boundedSpace(double rho, bool symmetric, double half)
    {
        auto space = std::make_shared<DubinsStateSpace>(rho, symmetric);
        ob::RealVectorBounds b(2);
        b.setLow(-half);
        b.setHigh(half);
        space->setBounds(b);
        space->setup();
        return space;
    }
}  // namespace

TEST(SymmetricDubins, RandomPairsAgainstOmpl)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(20260311));
    std::size_t total = 0, shortcuts = 0;
    for (double rho : {1.0, 0.35, 4.0})
    {
        Stats st;
        runPairs("random rho=" + std::to_string(rho), test::randomPairs(rng, test::scaled(40000), 10.0 * rho), rho,
                 st);
        if (HasFatalFailure())
            return;
        total += st.cases;
        shortcuts += st.midpointShortcuts;
    }
    EXPECT_GE(total, 100000u);
    // The evidence that geodesic() must be false: the midpoint identity fails on some pairs.
    EXPECT_GT(shortcuts, 0u);
}

TEST(SymmetricDubins, StructuredHardCases)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(31));
    for (double rho : {1.0, 0.1, 3.7, 25.0})
    {
        Stats st;
        runPairs("structured rho=" + std::to_string(rho), test::structuredPairs(rng, test::scaled(1000), rho), rho,
                 st);
        if (HasFatalFailure())
            return;
    }
}

TEST(SymmetricDubins, KnownAnswers)
{
    const SymmetricDubinsSteering sym(1.0);
    // The goal 1 m straight behind: forward it takes a loop, backwards it is 1 m reversed.
    const Pose2 a{0, 0, 0}, behind{-1, 0, 0};
    EXPECT_GT(sym.forward().distance(a, behind), 4.0);
    EXPECT_NEAR(sym.distance(a, behind), 1.0, 1e-15);
    const DubinsPath p = sym.solve(a, behind);
    EXPECT_TRUE(SymmetricDubinsSteering::isReversed(p));
    EXPECT_EQ(p.path.word(), "S-");
    EXPECT_NEAR(sym.sample(a, p, 0.5).x, -0.5, 1e-15);
    // Straight ahead stays forward.
    const DubinsPath q = sym.solve(a, Pose2{2, 0, 0});
    EXPECT_FALSE(SymmetricDubinsSteering::isReversed(q));
    EXPECT_EQ(q.path.word(), "S+");
    // Backwards on the left circle: a quarter turn reversed (L-), not three quarters forward.
    const Pose2 g{-1, 1, -kHalfPi};
    EXPECT_NEAR(sym.distance(a, g), kHalfPi, 1e-14);
    EXPECT_EQ(sym.solve(a, g).path.word(), "L-");
    // Coincident poses: the empty path.
    EXPECT_EQ(sym.solve(a, a).path.count, 0u);
    EXPECT_EQ(sym.distance(a, a), 0.0);
    // Without the flag it is DubinsSteering.
    const SymmetricDubinsSteering plain(1.0, false);
    EXPECT_EQ(plain.distance(a, behind), plain.forward().distance(a, behind));
    EXPECT_FALSE(SymmetricDubinsSteering::isReversed(plain.solve(a, behind)));
    EXPECT_THROW(SymmetricDubinsSteering(0.0), std::invalid_argument);
    EXPECT_THROW(sym.solve(a, Pose2{NAN, 0, 0}), std::invalid_argument);
}

TEST(SymmetricDubins, ReversedIsTheSameCurveBackwards)
{
    std::mt19937_64 rng(test::seed(32));
    const SymmetricDubinsSteering sym(1.3);
    for (const PosePair &p : test::randomPairs(rng, test::scaled(2000), 12.0))
    {
        const DubinsPath ba = sym.forward().solve(p.to, p.from);
        const DubinsPath r = SymmetricDubinsSteering::reversed(ba);
        EXPECT_EQ(r.path.count, ba.path.count);
        EXPECT_NEAR(r.length(), ba.length(), kLengthRound * (1.0 + ba.length()));
        EXPECT_NEAR(r.path.reverseLength(), ba.path.forwardLength(), kLengthRound * (1.0 + ba.length()));  // summed in the other order
        const double L = ba.length();
        for (double s : {0.0, 0.2 * L, 0.5 * L, 0.9 * L, L})
            ASSERT_LE(test::poseError(poseAlong(p.from, r.path, s), poseAlong(p.to, ba.path, L - s), 1.3),
                      kRel * test::scale(p, 1.3))
                << where(p) << " s=" << s;
        const DubinsPath rr = SymmetricDubinsSteering::reversed(r);
        for (std::size_t i = 0; i < ba.path.count; ++i)
        {
            EXPECT_EQ(rr.path.segments[i].type, ba.path.segments[i].type);
            EXPECT_EQ(rr.path.segments[i].length, ba.path.segments[i].length);
        }
    }
}

TEST(SymmetricDubins, TriangleInequalityFails)
{
    // isMetricSpace() is false: random triples break d(a, c) ≤ d(a, b) + d(b, c), by whole
    // metres. A forward hop a→b followed by a backward hop b→c has a cusp at b that no
    // single-gear Dubins path between a and c can copy.
    std::mt19937_64 rng(test::seed(33));
    const SymmetricDubinsSteering sym(1.0);
    std::size_t n = test::scaled(100000), broken = 0;
    double worst = 0.0;
    std::string worstCase;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Pose2 a = test::randomPose(rng, 10.0), b = test::randomPose(rng, 10.0), c = test::randomPose(rng, 10.0);
        const double excess = sym.distance(a, c) - sym.distance(a, b) - sym.distance(b, c);
        if (excess > 1e-6)
        {
            ++broken;
            if (excess > worst)
            {
                worst = excess;
                worstCase = "a = " + toString(a) + ", b = " + toString(b) + ", c = " + toString(c);
            }
        }
    }
    std::cout << "[ triangle ] broken on " << broken << " of " << n << " triples, worst by " << worst << " m: "
              << worstCase << "\n";
    EXPECT_GT(broken, 0u);
    EXPECT_GT(worst, 0.5);

    // A known case: m is the end of a 3π/2 left arc from a, b = m + 3 m straight + a
    // quarter left turn = (0, -3, 0). Backwards, m is a quarter turn from a (π/2); the rest
    // is a forward sub-path (3 + π/2); but neither single-gear path joins a and b in less
    // than 9.17 m.
    {
        CarPath lsl;
        lsl.radius = 1.0;
        lsl.count = 3;
        lsl.segments[0] = {SegmentType::Left, 1.5 * kPi};
        lsl.segments[1] = {SegmentType::Straight, 3.0};
        lsl.segments[2] = {SegmentType::Left, 0.5 * kPi};
        const Pose2 a{0, 0, 0};
        const Pose2 b = endPose(a, lsl), m = poseAlong(a, lsl, 1.5 * kPi);
        EXPECT_NEAR(sym.distance(a, m), 0.5 * kPi, 1e-12);
        EXPECT_LE(sym.distance(m, b), 3.0 + 0.5 * kPi + 1e-12);
        EXPECT_GT(sym.distance(a, b), sym.distance(a, m) + sym.distance(m, b) + 3.0);
    }
    EXPECT_FALSE(sym.metric());
    // OMPL says the same of its symmetric space.
    EXPECT_FALSE(ob::DubinsStateSpace(1.0, true).isMetricSpace());
}

TEST(SymmetricDubins, SubPathsAreNotAlwaysChosenPaths)
{
    // geodesic() is false: the midpoint m of the chosen path a→b can be joined to a or b
    // more cheaply the other way round, so d(a, m) + d(m, b) < d(a, b). Measured along the
    // chosen paths of random pairs.
    const SymmetricDubinsSteering sym(1.0);
    std::mt19937_64 rng(test::seed(34));
    std::size_t n = test::scaled(20000), shortcuts = 0, differ = 0;
    double worst = 0.0;
    for (const PosePair &p : test::randomPairs(rng, n, 10.0))
    {
        const DubinsPath ab = sym.solve(p.from, p.to);
        const Pose2 mid = sym.sample(p.from, ab, 0.5);
        const double gap = ab.length() - sym.distance(p.from, mid) - sym.distance(mid, p.to);
        ASSERT_GE(gap, -kRel * test::scale(p, 1.0)) << where(p);  // sub-paths are connections
        if (gap > 1e-6)
            ++shortcuts;
        worst = std::max(worst, gap);
        // OMPL's "continued interpolation" check, interpolate(m, b, ½) = interpolate(a, b, ¾).
        const Pose2 x = sym.sample(mid, sym.solve(mid, p.to), 0.5), y = sym.sample(p.from, ab, 0.75);
        if (test::poseError(x, y, 1.0) > 1e-6)
            ++differ;
    }
    std::cout << "[ midpoint ] d(a,m) + d(m,b) < d(a,b) on " << shortcuts << " of " << n << " pairs (worst by " << worst
              << " m); interpolate(m, b, 1/2) != interpolate(a, b, 3/4) on " << differ << "\n";
    EXPECT_GT(shortcuts, 0u);
    EXPECT_GT(differ, 0u);
    EXPECT_FALSE(sym.geodesic());
    // Forward Dubins keeps both (DubinsSteering_test checks the identity).
    EXPECT_TRUE(SymmetricDubinsSteering(1.0, false).geodesic());
}
TEST(SymmetricDubins, StateSpaceFlagsAndSanityChecks)
{
    for (double rho : {1.0, 0.35, 4.0})
    {
        SCOPED_TRACE(rho);
        auto space = boundedSpace(rho, true, 10.0 * rho);
        const auto &dub = static_cast<const DubinsStateSpace &>(*space);
        EXPECT_TRUE(dub.isSymmetric());
        EXPECT_EQ(dub.turningRadius(), rho);
        EXPECT_TRUE(space->hasSymmetricDistance());
        EXPECT_TRUE(space->hasSymmetricInterpolate());
        EXPECT_FALSE(space->isMetricSpace());
        EXPECT_EQ(space->getType(), ob::STATE_SPACE_SE2);  // cost ≥ Euclidean: the type-id rule
        // The flags OMPL's own symmetric space reports.
        const ob::DubinsStateSpace theirs(rho, true);
        EXPECT_EQ(space->hasSymmetricDistance(), theirs.hasSymmetricDistance());
        EXPECT_EQ(space->hasSymmetricInterpolate(), theirs.hasSymmetricInterpolate());
        EXPECT_EQ(space->isMetricSpace(), theirs.isMetricSpace());
        for (int k = 0; k < 5; ++k)
            EXPECT_NO_THROW(space->sanityChecks());

        auto plain = boundedSpace(rho, false, 10.0 * rho);
        EXPECT_FALSE(static_cast<const DubinsStateSpace &>(*plain).isSymmetric());
        EXPECT_FALSE(plain->hasSymmetricDistance());
        EXPECT_NO_THROW(plain->sanityChecks());
    }
}

TEST(SymmetricDubins, StateSpaceAndValidatorsFollowThePath)
{
    std::mt19937_64 rng(test::seed(35));
    const double rho = 1.5;
    auto space = boundedSpace(rho, true, 15.0);
    const auto &dub = static_cast<const DubinsStateSpace &>(*space);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setMotionValidator(std::make_shared<DubinsMotionValidator>(si));
    si->setup();
    const auto footprint = makeSteeringMotionValidator(si, 0.5);
    ob::ScopedState<ob::SE2StateSpace> a(space), b(space), m(space);
    std::size_t reversed = 0;
    for (const PosePair &p : test::randomPairs(rng, test::scaled(3000), 14.0))
    {
        a->setXY(p.from.x, p.from.y);
        a->setYaw(p.from.theta);
        b->setXY(p.to.x, p.to.y);
        b->setYaw(p.to.theta);
        const double tol = kRel * test::scale(p, rho);
        const DubinsPath path = dub.path(a.get(), b.get());
        reversed += SymmetricDubinsSteering::isReversed(path) ? 1 : 0;
        ASSERT_EQ(space->distance(a.get(), b.get()), dub.steering().distance(p.from, p.to));
        ASSERT_EQ(space->distance(a.get(), b.get()), space->distance(b.get(), a.get()));
        const collision::CarPathTraversal tr(p.from, path.path);
        ASSERT_NEAR(tr.duration(), path.length(), 1e-12 * test::scale(p, rho));
        for (double t : {0.0, 0.3, 0.5, 0.8, 1.0})
        {
            space->interpolate(a.get(), b.get(), t, m.get());
            const Pose2 q = poseOf(m.get());
            ASSERT_LE(test::poseError(q, dub.steering().sample(p.from, path, t), rho), tol) << t;
            ASSERT_LE(test::poseError(q, tr.pose(t * tr.duration()), rho), tol) << t;
        }
        space->interpolate(a.get(), b.get(), 1.0, m.get());
        ASSERT_TRUE(space->equalStates(m.get(), b.get()));
        // The state and the path overloads differ only in how the chord is rounded.
        const long n1 = space->validSegmentCount(a.get(), b.get()), n2 = dub.validSegmentCount(path);
        ASSERT_LE(std::labs(n1 - n2), 1L);
        ASSERT_TRUE(si->checkMotion(a.get(), b.get()));
        ASSERT_TRUE(footprint->checkMotion(a.get(), b.get()));
    }
    EXPECT_GT(reversed, 0u);
}
