// SPDX-License-Identifier: BSD-3-Clause
// One benchmark run in the calling process: space, planner, solve(), the solution measured.

#include "harness/RunExecutor.h"

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>


#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "kinosteer/collision/CollisionStateValidityChecker.h"
#include "kinosteer/collision/ContinuousControlPropagator.h"
#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "harness/ProcessPool.h"
#include "harness/RunSupport.h"

namespace kinosteer::harness
{
    namespace ob = ompl::base;
    namespace oc = ompl::control;
    namespace og = ompl::geometric;

    /// Counts validity checks (the "collision checks" of a run).
    class CountingChecker : public ob::StateValidityChecker
    {
    public:
        CountingChecker(const ob::SpaceInformationPtr &si, ob::StateValidityCheckerPtr inner)
          : StateValidityChecker(si), inner_(std::move(inner))
        {
        }
        bool isValid(const ob::State *s) const override
        {
            ++count;
            return inner_->isValid(s);
        }
        double clearance(const ob::State *s) const override { return inner_->clearance(s); }
        mutable std::atomic<long> count{0};

    private:
        ob::StateValidityCheckerPtr inner_;
    };

    namespace
    {
        const char *flag(bool b) { return b ? "1" : "0"; }

        double since(std::chrono::steady_clock::time_point t)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        }

        /// Calls a function every 0.1 s on its own thread until stopped (at once: the
        /// sampler wakes as soon as stop() is called).
        class PeriodicSampler
        {
        public:
            explicit PeriodicSampler(std::function<void()> sample)
              : thread_([this, sample = std::move(sample)] {
                    std::unique_lock<std::mutex> lock(mutex_);
                    while (!signal_.wait_for(lock, std::chrono::milliseconds(100), [&] { return done_; }))
                        sample();
                })
            {
            }
            ~PeriodicSampler() { stop(); }
            void stop()
            {
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    done_ = true;
                }
                signal_.notify_all();
                if (thread_.joinable())
                    thread_.join();
            }

