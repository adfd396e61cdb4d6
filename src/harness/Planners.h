// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Planners.h
/// The planners the harness knows, by the names OMPL.app configs use ([planner] keys such
/// as `rrt=`, `kpiece=`): every name OMPL.app's `ompl_benchmark` accepts (the geometric and
/// control planners of its CFGBenchmark::allocPlanner), plus `informedrrtstar`, `sorrtstar`,
/// `rrtsharp` and `bitrrt`. In each connection mode:
/// - sampled: OMPL control planners with random controls propagated by the dynamics;
/// - analytical: geometric planners on the system's steering state space, and the control
///   planners that steer (their extensions follow the steering function).
/// What a planner needs of the space (PlannerNeeds) decides where it runs: bidirectional and
/// undirected planners (RRTConnect, BiEST, SBL, BKPIECE1, LBKPIECE1, BiTRRT, the PRM and
/// SPARS roadmaps, FMT*, BFMT*, BIT*, ABIT*, AIT*, AnytimePathShortening) need a symmetric
/// distance; LBT-RRT, SPARS and STRIDE (GNAT pruning) need the triangle inequality; the
/// informed planners need an admissible informed sampler. A planner is refused, with the
/// reason, where its needs are not met.
/// SyclopRRT and SyclopEST (OMPL.app's `sycloprrt`, `syclopest`) plan over a grid
/// decomposition of the workspace; SyclopRRT extends through steer() in analytical mode.

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "kinosteer/steering/Pose2.h"

namespace kinosteer::harness
{
    enum class ConnectionMode
    {
        Sampled,
        Analytical
    };

    const char *toString(ConnectionMode m);

    /// What some planners need to know of the problem beyond the space information: the
    /// workspace rectangle and how states map to poses (Syclop's grid decomposition).
    struct PlannerContext
    {
        std::array<double, 4> workspace{};  ///< xmin, ymin, xmax, ymax
        std::function<Pose2(const ompl::base::State *)> pose;
        std::function<void(ompl::base::State *, const Pose2 &)> setPose;
        bool realVectorState{false};  ///< states are real vectors, position first (the double integrator)
    };

    /// Syclop's decomposition: a cells × cells grid over the workspace (as OMPL.app's
    /// default 2-D decomposition).
    inline constexpr int kSyclopGridCells = 32;

    /// What a planner needs of the state space to be correct.
    struct PlannerNeeds
    {
        bool symmetric{false};  ///< bidirectional or undirected: d(a, b) = d(b, a)
        bool metric{false};     ///< relies on the triangle inequality
        bool informed{false};   ///< samples an informed set (BIT*, InformedRRT*, …)
    };

    /// One planner in one mode.
    struct PlannerVariant
    {
        std::string configName;  ///< the [planner] key, e.g. "rrt"
        std::string omplName;    ///< the planner's name in logs, e.g. "RRT" (OMPL 1.5's getName(); kept on 2.0)
        std::string label;       ///< the log name, e.g. "geometric_RRT[analytical]"
        ConnectionMode mode;
        bool geometric;          ///< geometric planner (else control)
        bool steered;            ///< a control planner extending through steer()
        PlannerNeeds needs;
        std::string knownDefect;  ///< a defect of OMPL's planner the harness warns of ("" for none)
        std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)> makeGeometric;
        std::function<ompl::base::PlannerPtr(const ompl::control::SpaceInformationPtr &, const PlannerContext &)>
            makeControl;
    };

    /// The log label of a variant: "geometric_NAME[analytical]", "control_NAME[sampled]" or
    /// "control_NAME[steered]", where NAME is @p name (the planner's OMPL name, or the name a
    /// config gives it with `NAME.name = …`).
    std::string variantLabel(const PlannerVariant &v, const std::string &name);

    /// Every variant of @p configName for @p mode (empty when the planner does not exist in
    /// that mode, e.g. PRM has no sampled variant), labelled with the planner's OMPL name.
    std::vector<PlannerVariant> plannerVariants(const std::string &configName, ConnectionMode mode);

    /// The [planner] names known in any mode, sorted.
    std::vector<std::string> knownPlanners();

    /// The known planner nearest to @p word, for messages: the one whose OMPL name it is, case
    /// aside (`aps` → anytimepathshortening, `rrt#` → rrtsharp), else the nearest by edit distance.
    std::string nearestPlanner(const std::string &word);

    /// The planner names OMPL.app's `ompl_benchmark` itself accepts (a subset of
    /// knownPlanners()).
    const std::vector<std::string> &omplAppPlanners();

    /// Why a variant cannot run on a space with these properties, or "" when it can.
    /// @p informedUnsupported is the reason informed sampling is not admissible on the space
    /// ("" when it is).
    std::string refusalReason(const PlannerVariant &v, bool symmetric, bool metric,
                              const std::string &informedUnsupported);
}  // namespace kinosteer::harness
