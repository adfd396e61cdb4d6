// SPDX-License-Identifier: BSD-3-Clause
// Informed sampling on the steering spaces (SteeringInformedSampler.h): admissibility of the
// lower bounds on random pairs and chains, uniformity and reach of the sampler against
// rejection-filtered uniform samples, the measure bound, the type-id rule of the drop-in case,
// and OMPL's informed planners (BIT*, ABIT*, AIT*, InformedRRT*, SORRT*, RRT* with informed
// sampling) on every space with SteeringPathLengthObjective and with OMPL's default objective.

#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "TestSeed.h"
#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/LqrDoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/SteeringInformedSampler.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

using namespace kinosteer;
namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL 1.5.2's OrderedInfSampler (RRT* with informed and ordered sampling) never frees the
// states of its batches: suppressed here, where RRT* runs it; Kinosteer's code has none
// suppressed. Full stacks are needed to match the suppression.
extern "C" const char *__lsan_default_suppressions() { return "leak:ompl::base::OrderedInfSampler::createBatch\n"; }
extern "C" const char *__asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace
{
    /// OMPL's samplers derive their seeds from one global seed, effective only before the first
    /// RNG exists: set at static initialisation (the value kinosteer::test::seed(1100) records).
    const std::uint64_t kOmplSeed = [] {
        std::uint64_t s = 1100;
        if (const char *env = std::getenv("KINOSTEER_TEST_SEED"))
            s = std::strtoull(env, nullptr, 10);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(s == 0 ? 1 : s));
        return s;
    }();

    /// Random pairs (and chains) per space in the admissibility tests.
    constexpr std::size_t kAdmissibilityPairs = 100000;
    /// Two-sample binomial test per cell of the uniformity check: |f_sampler − f_uniform| ≤
    /// kSigmas standard deviations (per-cell false alarm ≈ 6e-7 at 5σ, seeds are fixed anyway).
    constexpr double kSigmas = 5.0;
    /// Samples drawn from the informed sampler, and uniform samples filtered by h < c.
    constexpr std::size_t kSamplerDraws = 20000;
    constexpr std::size_t kUniformDraws = 200000;
    /// Planning: at least this long (so informed sampling runs after the first solution), at
    /// most kMaxPlanningTime (only reached when no exact solution is found), seconds.
    constexpr double kMinPlanningTime = 0.3;
    constexpr double kMaxPlanningTime = 10.0;

    constexpr double kBox = 10.0;  ///< the planning box is [0, kBox]² in position

    // ---------------------------------------------------------------- spaces

    struct SpaceCase
    {
        std::string name;
        std::function<ob::StateSpacePtr()> make;
    };

    ob::StateSpacePtr se2Bounded(const std::shared_ptr<ob::SE2StateSpace> &space)
    {
        ob::RealVectorBounds b(2);
        b.setLow(0.0);
        b.setHigh(kBox);
        space->setBounds(b);
        space->setup();
        return space;
    }

    DoubleIntegratorLimits<2> boxLimits2() { return DoubleIntegratorLimits<2>::box(0.0, kBox, 2.0, 1.5); }

    template <int D>
    ob::StateSpacePtr doubleIntegrator(double r)
    {
        auto space = std::make_shared<DoubleIntegratorStateSpace<D>>(DoubleIntegratorLimits<D>::box(0.0, kBox, 2.0, 1.5), r);
        space->setup();
        return space;
    }

    ob::StateSpacePtr lqrDoubleIntegrator()
    {
        auto space = std::make_shared<LqrDoubleIntegratorStateSpace<2>>(LqrSteering<2>::withWeights(boxLimits2()));
        space->setup();
        return space;
    }

    const SpaceCase kDubins{"Dubins", [] { return se2Bounded(std::make_shared<DubinsStateSpace>(1.0)); }};
    const SpaceCase kReedsShepp{"ReedsShepp", [] { return se2Bounded(std::make_shared<ReedsSheppStateSpace>(1.0)); }};
    const SpaceCase kReedsSheppCheapReverse{"ReedsShepp_w0.5_cusp1", [] {
                                                return se2Bounded(std::make_shared<ReedsSheppStateSpace>(
                                                    1.0, ReedsSheppCost{0.5, 1.0}));
                                            }};
    const SpaceCase kReedsSheppDearReverse{"ReedsShepp_w2_cusp0.5", [] {
                                               return se2Bounded(std::make_shared<ReedsSheppStateSpace>(
                                                   1.0, ReedsSheppCost{2.0, 0.5}));
                                           }};
    const SpaceCase kReedsSheppFreeReverse{"ReedsShepp_w0", [] {
                                               return se2Bounded(std::make_shared<ReedsSheppStateSpace>(
                                                   1.0, ReedsSheppCost{0.0, 0.0}));
                                           }};
    const SpaceCase kUnicycle{"Unicycle_v1_w1", [] { return se2Bounded(std::make_shared<UnicycleSinusoidStateSpace>(1.0, 1.0)); }};
    const SpaceCase kFastUnicycle{"Unicycle_v2_w1.5",
                                  [] { return se2Bounded(std::make_shared<UnicycleSinusoidStateSpace>(2.0, 1.5)); }};
    const SpaceCase kDoubleIntegrator1{"DoubleIntegrator1D", [] { return doubleIntegrator<1>(1.0); }};
    const SpaceCase kDoubleIntegrator2{"DoubleIntegrator2D", [] { return doubleIntegrator<2>(1.0); }};
    const SpaceCase kDoubleIntegrator3{"DoubleIntegrator3D_r0.3", [] { return doubleIntegrator<3>(0.3); }};
    const SpaceCase kLqr{"LqrDoubleIntegrator2D", [] { return lqrDoubleIntegrator(); }};

    const std::vector<SpaceCase> kSupported{kDubins,   kReedsShepp,   kReedsSheppCheapReverse, kReedsSheppDearReverse,
                                            kReedsSheppFreeReverse, kUnicycle, kFastUnicycle,
                                            kDoubleIntegrator1, kDoubleIntegrator2, kDoubleIntegrator3};

    bool isPlanar(const ob::StateSpacePtr &space) { return space->isCompound(); }

    /// A state at position (x, y) with heading θ (SE(2)) or at rest (double integrator).
    void setState(const ob::StateSpacePtr &space, ob::State *s, double x, double y, double theta)
    {
        if (isPlanar(space))
        {
            setPose(s, Pose2{x, y, theta});
            return;
        }
        auto *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        const unsigned int d = space->getDimension() / 2;
        for (unsigned int i = 0; i < 2 * d; ++i)
            v[i] = 0.0;
        v[0] = x;
        if (d > 1)
            v[1] = y;
        if (d > 2)
            v[2] = 0.5 * (x + y);
    }

    double positionDistance(const ob::StateSpacePtr &space, const ob::State *a, const ob::State *b)
    {
        if (isPlanar(space))
        {
            const Pose2 pa = poseOf(a), pb = poseOf(b);
            return std::hypot(pb.x - pa.x, pb.y - pa.y);
        }
        const auto *va = a->as<ob::RealVectorStateSpace::StateType>()->values;
        const auto *vb = b->as<ob::RealVectorStateSpace::StateType>()->values;
        double s = 0.0;
        for (unsigned int i = 0; i < space->getDimension(); ++i)  // all of R^n, as OMPL's sampler
            s += (vb[i] - va[i]) * (vb[i] - va[i]);
        return std::sqrt(s);
    }

    // ---------------------------------------------------------------- problems

    struct Problem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<SteeringPathLengthObjective> objective;
    };

    /// A problem on @p space with the given starts and goals (x, y, θ); one goal gives a
    /// GoalState, several a GoalStates.
    Problem makeProblem(const ob::StateSpacePtr &space, const std::vector<std::array<double, 3>> &starts,
                        const std::vector<std::array<double, 3>> &goals)
    {
        Problem p;
        p.si = std::make_shared<ob::SpaceInformation>(space);
        p.si->setStateValidityChecker([si = p.si.get()](const ob::State *s) { return si->satisfiesBounds(s); });
        p.si->setup();
        p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
        ob::ScopedState<> s(space);
        for (const auto &st : starts)
        {
            setState(space, s.get(), st[0], st[1], st[2]);
            p.pdef->addStartState(s);
        }
        if (goals.size() == 1)
        {
            setState(space, s.get(), goals[0][0], goals[0][1], goals[0][2]);
            p.pdef->setGoalState(s, 1e-9);
        }
        else
        {
            auto g = std::make_shared<ob::GoalStates>(p.si);
            for (const auto &gl : goals)
            {
                setState(space, s.get(), gl[0], gl[1], gl[2]);
                g->addState(s);
            }
            g->setThreshold(1e-9);
            p.pdef->setGoal(g);
        }
        p.objective = std::make_shared<SteeringPathLengthObjective>(p.si);
        p.pdef->setOptimizationObjective(p.objective);
        return p;
    }
}  // namespace

