// kinosteer_benchmark's engine: config → problem → planners × modes × runs → OMPL log.

#include "harness/BenchmarkRunner.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include "kinosteer/Version.h"
#include "kinosteer/collision/CollisionChecker.h"
#include "kinosteer/collision/CollisionStateValidityChecker.h"
#include "kinosteer/collision/ContinuousControlPropagator.h"
#include "kinosteer/collision/ContinuousMotionValidator.h"
#include "kinosteer/collision/PlanarProblem.h"
#include "kinosteer/steering/Angle.h"
#include "detail/Parse.h"
#include "harness/PlannerConfig.h"
#include "harness/PluginLoader.h"
#include "kinosteer/ompl/SteeringInformedSampler.h"

namespace kinosteer::harness
{
    namespace ob = ompl::base;
    namespace oc = ompl::control;
    namespace og = ompl::geometric;

    namespace
    {
        /// mem_limit is an address-space limit (RLIMIT_AS) on each run's process. Under
        /// AddressSanitizer the process reserves terabytes of address space for its shadow
        /// memory, so any such limit would fail every allocation: sanitizer builds do not
        /// enforce mem_limit (and say so).
#if defined(__SANITIZE_ADDRESS__)
        constexpr bool kEnforceMemoryLimit = false;
#else
        constexpr bool kEnforceMemoryLimit = true;
#endif

        /// [problem] keys the harness reads itself (the system's plugin reads its own).
        /// OMPL.app's: name, world, robot, control, start/goal, volume, statespace (with the
        /// cars' turningradius, a plugin key), threshold, objective, objective.threshold,
        /// solution_length; Kinosteer's: system, world.primitives, robot.footprint and
        /// goal_tolerance (threshold's alias).
        const std::vector<std::string> kProblemKeys = {
            "name",         "system",       "control",      "robot",        "world",        "world.primitives",
            "robot.footprint", "start.x",   "start.y",      "start.theta",  "goal.x",       "goal.y",
            "goal.theta",   "volume.min.x", "volume.min.y", "volume.max.x", "volume.max.y", "goal_tolerance",
            "threshold",    "statespace",   "objective",    "objective.threshold", "solution_length"};
        const std::vector<std::string> kBenchmarkKeys = {"time_limit", "mem_limit",   "run_count",  "output",
                                                         "save_paths", "simplify",    "seed",       "connections",
                                                         "motion_check"};
        const std::vector<std::string> kSections = {"problem", "benchmark", "planner"};
        /// Settings of a planner's context that are not SpaceInformation parameters:
        /// OMPL.app's valid-state sampler choice and the objective's cost threshold.
        const std::vector<std::string> kContextKeys = {"sampler", "objective.threshold"};
        /// OMPL.app's valid-state samplers (CFGBenchmark::allocValidStateSampler).
        const std::vector<std::string> kSamplers = {"uniform", "gaussian", "obstacle_based", "max_clearance",
                                                    "bridge_test"};

        /// The plugin's view of [problem].
        class ConfigKeys : public plugin::Keys
        {
        public:
            /// @p defaults replace the plugin's fallbacks for keys the config does not set
            /// (OMPL.app's kinematic_car has its own turning radius and speed).
            explicit ConfigKeys(const IniConfig &c, std::map<std::string, double> defaults = {})
              : c_(c), defaults_(std::move(defaults))
            {
            }
            bool has(const std::string &k) const override { return c_.has("problem", k); }
            double number(const std::string &k, double fallback) const override
            {
                const auto d = defaults_.find(k);
                return c_.number("problem", k, d != defaults_.end() && !has(k) ? d->second : fallback);
            }
            std::string string(const std::string &k, const std::string &fallback) const override
            {
                return c_.string("problem", k, fallback);
            }
            [[noreturn]] void fail(const std::string &k, const std::string &m) const override
            {
                const IniEntry *e = c_.find("problem", k);
                throw ConfigError((e ? c_.where(*e) : c_.path()) + ": key '" + k + "' " + m);
            }

        private:
            const IniConfig &c_;
            std::map<std::string, double> defaults_;
        };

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

        std::string fmt(double v)
        {
            if (std::isnan(v))
                return "nan";
            if (std::isinf(v))
                return "inf";
            std::ostringstream o;
            o << std::setprecision(12) << v;
            return o.str();
        }

        /// Workspace length and cusps of a dense pose sequence: Σ‖Δp‖, and sign changes of
        /// the motion along the heading.
        void measure(const std::vector<std::array<double, 3>> &poses, double &length, int &cusps)
        {
            length = 0.0;
            cusps = 0;
            int gear = 0;
            for (std::size_t i = 1; i < poses.size(); ++i)
            {
                const double dx = poses[i][0] - poses[i - 1][0], dy = poses[i][1] - poses[i - 1][1];
                const double d = std::hypot(dx, dy);
                length += d;
                if (d < 1e-9)
                    continue;
                const double along = dx * std::cos(poses[i - 1][2]) + dy * std::sin(poses[i - 1][2]);
                const int g = along >= 0 ? 1 : -1;
                if (gear != 0 && g != gear)
                    ++cusps;
                gear = g;
            }
        }

        /// The optimization objective of a benchmark (OMPL.app's `objective` key).
        enum class ObjectiveKind
        {
            Length,          ///< path length: the steering cost (OMPL's PathLengthOptimizationObjective)
            MaxMinClearance, ///< OMPL's MaximizeMinClearanceObjective (larger is better)
            MechanicalWork   ///< OMPL's MechanicalWorkOptimizationObjective
        };

        const char *toString(ObjectiveKind k)
        {
            switch (k)
            {
                case ObjectiveKind::MaxMinClearance:
                    return "max_min_clearance";
                case ObjectiveKind::MechanicalWork:
                    return "mechanical_work";
                default:
                    return "length";
            }
        }

        /// Which solution paths are written to files (OMPL.app's `save_paths`).
        enum class SavePaths
        {
            None,
            All,
            Best
        };

        struct Problem
        {
            std::string name;
            std::shared_ptr<LoadedSystem> system;
            plugin::SystemSetup setup;
            std::shared_ptr<const collision::CollisionChecker> checker;
            Pose2 start, goal;
            double goalTolerance{1e-6};
            ob::RealVectorBounds bounds{2};
            double timeLimit{1.0}, memLimit{0.0};
            unsigned int runCount{1};
            unsigned long seed{1};
            bool continuous{true};  ///< motion_check = continuous (else discrete)
            bool geometricOnly{false};  ///< OMPL.app's `statespace` problems: geometric planners only
            std::string statespace;     ///< OMPL.app's statespace value, if given
            ObjectiveKind objective{ObjectiveKind::Length};
            std::optional<double> costThreshold;  ///< objective.threshold, or solution_length
            bool simplify{true};                  ///< OMPL.app's default
            SavePaths savePaths{SavePaths::None};
            std::vector<ConnectionMode> modes;
            std::vector<Setting> context;  ///< [problem] settings of every planner's space information
            std::vector<std::string> problemKeys;  ///< the [problem] keys of the harness and the system (for suggestions)
            std::vector<PlannerInstance> planners;
        };

        /// One planner variant ready to run: what the child needs beyond the problem.
        struct PreparedVariant
        {
            PlannerVariant variant;
            std::string name;  ///< the planner's name (OMPL's, or the config's NAME.name)
            std::map<std::string, std::string> params;         ///< planner parameters it has
            std::map<std::string, std::string> spaceParams;    ///< SpaceInformation parameters
            std::map<std::string, std::string> samplerParams;  ///< valid-state sampler parameters
            std::string sampler;                               ///< "" = OMPL's default
            std::optional<double> costThreshold;
            std::vector<std::string> progressNames;  ///< sorted, with "time REAL"
            std::string bestCostName;  ///< the best-cost progress property ("best cost REAL", or the planner's own)
            bool ownBestCost{false};   ///< the best cost is measured here (the planner has none, or is a control planner)
        };

        /// What a child reports back, one "key\tvalue" per line.
        struct RunOutcome
        {
            std::map<std::string, std::string> props;
            std::vector<std::vector<std::string>> progress;
            std::vector<std::array<double, 3>> poses;
            std::map<std::string, std::string> params;  ///< the planner's and space's parameters after setup
            std::string savedPath;                      ///< the solution as OMPL's printAsMatrix, if asked for
            std::string error;  ///< what the run threw, if it did
            double plannerDataTime{0.0};  ///< getPlannerData() for the tree size, seconds
            bool ok{false};
        };

