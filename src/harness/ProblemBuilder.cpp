// SPDX-License-Identifier: BSD-3-Clause
// A benchmark config → its Problem: OMPL.app's keys mapped onto Kinosteer's systems, the
// plugin, the world and footprint, every key checked with FILE:LINE in its error.

#include "harness/ProblemBuilder.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "detail/Parse.h"

namespace kinosteer::harness
{
    namespace
    {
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
        /// The [problem] keys that are numbers of the planar geometry.
        const char *const kGeometryNumbers[] = {"start.x",      "start.y",      "start.theta",  "goal.x",
                                                "goal.y",       "goal.theta",   "volume.min.x", "volume.min.y",
                                                "volume.max.x", "volume.max.y"};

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

        /// A number of @p key in @p section in (0, @p max] (when given), the range in the error.
        std::optional<double> positiveUpTo(const IniConfig &cfg, const std::string &section, const std::string &key,
                                           double max, const std::string &unit)
        {
            const auto v = positive(cfg, section, key);
            if (v && *v > max)
                throw ConfigError(cfg.where(*cfg.find(section, key)) + ": " + key + " = " + cfg.find(section, key)->value +
                                  " is out of range: use a number in (0, " +
                                  std::to_string(static_cast<long>(max)) + "] " + unit);
            return v;
        }

        /// "FILE:LINE" of section.key, or "FILE" when the key is not given.
        std::string whereOf(const IniConfig &cfg, const std::string &section, const std::string &key)
        {
            const IniEntry *e = cfg.find(section, key);
            return e ? cfg.where(*e) : cfg.path();
        }

        /// The plugin of @p system, the world, the footprint and the collision checker.
        void loadSystemAndWorld(const IniConfig &cfg, const ProblemOverrides &opt, const std::string &system,
                                Problem &pb)
        {
            PluginLoader loader(opt.pluginPath);
            try
            {
                pb.system = loader.load(system);
            }
            catch (const PluginError &e)
            {
                throw ConfigError(whereOf(cfg, "problem", "system") + ": " + e.what());
            }
            // Geometry through the collision module. Files resolve OMPL.app's way: the config's
            // folder, --resource-path, then KINOSTEER_RESOURCE_PATH.
            collision::PlanarProblem planar = readPlanarProblem(cfg);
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
            // A geometry error names the config line of the key it came from (the first of
            // @p keys the config has); a missing file also says where files are looked for.
            auto geometryError = [&](std::initializer_list<const char *> keys, const std::exception &e,
                                     bool missing) {
                std::string what = e.what();
                if (missing)
                    what += " (files are looked for in the config's folder, then --resource-path, then "
                            "KINOSTEER_RESOURCE_PATH)";
                for (const char *k : keys)
                    if (cfg.has("problem", k))
                        return ConfigError(whereOf(cfg, "problem", k) + ": " + k + ": " + what);
                return ConfigError(cfg.path() + ": " + what);
            };
            collision::World world;
            try
            {
                world = collision::loadWorld(planar, resolver);
            }
            catch (const collision::ResourceNotFoundError &e)
            {
                throw geometryError({"world", "world.primitives"}, e, true);
            }
            catch (const collision::GeometryError &e)
            {
                // The world text's messages name "CONFIG [problem] world.primitives[:ITEM]":
                // name the config line too.
                const std::string prefix = cfg.path() + " [problem] world.primitives";
                const std::string what = e.what();
                if (cfg.has("problem", "world.primitives") && what.rfind(prefix, 0) == 0)
                    throw ConfigError(whereOf(cfg, "problem", "world.primitives") + ": world.primitives" +
                                      what.substr(prefix.size()));
                throw geometryError({"world", "world.primitives"}, e, false);
            }
            std::optional<collision::Footprint> robot;
            try
            {
                robot = collision::loadFootprint(planar, resolver);
            }
            catch (const collision::ResourceNotFoundError &e)
            {
                throw geometryError({"robot.footprint", "robot"}, e, true);
            }
            catch (const collision::GeometryError &e)
            {
                throw geometryError({"robot.footprint", "robot"}, e, false);
            }
            pb.checker = std::make_shared<collision::CollisionChecker>(world, *robot, planar.bounds);
            pb.start = planar.start;
            pb.goal = planar.goal;
            pb.bounds.setLow(0, planar.bounds->xmin);
            pb.bounds.setLow(1, planar.bounds->ymin);
            pb.bounds.setHigh(0, planar.bounds->xmax);
            pb.bounds.setHigh(1, planar.bounds->ymax);
        }

