// SPDX-License-Identifier: BSD-3-Clause
// SteeringNearestNeighbors: exactly what a brute-force scan (OMPL's NearestNeighborsLinear)
// returns, for nearest / nearestK / nearestR, both argument orders of the distance, every
// Kinosteer space with a bound (and the linear fallback on the others), random and clustered
// trees; OMPL's own NearestNeighbors test pattern (tests/datastructures/nearestneighbors.cpp:
// add, nearest of every element is itself, nearestK/nearestR against a linear scan, remove,
// list, clear); the planner hook (RRT* through useSteeringNearestNeighbors).

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "TestSeed.h"
#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/LqrDoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"
#include "kinosteer/ompl/SteeringNearestNeighbors.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

namespace
{
    namespace ob = ompl::base;
    using kinosteer::SteeringNearestNeighbors;

    /// A planner's tree node, as OMPL's RRT* has it.
    struct Motion
    {
        ob::State *state{nullptr};
    };

    struct NamedSpace
    {
        std::string name;
        ob::StateSpacePtr space;
        bool expectBound;
    };

    ob::RealVectorBounds box2(double lo, double hi)
    {
        ob::RealVectorBounds b(2);
        b.setLow(lo);
        b.setHigh(hi);
        return b;
    }

    template <class S>
    ob::StateSpacePtr se2(std::shared_ptr<S> s)
    {
        s->setBounds(box2(-10.0, 10.0));
        s->setup();
        return s;
    }

    std::vector<NamedSpace> spaces()
    {
        using namespace kinosteer;
        std::vector<NamedSpace> out;
        out.push_back({"dubins", se2(std::make_shared<DubinsStateSpace>(1.5)), true});
        out.push_back({"dubins_symmetric", se2(std::make_shared<DubinsStateSpace>(1.5, true)), true});
        out.push_back({"reeds_shepp", se2(std::make_shared<ReedsSheppStateSpace>(2.0)), true});
        out.push_back({"reeds_shepp_w0.5_c1", se2(std::make_shared<ReedsSheppStateSpace>(1.0, ReedsSheppCost{0.5, 1.0})), true});
        out.push_back({"reeds_shepp_w3", se2(std::make_shared<ReedsSheppStateSpace>(1.0, ReedsSheppCost{3.0, 0.0})), true});
        out.push_back({"reeds_shepp_w0", se2(std::make_shared<ReedsSheppStateSpace>(1.0, ReedsSheppCost{0.0, 0.0})), false});
        out.push_back({"unicycle", se2(std::make_shared<UnicycleSinusoidStateSpace>(2.0, 1.5)), true});
        auto di = std::make_shared<DoubleIntegratorStateSpace<2>>(DoubleIntegratorLimits<2>::box(0.0, 10.0, 2.0, 1.5), 1.0);
        di->setup();
        out.push_back({"double_integrator", di, true});
        auto lqr = std::make_shared<LqrDoubleIntegratorStateSpace<2>>(
            LqrSteering<2>::withWeights(DoubleIntegratorLimits<2>::box(0.0, 10.0, 2.0, 1.5)));
        lqr->setup();
        out.push_back({"lqr_double_integrator", lqr, false});
        auto plain = std::make_shared<ob::SE2StateSpace>();
        plain->setBounds(box2(-10.0, 10.0));
        plain->setup();
        out.push_back({"ompl_se2", plain, false});
        return out;
    }

    /// Owns the states of one test tree.
    class Tree
    {
    public:
        explicit Tree(ob::StateSpacePtr space) : space_(std::move(space)), sampler_(space_->allocStateSampler()) {}
        ~Tree()
        {
            for (auto &m : motions_)
                space_->freeState(m->state);
        }
        Motion *uniform()
        {
            auto m = std::make_unique<Motion>();
            m->state = space_->allocState();
            sampler_->sampleUniform(m->state);
            motions_.push_back(std::move(m));
            return motions_.back().get();
        }
        /// A state within @p spread (per coordinate) of @p near: near pairs, tiny moves, pure rotations.
        Motion *near(const Motion *near, double spread)
        {
            auto m = std::make_unique<Motion>();
            m->state = space_->allocState();
            sampler_->sampleUniformNear(m->state, near->state, spread);
            motions_.push_back(std::move(m));
            return motions_.back().get();
        }
        Motion *copy(const Motion *of)
        {
            auto m = std::make_unique<Motion>();
            m->state = space_->cloneState(of->state);
            motions_.push_back(std::move(m));
            return motions_.back().get();
        }

    private:
        ob::StateSpacePtr space_;
        ob::StateSamplerPtr sampler_;
        std::vector<std::unique_ptr<Motion>> motions_;
    };

