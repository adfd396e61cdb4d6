// SPDX-License-Identifier: BSD-3-Clause
// Small pieces of a benchmark run: log text, objective, control path cost, measures, memory.

#include "harness/RunSupport.h"

#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "detail/Parse.h"

#include "kinosteer/ompl/SteeringInformedSampler.h"

namespace kinosteer::harness
{
    namespace ob = ompl::base;
    namespace oc = ompl::control;

    /// Log text of a number, as the OMPL log reads it back (12 significant digits, nan, inf).
    std::string fmt(double v)
    {
        if (std::isnan(v))
            return "nan";
        if (std::isinf(v))
            return "inf";
        return formatPrecision(v, 12);  // locale-independent
    }

    /// The OMPL log holds one property per line: tabs and newlines become spaces.
    std::string oneLine(std::string s)
    {
        std::replace(s.begin(), s.end(), '\n', ' ');
        std::replace(s.begin(), s.end(), '\t', ' ');
        return s;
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

    ob::OptimizationObjectivePtr makeObjective(ObjectiveKind kind, const ob::SpaceInformationPtr &si,
                                               const std::optional<double> &threshold)
    {
        ob::OptimizationObjectivePtr o;
        switch (kind)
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
            const auto steps = static_cast<unsigned int>(std::floor(pc.getControlDuration(i) / step + 0.5));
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

    double hardStopGrace(double timeLimit) { return std::max(1.0, 0.1 * timeLimit); }
}  // namespace kinosteer::harness
