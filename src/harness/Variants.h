// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Variants.h
/// The planner variants a problem runs: every [planner] instance in every connection mode,
/// refused where the space does not meet the planner's needs, its parameters and context
/// settings (OMPL.app's problem.KEY) checked against a throwaway instance, FILE:LINE in
/// every error.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/ValidStateSampler.h>

#include "harness/ProblemBuilder.h"

namespace kinosteer::harness
{
    /// One planner variant ready to run: what a run needs beyond the problem.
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
        bool ownBestCost{false};   ///< the best cost is measured by the run (the planner has none, or is a control planner)
    };

    /// Every variant of @p problem, in mode, instance, variant order; repeated instances get
    /// "#2", "#3", … in their labels. Refusals, known defects and skipped control planners
    /// go to @p warnings.
    /// @throws ConfigError naming FILE:LINE for a bad planner parameter or context setting,
    ///         or when no variant runs.
    std::vector<PreparedVariant> prepareVariants(const Problem &problem, std::vector<std::string> &warnings);

    /// One of OMPL.app's valid-state samplers by name (uniform, gaussian, obstacle_based,
    /// max_clearance, bridge_test). @throws std::invalid_argument for another name.
    ompl::base::ValidStateSamplerPtr makeValidStateSampler(const std::string &type,
                                                           const ompl::base::SpaceInformation *si);
}  // namespace kinosteer::harness
