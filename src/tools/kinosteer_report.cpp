// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_report LOG... [--output DIR]: rebuilds report.html and summary.json from OMPL
// benchmark logs written by kinosteer_benchmark; with several logs, a side-by-side
// comparison (per planner and mode, one column group per log).

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "harness/BenchmarkLogReader.h"
#include "harness/ConsoleSidecar.h"
#include "harness/LogMerge.h"
#include "harness/OutputFiles.h"
#include "harness/Report.h"
#include "CommandLine.h"

using namespace kinosteer::harness;

namespace
{
    const char *kUsage =
        "usage: kinosteer_report LOG... [--output DIR] [--help] [--version]\n"
        "Rebuilds DIR/report.html and DIR/summary.json from OMPL benchmark logs written by\n"
        "kinosteer_benchmark. One log: its report (the world is drawn from LOG's sidecar\n"
        "STEM.paths when present). Several logs: a comparison, one column group per log, labelled\n"
        "by the log file names. DIR defaults to the log's directory for one log and to\n"
        "./kinosteer-comparison for several.\n"
        "       kinosteer_report --merge SHARD.log... [--output DIR]\n"
        "Merges the logs of all N shards of one experiment (kinosteer_benchmark --shard K/N, any\n"
        "order) into DIR/<name>.log, DIR/<name>.paths, DIR/<name>.console, DIR/report.html and\n"
        "DIR/summary.json: what the unsharded run writes, apart from timings. Every shard's\n"
        "STEM.paths and STEM.console must be beside its log. Shards of different experiments or\n"
        "configs, repeated or missing shards are refused. DIR defaults to the first log's directory.\n";

    [[noreturn]] void usage(const std::string &msg)
    {
        std::cerr << "kinosteer_report: " << msg << "\n\n" << kUsage;
        std::exit(kinosteer::tools::kUsageExitCode);
    }

    /// The directory part of @p path, "." when it has none.
    std::string folderOf(const std::string &path)
    {
        const std::string dir = std::filesystem::path(path).parent_path().string();
        return dir.empty() ? "." : dir;
    }

    /// --merge: all shards read and checked, the merged log, sidecar and report rendered, and
    /// only then written (bad input leaves no output).
    int merge(const std::vector<std::string> &logs, std::string output)
    {
        try
        {
            std::vector<ShardInput> shards;
            for (const auto &log : logs)
            {
                ReportInput in = readReportInput(log);
                if (!in.hasDrawing)
                    throw MergeError(log + ": no drawing sidecar " + drawingPathFor(log) +
                                     " beside it (the merge needs every shard's)");
                // Each run's OMPL messages: a shard without its console sidecar is refused, as the
                // merged one would silently lack that shard's messages.
                const std::string console = consolePathFor(log);
                std::error_code ec;
                if (!std::filesystem::exists(console, ec))
                    throw MergeError(log + ": no console sidecar " + console +
                                     " beside it (the merge needs every shard's; kinosteer_benchmark writes it with the log)");
                ShardInput shard{log, std::move(in.experiment), std::move(in.sidecar), {}, {}, console};
                shard.console = readConsoleFile(console, &shard.consoleLines);
                shards.push_back(std::move(shard));
            }
            const MergedShards merged = mergeShards(shards);
            if (output.empty())
                output = folderOf(logs.front());
            const std::string log = output + "/" + merged.experiment.name + ".log";
            for (const auto &in : logs)
            {
                std::error_code ec;
                if (std::filesystem::equivalent(in, log, ec))
                    throw MergeError("the merged log " + log + " would overwrite the shard log " + in);
            }
            // The report is rendered from the log text as it is written, exactly as
            // `kinosteer_report DIR/<name>.log` would rebuild it.
            std::ostringstream logText, drawingText;
            writeLog(logText, merged.experiment);
            writeDrawing(drawingText, merged.sidecar);
            ReportInput input;
            input.log = log;
            input.label = merged.experiment.name;
            std::istringstream logIn(logText.str()), drawingIn(drawingText.str());
            input.experiment = readLog(logIn, log);
            input.config = input.experiment.properties.count("config STRING") != 0
                               ? input.experiment.properties.at("config STRING")
                               : std::string();
            input.sidecar = readDrawing(drawingIn, drawingPathFor(log));
            input.hasDrawing = true;
            const ReportFiles files = renderReport({input});

            // The merged log, its sidecar and the report: all or nothing (the folders made
            // for them go again on failure).
            std::string report;
            {
                const BlockedSignals blocked;
                const std::vector<std::string> created = createFolders(output);
                try
                {
                    OutputSet out;
                    out.add(log, logText.str());
                    out.add(drawingPathFor(log), drawingText.str());
                    out.add(consolePathFor(log), consoleText(merged.console));
                    report = addReportFiles(out, output, files);
                    out.commit();
                }
                catch (...)
                {
                    removeCreatedFolders(created);
                    throw;
                }
            }
            std::cout << "merged:  " << logs.size() << " shards, " << merged.experiment.planners.size()
                      << " planners × " << merged.experiment.runCount << " runs\nlog:     " << log
                      << "\ndrawing: " << drawingPathFor(log) << "\nconsole: " << consolePathFor(log) << "\nreport:  " << report << "\nsummary: " << output
                      << "/summary.json\n";
            return 0;
        }
        catch (const std::exception &e)
        {
            std::cerr << "kinosteer_report: error: " << e.what() << "\n";
            return 1;
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    kinosteer::tools::CommandLine line("kinosteer_report");
    line.option("output", "DIR", "where report.html and summary.json go")
        .flag("merge", "merge the shard logs of one experiment into one log, sidecar and report")
        .positionals();
    kinosteer::tools::ParsedCommandLine args;
    try
    {
        args = line.parse(argc, argv);
    }
    catch (const kinosteer::tools::UsageError &e)
    {
        usage(e.what());
    }
    if (args.helpWanted())
    {
        std::cout << kUsage << "\n" << line.optionTable();
        return 0;
    }
    if (args.versionWanted())
    {
        std::cout << kinosteer::tools::versionText("kinosteer_report");
        return 0;
    }
    const std::vector<std::string> logs = args.positionals();
    std::string output = args.get("output", "");
    if (logs.empty())
        usage("no benchmark log given");
    if (args.has("merge"))
        return merge(logs, output);
    try
    {
        // Everything is read and rendered before anything is written: bad input leaves no output.
        std::vector<ReportInput> inputs;
        for (const auto &log : logs)
            inputs.push_back(readReportInput(log));
        uniqueLabels(inputs);
        const ReportFiles files = renderReport(inputs);
        if (output.empty())
        {
            if (logs.size() == 1)
            {
                output = std::filesystem::path(logs.front()).parent_path().string();
                if (output.empty())
                    output = ".";
            }
            else
                output = "kinosteer-comparison";
        }
        std::string report;
        {
            // All or nothing; the folders made for it go again on failure.
            const BlockedSignals blocked;
            const std::vector<std::string> created = createFolders(output);
            try
            {
                OutputSet out;
                report = addReportFiles(out, output, files);
                out.commit();
            }
            catch (...)
            {
                removeCreatedFolders(created);
                throw;
            }
        }
        for (const auto &in : inputs)
            if (!in.hasDrawing)
                std::cerr << "kinosteer_report: note: " << in.note << "\n";
        std::cout << "report:  " << report << "\nsummary: " << output << "/summary.json\n";
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "kinosteer_report: error: " << e.what() << "\n";
        return 1;
    }
}