    using Distance = std::function<double(Motion *const &, Motion *const &)>;

    ::testing::AssertionResult sameDistances(const std::vector<Motion *> &got, const std::vector<Motion *> &want,
                                             Motion *query, const Distance &d)
    {
        if (got.size() != want.size())
            return ::testing::AssertionFailure() << "sizes " << got.size() << " vs brute force " << want.size();
        for (std::size_t i = 0; i < got.size(); ++i)
        {
            const double a = d(got[i], query), b = d(want[i], query);
            if (!(a == b))
                return ::testing::AssertionFailure()
                       << "rank " << i << ": distance " << a << " vs brute force " << b << " (of " << got.size() << ")";
        }
        return ::testing::AssertionSuccess();
    }

    /// Every query type against NearestNeighborsLinear, for one tree and distance function.
    /// @p expectDirected: 1 the directed Dubins bound must be in use at the end, 0 it must not, −1 either.
    void compareWithLinear(const NamedSpace &ns, const Distance &d, std::mt19937_64 &rng, std::size_t treeSize,
                           std::size_t queries, double clusterFraction, int expectDirected = -1)
    {
        Tree tree(ns.space);
        SteeringNearestNeighbors<Motion *> nn(ns.space);
        ompl::NearestNeighborsLinear<Motion *> linear;
        nn.setDistanceFunction(d);
        linear.setDistanceFunction(d);
        ASSERT_EQ(nn.bound().valid, ns.expectBound) << ns.name;
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<Motion *> added;
        for (std::size_t i = 0; i < treeSize; ++i)
        {
            Motion *m = added.empty() || u(rng) > clusterFraction ? tree.uniform()
                                                                  : tree.near(added[rng() % added.size()], 0.05);
            nn.add(m);
            linear.add(m);
            added.push_back(m);
        }
        ASSERT_EQ(nn.size(), treeSize);
        std::vector<Motion *> a, b;
        for (std::size_t q = 0; q < queries; ++q)
        {
            Motion *query = q % 4 == 0 ? tree.near(added[rng() % added.size()], 0.02)
                                       : (q % 4 == 1 ? tree.copy(added[rng() % added.size()]) : tree.uniform());
            EXPECT_EQ(d(nn.nearest(query), query), d(linear.nearest(query), query)) << ns.name << " query " << q;
            for (std::size_t k : {std::size_t(1), std::size_t(7), std::size_t(40), treeSize + 3})
            {
                nn.nearestK(query, k, a);
                linear.nearestK(query, k, b);
                ASSERT_TRUE(sameDistances(a, b, query, d)) << ns.name << " nearestK k=" << k << " query " << q;
            }
            // Radii around the 1st, 10th and 50th neighbour's distance, and 0.
            linear.nearestK(query, 50, b);
            for (double r : {0.0, d(b[0], query), d(b[std::min<std::size_t>(9, b.size() - 1)], query),
                             d(b.back(), query) * 1.0001})
            {
                nn.nearestR(query, r, a);
                linear.nearestR(query, r, b);
                std::sort(b.begin(), b.end(), [&](Motion *x, Motion *y) { return d(x, query) < d(y, query); });
                ASSERT_TRUE(sameDistances(a, b, query, d)) << ns.name << " nearestR r=" << r << " query " << q;
                for (Motion *m : a)
                    ASSERT_LE(d(m, query), r);
            }
        }
        if (ns.expectBound && treeSize >= 64)
        {
            // The point of the structure: most candidates are pruned without a solve.
            EXPECT_LT(nn.distanceEvaluations(), nn.candidatesConsidered()) << ns.name;
            // No exact distance was ever below its bound (the safety net stayed off).
            EXPECT_TRUE(nn.prunes()) << ns.name;
        }
        if (expectDirected >= 0 && ns.expectBound && treeSize >= 64)
        {
            EXPECT_EQ(nn.usesDirectedBound(), expectDirected == 1) << ns.name;
        }
    }
}  // namespace