// ==================================================================== (a) admissibility

TEST(InformedSampling, SupportedSpacesAndReasons)
{
    for (const auto &c : kSupported)
        EXPECT_FALSE(informedSamplingUnsupported(*c.make())) << c.name;
    const auto reason = informedSamplingUnsupported(*kLqr.make());
    ASSERT_TRUE(reason);
    EXPECT_NE(reason->find("squared norm"), std::string::npos) << *reason;
    EXPECT_THROW(SteeringLowerBound{kLqr.make()}, ompl::Exception);
    // A space that is not Kinosteer's: OMPL's own sampler decides (R^n is accepted).
    EXPECT_FALSE(informedSamplingUnsupported(ob::RealVectorStateSpace(3)));
    EXPECT_THROW(SteeringLowerBound{std::make_shared<ob::RealVectorStateSpace>(3)}, ompl::Exception);
}

/// lb(a, b) ≤ d(a, b) on random pairs; on chains a → m → b (m random, and m on the connection,
/// the tight case of the optimal steerings): lb(a, b) ≤ d(a, m) + d(m, b), the heuristic
/// h = lb(a, m) + lb(m, b) ≤ d(a, m) + d(m, b), and the consistency lb(a, b) ≤ lb(a, m) + d(m, b)
/// that makes the goal threshold admissible; and lb(a, a) = 0.
TEST(InformedSampling, LowerBoundsAdmitEveryChain)
{
    const std::size_t n = test::scaled(kAdmissibilityPairs);
    EXPECT_EQ(test::seed(1100), kOmplSeed);
    for (const auto &c : kSupported)
    {
        SCOPED_TRACE(c.name);
        const auto space = c.make();
        const SteeringLowerBound lb(space);
        auto sampler = space->allocStateSampler();
        ob::ScopedState<> a(space), b(space), m(space), onPath(space);
        ompl::RNG rng;
        std::size_t bad = 0, badChain = 0, badPath = 0, badHeuristic = 0, badConsistency = 0;
        double worst = 0.0, tightness = 0.0;
        std::size_t positive = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            sampler->sampleUniform(a.get());
            sampler->sampleUniform(b.get());
            sampler->sampleUniform(m.get());
            const double dab = space->distance(a.get(), b.get());
            const double lab = lb(a.get(), b.get());
            ASSERT_GE(lab, 0.0);
            ASSERT_EQ(lb(a.get(), a.get()), 0.0);
            if (lab > dab)
            {
                ++bad;
                worst = std::max(worst, lab - dab);
            }
            if (dab > 0.0)
            {
                tightness += lab / dab;
                ++positive;
            }
            const double dam = space->distance(a.get(), m.get()), dmb = space->distance(m.get(), b.get());
            badChain += lab > dam + dmb;
            badHeuristic += lb(a.get(), m.get()) + lb(m.get(), b.get()) > dam + dmb;
            badConsistency += lab > lb(a.get(), m.get()) + dmb;
            space->interpolate(a.get(), b.get(), rng.uniform01(), onPath.get());
            const double dap = space->distance(a.get(), onPath.get()), dpb = space->distance(onPath.get(), b.get());
            badPath += lab > dap + dpb;
            badHeuristic += lb(a.get(), onPath.get()) + lb(onPath.get(), b.get()) > dap + dpb;
        }
        EXPECT_EQ(bad, 0u) << "lb above the distance by up to " << worst;
        EXPECT_EQ(badChain, 0u);
        EXPECT_EQ(badPath, 0u) << "a chain through the connection's own states beats lb";
        EXPECT_EQ(badHeuristic, 0u);
        EXPECT_EQ(badConsistency, 0u);
        std::cout << "[ info     ] " << c.name << ": mean lb/d = " << tightness / static_cast<double>(positive)
                  << " over the " << positive << " pairs with d > 0 ("
                  << lb.description() << ")\n";
    }
}

