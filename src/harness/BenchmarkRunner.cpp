// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_benchmark's engine: config → problem → planner variants × runs, each run in its
// own child process → records → OMPL log.

#include "harness/BenchmarkRunner.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <system_error>

#include "harness/ProcessPool.h"
#include "harness/ProblemBuilder.h"
#include "harness/ResultCollector.h"
#include "harness/RunExecutor.h"
#include "harness/RunRecord.h"
#include "harness/RunSupport.h"
#include "harness/Variants.h"

namespace kinosteer::harness
{
    namespace
    {
        /// One run of one variant.
        struct Job
        {
            std::size_t variant;
            unsigned int run;
        };

        /// What the report draws of the problem: bounds, start, goal, obstacles.
        ProblemDrawing drawingOf(const Problem &pb)
        {
            ProblemDrawing d;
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
            return d;
        }

        /// The child's work: one run, its record serialized. What the run throws becomes a
        /// record with the error (ok = false), naming the memory limit where it may be the cause.
        std::string runInChild(const Problem &pb, const PreparedVariant &pv, unsigned long seed)
        {
            RunRecord failed;
            try
            {
                auto executor = std::make_unique<RunExecutor>(pb, pv, seed);
                std::string bytes = serialize(executor->run());
                // The result is out: leave without tearing the planner's data structures down
                // (freeing a large tree would only add to the measured overhead).
                executor.release();
                return bytes;
            }
            catch (const std::bad_alloc &)
            {
                failed.error = "ran out of memory" +
                               (pb.memLimit > 0 ? " (mem_limit = " + fmt(pb.memLimit) + " MB)" : std::string());
            }
            catch (const std::exception &ex)
            {
                failed.error = ex.what();
                if (pb.memLimit > 0 && dynamic_cast<const std::system_error *>(&ex))
                    failed.error += " (under mem_limit = " + fmt(pb.memLimit) + " MB)";
                failed.error = oneLine(failed.error);
            }
            catch (...)
            {
                failed.error = "unknown exception";
            }
            return serialize(failed);
        }

        void reportProgress(const BenchmarkOptions &opt, std::size_t finished, std::size_t total,
                            const std::string &label, unsigned int run)
        {
            if (opt.progress)
            {
                const int width = 40;
                const int filled = static_cast<int>(width * finished / std::max<std::size_t>(1, total));
                std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << finished
                          << "/" << total << std::flush;
            }
            else if (!opt.quiet)
                std::cerr << "run " << finished << "/" << total << " " << label << " #" << run << "\n";
        }

        /// This shard's jobs: the runs i with i % count == index, in variant, run order.
        std::vector<Job> shardJobs(std::size_t variants, unsigned int runCount, const BenchmarkOptions &opt)
        {
            std::vector<Job> jobs;
            std::size_t index = 0;
            for (std::size_t v = 0; v < variants; ++v)
                for (unsigned int r = 0; r < runCount; ++r, ++index)
                    if (index % opt.shardCount == opt.shardIndex)
                        jobs.push_back({v, r});
            return jobs;
        }
    }  // namespace

    BenchmarkResult runBenchmark(const IniConfig &cfg, const BenchmarkOptions &opt)
    {
        BenchmarkResult result;
        const ProblemOverrides overrides{opt.pluginPath, opt.resourcePath, opt.runCount,
                                         opt.timeLimit,  opt.seed,         opt.strict};
        const Problem pb = buildProblem(cfg, overrides, result.warnings);
        result.drawing = drawingOf(pb);
        const std::vector<PreparedVariant> variants = prepareVariants(pb, result.warnings);
        const std::vector<Job> jobs = shardJobs(variants.size(), pb.runCount, opt);
        result.variants = variants.size();
        result.jobs = jobs.size();
        if (opt.checkOnly)
            return result;

        ResultCollector collector(pb, variants, result);
        collector.describeExperiment(std::to_string(opt.shardIndex) + "/" + std::to_string(opt.shardCount));
        auto seedOf = [&](const Job &j) { return runSeed(pb.seed, variants[j.variant].variant.label, j.run); };
        ProcessLimits limits;
        limits.jobs = opt.jobs;
        limits.killAfterSeconds = 2.0 * pb.timeLimit + 30.0;  // far past the time limit
        limits.memoryMB = kEnforceMemoryLimit ? pb.memLimit : 0.0;
        std::size_t finished = 0;
        const auto t0 = std::chrono::steady_clock::now();
        runInChildren(
            jobs.size(), limits,
            [&](std::size_t i) { return runInChild(pb, variants[jobs[i].variant], seedOf(jobs[i])); },
            [&](ChildOutcome o) {
                const Job &job = jobs[o.task];
                collector.addOutcome(job.variant, job.run, o);
                reportProgress(opt, ++finished, jobs.size(), variants[job.variant].variant.label, job.run);
            });
        if (opt.progress)
            std::cerr << "\n";
        collector.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        return result;
    }
}  // namespace kinosteer::harness
