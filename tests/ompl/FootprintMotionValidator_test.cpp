// SPDX-License-Identifier: BSD-3-Clause
// SteeringMotionValidator's footprint mode and makeSteeringMotionValidator(): with a user's
// own StateValidityChecker that rejects states closer than ε to thin walls, a motion the
// validator accepts at δ ≤ ε never comes closer than ε − δ to a wall anywhere (dense
// re-check at 1 mm of footprint displacement), while OMPL's DiscreteMotionValidator accepts
// motions through the walls; the footprint speed bounds hold on sampled chords; lastValid
// semantics, OMPL's motion counters, concurrent use and the factory's dispatch and errors.

#include <gtest/gtest.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <atomic>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "TestSeed.h"
#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/ompl/DoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/DubinsStateSpace.h"
#include "kinosteer/ompl/LqrDoubleIntegratorStateSpace.h"
#include "kinosteer/ompl/MakeSteeringMotionValidator.h"
#include "kinosteer/ompl/ReedsSheppStateSpace.h"
#include "kinosteer/ompl/SteeringInformedSampler.h"
#include "kinosteer/ompl/UnicycleSinusoidStateSpace.h"

namespace ob = ompl::base;
using namespace kinosteer;
namespace kc = kinosteer::collision;

namespace
{
    /// Half width of the square world, metres.
    constexpr double kHalf = 10.0;
    /// The user checker's clearance: states closer than this to a wall are rejected, metres.
    constexpr double kClearance = 0.05;
    /// The validator's largest footprint displacement δ ≤ kClearance, metres.
    constexpr double kDelta = 0.04;
    /// Footprint displacement between the states of the dense re-check, metres.
    constexpr double kDense = 1e-3;
    /// Rounding allowance of the re-check, metres: CollisionChecker's own margin (1e-9 m) and
    /// the rounding of placing the footprint, far below the 1 cm being asserted.
    constexpr double kRounding = 1e-8;

    /// The robot: a 2 m × 1 m box 0.5 m ahead of the reference point (r = √(1.5² + 0.5²)).
    kc::Footprint robot() { return kc::Footprint::box(2.0, 1.0, 0.5); }

    /// Thin walls (1 cm thick, 1…4 m long) at random places and angles.
    std::shared_ptr<kc::CollisionChecker> thinWalls(std::mt19937_64 &rng)
    {
        kc::World world;
        world.setBounds(kc::Bounds2{-kHalf, -kHalf, kHalf, kHalf});
        std::uniform_real_distribution<double> pos(-kHalf + 1.0, kHalf - 1.0), len(1.0, 4.0), ang(-kPi, kPi);
        for (int i = 0; i < 14; ++i)
            world.addBox(pos(rng), pos(rng), len(rng), 0.01, ang(rng));
        return std::make_shared<kc::CollisionChecker>(world, robot());
    }

    /// The pose a state puts the footprint at: SE(2) states directly, double-integrator states
    /// at their position with heading 0 (translation only).
    Pose2 footprintPose(const ob::StateSpace &space, const ob::State *s)
    {
        if (dynamic_cast<const ob::SE2StateSpace *>(&space))
            return poseOf(s);
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return Pose2{v[0], v[1], 0.0};
    }

    /// A user's checker, written as users write them: valid when the footprint keeps
    /// clearance ≥ kClearance from every wall and the bounds.
    class ClearanceChecker : public ob::StateValidityChecker
    {
    public:
        ClearanceChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const kc::CollisionChecker> checker)
          : ob::StateValidityChecker(si), checker_(std::move(checker))
        {
        }
        bool isValid(const ob::State *s) const override
        {
            ++calls_;
            return checker_->clearance(footprintPose(*si_->getStateSpace(), s)) >= kClearance;
        }
        mutable std::atomic<long> calls_{0};

