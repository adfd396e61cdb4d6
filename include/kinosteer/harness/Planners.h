#pragma once
/// @file Planners.h
/// The planners the harness knows, by the names OMPL.app configs use ([planner] keys such
/// as `rrt=`, `kpiece=`), in each connection mode:
/// - sampled: OMPL control planners with random controls propagated by the dynamics;
/// - analytical: geometric planners on the system's steering state space, and the control
///   planners that steer (their extensions follow the steering function).
/// Planners that need a symmetric distance (bidirectional or undirected: SBL, BKPIECE1,
/// LBKPIECE1, RRTConnect, PRM) are refused on asymmetric spaces, with the reason.
/// SyclopRRT and SyclopEST (OMPL.app's `sycloprrt`, `syclopest`) plan over a grid
/// decomposition of the workspace; SyclopRRT extends through steer() in analytical mode.

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "kinosteer/core/Pose2.h"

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
    };

    /// Syclop's decomposition: a cells × cells grid over the workspace (as OMPL.app's
    /// default 2-D decomposition).
    inline constexpr int kSyclopGridCells = 32;

    /// One planner in one mode.
    struct PlannerVariant
    {
        std::string configName;  ///< the [planner] key, e.g. "rrt"
        std::string label;       ///< the log name, e.g. "geometric_RRT[analytical]"
        ConnectionMode mode;
        bool geometric;          ///< geometric planner (else control)
        bool steered;            ///< a control planner extending through steer()
        bool needsSymmetry;      ///< bidirectional or undirected
        std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)> makeGeometric;
        std::function<ompl::base::PlannerPtr(const ompl::control::SpaceInformationPtr &, const PlannerContext &)>
            makeControl;
    };

    /// Every variant of @p configName for @p mode (empty when the planner does not exist in
    /// that mode, e.g. PRM has no sampled variant).
    std::vector<PlannerVariant> plannerVariants(const std::string &configName, ConnectionMode mode);

    /// The [planner] names known in any mode.
    std::vector<std::string> knownPlanners();
}  // namespace kinosteer::harness
