// SPDX-License-Identifier: BSD-3-Clause
// The planner variants of a problem, each checked against a throwaway planner instance.

#include "harness/Variants.h"

#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "kinosteer/collision/CollisionStateValidityChecker.h"
#include "kinosteer/ompl/SteeringInformedSampler.h"
#include "detail/Parse.h"

namespace kinosteer::harness
{
    namespace ob = ompl::base;
    namespace oc = ompl::control;

    namespace
    {
        /// Settings of a planner's context that are not SpaceInformation parameters:
        /// OMPL.app's valid-state sampler choice and the objective's cost threshold.
        const std::vector<std::string> kContextKeys = {"sampler", "objective.threshold"};
        /// OMPL.app's valid-state samplers (CFGBenchmark::allocValidStateSampler).
        const std::vector<std::string> kSamplers = {"uniform", "gaussian", "obstacle_based", "max_clearance",
                                                    "bridge_test"};

        /// Checks and collects the variants of one problem.
        class VariantPreparer
        {
        public:
            VariantPreparer(const Problem &pb, std::vector<std::string> &warnings)
              : pb_(pb), warnings_(warnings), accepted_(pb.planners.size()), paramNames_(pb.planners.size()),
                probed_(pb.planners.size(), false)
            {
                // Where each planner can run: the space's symmetry, triangle inequality and
                // informed sampling decide (refusals name the reason).
                const ob::StateSpacePtr &space = pb.setup.steeringSpace;
                metric_ = space->isMetricSpace();
                if (pb.objective == ObjectiveKind::Length)
                    if (const auto why = informedSamplingUnsupported(*space))
                        informedWhy_ = *why;
                // The context settings are checked against a set-up SpaceInformation of the
                // steering space (its projection parameters exist only after setup).
                probeSi_ = std::make_shared<ob::SpaceInformation>(space);
                probeSi_->setStateValidityChecker(
                    std::make_shared<collision::CollisionStateValidityChecker>(probeSi_, pb.checker, pb.setup.pose));
                probeSi_->setup();
                contextKeys_ = kContextKeys;
                std::vector<std::string> names;
                probeSi_->params().getParamNames(names);
                contextKeys_.insert(contextKeys_.end(), names.begin(), names.end());
            }

            std::vector<PreparedVariant> run()
            {
                {
                    PreparedVariant any;  // the [problem] settings are checked once, whatever runs
                    applyContext(pb_.context, any, true);
                }
                for (ConnectionMode m : pb_.modes)
                    for (std::size_t i = 0; i < pb_.planners.size(); ++i)
                        for (PlannerVariant &v : plannerVariants(pb_.planners[i].planner, m))
                            add(i, std::move(v));
                rejectUnacceptedParams();
                numberRepeatedInstances();
                reportSkippedControls();
                return std::move(variants_);
            }

        private:
            /// The sampler first (its parameters are known only then), then the rest.
            void applyContext(const std::vector<Setting> &settings, PreparedVariant &pv, bool inProblem) const
            {
                for (const Setting &c : settings)
                    if (c.key == "sampler")
                    {
                        if (std::find(kSamplers.begin(), kSamplers.end(), c.value) == kSamplers.end())
                            throw ConfigError(c.where + ": sampler = " + c.value +
                                              " is not one of uniform, gaussian, obstacle_based, max_clearance, "
                                              "bridge_test");
                        pv.sampler = c.value;
                    }
                for (const Setting &c : settings)
                    if (c.key != "sampler")
                        applySetting(c, pv, inProblem);
            }