    private:
        std::shared_ptr<const kc::CollisionChecker> checker_;
    };

    ob::RealVectorBounds square()
    {
        ob::RealVectorBounds b(2);
        b.setLow(-kHalf);
        b.setHigh(kHalf);
        return b;
    }

    /// One space under test: its space information with the user checker, and a state sampler
    /// for motion ends (within 6 m of each other).
    struct SpaceCase
    {
        std::string name;
        ob::SpaceInformationPtr si;
        std::shared_ptr<kc::CollisionChecker> checker;
    };

    SpaceCase makeCase(const std::string &name, const ob::StateSpacePtr &space, std::shared_ptr<kc::CollisionChecker> checker)
    {
        SpaceCase s{name, std::make_shared<ob::SpaceInformation>(space), std::move(checker)};
        s.si->setStateValidityChecker(std::make_shared<ClearanceChecker>(s.si, s.checker));
        s.si->setup();
        return s;
    }

    std::vector<SpaceCase> allSpaces(std::mt19937_64 &rng)
    {
        auto checker = thinWalls(rng);
        std::vector<SpaceCase> out;
        auto dubins = std::make_shared<DubinsStateSpace>(1.5);
        dubins->setBounds(square());
        out.push_back(makeCase("Dubins", dubins, checker));
        auto rs = std::make_shared<ReedsSheppStateSpace>(1.5);
        rs->setBounds(square());
        out.push_back(makeCase("Reeds-Shepp", rs, checker));
        auto uni = std::make_shared<UnicycleSinusoidStateSpace>(1.0, 1.0);
        uni->setBounds(square());
        out.push_back(makeCase("Unicycle", uni, checker));
        auto di = std::make_shared<DoubleIntegratorStateSpace<2>>(
            DoubleIntegratorLimits<2>::box(-kHalf, kHalf, 2.0, 2.0), 0.5);
        out.push_back(makeCase("DoubleIntegrator2D", di, checker));
        return out;
    }

    /// Draws a valid state, and a second one within 6 m of its position.
    void randomMotion(std::mt19937_64 &rng, const SpaceCase &s, ob::State *a, ob::State *b)
    {
        auto sampler = s.si->allocStateSampler();
        const ob::StateSpace &space = *s.si->getStateSpace();
        do
            sampler->sampleUniform(a);
        while (!s.si->isValid(a));
        const Pose2 pa = footprintPose(space, a);
        do
            sampler->sampleUniform(b);
        while (std::hypot(footprintPose(space, b).x - pa.x, footprintPose(space, b).y - pa.y) > 6.0);
        (void)rng;
    }

    /// Applies @p f to the states of the motion a → b along its exact path at a footprint
    /// displacement of at most @p step between consecutive states; stops when f returns false.
    template <class F>
    void walk(const ob::StateSpace &space, const ob::State *a, const ob::State *b, double radius, double step, F f)
    {
        auto run = [&](const auto &sp) {
            const auto path = sp.path(a, b);
            if constexpr (detail::HasWithinLimits<std::decay_t<decltype(path)>>::value)
                if (!path.withinLimits)
                    return;
            const double speed = footprintSpeedBound(sp.steering(), path, radius);
            const auto n = std::max(1L, static_cast<long>(std::ceil(speed / step)));
            ob::State *s = sp.allocState();
            for (long k = 0; k <= n; ++k)
            {
                const double t = static_cast<double>(k) / static_cast<double>(n);
                if constexpr (std::is_base_of_v<ob::SE2StateSpace, std::decay_t<decltype(sp)>>)
                    sp.interpolate(a, path, t, s);
                else
                    sp.interpolate(path, t, s);
                if (!f(s, t))
                    break;
            }
            sp.freeState(s);
        };
        if (auto *d = dynamic_cast<const DubinsStateSpace *>(&space))
            run(*d);
        else if (auto *r = dynamic_cast<const ReedsSheppStateSpace *>(&space))
            run(*r);
        else if (auto *u = dynamic_cast<const UnicycleSinusoidStateSpace *>(&space))
            run(*u);
        else if (auto *di = dynamic_cast<const DoubleIntegratorStateSpace<2> *>(&space))
            run(*di);
        else
            FAIL() << "no walk for " << space.getName();
    }

    /// The smallest clearance met on a dense re-check of a → b (stops early below @p stopBelow).
    double denseClearance(const SpaceCase &s, const ob::State *a, const ob::State *b, double stopBelow)
    {
        const ob::StateSpace &space = *s.si->getStateSpace();
        double least = std::numeric_limits<double>::infinity();
        walk(space, a, b, robot().radius(), kDense, [&](const ob::State *x, double) {
            least = std::min(least, s.checker->clearance(footprintPose(space, x)));
            return least >= stopBelow;
        });
        return least;
    }
}  // namespace

