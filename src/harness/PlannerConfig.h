// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file PlannerConfig.h
/// The [planner] section of an OMPL.app `ompl_benchmark` config, read by OMPL.app's rules
/// (benchmark/BenchmarkOptions.cpp of OMPL.app), in file order, keys lower-cased:
/// - `NAME =` creates one more instance of planner NAME (a repeated line is one more
///   instance, not an error);
/// - `NAME.PARAM = V` sets PARAM of the last instance of NAME, creating one when NAME has
///   none yet (so a parameter written before its planner's line creates the instance, and
///   the later `NAME =` line is a second one); the last value given wins;
/// - `NAME.name = X` renames that instance (its log name becomes X);
/// - `problem.KEY = V` overrides a [problem] setting for the most recent instance only, or,
///   before any instance, for the next instance created; `problem.objective` sets the
///   objective of all planners when [problem] has none (one objective per benchmark).
/// A NAME that is not a known planner is skipped with a warning naming the nearest known one
/// (nearestPlanner(); OMPL.app skips it without a word), or is an error with `strict`.

#include <string>
#include <vector>

#include "harness/IniConfig.h"

namespace kinosteer::harness
{
    /// One `key = value` setting and where it was written ("FILE:LINE").
    struct Setting
    {
        std::string key;
        std::string value;
        std::string where;
    };

    /// One planner instance of the [planner] section.
    struct PlannerInstance
    {
        std::string planner;           ///< the planner name, e.g. "rrtconnect"
        std::string name;              ///< the `NAME.name` rename, or "" for OMPL's own name
        std::string where;             ///< the line that created the instance
        std::vector<Setting> params;   ///< planner parameters (later ones override earlier ones)
        std::vector<Setting> context;  ///< `problem.KEY` overrides for this instance
    };

    /// The [planner] section, read.
    struct PlannerSection
    {
        std::vector<PlannerInstance> instances;  ///< in the order they were created
        std::vector<Setting> objectives;         ///< `problem.objective` lines, in order
        std::vector<std::string> warnings;       ///< skipped names ("FILE:LINE: …")
    };

    /// Reads the [planner] section of @p config; @p known are the planner names.
    /// @throws ConfigError with FILE:LINE for an unknown planner name when @p strict, an empty
    ///         parameter name (`rrt. = 1`) or an empty `NAME.name`.
    PlannerSection readPlannerSection(const IniConfig &config, const std::vector<std::string> &known, bool strict);
}  // namespace kinosteer::harness
