// SPDX-License-Identifier: BSD-3-Clause
// validSegmentCount of every steering space against OMPL's own rule: on seeded random and
// structured pairs (U-turns, pure rotations, near pairs, long straights) and several
// longest-valid-segment fractions, our count is never below the count of OMPL's
// DubinsStateSpace / ReedsSheppStateSpace / SE2StateSpace (RealVectorStateSpace for the
// double integrator) with the same bounds and fraction. The turning measures are checked
// against the sampled total variation of the heading.

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <random>
#include <vector>

#include "CarCases.h"
#include "TestSeed.h"
#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

namespace ob = ompl::base;
using namespace kinosteer;

namespace
{
    /// Half width of the square workspace, metres.
    constexpr double kHalfWidth = 20.0;
    /// The fractions tried: OMPL's default 0.01 and the range people set.
    const std::vector<double> kFractions{0.0005, 0.002, 0.01, 0.05, 0.3};

    ob::RealVectorBounds square()
    {
        ob::RealVectorBounds b(2);
        b.setLow(-kHalfWidth);
        b.setHigh(kHalfWidth);
        return b;
    }

    /// The pairs of one run: random ones, CarCases' structured ones, and the motions OMPL's
    /// compound rule checks densely — U-turns (heading reversed, offset 0…4ρ sideways) and
    /// in-place turns — plus long straights.
    std::vector<test::PosePair> pairs(std::mt19937_64 &rng, double rho, std::size_t random, std::size_t perKind)
    {
        std::vector<test::PosePair> out = test::randomPairs(rng, random, kHalfWidth);
        for (auto &p : test::structuredPairs(rng, perKind, rho))
            if (p.kind != "far")
                out.push_back(p);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (std::size_t i = 0; i < perKind; ++i)
        {
            const Pose2 s = test::randomPose(rng, 0.8 * kHalfWidth);
            const double side = unit(rng) < 0.5 ? -1.0 : 1.0;
            out.push_back({s, test::fromLocal(s, Pose2{rho * (unit(rng) - 0.5), side * 4.0 * rho * unit(rng), kPi - 1e-9}),
                           "u-turn"});
            out.push_back({s, test::fromLocal(s, Pose2{1e-6 * unit(rng), 1e-6 * unit(rng), kPi * (2.0 * unit(rng) - 1.0)}),
                           "in-place"});
            out.push_back({s, test::fromLocal(s, Pose2{(unit(rng) < 0.5 ? -1.0 : 1.0) * 1.6 * kHalfWidth * unit(rng),
                                                       1e-9 * unit(rng), 0.0}),
                           "straight"});
        }
        return out;
    }

    /// The length of a car path (metres); −1 for paths that are not car paths.
    template <class P>
    auto carLength(const P &p, int) -> decltype(p.length())
    {
        return p.length();
    }
    template <class P>
    double carLength(const P &, long)
    {
        return -1.0;
    }

    /// For every fraction and pair: ours ≥ theirs; returns how many pairs ours checks more densely.
    template <class Ours>
    void expectNeverFewer(const std::shared_ptr<Ours> &ours, const ob::StateSpacePtr &theirs,
                          const std::vector<test::PosePair> &cases, const char *name)
    {
        ob::ScopedState<ob::SE2StateSpace> a(ours), b(ours), ta(theirs), tb(theirs);
        std::size_t checked = 0, omplLonger = 0;
        unsigned long oursTotal = 0, theirsTotal = 0, uturnOurs = 0, uturnTheirs = 0;
        for (double fraction : kFractions)
        {
            ours->setLongestValidSegmentFraction(fraction);
            theirs->setLongestValidSegmentFraction(fraction);
            ours->setup();
            theirs->setup();
            for (const auto &p : cases)
            {
                setPose(a.get(), p.from);
                setPose(b.get(), p.to);
                setPose(ta.get(), p.from);
                setPose(tb.get(), p.to);
                const unsigned int n = ours->validSegmentCount(a.get(), b.get());
                unsigned int m = theirs->validSegmentCount(ta.get(), tb.get());
                if (m > n)
                {
                    // OMPL 2.0's car spaces count along their own path (factor·⌈distance /
                    // segment⌉; 1.5 counts as SE(2)). Where that path is longer than the
                    // shortest (OMPL's short-straight defect, ≈ 2.414·L), ours is held to
                    // the same rule on the shortest path, the one it checks.
                    const double ourLength = carLength(ours->path(a.get(), b.get()), 0);
                    const double theirLength = theirs->distance(ta.get(), tb.get());
                    if (ourLength >= 0.0 && theirLength > ourLength * (1.0 + 1e-9) + 1e-12)
                    {
                        m = theirs->getValidSegmentCountFactor() *
                            static_cast<unsigned int>(std::ceil(ourLength / theirs->getLongestValidSegmentLength()));
                        ++omplLonger;
                    }
                }
                ASSERT_GE(n, m) << name << " " << p.kind << " fraction " << fraction << " from " << toString(p.from)
                                << " to " << toString(p.to);
                // The path overload (SteeringMotionValidator's) follows the same rule.
                const unsigned int np = ours->validSegmentCount(ours->path(a.get(), b.get()));
                ASSERT_GE(np + 1, m) << name << " " << p.kind << " (path overload) fraction " << fraction;
                ++checked;
                oursTotal += n;
                theirsTotal += m;
                if (p.kind == "u-turn")
                {
                    uturnOurs += n;
                    uturnTheirs += m;
                }
            }
        }
        std::cout << "[ counts   ] " << name << ": " << checked << " pairs, ours " << oursTotal << " checks, OMPL's "
                  << theirsTotal << "; U-turns ours " << uturnOurs << ", OMPL's " << uturnTheirs
                  << "; OMPL's path longer than the shortest (compared by its rule on the shortest) " << omplLonger
                  << "\n";
        EXPECT_GE(checked, 100000u);
    }