/// A pair where FixedFinalStateSteering's quartic solver once missed the positive root (the
/// linear coefficient is ~1e-8 of the others): the bound stays below c(τ) = τ + r·E(τ) for
/// every duration τ, and below the solver's optimum.
TEST(InformedSampling, DoubleIntegratorBoundSurvivesAQuarticMiss)
{
    const auto space = kDoubleIntegrator2.make();
    const auto &di = *space->as<DoubleIntegratorStateSpace<2>>();
    ob::ScopedState<> a(space), b(space);
    const double x[4] = {0x1.2c77cc529580fp+2, 0x1.660b2bf834f4ap+2, 0x1.b245b742d6cp-3, -0x1.ba63a2f04a17ap+0};
    for (int i = 0; i < 4; ++i)
        a[i] = x[i];
    setState(space, b.get(), 8.0, 6.0, 0.0);
    const SteeringLowerBound lb(space);
    const double bound = lb(a.get(), b.get());
    EXPECT_GT(bound, 0.0);
    const auto va = DoubleIntegratorStateSpace<2>::vectorOf(a.get()), vb = DoubleIntegratorStateSpace<2>::vectorOf(b.get());
    double best = std::numeric_limits<double>::infinity();
    for (double tau = 0.01; tau < 100.0; tau *= 1.001)
        best = std::min(best, di.steering().costForDuration(va, vb, tau));
    EXPECT_LE(bound, best);
    // The solver finds the root (FixedFinalStateProperty_test's regression pair): the bound is
    // below c* itself, and c* is the grid's minimum to the grid's resolution.
    const double exact = space->distance(a.get(), b.get());
    EXPECT_LE(bound, exact);
    EXPECT_LE(exact, best);
}