        /// The system's setup from its keys; the rest of [problem] is OMPL.app's planner
        /// context: SpaceInformation parameters (longest_valid_segment_fraction,
        /// projection.cellsize_factor, …), the valid-state sampler and its parameters, for
        /// every planner (checked against the planners when they are prepared).
        void readSystemKeys(const IniConfig &cfg, const std::map<std::string, double> &keyDefaults, Problem &pb)
        {
            const ConfigKeys keys(cfg, keyDefaults);
            pb.setup = pb.system->system().create(keys, pb.bounds);
            std::vector<std::string> known = kProblemKeys;
            for (const auto &k : pb.system->system().keys())
            {
                known.push_back(k.key);
                if (cfg.has("problem", k.key))
                    cfg.use("problem", k.key);
            }
            pb.problemKeys = known;
            for (const IniEntry *e : cfg.section("problem"))
                if (std::find(known.begin(), known.end(), e->key) == known.end())
                {
                    pb.context.push_back(Setting{e->key, e->value, cfg.where(*e)});
                    cfg.use("problem", e->key);
                }
        }

        /// The goal threshold: OMPL.app's `threshold` (default 1e-6) or its alias goal_tolerance.
        void readGoalThreshold(const IniConfig &cfg, Problem &pb)
        {
            const IniEntry *threshold = cfg.find("problem", "threshold");
            const IniEntry *tolerance = cfg.find("problem", "goal_tolerance");
            if (threshold && tolerance)
                throw ConfigError(cfg.where(*tolerance) + ": goal_tolerance and threshold (line " +
                                  std::to_string(threshold->line) + ") are the same setting; give one of them");
            const std::string thresholdKey = tolerance ? "goal_tolerance" : "threshold";
            pb.goalTolerance = positive(cfg, "problem", thresholdKey).value_or(1e-6);
            if (!(pb.goalTolerance > 0))
                throw ConfigError(cfg.path() + ": the goal threshold must be > 0");
        }

        /// The objective (OMPL.app's names; one for the whole benchmark), its threshold and
        /// solution_length.
        void readObjective(const IniConfig &cfg, const PlannerSection &planners, Problem &pb,
                           std::vector<std::string> &warnings)
        {
            std::string objective = cfg.string("problem", "objective", "");
            const IniEntry *objectiveEntry = cfg.find("problem", "objective");
            for (const Setting &o : planners.objectives)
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
                    std::string msg = (objectiveEntry ? cfg.where(*objectiveEntry) : planners.objectives[0].where) +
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
        }

        /// [benchmark] connections: a comma-separated list of sampled, analytical.
        void readConnections(const IniConfig &cfg, Problem &pb)
        {
            const std::string conn = cfg.string("benchmark", "connections", "sampled,analytical");
            std::stringstream cs(conn);
            std::string item;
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
                if (std::find(pb.modes.begin(), pb.modes.end(), m) != pb.modes.end())
                    throw ConfigError(cfg.where(*cfg.find("benchmark", "connections")) + ": connections = " + conn +
                                      ": mode '" + item + "' is given twice (list each of sampled, analytical once)");
                pb.modes.push_back(m);
            }
        }

