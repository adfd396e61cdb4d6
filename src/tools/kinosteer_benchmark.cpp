// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_benchmark CONFIG.cfg [options]: runs an OMPL.app-style benchmark config in both
// connection modes and writes an OMPL benchmark log (for ompl_benchmark_statistics and
// Planner Arena) plus a planner quality report.

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "harness/BenchmarkLog.h"
#include "harness/BenchmarkRunner.h"
#include "harness/ConsoleSidecar.h"
#include "harness/LogMerge.h"
#include "harness/OutputFiles.h"
#include "harness/Planners.h"
#include "harness/PluginLoader.h"
#include "harness/ProblemBuilder.h"
#include "harness/ProcessPool.h"
#include "harness/Report.h"
#include "detail/Parse.h"
#include "CommandLine.h"

using namespace kinosteer::harness;

namespace
{
    const char *kUsage =
        "usage: kinosteer_benchmark CONFIG.cfg [--output DIR] [--resource-path DIRS] [--plugin-path DIRS]\n"
        "                           [--run-count N] [--time-limit S] [--seed N] [--shard K/N] [--jobs J] [--quiet] [--check]\n"
        "                           [--strict]\n"
        "       kinosteer_benchmark --list-systems | --list-keys SYSTEM | --list-planners [--plugin-path DIRS]\n"
        "       kinosteer_benchmark --help | --version\n"
        "Runs every [planner] of CONFIG in the sampled and analytical connection modes and writes\n"
        "DIR/<name>.log (OMPL benchmark log), DIR/<name>.paths (the world and best paths, for\n"
        "kinosteer_report), DIR/report.html and DIR/summary.json. A shard (--shard K/N) writes only\n"
        "DIR/<name>.shardKofN.log and .paths: kinosteer_report --merge makes the report of all shards.\n"
        "--check validates the config completely (keys, system, planners, world, start, goal) and runs nothing.\n"
        "--strict makes a planner name OMPL.app does not know an error (it is skipped with a warning otherwise).\n"
        "[benchmark] output is relative to the config's folder (as in OMPL.app); --output to the working directory.\n"
        "[benchmark] save_paths = all | shortest writes DIR/<name>_<planner>_<run>.path (OMPL's printAsMatrix).\n";

    [[noreturn]] void usage(const std::string &msg)
    {
        std::cerr << "kinosteer_benchmark: " << msg << "\n\n" << kUsage;
        std::exit(kinosteer::tools::kUsageExitCode);
    }

    long number(const std::string &opt, const std::string &v)
    {
        long n = -1;
        if (!kinosteer::parseInteger(v, n) || n < 0)
            usage(opt + " needs a whole number >= 0, got '" + v + "'");
        return n;
    }

    /// A whole number option in [@p lo, @p hi]; a usage error naming the range otherwise.
    long bounded(const std::string &opt, const std::string &v, long lo, long hi)
    {
        long n = -1;
        if (!kinosteer::parseInteger(v, n) || n < lo || n > hi)
            usage(opt + " needs a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" +
                  v + "'");
        return n;
    }

    /// Checks that files can be written in @p dir before anything is planned: creates it (and
    /// its missing parents), writes and removes a probe file. Returns the folders it created,
    /// deepest first, so that removeCreated can take them away again.
    std::vector<std::filesystem::path> probeOutput(const std::string &dir)
    {
        namespace fs = std::filesystem;
        std::vector<fs::path> created;
        std::error_code ec;
        fs::path p = fs::absolute(fs::path(dir), ec).lexically_normal();
        if (ec)
            throw std::runtime_error("--output " + dir + ": " + ec.message());
        for (fs::path q = p; !q.empty() && !fs::exists(q, ec); q = q.parent_path())
        {
            created.push_back(q);
            if (q == q.parent_path())
                break;
        }
        fs::create_directories(p, ec);
        if (ec || !fs::is_directory(p))
        {
            const std::string why = ec ? ec.message() : std::string("it is not a folder");
            for (const auto &c : created)
                fs::remove(c, ec);
            throw std::runtime_error("output folder " + dir + " cannot be created: " + why);
        }
        const fs::path probe = p / (".kinosteer-probe-" + std::to_string(getpid()));
        {
            errno = 0;
            std::ofstream out(probe);
            out << "probe\n";
            out.close();
            const bool ok = static_cast<bool>(out);
            const int err = errno != 0 ? errno : EIO;
            fs::remove(probe, ec);
            if (!ok)
            {
                for (const auto &c : created)
                    fs::remove(c, ec);
                throw std::runtime_error("output folder " + dir + " is not writable: " + std::strerror(err));
            }
        }
        return created;
    }

