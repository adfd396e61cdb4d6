// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file CommandLine.h
/// The one command-line layer of Kinosteer's tools (kinosteer_analyze, kinosteer_benchmark,
/// kinosteer_report, kinosteer_demo), on Boost.Program_options. Private: not installed.
///
/// Every tool gets the same rules:
/// - long options only, each as `--key value` or `--key=value`; flags take no value
///   (`--json=1` is an error); an option given twice is an error; no abbreviations;
/// - `--help` (and `-h`) prints the usage and the option table, `--version` prints the
///   tool's, Kinosteer's and OMPL's versions (kinosteer/Version.h); both exit 0;
/// - bad usage (unknown option, named in the message; missing value; unexpected argument)
///   throws UsageError, which the tools print with their usage and exit with code 2.

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinosteer::tools
{
    /// Bad command-line usage: the tool prints it with its usage text and exits with code 2.
    struct UsageError : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };

    /// The exit code of bad usage, for every tool.
    constexpr int kUsageExitCode = 2;

    /// "PROGRAM VERSION (Kinosteer VERSION, OMPL VERSION)\n" — what --version prints.
    std::string versionText(const std::string &program);

    /// The options of one command line, parsed.
    class ParsedCommandLine
    {
    public:
        /// Whether --key was given (a flag, or an option with its value).
        bool has(const std::string &key) const { return values_.count(key) != 0; }
        /// The value of --key; throws UsageError "missing required option --key" when absent.
        const std::string &require(const std::string &key) const;
        /// The value of --key, or @p fallback.
        std::string get(const std::string &key, const std::string &fallback) const;
        /// The arguments that are not options, in order.
        const std::vector<std::string> &positionals() const { return positionals_; }
        /// --help or -h was given.
        bool helpWanted() const { return has("help"); }
        /// --version was given.
        bool versionWanted() const { return has("version"); }

    private:
        friend class CommandLine;
        std::map<std::string, std::string> values_;
        std::vector<std::string> positionals_;
    };

    /// The options a tool (or one subcommand) accepts; --help and --version are always there.
    class CommandLine
    {
    public:
        /// @p program names the tool in messages.
        explicit CommandLine(std::string program);
        ~CommandLine();
        CommandLine(CommandLine &&) noexcept;
        CommandLine &operator=(CommandLine &&) noexcept;

        /// An option without a value, --@p name.
        CommandLine &flag(const std::string &name, const std::string &help = "");
        /// An option with a value, --@p name VALUE (shown as @p valueName in the help).
        CommandLine &option(const std::string &name, const std::string &valueName = "VALUE",
                            const std::string &help = "");
        /// Accept arguments that are not options (at most @p max of them; -1 for any number);
        /// without this call they are an error ("unexpected argument 'X'").
        CommandLine &positionals(int max = -1);

        /// Parses @p args (without the program name); throws UsageError on bad usage.
        ParsedCommandLine parse(const std::vector<std::string> &args) const;
        ParsedCommandLine parse(int argc, const char *const *argv) const;

        /// The option table, one line per option with its help, for --help.
        std::string optionTable() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace kinosteer::tools