            /// OMPL.app's context of one instance: the [problem] settings, then the instance's
            /// own problem.KEY lines (later ones override earlier ones). @p inProblem: the
            /// setting comes from [problem] (else from a problem.KEY line of [planner]).
            void applySetting(const Setting &c, PreparedVariant &pv, bool inProblem) const
            {
                double value = 0.0;
                const bool isNumber = parseDouble(c.value, value) == ParsedNumber::Ok;
                if (c.key == "objective.threshold")
                {
                    if (!isNumber)
                        throw ConfigError(c.where + ": objective.threshold: '" + c.value + "' is not a number");
                    pv.costThreshold = value;
                }
                else if (probeSi_->params().hasParam(c.key))
                {
                    // All of them are numbers (fractions, factors, cell sizes); the fraction
                    // and the count factor have ranges OMPL throws on.
                    const bool ok = isNumber && (c.key != "longest_valid_segment_fraction" || (value > 0 && value < 1)) &&
                                    (c.key != "valid_segment_count_factor" || (value >= 1 && value == std::floor(value)));
                    if (!ok)
                        throw ConfigError(c.where + ": " + c.key + " = " + c.value + " is not a valid value");
                    pv.spaceParams[c.key] = c.value;
                }
                else if (!pv.sampler.empty() &&
                         makeValidStateSampler(pv.sampler, probeSi_.get())->params().hasParam(c.key))
                    pv.samplerParams[c.key] = c.value;
                else if (inProblem)
                {
                    std::vector<std::string> all = pb_.problemKeys;
                    all.insert(all.end(), contextKeys_.begin(), contextKeys_.end());
                    std::string msg = c.where + ": unknown key '" + c.key + "' in [problem]";
                    if (auto n = nearest(c.key, all))
                        msg += " (did you mean '" + *n + "'?)";
                    throw ConfigError(msg);
                }
                else
                {
                    std::string msg = c.where + ": unknown planner setting 'problem." + c.key + "'";
                    if (auto n = nearest(c.key, contextKeys_))
                        msg += " (did you mean 'problem." + *n + "'?)";
                    std::string list;
                    for (const auto &k : contextKeys_)
                        list += (list.empty() ? "" : ", ") + k;
                    throw ConfigError(msg + "; the settings are " + list +
                                      (pv.sampler.empty() ? "" : ", and the parameters of the " + pv.sampler + " sampler"));
                }
            }

            /// A throwaway instance of @p v, to check parameters on.
            ob::PlannerPtr probe(const PlannerVariant &v) const
            {
                if (v.geometric)
                    return v.makeGeometric(std::make_shared<ob::SpaceInformation>(pb_.setup.steeringSpace));
                return v.makeControl(
                    std::make_shared<oc::SpaceInformation>(pb_.setup.controlStateSpace, pb_.setup.controlSpace),
                    plannerContext(pb_));
            }

            /// Variant @p v of instance @p i, unless it is refused or cannot run.
            void add(std::size_t i, PlannerVariant v)
            {
                const PlannerInstance &inst = pb_.planners[i];
                if (!v.geometric && (!pb_.setup.controlSpace || pb_.geometricOnly))
                {
                    noControls_.insert(v.label);
                    return;
                }
                const std::string reason = refusalReason(v, pb_.setup.symmetric, metric_, informedWhy_);
                if (!reason.empty())
                {
                    warnings_.push_back("refused " + variantLabel(v, inst.name.empty() ? v.omplName : inst.name) + ": " +
                                        reason);
                    return;
                }
                // Parameters are checked on a throwaway instance; each variant gets the ones
                // it has (geometric RRT has `range`, control RRT does not).
                const ob::PlannerPtr planner = probe(v);
                probed_[i] = true;
                std::vector<std::string> names;
                planner->params().getParamNames(names);
                paramNames_[i].insert(names.begin(), names.end());
                PreparedVariant pv;
                pv.name = inst.name.empty() ? v.omplName : inst.name;  // stable across OMPL versions (2.0 names BIT* kBITstar)
                v.label = variantLabel(v, pv.name);
                for (const Setting &p : inst.params)
                    if (planner->params().hasParam(p.key))
                    {
                        bool ok = false;
                        try
                        {
                            ok = planner->params().setParam(p.key, p.value);
                        }
                        catch (const std::exception &)
                        {
                            // OMPL throws when the text is no number of the parameter's type.
                        }
                        if (!ok)
                            throw ConfigError(p.where + ": planner " + inst.planner + ": bad value '" + p.value +
                                              "' for " + p.key);
                        pv.params[p.key] = p.value;
                        accepted_[i].insert(p.key);
                    }
                pv.costThreshold = pb_.costThreshold;
                applyContext(pb_.context, pv, true);
                applyContext(inst.context, pv, false);
                setProgressNames(*planner, v.geometric, pv);
                if (!v.knownDefect.empty())
                    warnings_.push_back(v.label + ": known defect: " + v.knownDefect);
                pv.variant = std::move(v);
                variants_.push_back(std::move(pv));
            }