    /// Removes the folders probeOutput created, where they are still empty.
    void removeCreated(const std::vector<std::filesystem::path> &created)
    {
        std::error_code ec;
        for (const auto &c : created)
            if (std::filesystem::is_empty(c, ec) && !ec)
                std::filesystem::remove(c, ec);
    }

    /// The output folders this run created (deepest first), for onSignalOutsideRuns.
    std::vector<std::string> gCreatedFolders;

    /// SIGINT, SIGTERM or SIGHUP while no run's process goes (the process pool catches them
    /// while runs go, and throws Interrupted): the folders this run created are removed where
    /// empty, then the signal ends the program. Async-signal-safe calls only.
    extern "C" void onSignalOutsideRuns(int sig)
    {
        const char *name = sig == SIGINT ? "SIGINT\n" : sig == SIGTERM ? "SIGTERM\n" : "SIGHUP\n";
        const char head[] = "kinosteer_benchmark: interrupted by ";
        ssize_t ignored = ::write(STDERR_FILENO, head, sizeof head - 1);
        ignored = ::write(STDERR_FILENO, name, std::strlen(name));
        (void)ignored;
        for (const std::string &dir : gCreatedFolders)
            ::rmdir(dir.c_str());
        std::signal(sig, SIG_DFL);
        std::raise(sig);  // delivered as the handler returns: the default action, 128 + sig
    }

