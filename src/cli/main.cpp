// SPDX-License-Identifier: BSD-3-Clause
// kinosteer_analyze: steering solutions and system analysis from the command line.
//   kinosteer_analyze <command> [options]      (kinosteer_analyze help lists the commands)

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "Command.h"
#include "kinosteer/Version.h"
#include "detail/Parse.h"

namespace kinosteer::cli
{
    std::map<std::string, Command> &commands()
    {
        static std::map<std::string, Command> registry;
        return registry;
    }

    std::map<std::string, SteerSystem> &steerSystems()
    {
        static std::map<std::string, SteerSystem> registry;
        return registry;
    }

    double parseNumber(const std::string &text, const std::string &what)
    {
        double v = 0.0;
        const ParsedNumber parsed = parseDouble(text, v);
        if (parsed == ParsedNumber::NotANumber)
            throw UsageError(what + ": '" + text + "' is not a number");
        if (parsed == ParsedNumber::NotFinite)
            throw UsageError(what + ": '" + text + "' is not finite");
        return v;
    }

    std::vector<double> parseNumberList(const std::string &text, const std::string &what)
    {
        std::vector<double> out;
        std::string item;
        std::istringstream in(text);
        std::size_t index = 0;
        while (std::getline(in, item, ','))
        {
            out.push_back(parseNumber(item, what + " item " + std::to_string(index)));
            ++index;
        }
        if (!text.empty() && text.back() == ',')
            throw UsageError(what + ": '" + text + "' ends with a comma");
        if (out.empty())
            throw UsageError(what + ": empty list");
        return out;
    }

    Args::Args(const std::vector<std::string> &argv, const std::vector<std::string> &valued,
               const std::vector<std::string> &flags)
    {
        tools::CommandLine line("kinosteer_analyze");
        for (const auto &v : valued)
            line.option(v);
        for (const auto &f : flags)
            line.flag(f);
        parsed_ = line.parse(argv);
    }

    bool Args::has(const std::string &key) const { return parsed_.has(key); }

    const std::string &Args::require(const std::string &key) const { return parsed_.require(key); }

    std::string Args::get(const std::string &key, const std::string &fallback) const
    {
        return parsed_.get(key, fallback);
    }

    double Args::number(const std::string &key, double fallback) const
    {
        return has(key) ? parseNumber(require(key), "--" + key) : fallback;
    }

    double Args::requireNumber(const std::string &key) const { return parseNumber(require(key), "--" + key); }

    std::vector<double> Args::numbers(const std::string &key) const
    {
        return parseNumberList(require(key), "--" + key);
    }
}  // namespace kinosteer::cli

namespace
{
    void printHelp(std::ostream &out)
    {
        out << "kinosteer_analyze " KINOSTEER_VERSION " (OMPL " KINOSTEER_OMPL_VERSION ")\n"
            << "usage: kinosteer_analyze <command> [options]\n\ncommands:\n";
        for (const auto &[name, cmd] : kinosteer::cli::commands())
            out << "  " << name << "\t" << cmd.summary << "\n";
        out << "\nkinosteer_analyze help <command> (or <command> --help) prints a command's options;\n"
               "kinosteer_analyze --version prints the Kinosteer and OMPL versions.\n"
               "Options are --key value or --key=value.\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    using namespace kinosteer::cli;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty())
    {
        printHelp(std::cerr);
        return kinosteer::tools::kUsageExitCode;
    }
    const std::string name = args.front();
    args.erase(args.begin());
    if (name == "help" || name == "--help" || name == "-h")
    {
        if (!args.empty() && commands().count(args.front()))
            std::cout << commands()[args.front()].usage;
        else
            printHelp(std::cout);
        return 0;
    }
    if (name == "--version")
    {
        std::cout << kinosteer::tools::versionText("kinosteer_analyze");
        return 0;
    }
    if (name.size() > 1 && name[0] == '-')
    {
        std::cerr << "kinosteer_analyze: unknown option " << name.substr(0, name.find('=')) << "\n";
        printHelp(std::cerr);
        return kinosteer::tools::kUsageExitCode;
    }
    auto it = commands().find(name);
    if (it == commands().end())
    {
        std::cerr << "kinosteer_analyze: unknown command '" << name << "'\n";
        printHelp(std::cerr);
        return kinosteer::tools::kUsageExitCode;
    }
    for (const auto &a : args)
        if (a == "--help" || a == "-h")
        {
            std::cout << it->second.usage;
            return 0;
        }
        else if (a == "--version")
        {
            std::cout << kinosteer::tools::versionText("kinosteer_analyze");
            return 0;
        }
    try
    {
        return it->second.run(args, std::cout);
    }
    catch (const UsageError &e)
    {
        std::cerr << "kinosteer_analyze " << name << ": " << e.what() << "\n\n" << it->second.usage;
        return kinosteer::tools::kUsageExitCode;
    }
    catch (const std::exception &e)
    {
        std::cerr << "kinosteer_analyze " << name << ": error: " << e.what() << "\n";
        return 1;
    }
}