TEST(FootprintMotionValidator, AcceptedMotionsKeepClearanceBetweenChecks)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::mt19937_64 rng(test::seed(211));
    int throughWalls = 0;
    for (const SpaceCase &s : allSpaces(rng))
    {
        auto mv = makeSteeringMotionValidator(s.si, robot().radius(), kDelta);
        // The same validator at δ = 20ε: its checks jump the 11 cm thick inflated walls.
        auto coarse = makeSteeringMotionValidator(s.si, robot().radius(), 20.0 * kClearance);
        ob::State *a = s.si->allocState(), *b = s.si->allocState();
        int accepted = 0, tried = 0, coarseThroughWalls = 0;
        double least = std::numeric_limits<double>::infinity();
        while (accepted < 80 && tried < 3000)
        {
            ++tried;
            randomMotion(rng, s, a, b);
            const bool ok = mv->checkMotion(a, b);
            // The provable statement: every footprint point is within δ of a checked state
            // with clearance ≥ ε, so every state of the motion has clearance ≥ ε − δ.
            if (ok)
            {
                ++accepted;
                const double c = denseClearance(s, a, b, kClearance - kDelta - kRounding);
                least = std::min(least, c);
                ASSERT_GE(c, kClearance - kDelta - kRounding) << s.name << ": accepted motion #" << tried;
            }
            else if (coarse->checkMotion(a, b) && denseClearance(s, a, b, 0.0) < 0.0)
                ++coarseThroughWalls;
        }
        std::cout << "[ " << s.name << " ] " << accepted << " accepted of " << tried << ", least clearance " << least
                  << " m; at δ = " << 20.0 * kClearance << " m " << coarseThroughWalls
                  << " motions through a wall were accepted\n";
        EXPECT_GE(accepted, 40) << s.name;
        throughWalls += coarseThroughWalls;
        s.si->freeState(a);
        s.si->freeState(b);
    }
    // The construction has teeth: a resolution coarser than the walls misses them.
    EXPECT_GT(throughWalls, 0);
}

TEST(FootprintMotionValidator, SpeedBoundHoldsOnSampledChords)
{
    // Between consecutive checked states every footprint corner travels ≤ δ: the sum of
    // chords over 200 sub-steps (a lower bound of the corner's path length) stays ≤ δ.
    std::mt19937_64 rng(test::seed(212));
    const auto corners = robot().allVertices();
    for (const SpaceCase &s : allSpaces(rng))
    {
        const ob::StateSpace &space = *s.si->getStateSpace();
        ob::State *a = s.si->allocState(), *b = s.si->allocState();
        const double delta = 0.25;
        for (int i = 0; i < 60; ++i)
        {
            randomMotion(rng, s, a, b);
            std::vector<Pose2> poses;
            walk(space, a, b, robot().radius(), delta / 200.0, [&](const ob::State *x, double) {
                poses.push_back(footprintPose(space, x));
                return true;
            });
            if (poses.size() < 2)
                continue;
            // The walk's n is 200× the validator's: consecutive checks are 200 steps apart.
            const std::size_t stride = 200;
            for (std::size_t k0 = 0; k0 + 1 < poses.size(); k0 += stride)
                for (const auto &v : corners)
                {
                    double travel = 0.0;
                    for (std::size_t k = k0 + 1; k <= std::min(k0 + stride, poses.size() - 1); ++k)
                    {
                        const Pose2 &p = poses[k - 1], &q = poses[k];
                        const double px = p.x + std::cos(p.theta) * v.x - std::sin(p.theta) * v.y;
                        const double py = p.y + std::sin(p.theta) * v.x + std::cos(p.theta) * v.y;
                        const double qx = q.x + std::cos(q.theta) * v.x - std::sin(q.theta) * v.y;
                        const double qy = q.y + std::sin(q.theta) * v.x + std::cos(q.theta) * v.y;
                        travel += std::hypot(qx - px, qy - py);
                    }
                    ASSERT_LE(travel, delta * (1.0 + 1e-6)) << s.name << " motion " << i << " step " << k0 / stride;
                }
        }
        s.si->freeState(a);
        s.si->freeState(b);
    }
}