    /// Probes the output folder (probeOutput) and, from then on, has SIGINT, SIGTERM and
    /// SIGHUP remove the folders it created (a signal the caller ignores, say SIGHUP under
    /// nohup, stays ignored).
    std::vector<std::filesystem::path> probeOutputAndGuard(const std::string &dir)
    {
        const BlockedSignals blocked;  // a signal meanwhile comes once the handler is in place
        std::vector<std::filesystem::path> created = probeOutput(dir);
        for (const auto &c : created)
            gCreatedFolders.push_back(c.string());
        struct sigaction sa;
        std::memset(&sa, 0, sizeof sa);
        sa.sa_handler = onSignalOutsideRuns;
        sigemptyset(&sa.sa_mask);
        for (int sig : {SIGINT, SIGTERM, SIGHUP})
        {
            struct sigaction old;
            if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler != SIG_IGN)
                sigaction(sig, &sa, nullptr);
        }
        return created;
    }

    /// --list-systems: every plugin found, with its description.
    int listSystems(const std::string &pluginPath)
    {
        const PluginLoader loader(pluginPath);
        for (const auto &name : loader.available())
        {
            try
            {
                std::cout << name << "\t" << loader.load(name)->system().description() << "\n";
            }
            catch (const PluginError &e)
            {
                std::cout << name << "\t(cannot be loaded: " << e.what() << ")\n";
            }
        }
        return 0;
    }

    /// --list-keys SYSTEM: the [problem] keys the system reads.
    int listKeys(const std::string &pluginPath, const std::string &system)
    {
        const auto loaded = PluginLoader(pluginPath).load(system);
        std::cout << system << ": " << loaded->system().description() << "\n";
        for (const auto &k : loaded->system().keys())
            std::cout << "  " << k.key << "\t" << k.help << "\n";
        return 0;
    }

    /// --list-planners: the [planner] names, the variants each runs as, and what each needs.
    int listPlanners()
    {
        const auto &omplApp = omplAppPlanners();
        for (const auto &name : knownPlanners())
        {
            std::cout << name;
            if (std::find(omplApp.begin(), omplApp.end(), name) == omplApp.end())
                std::cout << " (not in OMPL.app)";
            for (ConnectionMode m : {ConnectionMode::Sampled, ConnectionMode::Analytical})
                for (const auto &v : plannerVariants(name, m))
                {
                    std::string needs;
                    if (v.needs.symmetric)
                        needs += ", symmetric distance";
                    if (v.needs.metric)
                        needs += ", triangle inequality";
                    if (v.needs.informed)
                        needs += ", informed sampling";
                    std::cout << "\t" << v.label << (needs.empty() ? "" : " (needs" + needs.substr(1) + ")");
                }
            std::cout << "\n";
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string config, output, listKeysOf;
    bool listSystemsWanted = false, listPlannersWanted = false;
    BenchmarkOptions opt;
    opt.progress = isatty(STDERR_FILENO) != 0;
    kinosteer::tools::CommandLine line("kinosteer_benchmark");
    line.option("output", "DIR", "where the log, the drawing sidecar, report.html and summary.json go")
        .option("resource-path", "DIRS", "folders searched for meshes (':'-separated)")
        .option("plugin-path", "DIRS", "folders searched for system plugins (':'-separated)")
        .option("run-count", "N", "runs per planner (overrides [benchmark] run_count)")
        .option("time-limit", "S", "seconds per run (overrides [benchmark] time_limit)")
        .option("seed", "N", "the random seed (overrides [problem] seed)")
        .option("shard", "K/N", "run the K-th of N interleaved shards of the runs")
        .option("jobs", "J", "runs in parallel")
        .flag("quiet", "no progress and no planner output")
        .flag("check", "validate the config completely and run nothing")
        .flag("strict", "an unknown planner name is an error")
        .flag("list-systems", "list the system plugins found")
        .option("list-keys", "SYSTEM", "list the [problem] keys SYSTEM reads")
        .flag("list-planners", "list the [planner] names and their variants")
        .positionals(1);
    kinosteer::tools::ParsedCommandLine args;
    try
    {
        args = line.parse(argc, argv);
    }
    catch (const kinosteer::tools::UsageError &e)
    {
        if (std::string(e.what()).rfind("unexpected argument", 0) == 0)
            usage("more than one config given");
        usage(e.what());
    }
    if (args.helpWanted())
    {
        std::cout << kUsage << "\n" << line.optionTable();
        return 0;
    }
    if (args.versionWanted())
    {
        std::cout << kinosteer::tools::versionText("kinosteer_benchmark");
        return 0;
    }
    if (!args.positionals().empty())
        config = args.positionals().front();
    output = args.get("output", "");
    opt.resourcePath = args.get("resource-path", opt.resourcePath);
    opt.pluginPath = args.get("plugin-path", opt.pluginPath);
    if (args.has("run-count"))
        opt.runCount = bounded("--run-count", args.require("run-count"), 1, kMaxRunCount);
    if (args.has("seed"))
        opt.seed = number("--seed", args.require("seed"));
    if (args.has("jobs"))
        opt.jobs = static_cast<unsigned int>(std::max(1L, bounded("--jobs", args.require("jobs"), 0, 4096)));
    listSystemsWanted = args.has("list-systems");
    listKeysOf = args.get("list-keys", "");
    if (args.has("list-keys") && listKeysOf.empty())
        usage("--list-keys needs a system name");
    listPlannersWanted = args.has("list-planners");
    opt.checkOnly = args.has("check");
    opt.strict = args.has("strict");
    if (args.has("quiet"))
    {
        opt.quiet = true;
        opt.progress = false;
    }
    if (args.has("time-limit"))
    {
        const std::string v = args.require("time-limit");
        if (kinosteer::parseDouble(v, opt.timeLimit) != kinosteer::ParsedNumber::Ok || !(opt.timeLimit > 0) ||
            opt.timeLimit > kMaxTimeLimit)
            usage("--time-limit needs a number of seconds in (0, " + std::to_string(static_cast<long>(kMaxTimeLimit)) +
                  "], got '" + v + "'");
    }
    if (args.has("shard"))
    {
        const std::string v = args.require("shard");
        const auto slash = v.find('/');
        if (slash == std::string::npos)
            usage("--shard needs K/N, got '" + v + "'");
        long k = -1, n = -1;
        if (!kinosteer::parseInteger(v.substr(0, slash), k) || !kinosteer::parseInteger(v.substr(slash + 1), n) ||
            n < 1 || n > kMaxShardCount || k < 0 || k >= n)
            usage("--shard K/N needs whole numbers 0 <= K < N <= " + std::to_string(kMaxShardCount) + ", got '" + v +
                  "'");
        opt.shardIndex = static_cast<unsigned int>(k);
        opt.shardCount = static_cast<unsigned int>(n);
    }
    try
    {
        if (listSystemsWanted)
            return listSystems(opt.pluginPath);
        if (!listKeysOf.empty())
            return listKeys(opt.pluginPath, listKeysOf);
        if (listPlannersWanted)
            return listPlanners();
    }
    catch (const std::exception &e)
    {
        std::cerr << "kinosteer_benchmark: error: " << e.what() << "\n";
        return 1;
    }
    if (config.empty())
        usage("no config file given");
    std::vector<std::filesystem::path> created;  // the output folders this run made
    try
    {
        const IniConfig cfg = IniConfig::load(config);
        const std::string name = problemName(cfg);
        if (output.empty())
        {
            // OMPL.app's rule: [benchmark] output is a folder relative to the config's folder.
            const std::string fromConfig = cfg.string("benchmark", "output", "");
            if (fromConfig.empty())
                output = name + "-results";
            else if (fromConfig[0] == '/')
                output = fromConfig;
            else
                output = (std::filesystem::path(cfg.directory()) / fromConfig).lexically_normal().string();
        }
        // A folder that cannot be written is found before anything is planned (and by --check).
        created = probeOutputAndGuard(output);
        BenchmarkResult result = runBenchmark(cfg, opt);
        if (opt.checkOnly)
            removeCreated(created);
        // The config's identity, so that kinosteer_report --merge refuses shards of other configs.
        {
            std::ifstream in(config, std::ios::binary);
            const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            result.experiment.properties[kConfigHashProperty] = configHash(text);
        }
        for (const auto &w : result.warnings)
            std::cerr << "kinosteer_benchmark: warning: " << w << "\n";
        if (opt.checkOnly)
        {
            std::cout << config << ": OK, " << result.variants << " planner variants, " << result.jobs
                      << " runs\n";
            return 0;
        }
        std::error_code ec;
        std::filesystem::create_directories(output, ec);
        if (ec)
            throw std::runtime_error("cannot create output directory " + output + ": " + ec.message());
        std::string suffix = opt.shardCount > 1 ? ".shard" + std::to_string(opt.shardIndex) + "of" +
                                                      std::to_string(opt.shardCount)
                                                : "";
        const std::string log = output + "/" + name + suffix + ".log";
        const std::string drawing = drawingPathFor(log);
        const bool sharded = opt.shardCount > 1;
        std::string report;
        {
            // Every file of the run, all or nothing: each written to a temporary name, then all
            // renamed into place. A signal meanwhile waits until the set is complete (or gone).
            const BlockedSignals blocked;
            OutputSet out;
            out.add(log, logText(result.experiment));
            // The world and the best paths, which an OMPL log cannot hold, for kinosteer_report.
            out.add(drawing, drawingText(DrawingSidecar{result.drawing, result.paths, result.warnings}));
            out.add(consolePathFor(log), consoleText(result.console));  // each run's OMPL messages
            // A shard writes only files named for it: report.html and summary.json are the whole
            // experiment's, written by kinosteer_report --merge from all the shard logs.
            if (!sharded)
                report = addReportFiles(out, output, renderRunReport(cfg, result));
            for (const SavedPath &p : result.savedPaths)
            {
                std::string planner = p.planner;
                std::replace(planner.begin(), planner.end(), '/', '_');
                out.add(output + "/" + name + suffix + "_" + planner + "_" + std::to_string(p.run) + ".path", p.matrix);
            }
            out.commit();
        }
        if (!result.savedPaths.empty())
            std::cout << "paths:   " << result.savedPaths.size() << " in " << output << "\n";
        std::cout << "log:     " << log << "\ndrawing: " << drawing << "\n";
        if (sharded)
            std::cout << "report:  none for a shard; when all " << opt.shardCount
                      << " have run: kinosteer_report --merge " << output << "/" << name << ".shard*of"
                      << opt.shardCount << ".log\n";
        else
            std::cout << "report:  " << report << "\nsummary: " << output << "/summary.json\n";
        if (result.plannerTime > 0.0)
            std::cout << "time:    planners " << std::fixed << std::setprecision(2) << result.plannerTime
                      << " s, runs " << result.runWallTime << " s, of which tree sizes (getPlannerData) "
                      << result.plannerDataTime << " s: harness overhead " << std::setprecision(1)
                      << 100.0 * (result.runWallTime - result.plannerTime - result.plannerDataTime) / result.plannerTime
                      << " %\n";
        return 0;
    }
    catch (const Interrupted &e)
    {
        // Every child is gone and nothing was written; the folders this run made go too. Then
        // the end of a program a signal stopped: the shell sees 128 + the signal (130: SIGINT).
        removeCreated(created);
        std::cerr << "kinosteer_benchmark: " << e.what() << "\n";
        std::cout.flush();
        std::cerr.flush();
        const int sig = e.signal();
        std::signal(sig, SIG_DFL);
        sigset_t only;
        sigemptyset(&only);
        sigaddset(&only, sig);
        pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
        std::raise(sig);
        return 128 + sig;
    }
    catch (const std::exception &e)
    {
        removeCreated(created);  // empty folders this run made (the output set left nothing in them)
        std::cerr << "kinosteer_benchmark: error: " << e.what() << "\n";
        return 1;
    }
}