            /// Progress properties as OMPL's Benchmark records them: "time REAL" and the
            /// planner's own, sorted; "best cost REAL" measured by the run where the planner
            /// has none, and always for control planners (their path cost is 0 in OMPL 1.5.2).
            /// (Some planners type theirs "best cost DOUBLE": one column either way.)
            static void setProgressNames(const ob::Planner &planner, bool geometric, PreparedVariant &pv)
            {
                pv.progressNames.push_back("time REAL");
                for (const auto &kv : planner.getPlannerProgressProperties())
                    if (kv.first != "time REAL")
                    {
                        pv.progressNames.push_back(kv.first);
                        if (kv.first.rfind("best cost ", 0) == 0)
                            pv.bestCostName = kv.first;
                    }
                pv.ownBestCost = !geometric || pv.bestCostName.empty();
                if (pv.bestCostName.empty())
                {
                    pv.bestCostName = "best cost REAL";
                    pv.progressNames.push_back(pv.bestCostName);
                }
                std::sort(pv.progressNames.begin(), pv.progressNames.end());
            }

            /// A parameter no variant of its instance has is an error.
            void rejectUnacceptedParams() const
            {
                for (std::size_t i = 0; i < pb_.planners.size(); ++i)
                    if (probed_[i])
                        for (const Setting &p : pb_.planners[i].params)
                            if (!accepted_[i].count(p.key))
                            {
                                std::string msg = p.where + ": planner " + pb_.planners[i].planner +
                                                  " has no parameter '" + p.key + "'";
                                const std::vector<std::string> names(paramNames_[i].begin(), paramNames_[i].end());
                                if (auto n = nearest(p.key, names))
                                    msg += " (did you mean '" + *n + "'?)";
                                throw ConfigError(msg);
                            }
            }

            /// Repeated planner lines are separate instances with the same name: their labels
            /// get "#2", "#3", … before the mode, so every run has its own seed and report row.
            void numberRepeatedInstances()
            {
                std::map<std::string, int> seen;
                for (PreparedVariant &pv : variants_)
                {
                    const int k = ++seen[pv.variant.label];
                    if (k > 1)
                        pv.variant.label = variantLabel(pv.variant, pv.name + "#" + std::to_string(k));
                }
            }

            void reportSkippedControls() const
            {
                const std::string system = pb_.system->system().name();
                if (!noControls_.empty())
                {
                    std::string list;
                    for (const auto &l : noControls_)
                        list += (list.empty() ? "" : ", ") + l;
                    warnings_.push_back(pb_.geometricOnly ? "statespace = " + pb_.statespace +
                                                                " problems are geometric: skipped the control planners " +
                                                                list
                                                          : "system " + system +
                                                                " has no controls: skipped the control planners " + list);
                }
                if (variants_.empty())
                    throw ConfigError(pb_.configPath + ": no planner runs in the requested connection modes" +
                                      (noControls_.empty() ? std::string()
                                                           : " (system " + system +
                                                                 " has no controls, so control planners cannot run)"));
            }

            const Problem &pb_;
            std::vector<std::string> &warnings_;
            bool metric_{true};
            std::string informedWhy_;
            ob::SpaceInformationPtr probeSi_;
            std::vector<std::string> contextKeys_;
            std::vector<PreparedVariant> variants_;
            std::vector<std::set<std::string>> accepted_;    ///< instance → parameters some variant has
            std::vector<std::set<std::string>> paramNames_;  ///< instance → its variants' parameters
            std::vector<bool> probed_;
            std::set<std::string> noControls_;  ///< control variants of a system without controls (or a geometric-only problem)
        };
    }  // namespace

    std::vector<PreparedVariant> prepareVariants(const Problem &pb, std::vector<std::string> &warnings)
    {
        // The throwaway planners would print their parameters.
        const ompl::msg::LogLevel logLevel = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        try
        {
            std::vector<PreparedVariant> variants = VariantPreparer(pb, warnings).run();
            ompl::msg::setLogLevel(logLevel);
            return variants;
        }
        catch (...)
        {
            ompl::msg::setLogLevel(logLevel);
            throw;
        }
    }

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
}  // namespace kinosteer::harness