TEST(FootprintMotionValidator, LastValidAndCounters)
{
    std::mt19937_64 rng(test::seed(213));
    for (const SpaceCase &s : allSpaces(rng))
    {
        auto mv = makeSteeringMotionValidator(s.si, robot().radius(), kDelta);
        mv->resetMotionCounter();
        ob::State *a = s.si->allocState(), *b = s.si->allocState(), *last = s.si->allocState();
        unsigned int valid = 0, invalid = 0, rejected = 0;
        for (int i = 0; i < 300; ++i)
        {
            randomMotion(rng, s, a, b);
            const bool plain = mv->checkMotion(a, b);
            std::pair<ob::State *, double> lv{last, -1.0};
            const bool ordered = mv->checkMotion(a, b, lv);
            ASSERT_EQ(plain, ordered) << s.name << ": the two overloads disagree";
            (plain ? valid : invalid) += 2;  // both overloads count
            if (ordered)
                continue;
            ++rejected;
            ASSERT_GE(lv.second, 0.0) << s.name;
            ASSERT_LT(lv.second, 1.0) << s.name;
            ASSERT_TRUE(s.si->isValid(last)) << s.name << ": lastValid.first is not valid";
            // lastValid.first is the state at lastValid.second of the motion, every checked
            // state before it passes, and the next check fails.
            std::pair<ob::State *, double> noState{nullptr, -1.0};
            ASSERT_FALSE(mv->checkMotion(a, b, noState));
            ASSERT_EQ(noState.second, lv.second);
            ++invalid;
            const ob::StateSpace &space = *s.si->getStateSpace();
            bool sawLast = false, nextFails = false;
            double prevT = 0.0;
            // The validator's own steps: k/n with n from its check count.
            walk(space, a, b, robot().radius(), kDelta, [&](const ob::State *x, double t) {
                if (t <= lv.second + 1e-12)
                {
                    if (std::fabs(t - lv.second) <= 1e-12)
                        sawLast = space.equalStates(x, last);
                    EXPECT_TRUE(t == 0.0 || s.si->isValid(x)) << s.name << " t = " << t;
                    prevT = t;
                    return true;
                }
                nextFails = !s.si->isValid(x);
                return false;
            });
            if (prevT == 0.0 && lv.second == 0.0 && !sawLast)
                sawLast = space.equalStates(a, last);  // an infeasible connection: the walk visits nothing
            EXPECT_TRUE(sawLast) << s.name << ": lastValid.first is not the state at lastValid.second";
            EXPECT_TRUE(nextFails || lv.second == 0.0) << s.name << ": the check after lastValid (" << prevT
                                                       << ") passes";
        }
        EXPECT_GT(rejected, 20u) << s.name;
        EXPECT_EQ(mv->getValidMotionCount(), valid) << s.name;
        EXPECT_EQ(mv->getInvalidMotionCount(), invalid) << s.name;
        s.si->freeState(a);
        s.si->freeState(b);
        s.si->freeState(last);
    }
}

