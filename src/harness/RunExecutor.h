// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file RunExecutor.h
/// One benchmark run, in the calling process: the space information (continuous or
/// discrete motion checks), the planner with its parameters and context, solve() under the
/// time limit (and [benchmark] mem_limit on resident memory, as OMPL's Benchmark applies it)
/// with its progress properties sampled every 0.1 s, then the solution measured
/// (OMPL's Benchmark properties, densified workspace poses, simplification) into a RunRecord.
/// The process pool runs it in a child process; tests run it directly.

#include <atomic>
#include <memory>

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "harness/ConsoleSidecar.h"
#include "harness/RunRecord.h"
#include "harness/Variants.h"

namespace kinosteer::collision
{
    class ContinuousControlPropagator;
    class ContinuousMotionValidator;
}  // namespace kinosteer::collision

namespace kinosteer::harness
{
    class CountingChecker;

    /// Runs one variant of a problem once. The planner and its data stay alive as long as
    /// the executor (a child process leaves without destroying it: freeing a large tree
    /// would only add to the measured overhead).
    class RunExecutor
    {
    public:
        /// @p problem and @p variant must outlive the executor.
        RunExecutor(const Problem &problem, const PreparedVariant &variant, unsigned long seed);
        ~RunExecutor();
        RunExecutor(const RunExecutor &) = delete;
        RunExecutor &operator=(const RunExecutor &) = delete;

        /// Sets up, solves and measures (once per executor). Keeps OMPL's console messages
        /// (level LOG_INFO and up) in the record instead of printing them, and seeds OMPL's
        /// RNG with the run's seed. solve() stops at the time limit or, with mem_limit > 0,
        /// once this process's resident memory is mem_limit MB above its start (checked
        /// every 0.1 s, as OMPL's Benchmark does; record.memoryExceeded then).
        /// @return the record (ok = true)
        /// @throws what the planner or the space setup throws (std::bad_alloc when memory runs out).
        RunRecord run();

        /// The console messages kept so far into @p record (for a run that threw).
        void takeConsole(RunRecord &record) { console_.moveInto(record); }

    private:
        void setupSpace();
        void setupControlSpace();
        void applyContext();
        void setupPlanner();
        void solve();
        void recordCounts();
        void recordGraph();
        void recordSolution();
        void recordGeometricSolution(std::vector<std::array<double, 3>> &poses, double &cost,
                                     const ompl::base::State *&last, std::string &matrix);
        void recordSimplified(const ompl::geometric::PathGeometric &geo);
        void recordControlSolution(std::vector<std::array<double, 3>> &poses, double &cost, double &duration,
                                   const ompl::base::State *&last, std::string &matrix);
        /// The objective's cost of the best solution so far (∞ without one).
        double bestCost();
        std::vector<std::string> sampleProgress(double t);

        const Problem &pb_;
        const PreparedVariant &pv_;
        unsigned long seed_;
        RunRecord record_;
        ompl::base::SpaceInformationPtr si_;
        ompl::control::SpaceInformationPtr csi_;
        ompl::control::StatePropagatorPtr plainPropagator_;  ///< the dynamics without collision checks
        std::shared_ptr<collision::ContinuousControlPropagator> continuousSteps_;
        std::shared_ptr<collision::ContinuousMotionValidator> continuousMotions_;
        std::shared_ptr<std::atomic<std::size_t>> avoidingQueries_;
        std::shared_ptr<CountingChecker> counting_;
        ompl::base::ProblemDefinitionPtr pdef_;
        std::shared_ptr<ompl::base::GoalState> goal_;
        ompl::base::OptimizationObjectivePtr objective_;
        ompl::base::PlannerPtr planner_;
        ompl::base::PathPtr costedPath_;  ///< the path bestCost() measured last
        double costedValue_{0.0};
        ConsoleCapture console_;
    };
}  // namespace kinosteer::harness
