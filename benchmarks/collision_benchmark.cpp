// SPDX-License-Identifier: BSD-3-Clause
// Collision checking side by side: nanoseconds per state check (exact and FCL-GJK narrow
// phases) and per swept-region query, and per motion the continuous validator (exact sweeps
// by default; the hull-only variants and the previous advancement-only algorithm for
// comparison) against OMPL's DiscreteMotionValidator
// at its default resolution, on the same worlds and the same Dubins motions, with the
// collisions each misses against a dense (1 mm) ground truth.
//
//   ./collision_benchmark --benchmark_counters_tabular=true
//   (KINOSTEER_RESOURCE_PATH locates OMPL.app's Maze; /work/shared/data/omplapp otherwise)

#include <benchmark/benchmark.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <atomic>
#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/CollisionStateValidityChecker.h"
#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/collision/PlanarProblem.h"
#include "harness/ProblemBuilder.h"
#include "kinosteer/ompl/DubinsStateSpace.h"

namespace ob = ompl::base;
using namespace kinosteer;
using namespace kinosteer::collision;

namespace
{
    /// Counts the state checks OMPL's validators make.
    class CountingValidityChecker : public CollisionStateValidityChecker
    {
    public:
        using CollisionStateValidityChecker::CollisionStateValidityChecker;
        bool isValid(const ob::State *s) const override
        {
            ++count;
            return CollisionStateValidityChecker::isValid(s);
        }
        mutable std::atomic<std::size_t> count{0};
    };

    struct Scene
    {
        std::string name;
        std::shared_ptr<CollisionChecker> checker;
        std::vector<Pose2> poses;                 // random poses for the state checks
        std::shared_ptr<DubinsStateSpace> space;
        ob::SpaceInformationPtr si;
        std::shared_ptr<CountingValidityChecker> svc;
        std::shared_ptr<ob::DiscreteMotionValidator> discrete;
        // the same validator at a fine 5 cm resolution, for context
        std::shared_ptr<DubinsStateSpace> fineSpace;
        ob::SpaceInformationPtr fineSi;
        std::shared_ptr<CountingValidityChecker> fineSvc;
        std::shared_ptr<ob::DiscreteMotionValidator> fineDiscrete;
        std::vector<std::pair<ob::State *, ob::State *>> motions;
        std::vector<char> truth;                  // dense ground truth: motion collides
        std::size_t truthColliding{0};
    };

    /// Dense ground truth: the exact state check every 1 mm of the fastest footprint point.
    bool denseCollides(const CollisionChecker &c, const PathTraversal &tr)
    {
        const double T = tr.duration();
        for (double t = 0.0;; )
        {
            if (!c.isValid(tr.pose(t)))
                return true;
            if (t >= T)
                return false;
            const double v = tr.speedBound(t).pointSpeed(c.footprint().radius());
            t = std::min(T, t + (v > 0 ? 1e-3 / v : T));
        }
    }

    constexpr double kFineResolution = 0.05;  // metres