TEST(FootprintMotionValidator, ConcurrentChecksAgreeWithSequentialOnes)
{
    std::mt19937_64 rng(test::seed(214));
    for (const SpaceCase &s : allSpaces(rng))
    {
        auto mv = makeSteeringMotionValidator(s.si, robot().radius());
        std::vector<ob::State *> as, bs;
        std::vector<char> expected;
        for (int i = 0; i < 200; ++i)
        {
            as.push_back(s.si->allocState());
            bs.push_back(s.si->allocState());
            randomMotion(rng, s, as.back(), bs.back());
            expected.push_back(mv->checkMotion(as.back(), bs.back()));
        }
        std::atomic<int> mismatches{0};
        auto worker = [&](int offset) {
            for (std::size_t i = 0; i < as.size(); ++i)
            {
                const std::size_t k = (i + static_cast<std::size_t>(offset)) % as.size();
                std::pair<ob::State *, double> lv{nullptr, 0.0};
                if (mv->checkMotion(as[k], bs[k]) != static_cast<bool>(expected[k]) ||
                    mv->checkMotion(as[k], bs[k], lv) != static_cast<bool>(expected[k]))
                    ++mismatches;
            }
        };
        std::thread t1(worker, 0), t2(worker, 97);
        t1.join();
        t2.join();
        EXPECT_EQ(mismatches.load(), 0) << s.name;
        for (std::size_t i = 0; i < as.size(); ++i)
        {
            s.si->freeState(as[i]);
            s.si->freeState(bs[i]);
        }
    }
}

TEST(FootprintMotionValidator, FactoryPicksTheSpaceAndNamesWhatItRejects)
{
    std::mt19937_64 rng(test::seed(215));
    for (const SpaceCase &s : allSpaces(rng))
    {
        auto mv = makeSteeringMotionValidator(s.si, 1.0, 0.1);
        ASSERT_TRUE(mv);
        const bool right = (s.name == "Dubins" && std::dynamic_pointer_cast<SteeringMotionValidator<DubinsStateSpace>>(mv)) ||
                           (s.name == "Reeds-Shepp" &&
                            std::dynamic_pointer_cast<SteeringMotionValidator<ReedsSheppStateSpace>>(mv)) ||
                           (s.name == "Unicycle" &&
                            std::dynamic_pointer_cast<SteeringMotionValidator<UnicycleSinusoidStateSpace>>(mv)) ||
                           (s.name == "DoubleIntegrator2D" &&
                            std::dynamic_pointer_cast<SteeringMotionValidator<DoubleIntegratorStateSpace<2>>>(mv));
        EXPECT_TRUE(right) << s.name;
        EXPECT_THROW(makeSteeringMotionValidator(s.si, -1.0), std::invalid_argument);
        EXPECT_THROW(makeSteeringMotionValidator(s.si, 1.0, std::nan("")), std::invalid_argument);
    }
    auto plain = std::make_shared<ob::SE2StateSpace>();
    plain->setBounds(square());
    auto si = std::make_shared<ob::SpaceInformation>(plain);
    try
    {
        makeSteeringMotionValidator(si, 1.0);
        FAIL() << "OMPL's SE2StateSpace was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find(plain->getName()), std::string::npos) << e.what();
    }
    // The default δ is the R² component's longest valid segment, read at each call.
    auto rs = std::make_shared<ReedsSheppStateSpace>(1.0);
    rs->setBounds(square());
    auto rsi = std::make_shared<ob::SpaceInformation>(rs);
    rsi->setStateValidityChecker([](const ob::State *) { return true; });
    rsi->setup();
    SteeringMotionValidator<ReedsSheppStateSpace> v(rsi, FootprintResolution{2.0, 0.0});
    EXPECT_DOUBLE_EQ(v.maxDisplacement(), 0.01 * std::sqrt(800.0));
    rs->setLongestValidSegmentFraction(0.001);
    rsi->setup();
    EXPECT_DOUBLE_EQ(v.maxDisplacement(), 0.001 * std::sqrt(800.0));
    // A U-turn of a point robot (r = 0) needs its length only; a footprint of radius 2 m on
    // the same arcs triples it (1 + r/ρ = 3).
    ob::ScopedState<ob::SE2StateSpace> a(rs), b(rs);
    setPose(a.get(), {0, 0, 0});
    setPose(b.get(), {0, 2, kPi - 1e-9});
    const auto path = rs->path(a.get(), b.get());
    SteeringMotionValidator<ReedsSheppStateSpace> point(rsi, FootprintResolution{0.0, 0.01});
    SteeringMotionValidator<ReedsSheppStateSpace> wide(rsi, FootprintResolution{2.0, 0.01});
    EXPECT_EQ(point.checkCount(path), static_cast<unsigned int>(std::ceil(path.length() * (1 + 1e-9) / 0.01)));
    EXPECT_EQ(wide.checkCount(path), static_cast<unsigned int>(std::ceil(3.0 * path.length() * (1 + 1e-9) / 0.01)));
}

