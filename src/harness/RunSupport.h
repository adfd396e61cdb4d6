// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file RunSupport.h
/// Small pieces of a benchmark run shared by the run executor and the result collector:
/// log text of numbers, the objective, a control path's cost, workspace length and cusps,
/// this process's memory.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>

#include "harness/ProblemBuilder.h"

namespace kinosteer::harness
{
    /// Log text of a number, as the OMPL log reads it back (12 significant digits, nan, inf).
    std::string fmt(double v);

    /// The OMPL log holds one property per line: tabs and newlines become spaces.
    std::string oneLine(std::string s);

    /// Workspace length Σ‖Δp‖ of a dense pose sequence (x, y, θ), and its cusps: sign changes
    /// of the motion along the heading.
    void measure(const std::vector<std::array<double, 3>> &poses, double &length, int &cusps);

    /// The objective of @p kind on @p si (length: Kinosteer's steering path length, with an
    /// admissible informed sampler), with @p threshold as its cost threshold if given.
    ompl::base::OptimizationObjectivePtr makeObjective(ObjectiveKind kind, const ompl::base::SpaceInformationPtr &si,
                                                       const std::optional<double> &threshold);

    /// The objective's cost of a control path, along its propagated states (OMPL 1.5.2's
    /// PathControl::cost returns 0): initial cost, the motion costs of every propagation
    /// step, terminal cost — as PathGeometric::cost along the same states. @p propagator
    /// replays the controls (without collision checks: they were checked when planned).
    ompl::base::Cost controlPathCost(const ompl::control::PathControl &pc, const ompl::base::OptimizationObjective &obj,
                                     const ompl::control::SpaceInformation &si,
                                     const ompl::control::StatePropagator &propagator);

    /// How long past its time limit a run's solve() may take before the run's process stops
    /// it and records a timeout: max(1 s, 10 % of the limit). (Planners check their
    /// termination condition between iterations; this catches one that does not return.)
    double hardStopGrace(double timeLimit);

    /// Resident memory of this process, MB (/proc/self/statm).
    double residentMB();

    /// Peak resident memory of this process so far, MB (getrusage).
    double peakResidentMB();
}  // namespace kinosteer::harness
