// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_benchmark's engine: config → problem → planner variants × runs, each run in its
// own child process → records → OMPL log.

#include "harness/BenchmarkRunner.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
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
            std::unique_ptr<RunExecutor> executor;
            try
            {
                executor = std::make_unique<RunExecutor>(pb, pv, seed);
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
            if (executor)
                executor->takeConsole(failed);  // what OMPL said before it threw
            executor.release();
            return serialize(failed);
        }

        /// The terminal's width (stderr), 80 if unknown.
        std::size_t terminalWidth()
        {
            struct winsize ws;
            if (ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 10)
                return ws.ws_col;
            return 80;
        }

        /// Progress on stderr: the updating line on a terminal (at starts and ends), else a
        /// plain line per finished run; nothing when quiet.
        void reportProgress(const BenchmarkOptions &opt, const ProgressState &state)
        {
            if (opt.progress)
                std::cerr << progressTerminalLine(state, terminalWidth()) << std::flush;
            else if (!opt.quiet && !state.finished.empty())
                std::cerr << progressLine(state) << "\n";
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

    std::string formatDuration(double seconds)
    {
        if (!(seconds >= 0.0))
            return "?";
        const auto s = static_cast<long long>(std::llround(std::min(seconds, 1e12)));
        char buf[64];
        if (s < 60)
            std::snprintf(buf, sizeof buf, "%lld s", s);
        else if (s < 3600)
            std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
        else
            std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
        return buf;
    }

    double remainingSeconds(const ProgressState &st)
    {
        if (st.done >= st.total)
            return 0.0;
        if (st.done == 0 || !(st.meanRunTime >= 0.0))
            return -1.0;
        const std::size_t left = st.total - st.done;
        const std::size_t parallel = std::max<std::size_t>(1, std::min<std::size_t>(st.jobs, left));
        return static_cast<double>(left) * st.meanRunTime / static_cast<double>(parallel);
    }

    std::string progressLine(const ProgressState &st)
    {
        return "run " + std::to_string(st.done) + "/" + std::to_string(st.total) + " " + st.finished + ", elapsed " +
               formatDuration(st.elapsed) + ", ETA " + formatDuration(remainingSeconds(st));
    }

    std::string progressTerminalLine(const ProgressState &st, std::size_t width)
    {
        std::string line = "[" + std::to_string(st.done) + "/" + std::to_string(st.total) + "] elapsed " +
                           formatDuration(st.elapsed) + ", ETA " + formatDuration(remainingSeconds(st));
        if (!st.running.empty())
        {
            line += ", running ";
            for (std::size_t i = 0; i < st.running.size(); ++i)
                line += (i > 0 ? ", " : "") + st.running[i];
        }
        const std::size_t room = width > 1 ? width - 1 : 0;
        if (line.size() > room)
            line = line.substr(0, room >= 3 ? room - 3 : 0) + (room >= 3 ? "..." : "");
        return "\r" + line + "\033[K";
    }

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
        // mem_limit is enforced as OMPL's Benchmark does, in the run (solve() stops once the
        // resident memory is mem_limit above the run's start); the parent kills a child whose
        // resident memory grows far past that (2 × mem_limit + 64 MB above the parent's own),
        // e.g. outside solve(). No address-space limit (thread stacks and arenas count there).
        if (kEnforceMemoryLimit && pb.memLimit > 0)
            limits.residentMB = residentMB() + 2.0 * pb.memLimit + 64.0;
        ProgressState progress;
        progress.total = jobs.size();
        progress.jobs = std::max(1u, opt.jobs);
        std::map<std::size_t, std::string> inFlight;
        auto nameOf = [&](std::size_t i) {
            return variants[jobs[i].variant].variant.label + " #" + std::to_string(jobs[i].run);
        };
        double wallSum = 0.0;
        const auto t0 = std::chrono::steady_clock::now();
        auto lastReport = t0;
        auto report = [&](std::string finishedName) {
            lastReport = std::chrono::steady_clock::now();
            progress.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            progress.meanRunTime = progress.done > 0 ? wallSum / static_cast<double>(progress.done) : 0.0;
            progress.running.clear();
            for (const auto &[i, name] : inFlight)
                progress.running.push_back(name);
            progress.finished = std::move(finishedName);
            reportProgress(opt, progress);
        };
        // SIGINT / SIGTERM: every child killed, Interrupted thrown, nothing written.
        struct EndProgressLine
        {
            bool on;
            ~EndProgressLine()
            {
                if (on)
                    std::cerr << "\n";
            }
        } endLine{opt.progress};
        runInChildren(
            jobs.size(), limits,
            [&](std::size_t i) { return runInChild(pb, variants[jobs[i].variant], seedOf(jobs[i])); },
            [&](ChildOutcome o) {
                const Job &job = jobs[o.task];
                collector.addOutcome(job.variant, job.run, o);
                inFlight.erase(o.task);
                wallSum += o.wallTime;
                ++progress.done;
                report(nameOf(o.task));
            },
            [&](std::size_t i) {
                inFlight[i] = nameOf(i);
                report("");
            },
            [&] {
                // The terminal's line ticks once a second between starts and ends.
                if (opt.progress && std::chrono::steady_clock::now() - lastReport > std::chrono::seconds(1))
                    report("");
            });
        collector.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        return result;
    }
}  // namespace kinosteer::harness