namespace
{
    /// A system the library does not know (here: Reeds–Shepp steering wrapped in a space of
    /// the user's own), told to the generic code only through SteeringSpaceHooks.
    class UserCarSpace : public SE2SteeringStateSpace<ReedsSheppSteering>, public SteeringSpaceHooks
    {
    public:
        UserCarSpace() : SE2SteeringStateSpace<ReedsSheppSteering>(ReedsSheppSteering(1.0))
        {
            setName("UserCar" + getName());
        }

        std::shared_ptr<const InformedBoundModel> informedBound() const override
        {
            auto m = std::make_shared<InformedBoundModel>();
            m->description = "the user's bound";
            m->raw = [this](const ob::State *a, const ob::State *b) { return distance(a, b); };
            return m;
        }
        std::optional<std::string> defaultObjectiveInformedRefusal() const override { return std::nullopt; }
        ob::MotionValidatorPtr makeFootprintMotionValidator(const ob::SpaceInformationPtr &si,
                                                            const FootprintResolution &res) const override
        {
            return std::make_shared<SteeringMotionValidator<UserCarSpace>>(si, res);
        }
    };
}  // namespace

TEST(FootprintMotionValidator, NewSystemsPlugInThroughTheHooks)
{
    // makeSteeringMotionValidator and the informed objective name no system: a space of the
    // user's own that implements SteeringSpaceHooks gets its own validator and its own bound,
    // without any change to the generic code.
    auto space = std::make_shared<UserCarSpace>();
    space->setBounds(square());
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto mv = makeSteeringMotionValidator(si, 1.0, 0.1);
    EXPECT_TRUE(std::dynamic_pointer_cast<SteeringMotionValidator<UserCarSpace>>(mv));
    EXPECT_FALSE(informedSamplingUnsupported(*space).has_value());
    EXPECT_FALSE(informedSamplingUnsupportedWithDefaultObjective(*space).has_value());
    const SteeringLowerBound lb(space);
    std::mt19937_64 rng(test::seed(216));
    auto sampler = space->allocStateSampler();
    ob::ScopedState<ob::SE2StateSpace> a(space), b(space);
    for (int i = 0; i < 100; ++i)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        const double d = space->distance(a.get(), b.get());
        EXPECT_LE(lb(a.get(), b.get()), d);
        EXPECT_GE(lb(a.get(), b.get()), d * (1.0 - 2.0 * SteeringLowerBound::kRelativeSlack));
    }
    SteeringPathLengthObjective objective(si);
    EXPECT_LE(objective.motionCostHeuristic(a.get(), b.get()).value(), space->distance(a.get(), b.get()));
    EXPECT_GT(objective.motionCostHeuristic(a.get(), b.get()).value(), 0.0);

    // A Kinosteer space with no footprint mode (the LQR double integrator) is named in the error.
    auto lqr = std::make_shared<LqrDoubleIntegratorStateSpace<2>>(
        LqrSteering<2>::withWeights(DoubleIntegratorLimits<2>::box(0.0, 10.0, 2.0, 1.5)));
    auto lsi = std::make_shared<ob::SpaceInformation>(lqr);
    try
    {
        makeSteeringMotionValidator(lsi, 1.0);
        FAIL() << "the LQR space has no footprint mode";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find(lqr->getName()), std::string::npos) << e.what();
    }
}