    void finish(Scene &s, double rho, double reach, std::size_t nMotions, std::mt19937_64 &rng)
    {
        const Bounds2 b = *s.checker->bounds();
        s.space = std::make_shared<DubinsStateSpace>(rho);
        ob::RealVectorBounds rb(2);
        rb.setLow(0, b.xmin);
        rb.setLow(1, b.ymin);
        rb.setHigh(0, b.xmax);
        rb.setHigh(1, b.ymax);
        s.space->setBounds(rb);
        s.si = std::make_shared<ob::SpaceInformation>(s.space);
        s.svc = std::make_shared<CountingValidityChecker>(s.si, s.checker);
        s.si->setStateValidityChecker(s.svc);
        s.si->setup();  // OMPL defaults: longest valid segment = 1 % of the maximum extent
        s.discrete = std::make_shared<ob::DiscreteMotionValidator>(s.si);
        s.fineSpace = std::make_shared<DubinsStateSpace>(rho);
        s.fineSpace->setBounds(rb);
        s.fineSpace->setup();
        s.fineSpace->setLongestValidSegmentFraction(kFineResolution / s.fineSpace->getMaximumExtent());
        s.fineSi = std::make_shared<ob::SpaceInformation>(s.fineSpace);
        s.fineSvc = std::make_shared<CountingValidityChecker>(s.fineSi, s.checker);
        s.fineSi->setStateValidityChecker(s.fineSvc);
        s.fineSi->setup();
        s.fineDiscrete = std::make_shared<ob::DiscreteMotionValidator>(s.fineSi);
        std::uniform_real_distribution<double> ux(b.xmin, b.xmax), uy(b.ymin, b.ymax), ang(-kPi, kPi),
            off(-reach, reach);
        for (int i = 0; i < 20000; ++i)
            s.poses.push_back({ux(rng), uy(rng), ang(rng)});
        while (s.motions.size() < nMotions)
        {
            const Pose2 a{ux(rng), uy(rng), ang(rng)};
            if (!s.checker->isValid(a))
                continue;
            Pose2 c{a.x + off(rng), a.y + off(rng), ang(rng)};
            if (!s.checker->isValid(c))
                continue;
            ob::State *sa = s.space->allocState(), *sc = s.space->allocState();
            setPose(sa, a);
            setPose(sc, c);
            s.motions.emplace_back(sa, sc);
            const bool hit = denseCollides(*s.checker, CarPathTraversal(a, s.space->path(sa, sc).path));
            s.truth.push_back(hit);
            s.truthColliding += hit ? 1 : 0;
        }
    }

    Scene &cluttered()
    {
        static Scene s = [] {
            Scene sc;
            sc.name = "cluttered";
            std::mt19937_64 rng(4242);
            World w;
            w.setBounds({-12.0, -12.0, 12.0, 12.0});
            std::uniform_real_distribution<double> pos(-12.0, 12.0), ext(0.2, 2.5), ang(-kPi, kPi), rad(0.15, 1.5);
            for (int i = 0; i < 22; ++i)
                w.addBox(pos(rng), pos(rng), ext(rng), ext(rng), i % 2 ? ang(rng) : 0.0);
            for (int i = 0; i < 12; ++i)
                w.addCircle(pos(rng), pos(rng), rad(rng));
            sc.checker = std::make_shared<CollisionChecker>(w, Footprint::box(1.6, 0.8, 0.5));
            finish(sc, 1.5, 6.0, 3000, rng);
            return sc;
        }();
        return s;
    }

    Scene &maze()
    {
        static Scene s = [] {
            Scene sc;
            sc.name = "Maze";
            std::string cfg;
            try
            {
                cfg = ResourceResolver().resolve("Maze_planar.cfg");
            }
            catch (const ResourceNotFoundError &)
            {
                cfg = "/work/shared/data/omplapp/Maze_planar.cfg";
            }
            const PlanarProblem p = kinosteer::harness::readPlanarProblem(cfg);
            const ResourceResolver r = p.resolver();
            sc.checker = std::make_shared<CollisionChecker>(loadWorld(p, r), loadFootprint(p, r));
            std::mt19937_64 rng(4343);
            finish(sc, 3.0, 10.0, 1000, rng);
            return sc;
        }();
        return s;
    }

    Scene &scene(int i) { return i == 0 ? cluttered() : maze(); }

    void BM_IsValid(benchmark::State &state)
    {
        Scene &s = scene(static_cast<int>(state.range(0)));
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(s.checker->isValid(s.poses[i++ % s.poses.size()]));
        state.SetLabel(s.name);
    }

    void BM_Clearance(benchmark::State &state)
    {
        Scene &s = scene(static_cast<int>(state.range(0)));
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(s.checker->clearance(s.poses[i++ % s.poses.size()]));
        state.SetLabel(s.name + " exact");
    }