        /// [benchmark]: config values are always read (and so validated); command-line
        /// options override them.
        void readBenchmarkSection(const IniConfig &cfg, const ProblemOverrides &opt, Problem &pb,
                                  std::vector<std::string> &warnings)
        {
            pb.timeLimit = positiveUpTo(cfg, "benchmark", "time_limit", kMaxTimeLimit, "seconds").value_or(10.0);
            if (opt.timeLimit > 0)
            {
                if (!(opt.timeLimit <= kMaxTimeLimit))
                    throw ConfigError("--time-limit " + formatDouble(opt.timeLimit) +
                                      " is out of range: use a number in (0, " + std::to_string(static_cast<long>(kMaxTimeLimit)) +
                                      "] seconds");
                pb.timeLimit = opt.timeLimit;
            }
            pb.memLimit = cfg.number("benchmark", "mem_limit", 0.0);
            if (!(pb.memLimit >= 0 && pb.memLimit <= kMaxMemLimit))
                throw ConfigError(cfg.where(*cfg.find("benchmark", "mem_limit")) + ": mem_limit = " +
                                  cfg.find("benchmark", "mem_limit")->value +
                                  " is out of range: use a number in [0, " + std::to_string(static_cast<long>(kMaxMemLimit)) +
                                  "] MB (0: no limit)");
            if (pb.memLimit > 0 && !kEnforceMemoryLimit)
                warnings.push_back("mem_limit is not enforced in this AddressSanitizer build");
            const std::string runRange = "use a whole number in [1, " + std::to_string(kMaxRunCount) + "]";
            if (const IniEntry *e = cfg.find("benchmark", "run_count"))
            {
                double v = 0.0;
                cfg.use("benchmark", "run_count");
                if (parseDouble(e->value, v) != ParsedNumber::Ok || v != std::floor(v) || v < 1 ||
                    v > static_cast<double>(kMaxRunCount))
                    throw ConfigError(cfg.where(*e) + ": run_count = " + e->value + " is out of range: " + runRange);
                pb.runCount = static_cast<unsigned int>(v);
            }
            else
                pb.runCount = 10;
            if (opt.runCount >= 0)
            {
                if (opt.runCount < 1 || opt.runCount > kMaxRunCount)
                    throw ConfigError("--run-count " + std::to_string(opt.runCount) + " is out of range: " + runRange);
                pb.runCount = static_cast<unsigned int>(opt.runCount);
            }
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
            readConnections(cfg, pb);
            if (cfg.has("benchmark", "output"))
                cfg.use("benchmark", "output");
            cfg.rejectUnused("benchmark", kBenchmarkKeys);
        }
    }  // namespace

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

    Problem buildProblem(const IniConfig &cfg, const ProblemOverrides &opt, std::vector<std::string> &warnings)
    {
        Problem pb;
        cfg.rejectSectionsOtherThan(kSections);
        if (!cfg.hasSection("problem"))
            throw ConfigError(cfg.path() + ": missing [problem] section");
        pb.configPath = cfg.path();
        pb.name = problemName(cfg);
        std::map<std::string, double> keyDefaults;
        const std::string system = resolveSystem(cfg, pb, keyDefaults, warnings);
        for (const char *k : {"start.z", "goal.z", "start.axis.x", "goal.axis.x", "volume.min.z"})
            if (cfg.has("problem", k))
                throw ConfigError(cfg.where(*cfg.find("problem", k)) + ": " + k +
                                  ": SE(3) problems are not supported (Kinosteer plans planar problems)");
        loadSystemAndWorld(cfg, opt, system, pb);
        readSystemKeys(cfg, keyDefaults, pb);
        readGoalThreshold(cfg, pb);
        const PlannerSection plannerSection = readPlannerSection(cfg, knownPlanners(), opt.strict);
        readObjective(cfg, plannerSection, pb, warnings);
        if (!pb.checker->isValid(pb.start))
            throw ConfigError(whereOf(cfg, "problem", "start.x") + ": the start " + toString(pb.start) +
                              " is in collision or outside the volume");
        if (!pb.checker->isValid(pb.goal))
            throw ConfigError(whereOf(cfg, "problem", "goal.x") + ": the goal " + toString(pb.goal) +
                              " is in collision or outside the volume");
        readBenchmarkSection(cfg, opt, pb, warnings);
        if (pb.geometricOnly)
        {
            // OMPL.app plans statespace problems with geometric planners alone.
            pb.modes = {ConnectionMode::Analytical};
            warnings.push_back(whereOf(cfg, "problem", "statespace") + ": statespace = " + pb.statespace +
                               " is OMPL.app's geometric SE(2) problem: planned as the " + system +
                               " system by the geometric planners only (no control planners)");
        }
        pb.planners = plannerSection.instances;
        for (const auto &w : plannerSection.warnings)
            warnings.push_back(w);
        if (pb.planners.empty())
            throw ConfigError(cfg.path() + ": [planner] enables no planner (e.g. rrt=)");
        return pb;
    }

    std::string badNameReason(const std::string &name)
    {
        if (name.empty())
            return "is empty (it names the output files: give a name)";
        if (name.size() > kMaxNameLength)
            return "is " + std::to_string(name.size()) + " bytes long: use at most " + std::to_string(kMaxNameLength);
        if (name[0] == '.')
            return "starts with '.': the output files would be hidden or outside the output folder";
        for (const char c : name)
        {
            if (c == '/')
                return "holds a '/': it names files in the output folder, not a path";
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
                return "holds a control character (byte " + std::to_string(static_cast<unsigned char>(c)) + ")";
        }
        return {};
    }

    std::string problemName(const IniConfig &cfg)
    {
        const IniEntry *e = cfg.find("problem", "name");
        if (!e)
            return "kinosteer";
        const std::string name = cfg.requireString("problem", "name");
        const std::string reason = badNameReason(name);
        if (!reason.empty())
            throw ConfigError(cfg.where(*e) + ": name = '" + name + "' " + reason +
                              " (a name is 1 to " + std::to_string(kMaxNameLength) +
                              " bytes, no '/', no control character, not starting with '.')");
        return name;
    }

    collision::PlanarProblem readPlanarProblem(const IniConfig &cfg)
    {
        std::map<std::string, std::string> keys;
        for (const IniEntry *e : cfg.section("problem"))
            keys[e->key] = e->value;
        for (const char *k : kGeometryNumbers)
            if (cfg.has("problem", k) && !(std::fabs(cfg.requireNumber("problem", k)) <= 1e9))
                throw ConfigError(cfg.where(*cfg.find("problem", k)) + ": " + k + " = " + cfg.find("problem", k)->value +
                                  " is out of range: coordinates are finite with |value| <= 1e9");
        try
        {
            return collision::planarProblemFromKeys(std::move(keys), cfg.path(), cfg.path());
        }
        catch (const std::invalid_argument &e)
        {
            // A missing key, or invalid bounds (their numbers are checked above).
            throw ConfigError(e.what());
        }
    }

    collision::PlanarProblem readPlanarProblem(const std::string &path)
    {
        if (!std::ifstream(path))
            throw collision::ResourceNotFoundError("config '" + path + "' cannot be opened for reading");
        return readPlanarProblem(IniConfig::load(path));
    }

    PlannerContext plannerContext(const Problem &pb)
    {
        PlannerContext ctx;
        ctx.workspace = {pb.bounds.low[0], pb.bounds.low[1], pb.bounds.high[0], pb.bounds.high[1]};
        ctx.pose = pb.setup.pose;
        ctx.setPose = pb.setup.setPose;
        ctx.realVectorState =
            dynamic_cast<const ompl::base::RealVectorStateSpace *>(pb.setup.controlStateSpace.get()) != nullptr;
        return ctx;
    }
}  // namespace kinosteer::harness