/// Longer chains a → m₁ → m₂ → m₃ → b with each mₖ near the straight line: the cheapest way
/// for a chain of non-optimal connections (unicycle) to undercut a bound.
TEST(InformedSampling, LowerBoundsAdmitLongChains)
{
    const std::size_t n = test::scaled(kAdmissibilityPairs / 5);
    for (const auto &c : kSupported)
    {
        SCOPED_TRACE(c.name);
        const auto space = c.make();
        const SteeringLowerBound lb(space);
        auto sampler = space->allocStateSampler();
        std::vector<ob::ScopedState<>> x(5, ob::ScopedState<>(space));
        ompl::RNG rng;
        std::size_t bad = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            sampler->sampleUniform(x[0].get());
            sampler->sampleUniform(x[4].get());
            for (int k = 1; k < 4; ++k)
            {
                space->interpolate(x[0].get(), x[4].get(), k / 4.0, x[k].get());
                space->enforceBounds(x[k].get());  // the connection may leave the box
                sampler->sampleUniformNear(x[k].get(), x[k].get(), 0.3);
            }
            double chain = 0.0;
            for (int k = 0; k < 4; ++k)
                chain += space->distance(x[k].get(), x[k + 1].get());
            bad += lb(x[0].get(), x[4].get()) > chain;
            bad += lb(x[0].get(), x[2].get()) + lb(x[2].get(), x[4].get()) > chain;
        }
        EXPECT_EQ(bad, 0u);
    }
}

/// The drop-in rule: a Kinosteer space reports STATE_SPACE_SE2 exactly when every connection
/// costs at least the Euclidean position distance (then d ≥ ‖Δp‖ on random pairs), and keeps a
/// Kinosteer id otherwise (then a witness pair costs less than ‖Δp‖, and the reason says so).
TEST(InformedSampling, TypeIdsFollowTheEuclideanBound)
{
    /// A pair (a, b) that costs less than its Euclidean distance, on the spaces that keep a
    /// Kinosteer id: a straight reverse move (cheap reverse), a straight move at 2 m/s (fast
    /// unicycle), coasting at 2 m/s (double integrator), a short move (LQR's squared norm).
    using Witness = std::function<void(const ob::StateSpacePtr &, ob::State *, ob::State *)>;
    const Witness reverseMove = [](const ob::StateSpacePtr &sp, ob::State *a, ob::State *b) {
        setState(sp, a, 6.0, 5.0, 0.0);
        setState(sp, b, 2.0, 5.0, 0.0);
    };
    const Witness forwardMove = [](const ob::StateSpacePtr &sp, ob::State *a, ob::State *b) {
        setState(sp, a, 2.0, 5.0, 0.0);
        setState(sp, b, 6.0, 5.0, 0.0);
    };
    const Witness coasting = [](const ob::StateSpacePtr &sp, ob::State *a, ob::State *b) {
        setState(sp, a, 2.0, 5.0, 0.0);
        setState(sp, b, 6.0, 5.0, 0.0);
        a->as<ob::RealVectorStateSpace::StateType>()->values[2] = 2.0;
        b->as<ob::RealVectorStateSpace::StateType>()->values[2] = 2.0;
    };
    const Witness shortMove = [](const ob::StateSpacePtr &sp, ob::State *a, ob::State *b) {
        setState(sp, a, 2.0, 5.0, 0.0);
        setState(sp, b, 2.1, 5.0, 0.0);
    };
    struct Expect
    {
        SpaceCase space;
        bool se2;
        Witness witness;  ///< only where the space is not SE(2) to OMPL
    };
    const std::vector<Expect> cases{{kDubins, true, {}},
                                    {kReedsShepp, true, {}},
                                    {kReedsSheppDearReverse, true, {}},
                                    {kUnicycle, true, {}},
                                    {kReedsSheppCheapReverse, false, reverseMove},
                                    {kReedsSheppFreeReverse, false, reverseMove},
                                    {kFastUnicycle, false, forwardMove},
                                    {kDoubleIntegrator2, false, coasting},
                                    {kLqr, false, shortMove}};
    const std::size_t n = test::scaled(kAdmissibilityPairs);
    for (const auto &e : cases)
    {
        SCOPED_TRACE(e.space.name);
        const auto space = e.space.make();
        const auto reason = informedSamplingUnsupportedWithDefaultObjective(*space);
        EXPECT_EQ(space->getType() == ob::STATE_SPACE_SE2, e.se2);
        EXPECT_EQ(!reason, e.se2) << (reason ? *reason : "");
        ob::ScopedState<> a(space), b(space);
        if (!e.se2)
        {
            EXPECT_GT(space->getType(), ob::STATE_SPACE_TYPE_COUNT);
            e.witness(space, a.get(), b.get());
            EXPECT_LT(space->distance(a.get(), b.get()), positionDistance(space, a.get(), b.get()));
            continue;
        }
        auto sampler = space->allocStateSampler();
        std::size_t below = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            sampler->sampleUniform(a.get());
            sampler->sampleUniform(b.get());
            below += space->distance(a.get(), b.get()) < positionDistance(space, a.get(), b.get());
        }
        EXPECT_EQ(below, 0u) << "a connection cheaper than its Euclidean distance";
    }
}