        void sendLine(int fd, const std::string &line)
        {
            const std::string l = line + "\n";
            std::size_t done = 0;
            while (done < l.size())
            {
                const ssize_t w = ::write(fd, l.data() + done, l.size() - done);
                if (w <= 0)
                    return;
                done += static_cast<std::size_t>(w);
            }
        }

        /// Tabs and newlines cannot travel inside one "key\tvalue" line.
        std::string oneLine(std::string s)
        {
            std::replace(s.begin(), s.end(), '\n', ' ');
            std::replace(s.begin(), s.end(), '\t', ' ');
            return s;
        }

        PlannerContext plannerContext(const Problem &pb)
        {
            PlannerContext ctx;
            ctx.workspace = {pb.bounds.low[0], pb.bounds.low[1], pb.bounds.high[0], pb.bounds.high[1]};
            ctx.pose = pb.setup.pose;
            ctx.setPose = pb.setup.setPose;
            ctx.realVectorState =
                dynamic_cast<const ob::RealVectorStateSpace *>(pb.setup.controlStateSpace.get()) != nullptr;
            return ctx;
        }

        /// One of OMPL.app's valid-state samplers by name (kSamplers).
        ob::ValidStateSamplerPtr makeValidStateSampler(const std::string &type, const ob::SpaceInformation *si)
        {
            if (type == "uniform")
                return std::make_shared<ob::UniformValidStateSampler>(si);
            if (type == "gaussian")
                return std::make_shared<ob::GaussianValidStateSampler>(si);
            if (type == "obstacle_based")
                return std::make_shared<ob::ObstacleBasedValidStateSampler>(si);
            if (type == "max_clearance")
                return std::make_shared<ob::MaximizeClearanceValidStateSampler>(si);
            if (type == "bridge_test")
                return std::make_shared<ob::BridgeTestValidStateSampler>(si);
            throw std::invalid_argument("unknown valid-state sampler '" + type + "'");
        }

        ob::OptimizationObjectivePtr makeObjective(const Problem &pb, const ob::SpaceInformationPtr &si,
                                                   const std::optional<double> &threshold)
        {
            ob::OptimizationObjectivePtr o;
            switch (pb.objective)
            {
                case ObjectiveKind::MaxMinClearance:
                    o = std::make_shared<ob::MaximizeMinClearanceObjective>(si);
                    break;
                case ObjectiveKind::MechanicalWork:
                    o = std::make_shared<ob::MechanicalWorkOptimizationObjective>(si);
                    break;
                default:
                    // Path length, with an admissible informed sampler on the steering spaces.
                    o = std::make_shared<SteeringPathLengthObjective>(si);
            }
            if (threshold)
                o->setCostThreshold(ob::Cost(*threshold));
            return o;
        }

        /// The objective's cost of a control path, along its propagated states (OMPL 1.5.2's
        /// PathControl::cost returns 0): initial cost, the motion costs of every propagation
        /// step, terminal cost — as PathGeometric::cost along the same states. @p propagator
        /// replays the controls (without collision checks: they were checked when planned).
        ob::Cost controlPathCost(const oc::PathControl &pc, const ob::OptimizationObjective &obj,
                                 const oc::SpaceInformation &si, const oc::StatePropagator &propagator)
        {
            if (pc.getStateCount() == 0)
                return obj.identityCost();
            ob::State *a = si.cloneState(pc.getState(0)), *b = si.allocState();
            ob::Cost c = obj.initialCost(a);
            const double step = si.getPropagationStepSize();
            for (std::size_t i = 0; i < pc.getControlCount(); ++i)
            {
                const double duration = pc.getControlDuration(i);
                const auto steps = static_cast<unsigned int>(std::floor(duration / step + 0.5));
                for (unsigned int k = 0; k < steps; ++k)
                {
                    propagator.propagate(a, pc.getControl(i), step, b);
                    c = obj.combineCosts(c, obj.motionCost(a, b));
                    std::swap(a, b);
                }
            }
            c = obj.combineCosts(c, obj.terminalCost(a));
            si.freeState(a);
            si.freeState(b);
            return c;
        }

        /// Resident memory of this process, MB (/proc/self/statm).
        double residentMB()
        {
            std::ifstream statm("/proc/self/statm");
            long size = 0, resident = 0;
            statm >> size >> resident;
            return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
        }

        /// Peak resident memory of this process so far, MB.
        double peakResidentMB()
        {
            struct rusage ru;
            getrusage(RUSAGE_SELF, &ru);
            return static_cast<double>(ru.ru_maxrss) / 1024.0;
        }

        /// Applies the variant's SpaceInformation parameters that exist now (the projection's
        /// appear when the space is set up) and returns those that do not yet.
        std::map<std::string, std::string> applySpaceParams(ob::SpaceInformation &si,
                                                            const std::map<std::string, std::string> &params)
        {
            std::map<std::string, std::string> later;
            for (const auto &[k, v] : params)
                if (si.params().hasParam(k))
                    si.params().setParam(k, v);
                else
                    later[k] = v;
            return later;
        }

