// kinosteer_benchmark's engine: config → problem → planners × modes × runs → OMPL log.

#include "kinosteer/harness/BenchmarkRunner.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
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
#include "kinosteer/core/Angle.h"
#include "kinosteer/harness/PluginLoader.h"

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
        const std::vector<std::string> kProblemKeys = {
            "name",         "system",       "control",      "robot",        "world",        "world.primitives",
            "robot.footprint", "start.x",   "start.y",      "start.theta",  "goal.x",       "goal.y",
            "goal.theta",   "volume.min.x", "volume.min.y", "volume.max.x", "volume.max.y", "goal_tolerance",
            "statespace",   "objective"};
        const std::vector<std::string> kBenchmarkKeys = {"time_limit", "mem_limit", "run_count", "output",
                                                         "save_paths", "seed", "connections", "motion_check"};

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
            std::vector<ConnectionMode> modes;
            std::vector<std::pair<std::string, std::map<std::string, std::string>>> planners;  // name, params
        };

        /// What a child reports back, one "key\tvalue" per line.
        struct RunOutcome
        {
            std::map<std::string, std::string> props;
            std::vector<std::vector<std::string>> progress;
            std::vector<std::array<double, 3>> poses;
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

        PlannerContext plannerContext(const Problem &pb)
        {
            PlannerContext ctx;
            ctx.workspace = {pb.bounds.low[0], pb.bounds.low[1], pb.bounds.high[0], pb.bounds.high[1]};
            ctx.pose = pb.setup.pose;
            ctx.setPose = pb.setup.setPose;
            return ctx;
        }

        /// The work of one run, in the child process.
        [[noreturn]] void childRun(const Problem &pb, const PlannerVariant &v,
                                   const std::map<std::string, std::string> &params, unsigned long seed, int fd)
        {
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
            si->setup();
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::State *start = si->allocState(), *goal = si->allocState();
            s.setPose(start, pb.start);
            s.setPose(goal, pb.goal);
            pdef->addStartState(start);
            auto g = std::make_shared<ob::GoalState>(si);
            g->setState(goal);
            g->setThreshold(pb.goalTolerance);
            pdef->setGoal(g);
            auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
            pdef->setOptimizationObjective(objective);
            ob::PlannerPtr planner = v.geometric ? v.makeGeometric(si) : v.makeControl(csi, plannerContext(pb));
            for (const auto &[k, val] : params)
                planner->params().setParam(k, val);
            planner->setProblemDefinition(pdef);
            planner->setup();
            const double setupTime = since(tStart);

            // Best cost over time, sampled every 0.1 s while the planner runs; the sampler
            // wakes as soon as the planner returns (no sleep to wait out).
            bool done = false;
            std::mutex doneMutex;
            std::condition_variable doneSignal;
            std::vector<std::pair<double, double>> samples;
            const auto t0 = std::chrono::steady_clock::now();
            std::thread sampler([&] {
                std::unique_lock<std::mutex> lock(doneMutex);
                while (!done)
                {
                    if (doneSignal.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; }))
                        break;
                    double best = INFINITY;
                    if (pdef->hasExactSolution())
                        best = pdef->getSolutionPath()->cost(objective).value();
                    samples.emplace_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                                         best);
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
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            stopSampler();

            const bool haveSolution = pdef->hasSolution();
            const bool exact = pdef->hasExactSolution();
            sendLine(fd, "time REAL\t" + fmt(elapsed));
            sendLine(fd, "status ENUM\t" + std::to_string(static_cast<int>(ob::PlannerStatus::StatusType(status))));
            sendLine(fd, "solved BOOLEAN\t" + std::string(exact ? "1" : "0"));
            // Collision checks: state checks plus the queries (swept-region and distance) of
            // the continuous checks.
            const long stateChecks = counting->count.load();
            const long queries = static_cast<long>(continuousMotions ? continuousMotions->queries() : 0) +
                                 static_cast<long>(continuousSteps ? continuousSteps->queries() : 0) +
                                 static_cast<long>(avoidingQueries->load());
            sendLine(fd, "collision checks INTEGER\t" + std::to_string(stateChecks + queries));
            sendLine(fd, "state checks INTEGER\t" + std::to_string(stateChecks));
            sendLine(fd, "continuous check queries INTEGER\t" + std::to_string(queries));
            if (continuousSteps)
                sendLine(fd, "colliding steps INTEGER\t" + std::to_string(continuousSteps->collidingSteps()));
            sendLine(fd, "seed INTEGER\t" + std::to_string(seed));
            const auto tData = std::chrono::steady_clock::now();
            // The tree or roadmap size. A planner that reports it as a progress property
            // (PRM's "milestone count") is asked directly: copying a large roadmap into
            // PlannerData costs ~0.1 s per 10⁴ milestones, more than many whole runs.
            const auto &props = planner->getPlannerProgressProperties();
            const auto milestones = props.find("milestone count INTEGER");
            if (milestones != props.end())
                sendLine(fd, "graph states INTEGER\t" + milestones->second());
            else
            {
                ob::PlannerData data(si);
                planner->getPlannerData(data);
                sendLine(fd, "graph states INTEGER\t" + std::to_string(data.numVertices()));
            }
            const double dataTime = since(tData);
            sendLine(fd, "planner data time\t" + fmt(dataTime));
            if (haveSolution)
            {
                sendLine(fd, "approximate solution BOOLEAN\t" + std::string(exact ? "0" : "1"));
                const ob::PathPtr path = pdef->getSolutionPath();
                std::vector<std::array<double, 3>> poses;
                double duration = NAN;
                double cost = path->cost(objective).value();
                const ob::State *last = nullptr;
                if (v.geometric)
                {
                    og::PathGeometric dense(*path->as<og::PathGeometric>());
                    dense.interpolate(std::max<unsigned int>(200, dense.getStateCount() * 20));
                    for (std::size_t i = 0; i < dense.getStateCount(); ++i)
                    {
                        const Pose2 p = s.pose(dense.getState(i));
                        poses.push_back({p.x, p.y, p.theta});
                    }
                    last = path->as<og::PathGeometric>()->getStates().back();
                }
                else
                {
                    oc::PathControl &pc = *path->as<oc::PathControl>();
                    duration = pc.length();  // PathControl::length() is the total duration
                    cost = duration;
                    last = pc.getStates().back();
                    // The propagated states, one per step (not steering curves). The planner is
                    // done: the path's steps were checked when they were planned, so they are
                    // replayed without the continuous check.
                    if (continuousSteps)
                        csi->setStatePropagator(continuousSteps->inner());
                    pc.interpolate();
                    og::PathGeometric geo = pc.asGeometric();
                    for (std::size_t i = 0; i < geo.getStateCount(); ++i)
                    {
                        const Pose2 p = s.pose(geo.getState(i));
                        poses.push_back({p.x, p.y, p.theta});
                    }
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
            }
            if (exact && (samples.empty() || std::isinf(samples.back().second)))
                samples.emplace_back(elapsed, pdef->getSolutionPath()->cost(objective).value());
            for (const auto &[t, c] : samples)
                sendLine(fd, "progress\t" + fmt(t) + " " + fmt(c));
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
                    std::istringstream ps(v);
                    std::string a, b;
                    ps >> a >> b;
                    r.progress.push_back({a, b});
                }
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

        Problem buildProblem(const IniConfig &cfg, const BenchmarkOptions &opt, std::vector<std::string> &warnings)
        {
            Problem pb;
            if (!cfg.hasSection("problem"))
                throw ConfigError(cfg.path() + ": missing [problem] section");
            pb.name = cfg.string("problem", "name", "kinosteer");
            // The system: ours, or what OMPL.app plans for the config: its `control` system,
            // or the rigid body in SE(2) when there is none.
            std::string system = cfg.string("problem", "system", "");
            std::map<std::string, double> keyDefaults;
            if (system.empty())
            {
                const std::string control = cfg.string("problem", "control", "");
                const IniEntry *ce = cfg.find("problem", "control");
                if (control == "kinematic_car")
                {
                    // OMPL.app's kinematic car: speed |u0| <= 5 m/s, steering angle |u1| <= 30 deg,
                    // axle distance L = 1, so the tightest turn has radius L / tan(30 deg) = sqrt(3).
                    system = "reeds_shepp";
                    keyDefaults = {{"turningradius", std::sqrt(3.0)}, {"speed", 5.0}};
                    warnings.push_back(cfg.where(*ce) +
                                       ": OMPL.app's kinematic_car is planned as the reeds_shepp system (turning "
                                       "radius sqrt(3) m and speed 5 m/s, OMPL.app's bounds, unless the config sets "
                                       "turningradius / speed)");
                }
                else if (!control.empty())
                    throw ConfigError(cfg.where(*ce) + ": control = " + control +
                                      " is an OMPL.app system Kinosteer does not support (supported: kinematic_car, or "
                                      "system = se2 | dubins | reeds_shepp | unicycle_sinusoid | "
                                      "lqr_double_integrator)");
                else
                    system = "se2";
            }
            if (cfg.has("problem", "statespace") && cfg.string("problem", "statespace", "") != "SE2")
                throw ConfigError(cfg.where(*cfg.find("problem", "statespace")) + ": statespace = " +
                                  cfg.string("problem", "statespace", "") +
                                  ": only planar (SE2) problems are supported");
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
            // Geometry through the collision module (reads start, goal, volume, world, robot).
            // Its files resolve OMPL.app's way: the config's folder, --resource-path, then
            // KINOSTEER_RESOURCE_PATH.
            collision::PlanarProblem planar = collision::readPlanarProblem(cfg.path());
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
            cfg.rejectUnused("problem", known);
            pb.goalTolerance = cfg.number("problem", "goal_tolerance", 1e-6);
            if (!(pb.goalTolerance > 0))
                throw ConfigError(cfg.where(*cfg.find("problem", "goal_tolerance")) + ": goal_tolerance must be > 0");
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
            pb.timeLimit = cfg.number("benchmark", "time_limit", 10.0);
            if (!(pb.timeLimit > 0))
                throw ConfigError(cfg.where(*cfg.find("benchmark", "time_limit")) + ": time_limit must be > 0");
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
            const std::string conn = cfg.string("benchmark", "connections", "sampled,analytical");
            std::stringstream cs(conn);
            while (std::getline(cs, item, ','))
            {
                if (item == "sampled")
                    pb.modes.push_back(ConnectionMode::Sampled);
                else if (item == "analytical")
                    pb.modes.push_back(ConnectionMode::Analytical);
                else
                    throw ConfigError(cfg.where(*cfg.find("benchmark", "connections")) + ": unknown connection mode '" +
                                      item + "' (sampled, analytical)");
            }
            for (const auto &k : {"output", "save_paths"})
                if (cfg.has("benchmark", k))
                    cfg.use("benchmark", k);
            cfg.rejectUnused("benchmark", kBenchmarkKeys);

            // [planner]: name= enables, name.param=value configures.
            std::map<std::string, std::map<std::string, std::string>> params;
            std::vector<std::string> order;
            for (const IniEntry *e : cfg.section("planner"))
            {
                const auto dot = e->key.find('.');
                const std::string name = e->key.substr(0, dot);
                const auto known = knownPlanners();
                if (std::find(known.begin(), known.end(), name) == known.end())
                {
                    std::string msg = cfg.where(*e) + ": unknown planner '" + name + "'";
                    if (auto s = nearest(name, known))
                        msg += " (did you mean '" + *s + "'?)";
                    throw ConfigError(msg);
                }
                if (dot == std::string::npos)
                {
                    if (!params.count(name))
                        order.push_back(name);
                    params[name];
                }
                else
                    params[name][e->key.substr(dot + 1)] = e->value;
                cfg.use("planner", e->key);
            }
            if (order.empty())
                throw ConfigError(cfg.path() + ": [planner] enables no planner (e.g. rrt=)");
            for (const auto &n : order)
                pb.planners.emplace_back(n, params[n]);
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

        // Every (variant, run) job, validated before anything runs.
        struct Job
        {
            std::size_t variant;
            unsigned int run;
        };
        std::vector<PlannerVariant> variants;
        std::vector<std::map<std::string, std::string>> variantParams;
        std::map<std::string, std::set<std::string>> accepted;  // planner → parameters some variant has
        std::set<std::string> noControls;                       // control variants of a system without controls
        // The throwaway planners below would print OMPL's parameter messages.
        const ompl::msg::LogLevel logLevel = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        for (ConnectionMode m : pb.modes)
            for (const auto &[name, params] : pb.planners)
                for (PlannerVariant &v : plannerVariants(name, m))
                {
                    if (!v.geometric && !pb.setup.controlSpace)
                    {
                        noControls.insert(v.label);
                        continue;
                    }
                    if (v.needsSymmetry && !pb.setup.symmetric)
                    {
                        result.warnings.push_back("refused " + v.label + ": " + name +
                                                  " needs a symmetric distance and this system's is asymmetric");
                        continue;
                    }
                    // Parameters are checked on a throwaway instance; each variant gets the
                    // ones it has (geometric RRT has `range`, control RRT does not).
                    ob::PlannerPtr probe;
                    if (v.geometric)
                        probe = v.makeGeometric(std::make_shared<ob::SpaceInformation>(pb.setup.steeringSpace));
                    else
                        probe = v.makeControl(std::make_shared<oc::SpaceInformation>(pb.setup.controlStateSpace,
                                                                                      pb.setup.controlSpace),
                                              plannerContext(pb));
                    std::map<std::string, std::string> mine;
                    for (const auto &[k, val] : params)
                        if (probe->params().hasParam(k))
                        {
                            if (!probe->params().setParam(k, val))
                                throw ConfigError(cfg.path() + ": planner " + name + ": bad value '" + val + "' for " +
                                                  k);
                            mine[k] = val;
                            accepted[name].insert(k);
                        }
                    variants.push_back(v);
                    variantParams.push_back(mine);
                }
        ompl::msg::setLogLevel(logLevel);
        for (const auto &[name, params] : pb.planners)
            for (const auto &kv : params)
                if (!accepted[name].count(kv.first))
                    throw ConfigError(cfg.path() + ": planner " + name + " has no parameter '" + kv.first + "'");
        if (!noControls.empty())
        {
            std::string list;
            for (const auto &l : noControls)
                list += (list.empty() ? "" : ", ") + l;
            result.warnings.push_back("system " + pb.system->system().name() +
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
            e.planners[v].name = variants[v].label;
            e.planners[v].common = variantParams[v];
            e.planners[v].common["steer mode"] = toString(variants[v].mode);
            if (variants[v].steered && pb.setup.avoidingPropagator)
                e.planners[v].common["steering"] = "cheapest collision-free word";
            e.planners[v].progressProperties = {"time REAL", "best cost REAL"};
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
            const std::string &label = variants[c.job.variant].label;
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
                        childRun(pb, variants[job.variant], variantParams[job.variant],
                                 runSeed(pb.seed, variants[job.variant].label, job.run), fds[1]);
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
        for (std::size_t v = 0; v < variants.size(); ++v)
        {
            auto &list = outcomes[v];
            std::sort(list.begin(), list.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
            PlannerRecord &rec = e.planners[v];
            RunPath best;
            best.planner = variants[v].label;
            best.length = INFINITY;
            for (auto &[run, r] : list)
            {
                rec.runs.push_back(r.props);
                rec.progress.push_back(r.progress);
                const bool solved = r.props["solved BOOLEAN"] == "1";
                const double len = r.props.count("path length REAL") ? std::atof(r.props["path length REAL"].c_str()) : INFINITY;
                if (solved && len < best.length)
                {
                    best.run = run;
                    best.solved = true;
                    best.length = len;
                    best.poses = r.poses;
                }
            }
            if (best.solved)
                result.paths.push_back(best);
        }
        return result;
    }
}  // namespace kinosteer::harness