// ==================================================================== (b, c) the sampler

namespace
{
    struct SamplerCase
    {
        SpaceCase space;
        std::vector<std::array<double, 3>> starts, goals;
        double costFactor;  ///< c = costFactor · min over pairs of lb(s, g) (+ an offset if lb = 0)
    };

    /// Index of the cell of @p s in a grid of @p bins per coordinate over the bounds.
    std::size_t cellOf(const ob::StateSpacePtr &space, const ob::State *s, unsigned int bins)
    {
        std::vector<double> r;
        space->copyToReals(r, s);
        std::vector<double> lo(r.size()), hi(r.size());
        if (isPlanar(space))
        {
            lo = {0.0, 0.0, -kPi};
            hi = {kBox, kBox, kPi};
        }
        else
        {
            const auto &b = space->as<ob::RealVectorStateSpace>()->getBounds();
            lo = b.low;
            hi = b.high;
        }
        std::size_t cell = 0;
        for (std::size_t i = 0; i < r.size(); ++i)
        {
            const auto k = static_cast<std::size_t>(
                std::clamp(std::floor((r[i] - lo[i]) / (hi[i] - lo[i]) * bins), 0.0, bins - 1.0));
            cell = cell * bins + k;
        }
        return cell;
    }

    void checkSampler(const SamplerCase &c)
    {
        SCOPED_TRACE(c.space.name + " with " + std::to_string(c.starts.size()) + " start(s), " +
                     std::to_string(c.goals.size()) + " goal(s)");
        const auto space = c.space.make();
        const Problem p = makeProblem(space, c.starts, c.goals);
        auto base = p.objective->allocInformedStateSampler(p.pdef, 1000000);
        auto *sampler = dynamic_cast<SteeringInformedSampler *>(base.get());
        ASSERT_NE(sampler, nullptr);
        const SteeringLowerBound &lb = sampler->lowerBound();

        double minPair = std::numeric_limits<double>::infinity();
        for (unsigned int i = 0; i < p.pdef->getStartStateCount(); ++i)
        {
            const ob::State *s = p.pdef->getStartState(i);
            const auto *gs = dynamic_cast<const ob::GoalState *>(p.pdef->getGoal().get());
            if (gs)
                minPair = std::min(minPair, lb(s, gs->getState()));
            else
            {
                const auto *gss = p.pdef->getGoal()->as<ob::GoalStates>();
                for (unsigned int j = 0; j < gss->getStateCount(); ++j)
                    minPair = std::min(minPair, lb(s, gss->getState(j)));
            }
        }
        const double cost = minPair > 0.0 ? c.costFactor * minPair : c.costFactor;
        const ob::Cost maxCost(cost);
        const double spaceMeasure = space->getMeasure();

        // The heuristic the sampler uses is the objective's: motionCostHeuristic + costToGo.
        ob::ScopedState<> x(space);
        auto uniform = space->allocStateSampler();
        for (int i = 0; i < 100; ++i)
        {
            uniform->sampleUniform(x.get());
            double fromStart = std::numeric_limits<double>::infinity();
            for (unsigned int k = 0; k < p.pdef->getStartStateCount(); ++k)
                fromStart = std::min(fromStart,
                                     p.objective->motionCostHeuristic(p.pdef->getStartState(k), x.get()).value());
            const double h = fromStart + p.objective->costToGo(x.get(), p.pdef->getGoal().get()).value();
            ASSERT_NEAR(sampler->heuristicSolnCost(x.get()).value(), h, 1e-9 * (1.0 + h));
        }

        // Uniform samples filtered by h < c: the reference distribution and the measure estimate.
        const unsigned int bins = isPlanar(space) ? 4 : (space->getDimension() == 2 ? 8 : (space->getDimension() == 4 ? 3 : 2));
        std::size_t cells = 1;
        for (unsigned int i = 0; i < space->getDimension(); ++i)
            cells *= bins;
        std::vector<double> uniformCount(cells, 0.0), samplerCount(cells, 0.0);
        std::size_t accepted = 0;
        for (std::size_t i = 0; i < kUniformDraws; ++i)
        {
            uniform->sampleUniform(x.get());
            if (sampler->heuristicSolnCost(x.get()).value() < cost)
            {
                ++accepted;
                uniformCount[cellOf(space, x.get(), bins)] += 1.0;
            }
        }
        const double fraction = static_cast<double>(accepted) / kUniformDraws;
        ASSERT_GT(accepted, 2000u) << "the case must have an informed set worth testing";
        ASSERT_LT(fraction, 0.9) << "the case must have an informed set smaller than the space";

        // (b) Every sample has h < c and lies in the bounds.
        std::size_t got = 0, failedCalls = 0;
        while (got < kSamplerDraws && failedCalls < 10 * kSamplerDraws)
        {
            if (!sampler->sampleUniform(x.get(), maxCost))
            {
                ++failedCalls;
                continue;
            }
            const double h = sampler->heuristicSolnCost(x.get()).value();
            ASSERT_LT(h, cost);
            ASSERT_TRUE(space->satisfiesBounds(x.get()));
            samplerCount[cellOf(space, x.get(), bins)] += 1.0;
            ++got;
        }
        ASSERT_EQ(got, kSamplerDraws) << failedCalls << " failed calls";

        // (b) Uniform on X_c: each cell's share matches the filtered uniform share.
        std::size_t mismatches = 0, unreached = 0;
        for (std::size_t k = 0; k < cells; ++k)
        {
            const double fs = samplerCount[k] / got, fu = uniformCount[k] / accepted;
            const double pooled = (samplerCount[k] + uniformCount[k]) / (got + accepted);
            const double sd = std::sqrt(pooled * (1.0 - pooled) * (1.0 / got + 1.0 / accepted));
            if (std::fabs(fs - fu) > kSigmas * sd + 1e-12)
            {
                ++mismatches;
                ADD_FAILURE() << "cell " << k << ": sampler " << fs << ", uniform-filtered " << fu << " (sd " << sd << ")";
            }
            unreached += uniformCount[k] >= 20.0 && samplerCount[k] == 0.0;
        }
        EXPECT_EQ(mismatches, 0u);
        EXPECT_EQ(unreached, 0u) << "cells of X_c the sampler never reaches";

        // (c) The measure is an upper bound of |X_c ∩ bounds| and at most the space's.
        const double estimate = fraction * spaceMeasure;
        const double estimateSd = spaceMeasure * std::sqrt(fraction * (1.0 - fraction) / kUniformDraws);
        const double bound = sampler->getInformedMeasure(maxCost);
        EXPECT_TRUE(sampler->hasInformedMeasure());
        EXPECT_LE(estimate - kSigmas * estimateSd, bound);
        EXPECT_LE(bound, spaceMeasure);
        EXPECT_EQ(sampler->getInformedMeasure(ob::Cost(std::numeric_limits<double>::infinity())), spaceMeasure);
        EXPECT_GE(sampler->getInformedMeasure(ob::Cost(0.5 * cost), maxCost), estimate - kSigmas * estimateSd);
        std::cout << "[ info     ] " << c.space.name << ": |X_c| / |space| = " << fraction << ", bound / estimate = "
                  << bound / estimate << ", failed calls " << failedCalls << "\n";
        if (minPair > 0.0)
        {
            const ob::Cost below(minPair * (1.0 - 1e-6));
            EXPECT_EQ(sampler->getInformedMeasure(below), 0.0);
            EXPECT_FALSE(sampler->sampleUniform(x.get(), below));
            EXPECT_TRUE(space->satisfiesBounds(x.get())) << "a failed call leaves a valid state";
        }

        // The shell [c₁, c): every sample in it.
        const double c1 = 0.5 * (minPair + cost);
        std::size_t inShell = 0;
        for (int i = 0; i < 2000; ++i)
            if (sampler->sampleUniform(x.get(), ob::Cost(c1), maxCost))
            {
                const double h = sampler->heuristicSolnCost(x.get()).value();
                ASSERT_GE(h, c1);
                ASSERT_LT(h, cost);
                ++inShell;
            }
        EXPECT_GT(inShell, 0u);
    }
}  // namespace