        /// The work of one run, in the child process.
        [[noreturn]] void childRun(const Problem &pb, const PreparedVariant &pv, unsigned long seed, int fd)
        {
            const PlannerVariant &v = pv.variant;
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
            // KINOSTEER_HARNESS_PROFILE=1 prints where a run's time goes (setup, solve, measuring).
            const bool profile = std::getenv("KINOSTEER_HARNESS_PROFILE") != nullptr;
            const auto tStart = std::chrono::steady_clock::now();
            auto since = [](std::chrono::steady_clock::time_point t) {
                return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
            };
            if (pb.memLimit > 0 && kEnforceMemoryLimit)
            {
                struct rlimit rl;
                rl.rlim_cur = rl.rlim_max = static_cast<rlim_t>(pb.memLimit * 1024.0 * 1024.0);
                setrlimit(RLIMIT_AS, &rl);
            }
            const plugin::SystemSetup &s = pb.setup;
            ob::SpaceInformationPtr si;
            oc::SpaceInformationPtr csi;
            oc::StatePropagatorPtr plainPropagator;  // the dynamics without collision checks
            std::shared_ptr<collision::ContinuousControlPropagator> continuousSteps;
            std::shared_ptr<collision::ContinuousMotionValidator> continuousMotions;
            auto avoidingQueries = std::make_shared<std::atomic<std::size_t>>(0);
            if (v.geometric)
                si = std::make_shared<ob::SpaceInformation>(s.steeringSpace);
            else
            {
                csi = std::make_shared<oc::SpaceInformation>(s.controlStateSpace, s.controlSpace);
                // Steered planners steer around obstacles when the system offers it (the cars'
                // alternative_words): the cheapest collision-free word instead of the shortest.
                oc::StatePropagatorPtr propagator = v.steered && s.avoidingPropagator
                                                        ? s.avoidingPropagator(csi.get(), pb.checker, avoidingQueries)
                                                        : s.propagator(csi.get(), v.steered);
                plainPropagator = propagator;
                if (pb.continuous && s.controlTraversal)
                {
                    // Every propagation step is checked along its exact motion; a colliding
                    // step ends in a NaN pose, which the validity checker rejects.
                    const auto setPose = s.setPose;
                    continuousSteps = std::make_shared<collision::ContinuousControlPropagator>(
                        csi.get(), propagator, pb.checker, s.controlTraversal, [setPose](ob::State *st) {
                            setPose(st, Pose2{NAN, NAN, NAN});
                        });
                    propagator = continuousSteps;
                }
                csi->setStatePropagator(propagator);
                csi->setPropagationStepSize(s.propagationStep);
                csi->setMinMaxControlDuration(s.minControlSteps, s.maxControlSteps);
                si = csi;
            }
            auto inner = std::make_shared<collision::CollisionStateValidityChecker>(si, pb.checker, s.pose);
            auto counting = std::make_shared<CountingChecker>(si, inner);
            si->setStateValidityChecker(counting);
            if (v.geometric && pb.continuous && s.traversal)
            {
                continuousMotions = std::make_shared<collision::ContinuousMotionValidator>(si, pb.checker, s.traversal);
                si->setMotionValidator(continuousMotions);
            }
            else if (v.geometric && s.steeringValidator)
                si->setMotionValidator(s.steeringValidator(si));
            // The planner's context (OMPL.app's problem.KEY settings): SpaceInformation
            // parameters before and after setup (projection parameters exist only then), and
            // the valid-state sampler.
            const auto afterSetup = applySpaceParams(*si, pv.spaceParams);
            if (!pv.sampler.empty())
            {
                const std::string type = pv.sampler;
                const auto samplerParams = pv.samplerParams;
                si->setValidStateSamplerAllocator([type, samplerParams](const ob::SpaceInformation *space) {
                    ob::ValidStateSamplerPtr vss = makeValidStateSampler(type, space);
                    vss->params().setParams(samplerParams, true);
                    return vss;
                });
            }
            si->setup();
            for (const auto &[k, val] : afterSetup)
                si->params().setParam(k, val);
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::State *start = si->allocState(), *goal = si->allocState();
            s.setPose(start, pb.start);
            s.setPose(goal, pb.goal);
            pdef->addStartState(start);
            auto g = std::make_shared<ob::GoalState>(si);
            g->setState(goal);
            g->setThreshold(pb.goalTolerance);
            pdef->setGoal(g);
            const ob::OptimizationObjectivePtr objective = makeObjective(pb, si, pv.costThreshold);
            pdef->setOptimizationObjective(objective);
            ob::PlannerPtr planner = v.geometric ? v.makeGeometric(si) : v.makeControl(csi, plannerContext(pb));
            if (pv.name != planner->getName())
                planner->setName(pv.name);
            for (const auto &[k, val] : pv.params)
                planner->params().setParam(k, val);
            planner->setProblemDefinition(pdef);
            planner->setup();
            // Every planner and SpaceInformation parameter after setup, as OMPL's Benchmark
            // records them (the planners' own defaults included).
            {
                std::map<std::string, std::string> all;
                planner->params().getParams(all);
                si->params().getParams(all);
                for (const auto &[k, val] : all)
                    sendLine(fd, "param\t" + oneLine(k) + "\t" + oneLine(val));
            }
            const double setupTime = since(tStart);

            // The real cost of the best solution so far: the objective along the path (for
            // control paths along their propagated states, computed once per new solution).
            ob::PathPtr costedPath;
            double costedValue = INFINITY;
            auto bestCost = [&]() -> double {
                if (!pdef->hasExactSolution())
                    return objective->infiniteCost().value();
                const ob::PathPtr path = pdef->getSolutionPath();
                if (path == costedPath)
                    return costedValue;
                costedPath = path;
                costedValue = v.geometric ? path->cost(objective).value()
                                          : controlPathCost(*path->as<oc::PathControl>(), *objective, *csi,
                                                            *plainPropagator)
                                                .value();
                return costedValue;
            };

            // The progress properties (the planner's own, and the best cost), sampled every
            // 0.1 s while the planner runs; the sampler wakes as soon as the planner returns.
            const auto &plannerProgress = planner->getPlannerProgressProperties();
            auto sampleProgress = [&](double t) {
                std::vector<std::string> values;
                for (const auto &n : pv.progressNames)
                {
                    if (n == "time REAL")
                        values.push_back(fmt(t));
                    else if (n == pv.bestCostName && pv.ownBestCost)
                        values.push_back(fmt(bestCost()));
                    else
                    {
                        const auto it = plannerProgress.find(n);
                        values.push_back(it != plannerProgress.end() ? oneLine(it->second()) : "");
                    }
                }
                return values;
            };
            bool done = false;
            std::mutex doneMutex;
            std::condition_variable doneSignal;
            std::vector<std::vector<std::string>> samples;
            const double memoryBefore = residentMB();
            const auto t0 = std::chrono::steady_clock::now();
            std::thread sampler([&] {
                std::unique_lock<std::mutex> lock(doneMutex);
                while (!done)
                {
                    if (doneSignal.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; }))
                        break;
                    samples.push_back(sampleProgress(since(t0)));
                }
            });
            auto stopSampler = [&] {
                {
                    std::lock_guard<std::mutex> lock(doneMutex);
                    done = true;
                }
                doneSignal.notify_all();
                sampler.join();
            };
            ob::PlannerStatus status;
            try
            {
                status = planner->solve(ob::timedPlannerTerminationCondition(pb.timeLimit));
            }
            catch (...)
            {
                stopSampler();
                throw;
            }
            const double elapsed = since(t0);
            stopSampler();
            const double memoryUsed = std::max(0.0, peakResidentMB() - memoryBefore);
            // The last sample is the state at the end of the run, as OMPL's Benchmark takes it.
            samples.push_back(sampleProgress(elapsed));