    void BM_ClearanceFclGjk(benchmark::State &state)
    {
        Scene &s = scene(static_cast<int>(state.range(0)));
        static std::shared_ptr<CollisionChecker> gjk[2];
        auto &g = gjk[state.range(0)];
        if (!g)
            g = std::make_shared<CollisionChecker>(s.checker->world(), s.checker->footprint(), s.checker->bounds(),
                                                   NarrowPhase::FclIndep);
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(g->clearance(s.poses[i++ % s.poses.size()]));
        state.SetLabel(s.name + " FCL GST_INDEP");
    }

    /// One full pass over the motion set (outside the timing) for the miss counts.
    template <class Check>
    void accuracy(Scene &s, Check check, benchmark::State &state)
    {
        std::size_t missed = 0, falseHits = 0, falseBeyond = 0;
        for (std::size_t i = 0; i < s.motions.size(); ++i)
        {
            const bool ok = check(s.motions[i].first, s.motions[i].second);
            missed += (ok && s.truth[i]) ? 1 : 0;
            if (!ok && !s.truth[i])
            {
                ++falseHits;
                // a rejection of a free motion is only allowed when it comes within the margin
                const Pose2 a = poseOf(s.motions[i].first);
                const CarPathTraversal tr(a, s.space->path(s.motions[i].first, s.motions[i].second).path);
                double minClearance = INFINITY;
                for (double t = 0.0; t <= tr.duration(); t += 1e-3)
                    minClearance = std::min(minClearance, s.checker->clearance(tr.pose(t)));
                falseBeyond += minClearance > kDefaultContactMargin + 1e-3 ? 1 : 0;
            }
        }
        state.counters["motions"] = static_cast<double>(s.motions.size());
        state.counters["truth_colliding"] = static_cast<double>(s.truthColliding);
        state.counters["missed"] = static_cast<double>(missed);
        state.counters["false_collisions"] = static_cast<double>(falseHits);
        state.counters["false_beyond_margin"] = static_cast<double>(falseBeyond);
    }

    const char *pieceTestName(PieceTest t)
    {
        switch (t)
        {
            case PieceTest::Sweep:
                return "exact sweeps";
            case PieceTest::HullThenAdvancement:
                return "hull, then advancement";
            case PieceTest::HullSplit:
                return "hull, split, then advancement";
            case PieceTest::Advancement:
                return "advancement only (before)";
        }
        return "?";
    }

    /// The continuous validator; range(1) selects the PieceTest (0 = Sweep, the default).
    void BM_MotionContinuous(benchmark::State &state)
    {
        Scene &s = scene(static_cast<int>(state.range(0)));
        const auto test = static_cast<PieceTest>(state.range(1));
        const auto mv = std::make_shared<ContinuousMotionValidator>(s.si, s.checker, kDefaultContactMargin, test);
        std::size_t i = 0, n = 0;
        for (auto _ : state)
        {
            const auto &m = s.motions[i++ % s.motions.size()];
            benchmark::DoNotOptimize(mv->checkMotion(m.first, m.second));
            ++n;
        }
        // queries: sweeps and distance queries together; also separately
        state.counters["queries_per_motion"] = static_cast<double>(mv->queries()) / n;
        state.counters["sweeps_per_motion"] = static_cast<double>(mv->sweepQueries()) / n;
        state.counters["distance_per_motion"] = static_cast<double>(mv->distanceQueries()) / n;
        accuracy(s, [&](auto a, auto b) { return mv->checkMotion(a, b); }, state);
        state.SetLabel(s.name + " continuous, " + pieceTestName(test));
    }