        private:
            std::mutex mutex_;
            std::condition_variable signal_;
            bool done_{false};
            std::thread thread_;  // last: starts once the rest exists
        };

        /// Ends the run's child process with a timeout record if solve() has not returned
        /// @p seconds after the watchdog starts (ProcessPool's finishChildEarly). In process
        /// (no child), it does nothing. The record is built from what the watchdog owns: it
        /// never touches the planner, which is still running.
        class SolveWatchdog
        {
        public:
            SolveWatchdog(double seconds, std::function<std::string(double elapsed)> timeoutRecord)
            {
                if (!inChildProcess())
                    return;
                const auto start = std::chrono::steady_clock::now();
                thread_ = std::thread([this, seconds, start, timeoutRecord = std::move(timeoutRecord)] {
                    std::unique_lock<std::mutex> lock(mutex_);
                    if (signal_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return done_; }))
                        return;
                    lock.unlock();
                    finishChildEarly(timeoutRecord(since(start)));  // ends the process
                });
            }
            ~SolveWatchdog()
            {
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    done_ = true;
                }
                signal_.notify_all();
                if (thread_.joinable())
                    thread_.join();
            }
            SolveWatchdog(const SolveWatchdog &) = delete;
            SolveWatchdog &operator=(const SolveWatchdog &) = delete;

        private:
            std::mutex mutex_;
            std::condition_variable signal_;
            bool done_{false};
            std::thread thread_;
        };
    }  // namespace

    RunExecutor::RunExecutor(const Problem &problem, const PreparedVariant &variant, unsigned long seed)
      : pb_(problem), pv_(variant), seed_(seed), avoidingQueries_(std::make_shared<std::atomic<std::size_t>>(0))
    {
    }

    RunExecutor::~RunExecutor() = default;

    RunRecord RunExecutor::run()
    {
        // The parent constructed every planner once to check its parameters, which started
        // OMPL's seed generator: OMPL's "Random number generation already started" error is
        // certain here and harmless (every RNG of the run is made after this reseed), so it is
        // silenced, not captured.
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed_));
        const ScopedConsoleCapture capture(console_);
        record_.residentAtStart = residentMB();
        // KINOSTEER_HARNESS_PROFILE=1 prints where a run's time goes (setup, solve, measuring).
        const bool profile = std::getenv("KINOSTEER_HARNESS_PROFILE") != nullptr;
        const auto tStart = std::chrono::steady_clock::now();
        setupSpace();
        setupPlanner();
        const double setupTime = since(tStart);
        solve();
        recordCounts();
        const auto tData = std::chrono::steady_clock::now();
        recordGraph();
        recordSolution();
        record_.ok = true;
        console_.moveInto(record_);
        if (profile)
            std::cerr << "profile " << pv_.variant.label << ": setup " << setupTime << " s, solve "
                      << record_.solveTime << " s, planner data " << record_.plannerDataTime << " s, path + report "
                      << since(tData) - record_.plannerDataTime << " s\n";
        return record_;
    }

    void RunExecutor::setupSpace()
    {
        const plugin::SystemSetup &s = pb_.setup;
        const PlannerVariant &v = pv_.variant;
        if (v.geometric)
            si_ = std::make_shared<ob::SpaceInformation>(s.steeringSpace);
        else
            setupControlSpace();
        auto inner = std::make_shared<collision::CollisionStateValidityChecker>(si_, pb_.checker, s.pose);
        counting_ = std::make_shared<CountingChecker>(si_, inner);
        si_->setStateValidityChecker(counting_);
        if (v.geometric && pb_.continuous && s.traversal)
        {
            continuousMotions_ = std::make_shared<collision::ContinuousMotionValidator>(si_, pb_.checker, s.traversal);
            si_->setMotionValidator(continuousMotions_);
        }
        else if (v.geometric && s.steeringValidator)
            si_->setMotionValidator(s.steeringValidator(si_));
        applyContext();
    }

    void RunExecutor::setupControlSpace()
    {
        const plugin::SystemSetup &s = pb_.setup;
        csi_ = std::make_shared<oc::SpaceInformation>(s.controlStateSpace, s.controlSpace);
        // Steered planners steer around obstacles when the system offers it (the cars'
        // alternative_words): the cheapest collision-free word instead of the shortest.
        oc::StatePropagatorPtr propagator = pv_.variant.steered && s.avoidingPropagator
                                                ? s.avoidingPropagator(csi_.get(), pb_.checker, avoidingQueries_)
                                                : s.propagator(csi_.get(), pv_.variant.steered);
        plainPropagator_ = propagator;
        if (pb_.continuous && s.controlTraversal)
        {
            // Every propagation step is checked along its exact motion; a colliding step ends
            // in a NaN pose, which the validity checker rejects.
            const auto setPose = s.setPose;
            continuousSteps_ = std::make_shared<collision::ContinuousControlPropagator>(
                csi_.get(), propagator, pb_.checker, s.controlTraversal,
                [setPose](ob::State *st) { setPose(st, Pose2{NAN, NAN, NAN}); });
            propagator = continuousSteps_;
        }
        csi_->setStatePropagator(propagator);
        csi_->setPropagationStepSize(s.propagationStep);
        csi_->setMinMaxControlDuration(s.minControlSteps, s.maxControlSteps);
        si_ = csi_;
    }

    /// The planner's context (OMPL.app's problem.KEY settings): SpaceInformation parameters
    /// before and after setup (projection parameters exist only then), and the valid-state
    /// sampler; then the space's setup.
    void RunExecutor::applyContext()
    {
        std::map<std::string, std::string> afterSetup;
        for (const auto &[k, v] : pv_.spaceParams)
            if (si_->params().hasParam(k))
                si_->params().setParam(k, v);
            else
                afterSetup[k] = v;
        if (!pv_.sampler.empty())
        {
            const std::string type = pv_.sampler;
            const auto samplerParams = pv_.samplerParams;
            si_->setValidStateSamplerAllocator([type, samplerParams](const ob::SpaceInformation *space) {
                ob::ValidStateSamplerPtr vss = makeValidStateSampler(type, space);
                vss->params().setParams(samplerParams, true);
                return vss;
            });
        }
        si_->setup();
        for (const auto &[k, v] : afterSetup)
            si_->params().setParam(k, v);
    }

    void RunExecutor::setupPlanner()
    {
        const plugin::SystemSetup &s = pb_.setup;
        const PlannerVariant &v = pv_.variant;
        pdef_ = std::make_shared<ob::ProblemDefinition>(si_);
        ob::State *start = si_->allocState(), *goal = si_->allocState();
        s.setPose(start, pb_.start);
        s.setPose(goal, pb_.goal);
        pdef_->addStartState(start);
        si_->freeState(start);
        goal_ = std::make_shared<ob::GoalState>(si_);
        goal_->setState(goal);
        si_->freeState(goal);
        goal_->setThreshold(pb_.goalTolerance);
        pdef_->setGoal(goal_);
        objective_ = makeObjective(pb_.objective, si_, pv_.costThreshold);
        pdef_->setOptimizationObjective(objective_);
        planner_ = v.geometric ? v.makeGeometric(si_) : v.makeControl(csi_, plannerContext(pb_));
        if (pv_.name != planner_->getName())
            planner_->setName(pv_.name);
        for (const auto &[k, val] : pv_.params)
            planner_->params().setParam(k, val);
        planner_->setProblemDefinition(pdef_);
        planner_->setup();
        // Every planner and SpaceInformation parameter after setup, as OMPL's Benchmark
        // records them (the planners' own defaults included).
        std::map<std::string, std::string> all;
        planner_->params().getParams(all);
        si_->params().getParams(all);
        for (const auto &[k, val] : all)
            record_.params[oneLine(k)] = oneLine(val);
    }

    double RunExecutor::bestCost()
    {
        // The objective along the path (for control paths along their propagated states),
        // computed once per new solution.
        if (!pdef_->hasExactSolution())
            return objective_->infiniteCost().value();
        const ob::PathPtr path = pdef_->getSolutionPath();
        if (path == costedPath_)
            return costedValue_;
        costedPath_ = path;
        costedValue_ = pv_.variant.geometric
                           ? path->cost(objective_).value()
                           : controlPathCost(*path->as<oc::PathControl>(), *objective_, *csi_, *plainPropagator_).value();
        return costedValue_;
    }

    std::vector<std::string> RunExecutor::sampleProgress(double t)
    {
        const auto &plannerProgress = planner_->getPlannerProgressProperties();
        std::vector<std::string> values;
        for (const auto &n : pv_.progressNames)
        {
            if (n == "time REAL")
                values.push_back(fmt(t));
            else if (n == pv_.bestCostName && pv_.ownBestCost)
                values.push_back(fmt(bestCost()));
            else
            {
                const auto it = plannerProgress.find(n);
                values.push_back(it != plannerProgress.end() ? oneLine(it->second()) : "");
            }
        }
        return values;
    }

    /// solve() under the time limit; the progress properties (the planner's own, and the
    /// best cost) sampled every 0.1 s meanwhile, and once at the end, as OMPL's Benchmark
    /// takes them.
    void RunExecutor::solve()
    {
        const auto t0 = std::chrono::steady_clock::now();
        ob::PlannerStatus status;
        {
            // OMPL's Benchmark: solve() ends at the time limit, or once the process's resident
            // memory reaches its start + mem_limit (getProcessMemoryUsage, checked every 0.1 s).
            ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(pb_.timeLimit);
            auto stoppedAt = std::make_shared<std::atomic<double>>(0.0);
            if (pb_.memLimit > 0 && kEnforceMemoryLimit)
            {
                const double limit = record_.residentAtStart + pb_.memLimit;
                ptc = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition(
                                                                 [limit, stoppedAt] {
                                                                     const double rss = residentMB();
                                                                     if (rss < limit)
                                                                         return false;
                                                                     *stoppedAt = rss;
                                                                     return true;
                                                                 },
                                                                 0.1));
            }
            PeriodicSampler sampler([&] { record_.progress.push_back(sampleProgress(since(t0))); });
            // A planner that does not return at its time limit (one iteration that never
            // ends, e.g. a degenerate system) is stopped at the limit + grace: a timeout.
            const double residentAtStart = record_.residentAtStart;
            const SolveWatchdog watchdog(
                pb_.timeLimit + hardStopGrace(pb_.timeLimit), [this, residentAtStart](double elapsed) {
                    RunRecord r;
                    r.ok = true;
                    r.stoppedAtGrace = true;
                    r.solveTime = elapsed;
                    r.residentAtStart = residentAtStart;
                    r.pathLength = INFINITY;
                    r.cost = std::numeric_limits<double>::quiet_NaN();
                    r.props["time REAL"] = fmt(elapsed);
                    r.props["memory REAL"] = fmt(residentMB());
                    r.props["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::TIMEOUT));
                    r.props["solved BOOLEAN"] = "0";
                    r.props["seed INTEGER"] = std::to_string(seed_);
                    return serialize(r);
                });
            status = planner_->solve(ptc);
            record_.solveTime = since(t0);
            record_.residentAtStop = stoppedAt->load();
            record_.memoryExceeded = record_.residentAtStop > 0.0;
        }
        // OMPL's "memory REAL": the process's resident memory after solve(), MB (not a delta).
        const double memoryUsed = residentMB();
        record_.progress.push_back(sampleProgress(record_.solveTime));
        record_.solved = pdef_->hasExactSolution();
        auto &p = record_.props;
        p["time REAL"] = fmt(record_.solveTime);
        p["memory REAL"] = fmt(memoryUsed);
        p["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::StatusType(status)));
        p["solved BOOLEAN"] = flag(record_.solved);
        p["seed INTEGER"] = std::to_string(seed_);
    }

    /// Collision checks: state checks plus the queries (swept-region and distance) of the
    /// continuous checks, counted before the solution is measured and checked.
    void RunExecutor::recordCounts()
    {
        auto &p = record_.props;
        const long stateChecks = counting_->count.load();
        const long queries = static_cast<long>(continuousMotions_ ? continuousMotions_->queries() : 0) +
                             static_cast<long>(continuousSteps_ ? continuousSteps_->queries() : 0) +
                             static_cast<long>(avoidingQueries_->load());
        p["collision checks INTEGER"] = std::to_string(stateChecks + queries);
        p["state checks INTEGER"] = std::to_string(stateChecks);
        p["continuous check queries INTEGER"] = std::to_string(queries);
        if (continuousSteps_)
            p["colliding steps INTEGER"] = std::to_string(continuousSteps_->collidingSteps());
        // The continuous validator keeps its own (atomic) counts of valid and invalid motions.
        double validFraction = si_->getMotionValidator()->getValidMotionFraction();
        if (continuousMotions_)
        {
            const double valid = static_cast<double>(continuousMotions_->validMotions());
            const double all = valid + static_cast<double>(continuousMotions_->invalidMotions());
            validFraction = all > 0 ? valid / all : 0.0;
        }
        p["valid segment fraction REAL"] = fmt(validFraction);
    }

    /// The tree or roadmap size. A planner that reports it as a progress property (PRM's
    /// "milestone count", "edge count") is asked directly: copying a large roadmap into
    /// PlannerData costs ~0.1 s per 10⁴ milestones, more than many whole runs.
    void RunExecutor::recordGraph()
    {
        const auto tData = std::chrono::steady_clock::now();
        auto &p = record_.props;
        const auto &progress = planner_->getPlannerProgressProperties();
        const auto milestones = progress.find("milestone count INTEGER");
        const auto edges = progress.find("edge count INTEGER");
        if (milestones != progress.end() && edges != progress.end())
        {
            p["graph states INTEGER"] = oneLine(milestones->second());
            p["graph motions INTEGER"] = oneLine(edges->second());
        }
        else
        {
            ob::PlannerData data(si_);
            planner_->getPlannerData(data);
            p["graph states INTEGER"] = std::to_string(data.numVertices());
            p["graph motions INTEGER"] = std::to_string(data.numEdges());
            for (const auto &[k, val] : data.properties)
                p[oneLine(k)] = oneLine(val);
        }
        record_.plannerDataTime = since(tData);
    }

    void RunExecutor::recordSolution()
    {
        record_.pathLength = INFINITY;
        record_.cost = NAN;
        if (!pdef_->hasSolution())
            return;
        auto &p = record_.props;
        const bool exact = record_.solved;
        p["approximate solution BOOLEAN"] = flag(!exact);
        p["solution difference REAL"] = fmt(pdef_->getSolutionDifference());
        std::vector<std::array<double, 3>> poses;
        double duration = NAN, cost = NAN;
        const ob::State *last = nullptr;
        std::string matrix;
        if (pv_.variant.geometric)
            recordGeometricSolution(poses, cost, last, matrix);
        else
            recordControlSolution(poses, cost, duration, last, matrix);
        double length = 0.0;
        int cusps = 0;
        measure(poses, length, cusps);
        p["goal distance REAL"] = fmt(goal_->distanceGoal(last));
        p["path length REAL"] = fmt(length);
        p["duration REAL"] = fmt(duration);
        p["cost REAL"] = fmt(cost);
        if (pb_.setup.drivesAlongHeading)
            p["cusps INTEGER"] = std::to_string(cusps);
        record_.pathLength = length;
        record_.cost = cost;
        record_.poses = std::move(poses);
        record_.savedPath = std::move(matrix);
    }

    void RunExecutor::recordGeometricSolution(std::vector<std::array<double, 3>> &poses, double &cost,
                                              const ob::State *&last, std::string &matrix)
    {
        auto &p = record_.props;
        auto &geo = *pdef_->getSolutionPath()->as<og::PathGeometric>();
        cost = geo.cost(objective_).value();
        last = geo.getStates().back();
        // OMPL's Benchmark properties of a geometric solution, the same names and meanings
        // (length is the sum of distance(), the steering cost).
        p["solution length REAL"] = fmt(geo.length());
        p["solution smoothness REAL"] = fmt(geo.smoothness());
        p["solution clearance REAL"] = fmt(geo.clearance());
        p["solution segments INTEGER"] = std::to_string(geo.getStateCount() - 1);
        p["correct solution BOOLEAN"] = flag(geo.check());
        const unsigned int factor = si_->getStateSpace()->getValidSegmentCountFactor();
        si_->getStateSpace()->setValidSegmentCountFactor(factor * 4);
        p["correct solution strict BOOLEAN"] = flag(geo.check());
        si_->getStateSpace()->setValidSegmentCountFactor(factor);
        og::PathGeometric dense(geo);
        dense.interpolate(std::max<unsigned int>(200, dense.getStateCount() * 20));
        for (std::size_t i = 0; i < dense.getStateCount(); ++i)
        {
            const Pose2 q = pb_.setup.pose(dense.getState(i));
            poses.push_back({q.x, q.y, q.theta});
        }
        if (pb_.savePaths != SavePaths::None)
        {
            og::PathGeometric saved(geo);
            saved.interpolate();
            std::ostringstream out;
            saved.printAsMatrix(out);
            matrix = out.str();
        }
        if (pb_.simplify && record_.solved)
            recordSimplified(geo);
    }

    void RunExecutor::recordSimplified(const og::PathGeometric &geo)
    {
        auto &p = record_.props;
        og::PathGeometric simplified(geo);
        og::PathSimplifier simplifier(si_, pdef_->getGoal(), objective_);
        const auto tSimplify = std::chrono::steady_clock::now();
        simplifier.simplifyMax(simplified);
        p["simplification time REAL"] = fmt(since(tSimplify));
        p["simplified solution length REAL"] = fmt(simplified.length());
        p["simplified solution smoothness REAL"] = fmt(simplified.smoothness());
        p["simplified solution clearance REAL"] = fmt(simplified.clearance());
        p["simplified solution segments INTEGER"] = std::to_string(simplified.getStateCount() - 1);
        p["simplified correct solution BOOLEAN"] = flag(simplified.check());
        const unsigned int factor = si_->getStateSpace()->getValidSegmentCountFactor();
        si_->getStateSpace()->setValidSegmentCountFactor(factor * 4);
        p["simplified correct solution strict BOOLEAN"] = flag(simplified.check());
        si_->getStateSpace()->setValidSegmentCountFactor(factor);
        p["simplified cost REAL"] = fmt(simplified.cost(objective_).value());
    }

    void RunExecutor::recordControlSolution(std::vector<std::array<double, 3>> &poses, double &cost, double &duration,
                                            const ob::State *&last, std::string &matrix)
    {
        auto &p = record_.props;
        oc::PathControl &pc = *pdef_->getSolutionPath()->as<oc::PathControl>();
        duration = pc.length();  // PathControl::length() is the total duration
        cost = controlPathCost(pc, *objective_, *csi_, *plainPropagator_).value();
        last = pc.getStates().back();
        // OMPL's Benchmark properties of a control solution (its length is the duration, as
        // OMPL writes it).
        p["solution length REAL"] = fmt(duration);
        p["solution clearance REAL"] = fmt(pc.asGeometric().clearance());
        p["solution segments INTEGER"] = std::to_string(pc.getControlCount());
        p["correct solution BOOLEAN"] = flag(pc.check());
        // The propagated states, one per step (not steering curves). The path's steps were
        // checked when they were planned, so they are replayed without the continuous check.
        csi_->setStatePropagator(plainPropagator_);
        pc.interpolate();
        og::PathGeometric geo = pc.asGeometric();
        for (std::size_t i = 0; i < geo.getStateCount(); ++i)
        {
            const Pose2 q = pb_.setup.pose(geo.getState(i));
            poses.push_back({q.x, q.y, q.theta});
        }
        if (pb_.savePaths != SavePaths::None)
        {
            std::ostringstream out;
            pc.printAsMatrix(out);
            matrix = out.str();
        }
    }
}  // namespace kinosteer::harness