    /// Σ|Δθ| over @p samples + 1 equally spaced states of the path (a lower bound of the
    /// total turning that converges to it).
    template <class Space>
    double sampledTurning(const Space &space, const Pose2 &from, const typename Space::Path &path, int samples)
    {
        double total = 0.0;
        Pose2 prev = from;
        for (int k = 1; k <= samples; ++k)
        {
            const Pose2 cur = space.steering().sample(from, path, static_cast<double>(k) / samples);
            total += std::fabs(angleDiff(prev.theta, cur.theta));
            prev = cur;
        }
        return total;
    }

    /// Samples per path of the turning checks.
    constexpr int kTurningSamples = 4000;

    /// turning() against the sampled total variation: never below it, and above it by at
    /// most what sampling can lose — where the turn rate changes sign inside a sample step
    /// (an L–R junction, a cusp, phase 2's φ = π), up to 2·(rate bound)·step each; 6 such
    /// places bound every path here. @p rateBound(path) bounds |dθ/df|.
    template <class Space, class RateBound>
    void expectExactTurning(const Space &space, const std::vector<test::PosePair> &cases, RateBound rateBound)
    {
        for (const auto &p : cases)
        {
            const auto path = space.steering().solve(p.from, p.to);
            const double turning = space.steering().turning(path);
            const double sampled = sampledTurning(space, p.from, path, kTurningSamples);
            const double slack = 12.0 * rateBound(path) / kTurningSamples + 1e-9;
            ASSERT_LE(sampled, turning + 1e-9) << p.kind << " from " << toString(p.from) << " to " << toString(p.to);
            ASSERT_GE(sampled, turning - slack) << p.kind << " from " << toString(p.from) << " to " << toString(p.to);
            ASSERT_GE(turning + 1e-12, std::fabs(angleDiff(p.from.theta, p.to.theta))) << p.kind;
        }
    }
}  // namespace

TEST(ValidSegmentCount, DubinsNeverBelowOmplDubins)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(101));
    const double rho = 2.5;
    auto ours = std::make_shared<DubinsStateSpace>(rho);
    auto theirs = std::make_shared<ob::DubinsStateSpace>(rho);
    ours->setBounds(square());
    theirs->setBounds(square());
    expectNeverFewer(ours, theirs, pairs(rng, rho, 16000, 500), "Dubins");
}

TEST(ValidSegmentCount, ReedsSheppNeverBelowOmplReedsShepp)
{
    std::mt19937_64 rng(test::seed(102));
    const double rho = 2.5;
    for (const ReedsSheppCost cost : {ReedsSheppCost{}, ReedsSheppCost{1.5, 2.0}})
    {
        auto ours = std::make_shared<ReedsSheppStateSpace>(rho, cost);
        auto theirs = std::make_shared<ob::ReedsSheppStateSpace>(rho);
        ours->setBounds(square());
        theirs->setBounds(square());
        expectNeverFewer(ours, theirs, pairs(rng, rho, 16000, 500),
                         cost.isDefault() ? "Reeds-Shepp" : "Reeds-Shepp weighted");
    }
}

TEST(ValidSegmentCount, UnicycleNeverBelowOmplSE2)
{
    std::mt19937_64 rng(test::seed(103));
    auto ours = std::make_shared<UnicycleSinusoidStateSpace>(1.0, 1.0);
    auto theirs = std::make_shared<ob::SE2StateSpace>();
    ours->setBounds(square());
    theirs->setBounds(square());
    expectNeverFewer(ours, theirs, pairs(rng, 1.0, 16000, 500), "Unicycle");
}

TEST(ValidSegmentCount, FactorMultipliesTheCount)
{
    auto ours = std::make_shared<ReedsSheppStateSpace>(1.0);
    ours->setBounds(square());
    ours->setup();
    ob::ScopedState<ob::SE2StateSpace> a(ours), b(ours);
    setPose(a.get(), {0, 0, 0});
    setPose(b.get(), {0, 2, kPi - 1e-9});  // a U-turn: two quarter… half-circle arcs
    const unsigned int n1 = ours->validSegmentCount(a.get(), b.get());
    ours->setValidSegmentCountFactor(3);
    EXPECT_EQ(ours->validSegmentCount(a.get(), b.get()), 3 * n1);
    // The U-turn drives a half circle, Θ = π: ⌈π/(0.01·π)⌉ = 100 checks from the heading
    // (its length π·ρ = π m gives only ⌈π/(0.01·40√2)⌉ = 6).
    EXPECT_GE(n1, 100u);
}

