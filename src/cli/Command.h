// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The subcommand registry of kinosteer_analyze. Each subcommand lives in its own
// src/cli/Cmd*.cpp and registers itself with a static RegisterCommand; each system that
// `steer` can solve registers a RegisterSteerSystem. Adding one never edits main.cpp.

#include <algorithm>
#include <functional>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "detail/Parse.h"

namespace kinosteer::cli
{
    /// Bad command-line usage: printed with the subcommand's usage text, exit code 2.
    using tools::UsageError;

    /// Throws std::runtime_error (exit status 1) unless a steering result reaches its goal:
    /// @p endError (m, or the system's own mixed measure) at most 1e-6 of @p scale (the
    /// query's size, at least 1). A query beyond what double precision serves (a turning
    /// radius of 1e-300 beside metre-sized moves, coordinates of 1e308) then fails with the
    /// figures instead of printing a wrong answer with status 0.
    inline void requireReached(const std::string &system, double endError, double scale, const std::string &what)
    {
        const double s = std::max(1.0, scale);
        if (!(endError <= 1e-6 * s))
            throw std::runtime_error(system + ": the computed path misses the goal by " +
                                     formatPrecision(endError, 6) + " (" + what +
                                     "): the query is outside the range double precision serves; "
                                     "use coordinates and radii within about 1e12 of each other");
    }

    /// Parsed "--key value" / "--key=value" / "--flag" arguments of one subcommand, through
    /// the tools' shared command-line layer (tools::CommandLine).
    class Args
    {
    public:
        /// Parses @p argv; @p valued lists the options that take a value, @p flags those that
        /// take none. Throws UsageError naming an unknown option, a missing value, a repeat.
        Args(const std::vector<std::string> &argv, const std::vector<std::string> &valued,
             const std::vector<std::string> &flags);

        bool has(const std::string &key) const;
        /// The value of --key; throws UsageError when absent.
        const std::string &require(const std::string &key) const;
        std::string get(const std::string &key, const std::string &fallback) const;
        /// --key as a finite double; throws UsageError naming the key and text otherwise.
        double number(const std::string &key, double fallback) const;
        double requireNumber(const std::string &key) const;
        /// --key as comma-separated finite doubles ("1,2,0.5").
        std::vector<double> numbers(const std::string &key) const;

    private:
        tools::ParsedCommandLine parsed_;
    };

    /// Parses a finite double from @p text; throws UsageError naming @p what.
    double parseNumber(const std::string &text, const std::string &what);
    /// Parses "a,b,c" into finite doubles; throws UsageError naming @p what.
    std::vector<double> parseNumberList(const std::string &text, const std::string &what);

    using CommandFn = std::function<int(const std::vector<std::string> &args, std::ostream &out)>;

    struct Command
    {
        std::string summary;
        std::string usage;
        CommandFn run;
    };

    std::map<std::string, Command> &commands();

    struct RegisterCommand
    {
        RegisterCommand(const std::string &name, const std::string &summary, const std::string &usage,
                        CommandFn fn)
        {
            commands()[name] = Command{summary, usage, std::move(fn)};
        }
    };

    /// A system for `kinosteer_analyze steer --system NAME`: gets all the steer arguments.
    using SteerFn = std::function<int(const Args &args, std::ostream &out)>;

    struct SteerSystem
    {
        std::string options;  ///< extra options this system accepts, for the usage text
        std::vector<std::string> valued;
        SteerFn run;
        std::vector<std::string> flags;  ///< extra options without a value (--json is always accepted)
    };

    std::map<std::string, SteerSystem> &steerSystems();

    struct RegisterSteerSystem
    {
        RegisterSteerSystem(const std::string &name, const std::string &options,
                            std::vector<std::string> valued, SteerFn fn, std::vector<std::string> flags = {})
        {
            steerSystems()[name] = SteerSystem{options, std::move(valued), std::move(fn), std::move(flags)};
        }
    };
}  // namespace kinosteer::cli