            const bool haveSolution = pdef->hasSolution();
            const bool exact = pdef->hasExactSolution();
            sendLine(fd, "time REAL\t" + fmt(elapsed));
            sendLine(fd, "memory REAL\t" + fmt(memoryUsed));
            sendLine(fd, "status ENUM\t" + std::to_string(static_cast<int>(ob::PlannerStatus::StatusType(status))));
            sendLine(fd, "solved BOOLEAN\t" + std::string(exact ? "1" : "0"));
            // Collision checks: state checks plus the queries (swept-region and distance) of
            // the continuous checks, counted before the solution is measured and checked.
            const long stateChecks = counting->count.load();
            const long queries = static_cast<long>(continuousMotions ? continuousMotions->queries() : 0) +
                                 static_cast<long>(continuousSteps ? continuousSteps->queries() : 0) +
                                 static_cast<long>(avoidingQueries->load());
            sendLine(fd, "collision checks INTEGER\t" + std::to_string(stateChecks + queries));
            sendLine(fd, "state checks INTEGER\t" + std::to_string(stateChecks));
            sendLine(fd, "continuous check queries INTEGER\t" + std::to_string(queries));
            if (continuousSteps)
                sendLine(fd, "colliding steps INTEGER\t" + std::to_string(continuousSteps->collidingSteps()));
            // The continuous validator keeps its own (atomic) counts of valid and invalid motions.
            double validFraction = si->getMotionValidator()->getValidMotionFraction();
            if (continuousMotions)
            {
                const double valid = static_cast<double>(continuousMotions->validMotions());
                const double all = valid + static_cast<double>(continuousMotions->invalidMotions());
                validFraction = all > 0 ? valid / all : 0.0;
            }
            sendLine(fd, "valid segment fraction REAL\t" + fmt(validFraction));
            sendLine(fd, "seed INTEGER\t" + std::to_string(seed));
            const auto tData = std::chrono::steady_clock::now();
            // The tree or roadmap size. A planner that reports it as a progress property
            // (PRM's "milestone count", "edge count") is asked directly: copying a large
            // roadmap into PlannerData costs ~0.1 s per 10⁴ milestones, more than many whole runs.
            const auto milestones = plannerProgress.find("milestone count INTEGER");
            const auto edges = plannerProgress.find("edge count INTEGER");
            if (milestones != plannerProgress.end() && edges != plannerProgress.end())
            {
                sendLine(fd, "graph states INTEGER\t" + milestones->second());
                sendLine(fd, "graph motions INTEGER\t" + edges->second());
            }
            else
            {
                ob::PlannerData data(si);
                planner->getPlannerData(data);
                sendLine(fd, "graph states INTEGER\t" + std::to_string(data.numVertices()));
                sendLine(fd, "graph motions INTEGER\t" + std::to_string(data.numEdges()));
                for (const auto &[k, val] : data.properties)
                    sendLine(fd, oneLine(k) + "\t" + oneLine(val));
            }
            const double dataTime = since(tData);
            sendLine(fd, "planner data time\t" + fmt(dataTime));
            if (haveSolution)
            {
                sendLine(fd, "approximate solution BOOLEAN\t" + std::string(exact ? "0" : "1"));
                sendLine(fd, "solution difference REAL\t" + fmt(pdef->getSolutionDifference()));
                const ob::PathPtr path = pdef->getSolutionPath();
                std::vector<std::array<double, 3>> poses;
                double duration = NAN;
                double cost = NAN;
                const ob::State *last = nullptr;
                std::ostringstream matrix;
                if (v.geometric)
                {
                    auto &geo = *path->as<og::PathGeometric>();
                    cost = geo.cost(objective).value();
                    last = geo.getStates().back();
                    // OMPL's Benchmark properties of a geometric solution, the same names and
                    // meanings (length is the sum of distance(), the steering cost).
                    sendLine(fd, "solution length REAL\t" + fmt(geo.length()));
                    sendLine(fd, "solution smoothness REAL\t" + fmt(geo.smoothness()));
                    sendLine(fd, "solution clearance REAL\t" + fmt(geo.clearance()));
                    sendLine(fd, "solution segments INTEGER\t" + std::to_string(geo.getStateCount() - 1));
                    sendLine(fd, "correct solution BOOLEAN\t" + std::string(geo.check() ? "1" : "0"));
                    const unsigned int factor = si->getStateSpace()->getValidSegmentCountFactor();
                    si->getStateSpace()->setValidSegmentCountFactor(factor * 4);
                    sendLine(fd, "correct solution strict BOOLEAN\t" + std::string(geo.check() ? "1" : "0"));
                    si->getStateSpace()->setValidSegmentCountFactor(factor);
                    og::PathGeometric dense(geo);
                    dense.interpolate(std::max<unsigned int>(200, dense.getStateCount() * 20));
                    for (std::size_t i = 0; i < dense.getStateCount(); ++i)
                    {
                        const Pose2 p = s.pose(dense.getState(i));
                        poses.push_back({p.x, p.y, p.theta});
                    }
                    if (pb.savePaths != SavePaths::None)
                    {
                        og::PathGeometric saved(geo);
                        saved.interpolate();
                        saved.printAsMatrix(matrix);
                    }
                    if (pb.simplify && exact)
                    {
                        og::PathGeometric simplified(geo);
                        og::PathSimplifier simplifier(si, pdef->getGoal(), objective);
                        const auto tSimplify = std::chrono::steady_clock::now();
                        simplifier.simplifyMax(simplified);
                        sendLine(fd, "simplification time REAL\t" + fmt(since(tSimplify)));
                        sendLine(fd, "simplified solution length REAL\t" + fmt(simplified.length()));
                        sendLine(fd, "simplified solution smoothness REAL\t" + fmt(simplified.smoothness()));
                        sendLine(fd, "simplified solution clearance REAL\t" + fmt(simplified.clearance()));
                        sendLine(fd, "simplified solution segments INTEGER\t" +
                                         std::to_string(simplified.getStateCount() - 1));
                        sendLine(fd, "simplified correct solution BOOLEAN\t" +
                                         std::string(simplified.check() ? "1" : "0"));
                        si->getStateSpace()->setValidSegmentCountFactor(factor * 4);
                        sendLine(fd, "simplified correct solution strict BOOLEAN\t" +
                                         std::string(simplified.check() ? "1" : "0"));
                        si->getStateSpace()->setValidSegmentCountFactor(factor);
                        sendLine(fd, "simplified cost REAL\t" + fmt(simplified.cost(objective).value()));
                    }
                }
                else
                {
                    oc::PathControl &pc = *path->as<oc::PathControl>();
                    duration = pc.length();  // PathControl::length() is the total duration
                    cost = controlPathCost(pc, *objective, *csi, *plainPropagator).value();
                    last = pc.getStates().back();
                    // OMPL's Benchmark properties of a control solution (its length is the
                    // duration, as OMPL writes it).
                    sendLine(fd, "solution length REAL\t" + fmt(duration));
                    sendLine(fd, "solution clearance REAL\t" + fmt(pc.asGeometric().clearance()));
                    sendLine(fd, "solution segments INTEGER\t" + std::to_string(pc.getControlCount()));
                    sendLine(fd, "correct solution BOOLEAN\t" + std::string(pc.check() ? "1" : "0"));
                    // The propagated states, one per step (not steering curves). The path's
                    // steps were checked when they were planned, so they are replayed without
                    // the continuous check.
                    csi->setStatePropagator(plainPropagator);
                    pc.interpolate();
                    og::PathGeometric geo = pc.asGeometric();
                    for (std::size_t i = 0; i < geo.getStateCount(); ++i)
                    {
                        const Pose2 p = s.pose(geo.getState(i));
                        poses.push_back({p.x, p.y, p.theta});
                    }
                    if (pb.savePaths != SavePaths::None)
                        pc.printAsMatrix(matrix);
                }
                double length = 0.0;
                int cusps = 0;
                measure(poses, length, cusps);
                sendLine(fd, "goal distance REAL\t" + fmt(g->distanceGoal(last)));
                sendLine(fd, "path length REAL\t" + fmt(length));
                sendLine(fd, "duration REAL\t" + fmt(duration));
                sendLine(fd, "cost REAL\t" + fmt(cost));
                if (s.drivesAlongHeading)
                    sendLine(fd, "cusps INTEGER\t" + std::to_string(cusps));
                for (const auto &p : poses)
                    sendLine(fd, "pose\t" + fmt(p[0]) + " " + fmt(p[1]) + " " + fmt(p[2]));
                std::istringstream rows(matrix.str());
                std::string row;
                while (std::getline(rows, row))
                    sendLine(fd, "pathrow\t" + oneLine(row));
            }
            for (const auto &sample : samples)
            {
                std::string line = "progress";
                for (const auto &value : sample)
                    line += "\t" + value;
                sendLine(fd, line);
            }
            sendLine(fd, "end\t1");
            if (profile)
                std::cerr << "profile " << v.label << ": setup " << setupTime << " s, solve " << elapsed
                          << " s, planner data " << dataTime << " s, path + report " << since(tData) - dataTime
                          << " s\n";
            // The result is out: leave without tearing the planner's data structures down
            // (freeing a large tree would only add to the measured overhead).
            close(fd);
            _exit(0);
        }

        RunOutcome parseOutcome(const std::string &text)
        {
            RunOutcome r;
            std::istringstream in(text);
            std::string line;
            while (std::getline(in, line))
            {
                const auto tab = line.find('\t');
                if (tab == std::string::npos)
                    continue;
                const std::string k = line.substr(0, tab), v = line.substr(tab + 1);
                if (k == "pose")
                {
                    std::array<double, 3> p{};
                    std::istringstream ps(v);
                    ps >> p[0] >> p[1] >> p[2];
                    r.poses.push_back(p);
                }
                else if (k == "progress")
                {
                    std::vector<std::string> values;
                    std::size_t from = 0;
                    while (true)
                    {
                        const auto next = v.find('\t', from);
                        values.push_back(v.substr(from, next == std::string::npos ? std::string::npos : next - from));
                        if (next == std::string::npos)
                            break;
                        from = next + 1;
                    }
                    r.progress.push_back(std::move(values));
                }
                else if (k == "param")
                {
                    const auto t2 = v.find('\t');
                    if (t2 != std::string::npos)
                        r.params[v.substr(0, t2)] = v.substr(t2 + 1);
                }
                else if (k == "pathrow")
                    r.savedPath += v + "\n";
                else if (k == "end")
                    r.ok = true;
                else if (k == "error")
                    r.error = v;
                else if (k == "planner data time")
                    r.plannerDataTime = std::atof(v.c_str());
                else
                    r.props[k] = v;
            }
            return r;
        }

        /// A deterministic per-run seed from the experiment seed, the planner and the run.
        unsigned long runSeed(unsigned long base, const std::string &planner, unsigned int run)
        {
            std::uint64_t h = 1469598103934665603ull ^ base;
            for (char c : planner)
                h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
            h = (h ^ run) * 1099511628211ull;
            return static_cast<unsigned long>((h >> 16) % 2000000000ull) + 1;
        }

        /// The system a config asks for: Kinosteer's `system`, OMPL.app's `control` (its
        /// kinematic car), OMPL.app's `statespace` (a Dubins or Reeds–Shepp SE(2) problem,
        /// geometric planners only), or OMPL.app's rigid body in SE(2).
        std::string resolveSystem(const IniConfig &cfg, Problem &pb, std::map<std::string, double> &keyDefaults,
                                  std::vector<std::string> &warnings)
        {
            auto where = [&](const char *k) { return cfg.where(*cfg.find("problem", k)); };
            std::string system = cfg.string("problem", "system", "");
            const std::string control = cfg.string("problem", "control", "");
            pb.statespace = cfg.string("problem", "statespace", "");
            if (!control.empty())
            {
                if (!system.empty())
                    throw ConfigError(where("control") + ": control = " + control + " and system = " + system +
                                      " both choose the system; give one of them");
                if (control != "kinematic_car")
                    throw ConfigError(where("control") + ": control = " + control +
                                      " is an OMPL.app system Kinosteer does not support (supported: kinematic_car, "
                                      "or system = se2 | dubins | reeds_shepp | unicycle_sinusoid | "
                                      "lqr_double_integrator)");
                // OMPL.app's kinematic car: speed |u0| <= 5 m/s, steering angle |u1| <= 30 deg,
                // axle distance L = 1, so the tightest turn has radius L / tan(30 deg) = sqrt(3).
                keyDefaults = {{"turningradius", std::sqrt(3.0)}, {"speed", 5.0}};
                warnings.push_back(where("control") +
                                   ": OMPL.app's kinematic_car is planned as the reeds_shepp system (turning "
                                   "radius sqrt(3) m and speed 5 m/s, OMPL.app's bounds, unless the config sets "
                                   "turningradius / speed)");
                if (!pb.statespace.empty())
                    warnings.push_back(where("statespace") + ": statespace is ignored with control = " + control +
                                       ", as OMPL.app ignores it");
                pb.statespace.clear();
                return "reeds_shepp";
            }
            if (!pb.statespace.empty())
            {
                // OMPL.app's SE(2) problems on a car's state space (BenchmarkTypes.cpp,
                // SE2Benchmark::configure): geometric planners on OMPL's Dubins or Reeds–Shepp
                // space with `turningradius` (default 1).
                static const std::map<std::string, std::string> mapped = {
                    {"dubins", "dubins"}, {"dubinssymmetric", "dubins"}, {"reedsshepp", "reeds_shepp"}, {"se2", "se2"},
                    {"SE2", "se2"}};
                const auto it = mapped.find(pb.statespace);
                if (it == mapped.end())
                {
                    std::string msg = where("statespace") + ": statespace = " + pb.statespace + " is not one of " +
                                      "dubins, dubinssymmetric, reedsshepp (or se2 for the rigid body)";
                    if (auto n = nearest(pb.statespace, {"dubins", "dubinssymmetric", "reedsshepp", "se2"}))
                        msg += " (did you mean '" + *n + "'?)";
                    throw ConfigError(msg);
                }
                if (!system.empty() && system != it->second)
                    throw ConfigError(where("system") + ": system = " + system + " contradicts statespace = " +
                                      pb.statespace + " (the " + it->second + " system)");
                if (pb.statespace == "dubinssymmetric")
                {
                    // OMPL's DubinsStateSpace(ρ, true): the dubins system's symmetric mode.
                    if (cfg.has("problem", "symmetric") && cfg.requireNumber("problem", "symmetric") != 1.0)
                        throw ConfigError(cfg.where(*cfg.find("problem", "symmetric")) +
                                          ": symmetric contradicts statespace = dubinssymmetric");
                    keyDefaults["symmetric"] = 1.0;
                }
                pb.geometricOnly = it->second != "se2";
                return it->second;
            }
            return system.empty() ? "se2" : system;
        }

        /// A number of @p key in @p section that must be > 0 (when given).
        std::optional<double> positive(const IniConfig &cfg, const std::string &section, const std::string &key)
        {
            if (!cfg.has(section, key))
                return std::nullopt;
            const double v = cfg.requireNumber(section, key);
            if (!(v > 0))
                throw ConfigError(cfg.where(*cfg.find(section, key)) + ": " + key + " must be > 0, got " +
                                  cfg.find(section, key)->value);
            return v;
        }

        Problem buildProblem(const IniConfig &cfg, const BenchmarkOptions &opt, std::vector<std::string> &warnings)
        {
            Problem pb;
            cfg.rejectSectionsOtherThan(kSections);
            if (!cfg.hasSection("problem"))
                throw ConfigError(cfg.path() + ": missing [problem] section");
            pb.name = cfg.string("problem", "name", "kinosteer");
            std::map<std::string, double> keyDefaults;
            const std::string system = resolveSystem(cfg, pb, keyDefaults, warnings);
            for (const char *k : {"start.z", "goal.z", "start.axis.x", "goal.axis.x", "volume.min.z"})
                if (cfg.has("problem", k))
                    throw ConfigError(cfg.where(*cfg.find("problem", k)) + ": " + k +
                                      ": SE(3) problems are not supported (Kinosteer plans planar problems)");
            PluginLoader loader(opt.pluginPath);
            try
            {
                pb.system = loader.load(system);
            }
            catch (const PluginError &e)
            {
                const IniEntry *se = cfg.find("problem", "system");
                throw ConfigError((se ? cfg.where(*se) : cfg.path()) + ": " + e.what());
            }
            // Geometry through the collision module, from the [problem] keys read here (their
            // numbers are checked first, so that errors name their lines). Files resolve
            // OMPL.app's way: the config's folder, --resource-path, then KINOSTEER_RESOURCE_PATH.
            std::map<std::string, std::string> problemKeys;
            for (const IniEntry *e : cfg.section("problem"))
                problemKeys[e->key] = e->value;
            for (const char *k : {"start.x", "start.y", "start.theta", "goal.x", "goal.y", "goal.theta",
                                  "volume.min.x", "volume.min.y", "volume.max.x", "volume.max.y"})
                if (cfg.has("problem", k))
                    cfg.requireNumber("problem", k);
            collision::PlanarProblem planar = collision::planarProblemFromKeys(problemKeys, cfg.path(), cfg.path());
            for (const auto &k : kProblemKeys)
                if (cfg.has("problem", k))
                    cfg.use("problem", k);
            if (!planar.bounds)
                throw ConfigError(cfg.path() + ": [problem] needs volume.min.x/y and volume.max.x/y");
            std::vector<std::string> extra;
            std::stringstream rp(opt.resourcePath);
            std::string item;
            while (std::getline(rp, item, ':'))
                if (!item.empty())
                    extra.push_back(item);
            const collision::ResourceResolver resolver = planar.resolver(extra);
            collision::World world = collision::loadWorld(planar, resolver);
            collision::Footprint robot = collision::loadFootprint(planar, resolver);
            pb.checker = std::make_shared<collision::CollisionChecker>(world, robot, planar.bounds);
            pb.start = planar.start;
            pb.goal = planar.goal;
            pb.bounds.setLow(0, planar.bounds->xmin);
            pb.bounds.setLow(1, planar.bounds->ymin);
            pb.bounds.setHigh(0, planar.bounds->xmax);
            pb.bounds.setHigh(1, planar.bounds->ymax);
            const ConfigKeys keys(cfg, keyDefaults);
            pb.setup = pb.system->system().create(keys, pb.bounds);
            std::vector<std::string> known = kProblemKeys;
            for (const auto &k : pb.system->system().keys())
            {
                known.push_back(k.key);
                if (cfg.has("problem", k.key))
                    cfg.use("problem", k.key);
            }
            // The rest of [problem] is OMPL.app's planner context: SpaceInformation parameters
            // (longest_valid_segment_fraction, projection.cellsize_factor, …), the valid-state
            // sampler and its parameters, for every planner. Checked in runBenchmark.
            pb.problemKeys = known;
            for (const IniEntry *e : cfg.section("problem"))
                if (std::find(known.begin(), known.end(), e->key) == known.end())
                {
                    pb.context.push_back(Setting{e->key, e->value, cfg.where(*e)});
                    cfg.use("problem", e->key);
                }

            // The goal threshold: OMPL.app's `threshold` (default 1e-6) or its alias goal_tolerance.
            const IniEntry *threshold = cfg.find("problem", "threshold");
            const IniEntry *tolerance = cfg.find("problem", "goal_tolerance");
            if (threshold && tolerance)
                throw ConfigError(cfg.where(*tolerance) + ": goal_tolerance and threshold (line " +
                                  std::to_string(threshold->line) + ") are the same setting; give one of them");
            const std::string thresholdKey = tolerance ? "goal_tolerance" : "threshold";
            pb.goalTolerance = positive(cfg, "problem", thresholdKey).value_or(1e-6);

            // The objective (OMPL.app's names; one for the whole benchmark).
            std::string objective = cfg.string("problem", "objective", "");
            const IniEntry *objectiveEntry = cfg.find("problem", "objective");
            const PlannerSection plannerSection = readPlannerSection(cfg, knownPlanners(), opt.strict);
            for (const Setting &o : plannerSection.objectives)
            {
                if (objective.empty())
                    objective = o.value;
                else if (o.value != objective)
                    warnings.push_back(o.where + ": problem.objective = " + o.value +
                                       " ignored: one objective serves every planner of a benchmark (" + objective +
                                       "), as in OMPL.app");
            }
            if (!objective.empty())
            {
                static const std::map<std::string, ObjectiveKind> kinds = {
                    {"length", ObjectiveKind::Length},
                    {"max_min_clearance", ObjectiveKind::MaxMinClearance},
                    {"mechanical_work", ObjectiveKind::MechanicalWork}};
                const auto it = kinds.find(objective);
                if (it == kinds.end())
                {
                    std::string msg = (objectiveEntry ? cfg.where(*objectiveEntry) : plannerSection.objectives[0].where) +
                                      ": objective = " + objective +
                                      " is not one of length, max_min_clearance, mechanical_work";
                    if (auto n = nearest(objective, {"length", "max_min_clearance", "mechanical_work"}))
                        msg += " (did you mean '" + *n + "'?)";
                    throw ConfigError(msg);
                }
                pb.objective = it->second;
            }
            if (cfg.has("problem", "objective.threshold"))
                pb.costThreshold = cfg.requireNumber("problem", "objective.threshold");
            if (const auto length = positive(cfg, "problem", "solution_length"))
            {
                // "Maximum desired solution length": the length objective's cost threshold
                // (optimizing planners stop once a path this short is found).
                if (pb.objective != ObjectiveKind::Length)
                    throw ConfigError(cfg.where(*cfg.find("problem", "solution_length")) +
                                      ": solution_length is a path length and needs objective = length");
                if (!pb.costThreshold)
                    pb.costThreshold = *length;
            }
            if (!(pb.goalTolerance > 0))
                throw ConfigError(cfg.path() + ": the goal threshold must be > 0");
            auto poseWhere = [&](const char *k) {
                const IniEntry *e = cfg.find("problem", k);
                return e ? cfg.where(*e) : cfg.path();
            };
            if (!pb.checker->isValid(pb.start))
                throw ConfigError(poseWhere("start.x") + ": the start " + toString(pb.start) +
                                  " is in collision or outside the volume");
            if (!pb.checker->isValid(pb.goal))
                throw ConfigError(poseWhere("goal.x") + ": the goal " + toString(pb.goal) +
                                  " is in collision or outside the volume");

            // [benchmark]
            // Config values are always read (and so validated); command-line options override them.
            pb.timeLimit = positive(cfg, "benchmark", "time_limit").value_or(10.0);
            if (opt.timeLimit > 0)
                pb.timeLimit = opt.timeLimit;
            pb.memLimit = cfg.number("benchmark", "mem_limit", 0.0);
            if (pb.memLimit < 0)
                throw ConfigError(cfg.where(*cfg.find("benchmark", "mem_limit")) + ": mem_limit must be >= 0 (MB)");
            if (pb.memLimit > 0 && !kEnforceMemoryLimit)
                warnings.push_back("mem_limit is not enforced in this AddressSanitizer build");
            pb.runCount = static_cast<unsigned int>(cfg.integer("benchmark", "run_count", 10));
            if (opt.runCount >= 0)
                pb.runCount = static_cast<unsigned int>(opt.runCount);
            pb.seed = static_cast<unsigned long>(cfg.integer("benchmark", "seed", 1));
            if (opt.seed >= 0)
                pb.seed = static_cast<unsigned long>(opt.seed);
            const std::string check = cfg.string("benchmark", "motion_check", "continuous");
            if (check != "continuous" && check != "discrete")
                throw ConfigError(cfg.where(*cfg.find("benchmark", "motion_check")) + ": motion_check = " + check +
                                  ": use continuous (every motion and propagation step checked exactly) or "
                                  "discrete (OMPL's sampled checks)");
            pb.continuous = check == "continuous";
            pb.simplify = cfg.boolean("benchmark", "simplify", true);  // OMPL.app simplifies by default
            const std::string save = cfg.string("benchmark", "save_paths", "none");
            // OMPL.app's prefixes: "all…", "shortest…" or "best…"; anything else saves none.
            if (save.rfind("all", 0) == 0)
                pb.savePaths = SavePaths::All;
            else if (save.rfind("shortest", 0) == 0 || save.rfind("best", 0) == 0)
                pb.savePaths = SavePaths::Best;
            else if (save != "none" && save != "0" && save != "false")
                throw ConfigError(cfg.where(*cfg.find("benchmark", "save_paths")) + ": save_paths = " + save +
                                  ": use none, all, or shortest (best)");
            const std::string conn = cfg.string("benchmark", "connections", "sampled,analytical");
            std::stringstream cs(conn);
            while (std::getline(cs, item, ','))
            {
                // Spaces around list items, as Boost.Program_options' users write them.
                const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
                item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
                ConnectionMode m;
                if (item == "sampled")
                    m = ConnectionMode::Sampled;
                else if (item == "analytical")
                    m = ConnectionMode::Analytical;
                else
                    throw ConfigError(cfg.where(*cfg.find("benchmark", "connections")) + ": unknown connection mode '" +
                                      item + "' (sampled, analytical)");
                if (std::find(pb.modes.begin(), pb.modes.end(), m) == pb.modes.end())
                    pb.modes.push_back(m);
            }
            if (cfg.has("benchmark", "output"))
                cfg.use("benchmark", "output");
            cfg.rejectUnused("benchmark", kBenchmarkKeys);
            if (pb.geometricOnly)
            {
                // OMPL.app plans statespace problems with geometric planners alone.
                pb.modes = {ConnectionMode::Analytical};
                warnings.push_back(poseWhere("statespace") + ": statespace = " + pb.statespace +
                                   " is OMPL.app's geometric SE(2) problem: planned as the " + system +
                                   " system by the geometric planners only (no control planners)");
            }

            // [planner]
            pb.planners = plannerSection.instances;
            for (const auto &w : plannerSection.warnings)
                warnings.push_back(w);
            if (pb.planners.empty())
                throw ConfigError(cfg.path() + ": [planner] enables no planner (e.g. rrt=)");
            return pb;
        }
    }  // namespace


    BenchmarkResult runBenchmark(const IniConfig &cfg, const BenchmarkOptions &opt)
    {
        BenchmarkResult result;
        Problem pb = buildProblem(cfg, opt, result.warnings);
        {
            ProblemDrawing &d = result.drawing;
            d.bounds = {pb.bounds.low[0], pb.bounds.low[1], pb.bounds.high[0], pb.bounds.high[1]};
            d.start = {pb.start.x, pb.start.y, pb.start.theta};
            d.goal = {pb.goal.x, pb.goal.y, pb.goal.theta};
            for (const auto &o : pb.checker->world().obstacles())
            {
                if (o.kind == collision::Obstacle::Kind::Circle)
                    d.circles.push_back({o.center.x, o.center.y, o.radius});
                else
                {
                    std::vector<std::array<double, 2>> poly;
                    for (const auto &v : o.vertices)
                        poly.push_back({v.x, v.y});
                    d.polygons.push_back(poly);
                }
            }
        }

        // Where each planner can run: the space's symmetry, triangle inequality and informed
        // sampling decide (refusals name the reason).
        const ob::StateSpacePtr &space = pb.setup.steeringSpace;
        const bool metric = space->isMetricSpace();
        std::string informedWhy;
        if (pb.objective == ObjectiveKind::Length)
            if (const auto why = informedSamplingUnsupported(*space))
                informedWhy = *why;

        // The planners' context settings are checked against a set-up SpaceInformation of the
        // steering space (its projection parameters exist only after setup).
        const ompl::msg::LogLevel logLevel = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // the throwaway planners below would print their parameters
        auto probeSi = std::make_shared<ob::SpaceInformation>(space);
        probeSi->setStateValidityChecker(
            std::make_shared<collision::CollisionStateValidityChecker>(probeSi, pb.checker, pb.setup.pose));
        probeSi->setup();
        std::vector<std::string> contextKeys = kContextKeys;
        {
            std::vector<std::string> names;
            probeSi->params().getParamNames(names);
            contextKeys.insert(contextKeys.end(), names.begin(), names.end());
        }
        // OMPL.app's context of one instance: the [problem] settings, then the instance's own
        // problem.KEY lines (later ones override earlier ones).
        // @p inProblem: the settings come from [problem] (else from problem.KEY lines of [planner]).
        auto applyContext = [&](const std::vector<Setting> &settings, PreparedVariant &pv, bool inProblem) {
            for (const Setting &c : settings)
                if (c.key == "sampler")
                {
                    if (std::find(kSamplers.begin(), kSamplers.end(), c.value) == kSamplers.end())
                        throw ConfigError(c.where + ": sampler = " + c.value +
                                          " is not one of uniform, gaussian, obstacle_based, max_clearance, bridge_test");
                    pv.sampler = c.value;
                }
            for (const Setting &c : settings)
            {
                if (c.key == "sampler")
                    continue;
                double value = 0.0;
                const bool isNumber = parseDouble(c.value, value) == ParsedNumber::Ok;
                if (c.key == "objective.threshold")
                {
                    if (!isNumber)
                        throw ConfigError(c.where + ": objective.threshold: '" + c.value + "' is not a number");
                    pv.costThreshold = value;
                }
                else if (probeSi->params().hasParam(c.key))
                {
                    // All of them are numbers (fractions, factors, cell sizes); the fraction
                    // and the count factor have ranges OMPL throws on.
                    const bool ok = isNumber && (c.key != "longest_valid_segment_fraction" || (value > 0 && value < 1)) &&
                                    (c.key != "valid_segment_count_factor" || (value >= 1 && value == std::floor(value)));
                    if (!ok)
                        throw ConfigError(c.where + ": " + c.key + " = " + c.value + " is not a valid value");
                    pv.spaceParams[c.key] = c.value;
                }
                else if (!pv.sampler.empty() && makeValidStateSampler(pv.sampler, probeSi.get())->params().hasParam(c.key))
                    pv.samplerParams[c.key] = c.value;
                else if (inProblem)
                {
                    std::vector<std::string> all = pb.problemKeys;
                    all.insert(all.end(), contextKeys.begin(), contextKeys.end());
                    std::string msg = c.where + ": unknown key '" + c.key + "' in [problem]";
                    if (auto n = nearest(c.key, all))
                        msg += " (did you mean '" + *n + "'?)";
                    throw ConfigError(msg);
                }
                else
                {
                    std::string msg = c.where + ": unknown planner setting 'problem." + c.key + "'";
                    if (auto n = nearest(c.key, contextKeys))
                        msg += " (did you mean 'problem." + *n + "'?)";
                    std::string list;
                    for (const auto &k : contextKeys)
                        list += (list.empty() ? "" : ", ") + k;
                    throw ConfigError(msg + "; the settings are " + list +
                                      (pv.sampler.empty() ? "" : ", and the parameters of the " + pv.sampler + " sampler"));
                }
            }
        };

        {
            PreparedVariant any;  // the [problem] settings are checked once, whatever runs
            applyContext(pb.context, any, true);
        }

        // Every (variant, run) job, validated before anything runs.
        struct Job
        {
            std::size_t variant;
            unsigned int run;
        };
        std::vector<PreparedVariant> variants;
        std::vector<std::set<std::string>> accepted(pb.planners.size());  // instance → parameters some variant has
        std::vector<std::set<std::string>> paramNames(pb.planners.size());  // instance → its variants' parameters
        std::vector<bool> probed(pb.planners.size(), false);
        std::set<std::string> noControls;  // control variants of a system without controls (or a geometric-only problem)
        for (ConnectionMode m : pb.modes)
            for (std::size_t i = 0; i < pb.planners.size(); ++i)
            {
                const PlannerInstance &inst = pb.planners[i];
                for (PlannerVariant &v : plannerVariants(inst.planner, m))
                {
                    if (!v.geometric && (!pb.setup.controlSpace || pb.geometricOnly))
                    {
                        noControls.insert(v.label);
                        continue;
                    }
                    const std::string reason = refusalReason(v, pb.setup.symmetric, metric, informedWhy);
                    if (!reason.empty())
                    {
                        result.warnings.push_back("refused " + variantLabel(v, inst.name.empty() ? v.omplName : inst.name) +
                                                  ": " + reason);
                        continue;
                    }
                    // Parameters are checked on a throwaway instance; each variant gets the
                    // ones it has (geometric RRT has `range`, control RRT does not).
                    ob::PlannerPtr probe;
                    if (v.geometric)
                        probe = v.makeGeometric(std::make_shared<ob::SpaceInformation>(space));
                    else
                        probe = v.makeControl(std::make_shared<oc::SpaceInformation>(pb.setup.controlStateSpace,
                                                                                      pb.setup.controlSpace),
                                              plannerContext(pb));
                    probed[i] = true;
                    {
                        std::vector<std::string> names;
                        probe->params().getParamNames(names);
                        paramNames[i].insert(names.begin(), names.end());
                    }
                    PreparedVariant pv;
                    pv.name = inst.name.empty() ? probe->getName() : inst.name;
                    v.label = variantLabel(v, pv.name);
                    for (const Setting &p : inst.params)
                        if (probe->params().hasParam(p.key))
                        {
                            bool ok = false;
                            try
                            {
                                ok = probe->params().setParam(p.key, p.value);
                            }
                            catch (const std::exception &)
                            {
                                // OMPL throws when the text is no number of the parameter's type.
                            }
                            if (!ok)
                                throw ConfigError(p.where + ": planner " + inst.planner + ": bad value '" + p.value +
                                                  "' for " + p.key);
                            pv.params[p.key] = p.value;
                            accepted[i].insert(p.key);
                        }
                    pv.costThreshold = pb.costThreshold;
                    applyContext(pb.context, pv, true);
                    applyContext(inst.context, pv, false);
                    // Progress properties as OMPL's Benchmark records them: "time REAL" and the
                    // planner's own, sorted; "best cost REAL" measured here where the planner has
                    // none, and always for control planners (their path cost is 0 in OMPL 1.5.2).
                    // (Some planners type theirs "best cost DOUBLE": one column either way.)
                    pv.progressNames.push_back("time REAL");
                    for (const auto &kv : probe->getPlannerProgressProperties())
                        if (kv.first != "time REAL")
                        {
                            pv.progressNames.push_back(kv.first);
                            if (kv.first.rfind("best cost ", 0) == 0)
                                pv.bestCostName = kv.first;
                        }
                    pv.ownBestCost = !v.geometric || pv.bestCostName.empty();
                    if (pv.bestCostName.empty())
                    {
                        pv.bestCostName = "best cost REAL";
                        pv.progressNames.push_back(pv.bestCostName);
                    }
                    std::sort(pv.progressNames.begin(), pv.progressNames.end());
                    if (!v.knownDefect.empty())
                        result.warnings.push_back(v.label + ": known defect: " + v.knownDefect);
                    pv.variant = std::move(v);
                    variants.push_back(std::move(pv));
                }
            }
        ompl::msg::setLogLevel(logLevel);
        for (std::size_t i = 0; i < pb.planners.size(); ++i)
            if (probed[i])
                for (const Setting &p : pb.planners[i].params)
                    if (!accepted[i].count(p.key))
                    {
                        std::string msg = p.where + ": planner " + pb.planners[i].planner + " has no parameter '" +
                                          p.key + "'";
                        const std::vector<std::string> names(paramNames[i].begin(), paramNames[i].end());
                        if (auto n = nearest(p.key, names))
                            msg += " (did you mean '" + *n + "'?)";
                        throw ConfigError(msg);
                    }
        // Repeated planner lines are separate instances with the same name: their labels get
        // "#2", "#3", … before the mode, so every run has its own seed and report row.
        {
            std::map<std::string, int> seen;
            for (PreparedVariant &pv : variants)
            {
                const int k = ++seen[pv.variant.label];
                if (k > 1)
                    pv.variant.label = variantLabel(pv.variant, pv.name + "#" + std::to_string(k));
            }
        }
        if (!noControls.empty())
        {
            std::string list;
            for (const auto &l : noControls)
                list += (list.empty() ? "" : ", ") + l;
            result.warnings.push_back(pb.geometricOnly
                                          ? "statespace = " + pb.statespace +
                                                " problems are geometric: skipped the control planners " + list
                                          : "system " + pb.system->system().name() +
                                                " has no controls: skipped the control planners " + list);
        }
        if (variants.empty())
            throw ConfigError(cfg.path() + ": no planner runs in the requested connection modes" +
                              (noControls.empty() ? std::string()
                                                  : " (system " + pb.system->system().name() +
                                                        " has no controls, so control planners cannot run)"));
        std::vector<Job> jobs;
        std::size_t index = 0;
        for (std::size_t v = 0; v < variants.size(); ++v)
            for (unsigned int r = 0; r < pb.runCount; ++r, ++index)
                if (index % opt.shardCount == opt.shardIndex)
                    jobs.push_back({v, r});
        result.variants = variants.size();
        result.jobs = jobs.size();
        if (opt.checkOnly)
            return result;

        Experiment &e = result.experiment;
        e.name = pb.name;
        e.omplVersion = KINOSTEER_OMPL_VERSION;
        char host[256] = "unknown";
        gethostname(host, sizeof host);
        e.host = host;
        {
            std::time_t now = std::time(nullptr);
            char buf[64];
            std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
            e.startTime = buf;
        }
        e.seed = pb.seed;
        e.timeLimit = pb.timeLimit;
        e.memoryLimit = pb.memLimit;
        e.runCount = pb.runCount;
        e.properties["kinosteer version STRING"] = KINOSTEER_VERSION;
        e.properties["system STRING"] = pb.system->system().name();
        e.properties["shard STRING"] = std::to_string(opt.shardIndex) + "/" + std::to_string(opt.shardCount);
        e.properties["config STRING"] = cfg.path();
        e.properties["objective STRING"] = toString(pb.objective);
        e.properties["motion check STRING"] = pb.continuous ? "continuous" : "discrete";
        e.properties["simplify BOOLEAN"] = pb.simplify ? "1" : "0";
        e.properties["goal threshold REAL"] = fmt(pb.goalTolerance);
        if (!pb.statespace.empty())
            e.properties["statespace STRING"] = pb.statespace;
        e.cpuInfo = ompl::machine::getCPUInfo();
        std::ostringstream setup;
        setup << "Kinosteer " << KINOSTEER_VERSION << " benchmark of " << cfg.path() << "\nsystem "
              << pb.system->system().name() << " (" << pb.system->path() << ")\nstart " << toString(pb.start)
              << "\ngoal " << toString(pb.goal) << " tolerance " << pb.goalTolerance << "\n";
        for (const auto &w : result.warnings)
            setup << "warning: " << w << "\n";
        e.setup = setup.str();
        e.planners.resize(variants.size());
        for (std::size_t v = 0; v < variants.size(); ++v)
        {
            const PlannerVariant &pv = variants[v].variant;
            e.planners[v].name = pv.label;
            e.planners[v].progressProperties = variants[v].progressNames;
        }
        std::vector<std::vector<std::pair<unsigned int, RunOutcome>>> outcomes(variants.size());

        // Children, at most opt.jobs at once.
        struct Child
        {
            pid_t pid;
            int fd;
            Job job;
            std::string text;
            std::chrono::steady_clock::time_point started;
        };
        std::vector<Child> running;
        std::size_t next = 0, finished = 0;
        const auto t0 = std::chrono::steady_clock::now();
        double plannerTime = 0.0, runWallTime = 0.0, dataTime = 0.0;  // Σ solve(), Σ run wall, Σ getPlannerData
        auto reap = [&](Child &c, bool killed) {
            int status = 0;
            waitpid(c.pid, &status, 0);
            RunOutcome r = parseOutcome(c.text);
            if (r.ok)
            {
                runWallTime += std::chrono::duration<double>(std::chrono::steady_clock::now() - c.started).count();
                plannerTime += std::atof(r.props["time REAL"].c_str());
                dataTime += r.plannerDataTime;
            }
            const std::string &label = variants[c.job.variant].variant.label;
            r.props["seed INTEGER"] = std::to_string(runSeed(pb.seed, label, c.job.run));
            if (!r.ok)
            {
                // Crashed, killed, or out of memory: recorded, the benchmark goes on.
                r.props["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::CRASH));
                r.props["solved BOOLEAN"] = "0";
                r.props["time REAL"] = fmt(pb.timeLimit);
                r.props["crashed BOOLEAN"] = "1";
                result.warnings.push_back(label + " run " + std::to_string(c.job.run) +
                                          (killed ? " exceeded its time limit and was stopped"
                                           : !r.error.empty() ? " failed: " + r.error
                                           : (WIFSIGNALED(status) ? std::string(" died of signal ") +
                                                                        strsignal(WTERMSIG(status))
                                                                  : " failed (memory limit?)")));
            }
            else
                r.props["crashed BOOLEAN"] = "0";
            outcomes[c.job.variant].emplace_back(c.job.run, std::move(r));
            ++finished;
            if (opt.progress)
            {
                const int width = 40;
                const int filled = static_cast<int>(width * finished / std::max<std::size_t>(1, jobs.size()));
                std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << finished
                          << "/" << jobs.size() << std::flush;
            }
            else if (!opt.quiet)
                std::cerr << "run " << finished << "/" << jobs.size() << " " << label << " #" << c.job.run << "\n";
        };
        while (next < jobs.size() || !running.empty())
        {
            while (next < jobs.size() && running.size() < std::max(1u, opt.jobs))
            {
                const Job job = jobs[next++];
                int fds[2];
                if (pipe(fds) != 0)
                    throw std::runtime_error("pipe failed");
                std::cout.flush();
                std::cerr.flush();
                const pid_t pid = fork();
                if (pid < 0)
                    throw std::runtime_error("fork failed");
                if (pid == 0)
                {
                    close(fds[0]);
                    try
                    {
                        childRun(pb, variants[job.variant], runSeed(pb.seed, variants[job.variant].variant.label, job.run),
                                 fds[1]);
                    }
                    catch (const std::bad_alloc &)
                    {
                        sendLine(fds[1], "error\tran out of memory" +
                                             (pb.memLimit > 0 ? " (mem_limit = " + fmt(pb.memLimit) + " MB)"
                                                              : std::string()));
                        _exit(3);
                    }
                    catch (const std::exception &ex)
                    {
                        std::string what = ex.what();
                        if (pb.memLimit > 0 && dynamic_cast<const std::system_error *>(&ex))
                            what += " (under mem_limit = " + fmt(pb.memLimit) + " MB)";
                        std::replace(what.begin(), what.end(), '\n', ' ');
                        sendLine(fds[1], "error\t" + what);
                        _exit(3);
                    }
                    catch (...)
                    {
                        sendLine(fds[1], "error\tunknown exception");
                        _exit(3);
                    }
                    close(fds[1]);
                    _exit(0);
                }
                close(fds[1]);
                running.push_back({pid, fds[0], job, "", std::chrono::steady_clock::now()});
            }
            // Wait for output from any child at once (a child that finishes is reaped at
            // once, whichever it is); stop children far past their time limit.
            std::vector<pollfd> fds(running.size());
            for (std::size_t i = 0; i < running.size(); ++i)
                fds[i] = pollfd{running[i].fd, POLLIN, 0};
            poll(fds.data(), fds.size(), 20);
            std::vector<bool> closed(running.size(), false), killed(running.size(), false);
            for (std::size_t i = 0; i < running.size(); ++i)
            {
                Child &c = running[i];
                if (fds[i].revents & (POLLIN | POLLHUP | POLLERR))
                {
                    char buf[65536];
                    const ssize_t n = read(c.fd, buf, sizeof buf);
                    if (n > 0)
                        c.text.append(buf, static_cast<std::size_t>(n));
                    else
                        closed[i] = true;
                }
                const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.started).count();
                if (!closed[i] && age > 2.0 * pb.timeLimit + 30.0)
                {
                    kill(c.pid, SIGKILL);
                    closed[i] = killed[i] = true;
                }
            }
            for (std::size_t i = running.size(); i-- > 0;)
                if (closed[i])
                {
                    close(running[i].fd);
                    reap(running[i], killed[i]);
                    running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
                }
        }
        if (opt.progress)
            std::cerr << "\n";
        e.totalTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // What the harness adds to the planners' own time: process start, space and planner
        // setup, measuring and reporting the path (the wall time of a run beyond its solve()).
        result.plannerTime = plannerTime;
        result.runWallTime = runWallTime;
        result.plannerDataTime = dataTime;
        if (plannerTime > 0.0)
            e.properties["harness overhead REAL"] = fmt((runWallTime - plannerTime - dataTime) / plannerTime);
        e.properties["planner data time REAL"] = fmt(dataTime);

        // Into the log, runs in run order; the best solved path of each planner for the report.
        const bool higherIsBetter = pb.objective == ObjectiveKind::MaxMinClearance;
        for (std::size_t v = 0; v < variants.size(); ++v)
        {
            auto &list = outcomes[v];
            std::sort(list.begin(), list.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
            PlannerRecord &rec = e.planners[v];
            // Every planner and SpaceInformation parameter (after setup, as the first run that
            // finished reported them; the config's own values if none did), and Kinosteer's
            // description of the variant.
            rec.common = variants[v].params;
            rec.common.insert(variants[v].spaceParams.begin(), variants[v].spaceParams.end());
            for (const auto &[run, r] : list)
                if (r.ok)
                {
                    rec.common = r.params;
                    break;
                }
            rec.common["steer mode"] = toString(variants[v].variant.mode);
            if (variants[v].variant.steered && pb.setup.avoidingPropagator)
                rec.common["steering"] = "cheapest collision-free word";
            if (!variants[v].sampler.empty())
                rec.common["valid state sampler"] = variants[v].sampler;
            RunPath best;
            best.planner = variants[v].variant.label;
            best.length = INFINITY;
            std::optional<SavedPath> bestSaved;  // save_paths = shortest: this planner's best
            double bestCost = higherIsBetter ? -INFINITY : INFINITY;
            for (auto &[run, r] : list)
            {
                const bool solved = r.props["solved BOOLEAN"] == "1";
                const double len = r.props.count("path length REAL") ? std::atof(r.props["path length REAL"].c_str()) : INFINITY;
                if (solved && len < best.length)
                {
                    best.run = run;
                    best.solved = true;
                    best.length = len;
                    best.poses = r.poses;
                }
                if (solved && !r.savedPath.empty())
                {
                    const double cost = std::atof(r.props["cost REAL"].c_str());
                    if (pb.savePaths == SavePaths::All)
                        result.savedPaths.push_back({best.planner, run, r.savedPath});
                    else if (higherIsBetter ? cost > bestCost : cost < bestCost)
                    {
                        bestCost = cost;
                        bestSaved = SavedPath{best.planner, run, r.savedPath};
                    }
                }
                rec.runs.push_back(r.props);
                rec.progress.push_back(r.progress);
            }
            if (bestSaved)
                result.savedPaths.push_back(*bestSaved);
            if (best.solved)
                result.paths.push_back(best);
        }
        return result;
    }
}  // namespace kinosteer::harness