TEST(SteeringNearestNeighbors, MatchesBruteForceBothArgumentOrders)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::uint64_t seed = kinosteer::test::seed(20261218);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    std::mt19937_64 rng(seed);
    for (const NamedSpace &ns : spaces())
    {
        SCOPED_TRACE(ns.name);
        const ob::StateSpace *s = ns.space.get();
        const Distance forward = [s](Motion *const &a, Motion *const &b) { return s->distance(a->state, b->state); };
        const Distance backward = [s](Motion *const &a, Motion *const &b) { return s->distance(b->state, a->state); };
        const std::size_t n = kinosteer::test::scaled(600);
        // The forward-only Dubins cost learns its argument order: the directed bound prunes
        // d(element → query) and is never used for the reversed function.
        const int directed = ns.name == "dubins" ? 1 : 0;
        compareWithLinear(ns, forward, rng, n, kinosteer::test::scaled(25), 0.3, directed);
        compareWithLinear(ns, backward, rng, n, kinosteer::test::scaled(25), 0.3, 0);
        // A clustered tree (most states within 5 cm of another) and a tiny one (below the grid's threshold).
        compareWithLinear(ns, forward, rng, n, kinosteer::test::scaled(10), 0.9);
        compareWithLinear(ns, backward, rng, 12, kinosteer::test::scaled(10), 0.0);
    }
}

// The directed bound of the forward-only Dubins cost is a lower bound of the exact Dubins
// length a → b: random pairs, and pairs whose positions lie on and just off the turning
// circles of either pose (where the point reach switches between CS and CC), straight ahead
// and behind, at several turning radii; and coarseAtan2 is within its stated error.
TEST(SteeringNearestNeighbors, DirectedDubinsBoundIsALowerBound)
{
    using kinosteer::SteeringNeighborBound;
    const std::uint64_t seed = kinosteer::test::seed(1812);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // coarseAtan2 against std::atan2 on a dense set of directions and magnitudes.
    double worst = 0.0;
    const int directions = static_cast<int>(kinosteer::test::scaled(2000000));
    for (int i = 0; i < directions; ++i)
    {
        const double a = -kinosteer::kPi + 2.0 * kinosteer::kPi * (i + 0.5) / directions;
        const double r = std::exp(8.0 * u(rng));
        const double y = r * std::sin(a), x = r * std::cos(a);
        worst = std::max(worst, std::fabs(SteeringNeighborBound::coarseAtan2(y, x) - std::atan2(y, x)));
    }
    EXPECT_LT(worst, 0.1 * SteeringNeighborBound::kAtanError) << "seed " << seed;
    EXPECT_EQ(SteeringNeighborBound::coarseAtan2(0.0, 0.0), 0.0);

    std::size_t cases = 0, tight = 0;
    for (double rho : {0.05, 1.0, 2.5, 40.0})
    {
        auto space = se2(std::make_shared<kinosteer::DubinsStateSpace>(rho));
        const SteeringNeighborBound bound = SteeringNeighborBound::of(*space);
        ASSERT_TRUE(bound.forwardOnly);
        ob::ScopedState<ob::SE2StateSpace> a(space), b(space);
        const std::size_t n = kinosteer::test::scaled(400000);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double scale = (i % 3 == 0 ? 0.5 : (i % 3 == 1 ? 3.0 : 10.0)) * rho;
            a->setXY(10.0 * u(rng), 10.0 * u(rng));
            a->setYaw(kinosteer::kPi * u(rng));
            const int shape = static_cast<int>(i % 5);
            if (shape == 0 || shape == 1)
            {
                // b on (or 1e-9 ρ off) a turning circle of a (shape 0) or, seen from b, a on
                // one of b̄'s (shape 1: built from b's side by swapping afterwards).
                const double side = u(rng) < 0.0 ? -1.0 : 1.0, phi = kinosteer::kPi * u(rng);
                const double off = (i % 7 == 0 ? 0.0 : 1e-9 * u(rng)) * rho;
                const double cx = -side * std::sin(a->getYaw()) * rho, cy = side * std::cos(a->getYaw()) * rho;
                b->setXY(a->getX() + cx + (rho + off) * std::cos(phi), a->getY() + cy + (rho + off) * std::sin(phi));
                b->setYaw(kinosteer::kPi * u(rng));
                if (shape == 1)
                {
                    // Swap the roles: a becomes the end, turned by π.
                    const double ax = a->getX(), ay = a->getY(), ya = a->getYaw();
                    a->setXY(b->getX(), b->getY());
                    a->setYaw(kinosteer::wrapPi(b->getYaw() + kinosteer::kPi));
                    b->setXY(ax, ay);
                    b->setYaw(kinosteer::wrapPi(ya + kinosteer::kPi));
                }
            }
            else if (shape == 2)
            {
                // Straight ahead or behind, a heading turned by a small or a half turn.
                const double t = scale * u(rng);
                b->setXY(a->getX() + t * std::cos(a->getYaw()), a->getY() + t * std::sin(a->getYaw()));
                b->setYaw(kinosteer::wrapPi(a->getYaw() + (i % 2 == 0 ? 1e-6 * u(rng) : kinosteer::kPi)));
            }
            else
            {
                b->setXY(a->getX() + scale * u(rng), a->getY() + scale * u(rng));
                b->setYaw(kinosteer::kPi * u(rng));
            }
            const auto fa = bound.features(a.get()), fb = bound.features(b.get());
            const double sym = bound(fa, fb);
            const double lb = bound.directed(fa, fb, sym);
            const double d = space->distance(a.get(), b.get());
            ++cases;
            ASSERT_LE(lb, d) << "rho " << rho << " a (" << a->getX() << ", " << a->getY() << ", " << a->getYaw()
                             << ") b (" << b->getX() << ", " << b->getY() << ", " << b->getYaw() << ") shape " << shape
                             << " seed " << seed;
            ASSERT_GE(lb, sym);
            // A bound computed only up to a threshold is a bound too, and decides the same.
            const double cut = d * (0.5 + 0.5 * (u(rng) + 1.0));
            const double partial = bound.directed(fa, fb, sym, cut);
            ASSERT_LE(partial, lb);
            ASSERT_EQ(partial > cut, lb > cut);
            tight += lb > sym ? 1 : 0;
        }
    }
    // The point of the bound: it is above the symmetric one for many pairs.
    EXPECT_GT(tight, cases / 4) << tight << " of " << cases;
}