TEST(InformedSampling, SamplerIsUniformOnTheInformedSet)
{
    EXPECT_EQ(test::seed(1100), kOmplSeed);
    const std::vector<std::array<double, 3>> start{{2.0, 3.0, 0.3}}, goal{{8.0, 6.0, 2.0}};
    const std::vector<SamplerCase> cases{
        {kDubins, start, goal, 1.3},
        {kReedsShepp, start, goal, 1.3},
        {kReedsSheppCheapReverse, start, goal, 1.5},
        {kReedsSheppDearReverse, start, goal, 1.3},
        {kReedsSheppFreeReverse, start, goal, 3.0},  // lb = 0: X_c is the whole space
        {kUnicycle, start, goal, 1.3},
        {kFastUnicycle, start, goal, 1.6},
        {kDoubleIntegrator1, {{2.0, 0.0, 0.0}}, {{8.0, 0.0, 0.0}}, 1.1},
        {kDoubleIntegrator2, start, goal, 1.15},
        {kDoubleIntegrator3, start, goal, 1.5},
        // Several starts and goals: a union of overlapping regions.
        {kDubins, {{2.0, 3.0, 0.3}, {3.0, 2.0, -1.0}}, {{8.0, 6.0, 2.0}, {7.0, 8.0, 0.0}}, 1.3},
        {kUnicycle, {{2.0, 3.0, 0.3}}, {{8.0, 6.0, 2.0}, {6.0, 8.0, -2.5}}, 1.3},
        {kDoubleIntegrator2, {{2.0, 3.0, 0.0}, {3.0, 2.0, 0.0}}, {{8.0, 6.0, 0.0}}, 1.15},
    };
    for (const auto &c : cases)
    {
        if (c.space.name == kReedsSheppFreeReverse.name)
            continue;  // checked below: X_c is everything, the uniformity test has nothing to compare
        checkSampler(c);
    }
    // w_rev = 0: lb ≡ 0, every state is informed, the measure is the space's.
    const auto space = kReedsSheppFreeReverse.make();
    const Problem p = makeProblem(space, start, goal);
    auto sampler = p.objective->allocInformedStateSampler(p.pdef, 100);
    ob::ScopedState<> x(space);
    EXPECT_TRUE(sampler->sampleUniform(x.get(), ob::Cost(1.0)));
    EXPECT_EQ(sampler->getInformedMeasure(ob::Cost(1.0)), space->getMeasure());
}