    /// The same validator through the lastValid overload (forward order).
    void BM_MotionContinuousForward(benchmark::State &state)
    {
        Scene &s = scene(static_cast<int>(state.range(0)));
        const auto test = static_cast<PieceTest>(state.range(1));
        const auto mv = std::make_shared<ContinuousMotionValidator>(s.si, s.checker, kDefaultContactMargin, test);
        std::pair<ob::State *, double> last{nullptr, 0.0};
        std::size_t i = 0, n = 0;
        for (auto _ : state)
        {
            const auto &m = s.motions[i++ % s.motions.size()];
            benchmark::DoNotOptimize(mv->checkMotion(m.first, m.second, last));
            ++n;
        }
        state.counters["queries_per_motion"] = static_cast<double>(mv->queries()) / n;
        state.counters["sweeps_per_motion"] = static_cast<double>(mv->sweepQueries()) / n;
        state.counters["distance_per_motion"] = static_cast<double>(mv->distanceQueries()) / n;
        accuracy(s, [&](auto a, auto b) { return mv->checkMotion(a, b, last); }, state);
        state.SetLabel(s.name + " continuous forward (lastValid), " + pieceTestName(test));
    }

    void BM_Sweep(benchmark::State &state)
    {
        // one swept-region query of a straight or an arc piece of the motions
        Scene &s = scene(static_cast<int>(state.range(0)));
        static std::vector<RigidSweep2> pieces[2];
        auto &p = pieces[state.range(0)];
        if (p.empty())
            for (const auto &m : s.motions)
            {
                const Pose2 a = poseOf(m.first);
                const CarPathTraversal tr(a, s.space->path(m.first, m.second).path);
                for (double t = 0.0; t < tr.duration();)
                {
                    const auto w = tr.twistPiece(t);
                    p.push_back(RigidSweep2{tr.pose(t), w->vx, w->vy, w->omega, std::min(w->end, tr.duration()) - t});
                    t = w->end;
                }
            }
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(s.checker->sweep(p[i++ % p.size()], kDefaultContactMargin));
        state.SetLabel(s.name + " sweep of one path piece");
    }

    void BM_MotionDiscreteOmpl(benchmark::State &state)
    {
        Scene &s = scene(static_cast<int>(state.range(0)));
        s.svc->count = 0;
        std::size_t i = 0, n = 0;
        for (auto _ : state)
        {
            const auto &m = s.motions[i++ % s.motions.size()];
            benchmark::DoNotOptimize(s.discrete->checkMotion(m.first, m.second));
            ++n;
        }
        state.counters["checks_per_motion"] = static_cast<double>(s.svc->count.load()) / n;
        state.counters["resolution_m"] = s.space->getLongestValidSegmentLength();
        accuracy(s, [&](auto a, auto b) { return s.discrete->checkMotion(a, b); }, state);
        state.SetLabel(s.name + " OMPL DiscreteMotionValidator");
    }
    void BM_MotionDiscreteOmplFine(benchmark::State &state)
    {
        Scene &s = scene(static_cast<int>(state.range(0)));
        s.fineSvc->count = 0;
        std::size_t i = 0, n = 0;
        for (auto _ : state)
        {
            const auto &m = s.motions[i++ % s.motions.size()];
            benchmark::DoNotOptimize(s.fineDiscrete->checkMotion(m.first, m.second));
            ++n;
        }
        state.counters["checks_per_motion"] = static_cast<double>(s.fineSvc->count.load()) / n;
        state.counters["resolution_m"] = s.fineSpace->getLongestValidSegmentLength();
        accuracy(s, [&](auto a, auto b) { return s.fineDiscrete->checkMotion(a, b); }, state);
        state.SetLabel(s.name + " OMPL DiscreteMotionValidator at 5 cm");
    }
}  // namespace

BENCHMARK(BM_IsValid)->Arg(0)->Arg(1);
BENCHMARK(BM_Clearance)->Arg(0)->Arg(1);
BENCHMARK(BM_ClearanceFclGjk)->Arg(0)->Arg(1);
BENCHMARK(BM_Sweep)->Arg(0)->Arg(1);
BENCHMARK(BM_MotionContinuous)->ArgsProduct({{0, 1}, {0, 1, 2, 3}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MotionContinuousForward)->ArgsProduct({{0, 1}, {0, 3}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MotionDiscreteOmpl)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MotionDiscreteOmplFine)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