// OMPL's tests/datastructures/nearestneighbors.cpp pattern: every element is its own nearest
// neighbour, nearestK/nearestR agree with a linear scan, remove and list keep the contents.
TEST(SteeringNearestNeighbors, OmplNearestNeighborsPattern)
{
    const std::uint64_t seed = kinosteer::test::seed(7);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    auto space = se2(std::make_shared<kinosteer::ReedsSheppStateSpace>(1.0));
    const ob::StateSpace *s = space.get();
    Tree tree(space);
    SteeringNearestNeighbors<Motion *> nn(space);
    nn.setDistanceFunction([s](Motion *const &a, Motion *const &b) { return s->distance(a->state, b->state); });
    EXPECT_TRUE(nn.reportsSortedResults());
    EXPECT_THROW(nn.nearest(tree.uniform()), ompl::Exception);
    std::vector<Motion *> states;
    const std::size_t n = 300;
    for (std::size_t i = 0; i < n; ++i)
        states.push_back(tree.uniform());
    nn.add(states);  // the vector overload
    EXPECT_EQ(nn.size(), n);
    for (Motion *m : states)
    {
        EXPECT_EQ(nn.nearest(m), m);
        std::vector<Motion *> nbh;
        nn.nearestK(m, 1, nbh);
        ASSERT_EQ(nbh.size(), 1u);
        EXPECT_EQ(nbh[0], m);
        nn.nearestR(m, 0.0, nbh);
        ASSERT_EQ(nbh.size(), 1u);
        EXPECT_EQ(nbh[0], m);
    }
    // Remove every other element: the rest is still found, the removed are not.
    for (std::size_t i = 0; i < n; i += 2)
        EXPECT_TRUE(nn.remove(states[i]));
    EXPECT_FALSE(nn.remove(states[0]));
    EXPECT_EQ(nn.size(), n / 2);
    std::vector<Motion *> listed;
    nn.list(listed);
    EXPECT_EQ(listed.size(), n / 2);
    for (std::size_t i = 0; i < n; ++i)
    {
        const bool present = std::find(listed.begin(), listed.end(), states[i]) != listed.end();
        EXPECT_EQ(present, i % 2 == 1) << i;
        if (i % 2 == 1)
            EXPECT_EQ(nn.nearest(states[i]), states[i]);
        else
            EXPECT_NE(nn.nearest(states[i]), states[i]);
    }
    nn.clear();
    EXPECT_EQ(nn.size(), 0u);
    EXPECT_THROW(nn.nearest(states[1]), ompl::Exception);
}

// Elements that are states (no Motion) use the state itself; other element types need a
// state function and scan linearly without one.
TEST(SteeringNearestNeighbors, StateFunctions)
{
    auto space = se2(std::make_shared<kinosteer::DubinsStateSpace>(1.0));
    const ob::StateSpace *s = space.get();
    ob::StateSamplerPtr sampler = space->allocStateSampler();
    std::vector<ob::State *> states(200);
    for (auto &st : states)
    {
        st = space->allocState();
        sampler->sampleUniform(st);
    }
    SteeringNearestNeighbors<const ob::State *> direct(space);
    direct.setDistanceFunction([s](const ob::State *const &a, const ob::State *const &b) { return s->distance(a, b); });
    EXPECT_TRUE(direct.prunes());

    // Indices into the vector, like PRM's graph vertices.
    SteeringNearestNeighbors<std::size_t> indexed(space);
    indexed.setDistanceFunction(
        [&](const std::size_t &a, const std::size_t &b) { return s->distance(states[a], states[b]); });
    EXPECT_FALSE(indexed.prunes());  // no state function yet: exact linear scan
    for (std::size_t i = 0; i + 1 < states.size(); ++i)
    {
        direct.add(states[i]);
        indexed.add(i);
    }
    const std::size_t q = states.size() - 1;
    const std::size_t linearAnswer = indexed.nearest(q);
    indexed.setStateFunction([&](const std::size_t &i) { return static_cast<const ob::State *>(states[i]); });
    EXPECT_TRUE(indexed.prunes());
    EXPECT_EQ(indexed.nearest(q), linearAnswer);
    EXPECT_EQ(direct.nearest(states[q]), states[linearAnswer]);
    for (auto *st : states)
        space->freeState(st);
}