// ==================================================================== (d) planners

namespace
{
    /// Counts the informed sampler's calls with a finite cost (those after a first solution).
    struct Counters
    {
        std::atomic<std::size_t> allocations{0}, finiteCalls{0};
    };

    class CountingSampler : public ob::InformedSampler
    {
    public:
        CountingSampler(const ob::ProblemDefinitionPtr &pdef, unsigned int n, ob::InformedSamplerPtr inner,
                        std::shared_ptr<Counters> counters)
          : ob::InformedSampler(pdef, n), inner_(std::move(inner)), counters_(std::move(counters))
        {
        }
        bool sampleUniform(ob::State *s, const ob::Cost &maxCost) override
        {
            counters_->finiteCalls += std::isfinite(maxCost.value());
            return inner_->sampleUniform(s, maxCost);
        }
        bool sampleUniform(ob::State *s, const ob::Cost &minCost, const ob::Cost &maxCost) override
        {
            counters_->finiteCalls += std::isfinite(maxCost.value());
            return inner_->sampleUniform(s, minCost, maxCost);
        }
        bool hasInformedMeasure() const override { return inner_->hasInformedMeasure(); }
        double getInformedMeasure(const ob::Cost &c) const override { return inner_->getInformedMeasure(c); }
        double getInformedMeasure(const ob::Cost &a, const ob::Cost &b) const override
        {
            return inner_->getInformedMeasure(a, b);
        }
        ob::Cost heuristicSolnCost(const ob::State *s) const override { return inner_->heuristicSolnCost(s); }

    private:
        ob::InformedSamplerPtr inner_;
        std::shared_ptr<Counters> counters_;
    };

    class CountingObjective : public SteeringPathLengthObjective
    {
    public:
        CountingObjective(const ob::SpaceInformationPtr &si, std::shared_ptr<Counters> counters)
          : SteeringPathLengthObjective(si), counters_(std::move(counters))
        {
        }
        ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr &pdef,
                                                         unsigned int n) const override
        {
            auto inner = SteeringPathLengthObjective::allocInformedStateSampler(pdef, n);
            if (!std::dynamic_pointer_cast<SteeringInformedSampler>(inner))
                throw std::logic_error("SteeringPathLengthObjective did not give a SteeringInformedSampler");
            ++counters_->allocations;
            return std::make_shared<CountingSampler>(pdef, n, inner, counters_);
        }

