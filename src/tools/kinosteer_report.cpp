// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_report LOG... [--output DIR]: rebuilds report.html and summary.json from OMPL
// benchmark logs written by kinosteer_benchmark; with several logs, a side-by-side
// comparison (per planner and mode, one column group per log).

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "harness/BenchmarkLogReader.h"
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
        "./kinosteer-comparison for several.\n";

    [[noreturn]] void usage(const std::string &msg)
    {
        std::cerr << "kinosteer_report: " << msg << "\n\n" << kUsage;
        std::exit(kinosteer::tools::kUsageExitCode);
    }
}  // namespace

int main(int argc, char **argv)
{
    kinosteer::tools::CommandLine line("kinosteer_report");
    line.option("output", "DIR", "where report.html and summary.json go").positionals();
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
        std::error_code ec;
        std::filesystem::create_directories(output, ec);
        if (ec)
            throw std::runtime_error("cannot create output directory " + output + ": " + ec.message());
        const std::string report = writeReportFiles(output, files);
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