// A distance function below the bound (not the space's distance) is detected on the first
// solved candidate below its bound; from then on the container scans linearly, still exact.
TEST(SteeringNearestNeighbors, DistanceBelowTheBoundFallsBackToLinearScan)
{
    ompl::RNG::setSeed(3);
    auto space = se2(std::make_shared<kinosteer::ReedsSheppStateSpace>(1.0));
    const ob::StateSpace *s = space.get();
    Tree tree(space);
    SteeringNearestNeighbors<Motion *> nn(space);
    ompl::NearestNeighborsLinear<Motion *> linear;
    const auto tenth = [s](Motion *const &a, Motion *const &b) { return 0.1 * s->distance(a->state, b->state); };
    nn.setDistanceFunction(tenth);
    linear.setDistanceFunction(tenth);
    for (int i = 0; i < 500; ++i)
    {
        Motion *m = tree.uniform();
        nn.add(m);
        linear.add(m);
    }
    const auto level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // the one warning
    for (int q = 0; q < 20; ++q)
    {
        Motion *query = tree.uniform();
        EXPECT_EQ(nn.nearest(query), linear.nearest(query));
    }
    ompl::msg::setLogLevel(level);
    EXPECT_FALSE(nn.prunes());
}

// The planner hook: a default-constructed container takes the space of the scope, and RRT*
// plans with it (the same tree as with a linear scan for the same seed: exact neighbours).
TEST(SteeringNearestNeighbors, PlannerHookGivesTheSameTreeAsALinearScan)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto run = [](bool ours) {  // ours: SteeringNearestNeighbors; else OMPL's NearestNeighborsLinear
        ompl::RNG::setSeed(11);
        auto space = se2(std::make_shared<kinosteer::DubinsStateSpace>(1.0));
        ompl::geometric::SimpleSetup ss(space);
        ss.setStateValidityChecker([](const ob::State *st) {
            const auto *p = st->as<ob::SE2StateSpace::StateType>();
            return std::hypot(p->getX(), p->getY()) > 2.0;  // a round pillar at the origin
        });
        ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
        start->setXY(-6.0, 0.0);
        start->setYaw(0.0);
        goal->setXY(6.0, 0.0);
        goal->setYaw(0.0);
        ss.setStartAndGoalStates(start, goal, 0.1);
        auto rrt = std::make_shared<ompl::geometric::RRTstar>(ss.getSpaceInformation());
        if (ours)
            kinosteer::useSteeringNearestNeighbors(*rrt);
        else
            rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
        ss.setPlanner(rrt);
        ss.setup();
        ob::PlannerTerminationCondition ptc([&] { return rrt->numIterations() >= 1500; });
        const bool solved = static_cast<bool>(ss.solve(ptc));
        ob::PlannerData data(ss.getSpaceInformation());
        rrt->getPlannerData(data);
        return std::make_pair(solved ? ss.getSolutionPath().length() : -1.0, data.numVertices());
    };
    const auto ours = run(true);
    const auto reference = run(false);
    EXPECT_GT(ours.first, 0.0);
    EXPECT_EQ(ours.second, reference.second);
    EXPECT_DOUBLE_EQ(ours.first, reference.first);
    // Without a scope a default-constructed container has no space and scans linearly.
    SteeringNearestNeighbors<Motion *> bare;
    EXPECT_FALSE(bare.bound().valid);
    {
        auto space = se2(std::make_shared<kinosteer::DubinsStateSpace>(1.0));
        kinosteer::SteeringNearestNeighborsScope scope(space);
        SteeringNearestNeighbors<Motion *> scoped;
        EXPECT_TRUE(scoped.bound().valid);
    }
    SteeringNearestNeighbors<Motion *> after;
    EXPECT_FALSE(after.bound().valid);
}