TEST(ValidSegmentCount, CarTurningIsTheTotalArcAngle)
{
    std::mt19937_64 rng(test::seed(104));
    const double rho = 1.3;
    DubinsStateSpace dubins(rho);
    ReedsSheppStateSpace rs(rho);
    const auto cases = pairs(rng, rho, 1000, 100);
    // A car's heading turns at |dθ/ds| ≤ 1/ρ: |dθ/df| ≤ L/ρ.
    expectExactTurning(dubins, cases, [&](const DubinsPath &p) { return p.length() / rho; });
    expectExactTurning(rs, cases, [&](const ReedsSheppPath &p) { return p.length() / rho; });
}

TEST(ValidSegmentCount, UnicycleTurningIsExact)
{
    std::mt19937_64 rng(test::seed(105));
    UnicycleSinusoidStateSpace space(1.0, 1.0);
    // |ω| ≤ ω_max = 1 rad/s: |dθ/df| ≤ T·ω_max.
    expectExactTurning(space, pairs(rng, 1.0, 1000, 100), [](const SinusoidManeuver &p) { return p.duration(); });
}

namespace
{
    template <int D>
    void expectDoubleIntegratorNeverFewer(std::mt19937_64 &rng)
    {
        const auto limits = DoubleIntegratorLimits<D>::box(-10.0, 10.0, 2.0, 1.5);
        auto ours = std::make_shared<DoubleIntegratorStateSpace<D>>(limits, 0.5);
        auto theirs = std::make_shared<ob::RealVectorStateSpace>(2 * D);
        theirs->setBounds(doubleIntegratorBounds(limits));
        using Vector = DoubleIntegratorVector<D>;
        std::uniform_real_distribution<double> pos(-10.0, 10.0), vel(-2.0, 2.0), unit(0.0, 1.0);
        std::vector<std::pair<Vector, Vector>> cases;
        auto random = [&] {
            Vector x;
            for (int i = 0; i < D; ++i)
            {
                x(i) = pos(rng);
                x(D + i) = vel(rng);
            }
            return x;
        };
        for (int i = 0; i < 12000; ++i)
        {
            const Vector a = random();
            cases.emplace_back(a, random());
            // Same position, new velocity (the double integrator's "pure rotation").
            Vector b = a;
            b.template tail<D>() = random().template tail<D>();
            cases.emplace_back(a, b);
            // Near pair.
            Vector c = a;
            for (int k = 0; k < 2 * D; ++k)
                c(k) += 1e-6 * (unit(rng) - 0.5);
            cases.emplace_back(a, c);
            // Long rest-to-rest straight along axis 0.
            Vector s = Vector::Zero(), e = Vector::Zero();
            s(0) = -9.9 * unit(rng);
            e(0) = 9.9 * unit(rng);
            cases.emplace_back(s, e);
        }
        ob::State *sa = ours->allocState(), *sb = ours->allocState();
        ob::State *ta = theirs->allocState(), *tb = theirs->allocState();
        std::size_t checked = 0;
        for (double fraction : kFractions)
        {
            ours->setLongestValidSegmentFraction(fraction);
            theirs->setLongestValidSegmentFraction(fraction);
            ours->setup();
            theirs->setup();
            for (const auto &[a, b] : cases)
            {
                DoubleIntegratorStateSpace<D>::setVector(sa, a);
                DoubleIntegratorStateSpace<D>::setVector(sb, b);
                DoubleIntegratorStateSpace<D>::setVector(ta, a);
                DoubleIntegratorStateSpace<D>::setVector(tb, b);
                // Every pair has its optimal connection (solve() never throws for distinct
                // finite states; FixedFinalStateProperty_test holds it to that).
                const unsigned int n = ours->validSegmentCount(sa, sb);
                ASSERT_GE(n, theirs->validSegmentCount(ta, tb))
                    << D << " axes, fraction " << fraction << ", from " << a.transpose() << " to " << b.transpose();
                ++checked;
            }
        }
        ours->freeState(sa);
        ours->freeState(sb);
        theirs->freeState(ta);
        theirs->freeState(tb);
        std::cout << "[ counts   ] double integrator, " << D << " axes: " << checked << " pairs\n";
        EXPECT_GE(checked, 100000u);
    }
}  // namespace

TEST(ValidSegmentCount, DoubleIntegratorNeverBelowOmplRealVector)
{
    std::mt19937_64 rng(test::seed(106));
    expectDoubleIntegratorNeverFewer<1>(rng);
    expectDoubleIntegratorNeverFewer<2>(rng);
}