    private:
        std::shared_ptr<Counters> counters_;
    };

    struct PlannerCase
    {
        std::string name;
        std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)> make;
    };

    const std::vector<PlannerCase> kPlanners{
        {"BITstar", [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::BITstar>(si); }},
        {"ABITstar", [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::ABITstar>(si); }},
        {"AITstar", [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::AITstar>(si); }},
        {"InformedRRTstar", [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::InformedRRTstar>(si); }},
        {"SORRTstar", [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::SORRTstar>(si); }},
        {"RRTstar+informed",
         [](const ob::SpaceInformationPtr &si) {
             auto p = std::make_shared<og::RRTstar>(si);
             // OMPL 1.5.2's name of the use-informed-sampling switch (setInformedSampling).
             if (!p->params().setParam("informed_sampling", "1"))
                 throw std::logic_error("RRTstar has no parameter informed_sampling");
             return p;
         }},
    };

    enum class Objective
    {
        Steering,
        OmplDefault
    };

    /// The planner's best exact solution cost from its progress properties (BIT*, ABIT*, AIT*
    /// and RRT* publish their solution to the problem definition only when solve() returns);
    /// NaN when it has none of those properties.
    double bestCostOf(const ob::Planner &planner)
    {
        const auto &props = planner.getPlannerProgressProperties();
        for (const char *key : {"best cost DOUBLE", "best cost REAL"})
        {
            const auto it = props.find(key);
            if (it != props.end())
                return std::stod(it->second());
        }
        return std::numeric_limits<double>::quiet_NaN();
    }

    /// Sets up the planning problem in the obstacle-free box: bounds as the only validity
    /// check, the double integrator's limits in its motion validator.
    ob::SpaceInformationPtr planningSpaceInformation(const ob::StateSpacePtr &space)
    {
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([s = si.get()](const ob::State *x) { return s->satisfiesBounds(x); });
        if (dynamic_cast<DoubleIntegratorStateSpace<2> *>(space.get()))
            si->setMotionValidator(std::make_shared<DoubleIntegratorMotionValidator<2>>(si.get()));
        si->setup();
        return si;
    }

    void runPlanner(const SpaceCase &sc, const PlannerCase &pc, Objective objective)
    {
        const std::string label =
            pc.name + " on " + sc.name + (objective == Objective::Steering ? " (SteeringPathLengthObjective)" : " (OMPL default objective)");
        SCOPED_TRACE(label);
        const auto space = sc.make();
        const auto si = planningSpaceInformation(space);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> s(space), g(space);
        setState(space, s.get(), 2.0, 2.0, 0.0);
        setState(space, g.get(), 8.0, 7.0, kHalfPi);
        pdef->setStartAndGoalStates(s, g, 1e-9);
        auto counters = std::make_shared<Counters>();
        if (objective == Objective::Steering)
            pdef->setOptimizationObjective(std::make_shared<CountingObjective>(si, counters));
        const auto expectedRefusal = objective == Objective::Steering
                                         ? informedSamplingUnsupported(*space)
                                         : informedSamplingUnsupportedWithDefaultObjective(*space);

        auto planner = pc.make(si);
        planner->setProblemDefinition(pdef);
        const auto t0 = std::chrono::steady_clock::now();
        auto elapsed = [t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
        const ob::PlannerTerminationCondition ptc([&] {
            const double t = elapsed();
            if (t > kMaxPlanningTime)
                return true;
            if (t < kMinPlanningTime)
                return false;
            const double best = bestCostOf(*planner);
            return std::isnan(best) ? pdef->hasExactSolution() : std::isfinite(best);
        });
        if (expectedRefusal)
        {
            try
            {
                planner->setup();
                planner->solve(ptc);
                ADD_FAILURE() << "no exception; expected the refusal: " << *expectedRefusal;
            }
            catch (const ompl::Exception &e)
            {
                const std::string what = e.what();
                if (objective == Objective::Steering)
                    EXPECT_NE(what.find(*expectedRefusal), std::string::npos) << what;
                else
                    EXPECT_NE(what.find("PathLengthDirectInfSampler"), std::string::npos) << what;
                std::cout << "[ refused  ] " << label << ": " << what << "\n";
            }
            return;
        }
        ob::PlannerStatus status;
        ASSERT_NO_THROW({
            planner->setup();
            status = planner->solve(ptc);
        });
        EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        ASSERT_TRUE(pdef->hasExactSolution());
        auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
        EXPECT_TRUE(path->check());
        const double cost = path->cost(pdef->getOptimizationObjective()).value();
        if (!informedSamplingUnsupported(*space))
        {
            EXPECT_GE(cost, SteeringLowerBound(space)(s.get(), g.get()));
        }
        if (objective == Objective::Steering)
        {
            EXPECT_GT(counters->allocations.load(), 0u);
            EXPECT_GT(counters->finiteCalls.load(), 0u) << "informed sampling never ran with a solution cost";
        }
        std::cout << "[ solved   ] " << label << ": cost " << cost << " in " << elapsed() << " s, "
                  << counters->finiteCalls.load() << " informed calls\n";
    }

    class InformedPlanners : public ::testing::TestWithParam<SpaceCase>
    {
    };
}  // namespace

TEST_P(InformedPlanners, SteeringObjective)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const auto &pc : kPlanners)
        runPlanner(GetParam(), pc, Objective::Steering);
}

TEST_P(InformedPlanners, OmplDefaultObjective)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const auto &pc : kPlanners)
        runPlanner(GetParam(), pc, Objective::OmplDefault);
}

INSTANTIATE_TEST_SUITE_P(Spaces, InformedPlanners,
                         ::testing::Values(kDubins, kReedsShepp, kReedsSheppCheapReverse, kUnicycle, kFastUnicycle,
                                           kDoubleIntegrator2, kLqr),
                         [](const ::testing::TestParamInfo<SpaceCase> &info) {
                             std::string n = info.param.name;
                             std::replace_if(n.begin(), n.end(), [](char ch) { return !std::isalnum(ch); }, '_');
                             return n;
                         });
