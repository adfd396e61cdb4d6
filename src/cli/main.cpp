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
        auto contains = [](const std::vector<std::string> &v, const std::string &s) {
            for (const auto &x : v)
                if (x == s)
                    return true;
            return false;
        };
        for (std::size_t i = 0; i < argv.size(); ++i)
        {
            const std::string &a = argv[i];
            if (a.rfind("--", 0) != 0)
                throw UsageError("unexpected argument '" + a + "'");
            std::string key = a.substr(2);
            std::string value;
            const auto eq = key.find('=');
            const bool inlineValue = eq != std::string::npos;
            if (inlineValue)
            {
                value = key.substr(eq + 1);
                key = key.substr(0, eq);
            }
            if (values_.count(key))
                throw UsageError("option --" + key + " given twice");
            if (contains(flags, key))
            {
                if (inlineValue)
                    throw UsageError("option --" + key + " takes no value");
                values_[key] = "";
            }
            else if (contains(valued, key))
            {
                if (!inlineValue)
                {
                    if (i + 1 >= argv.size())
                        throw UsageError("option --" + key + " needs a value");
                    value = argv[++i];
                }
                values_[key] = value;
            }
            else
                throw UsageError("unknown option --" + key);
        }
    }

    bool Args::has(const std::string &key) const { return values_.count(key) != 0; }

    const std::string &Args::require(const std::string &key) const
    {
        auto it = values_.find(key);
        if (it == values_.end())
            throw UsageError("missing required option --" + key);
        return it->second;
    }

    std::string Args::get(const std::string &key, const std::string &fallback) const
    {
        auto it = values_.find(key);
        return it == values_.end() ? fallback : it->second;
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
        out << "\nkinosteer_analyze help <command> prints a command's options.\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    using namespace kinosteer::cli;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty())
    {
        printHelp(std::cerr);
        return 2;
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
        std::cout << "kinosteer_analyze " KINOSTEER_VERSION "\n";
        return 0;
    }
    auto it = commands().find(name);
    if (it == commands().end())
    {
        std::cerr << "kinosteer_analyze: unknown command '" << name << "'\n";
        printHelp(std::cerr);
        return 2;
    }
    try
    {
        return it->second.run(args, std::cout);
    }
    catch (const UsageError &e)
    {
        std::cerr << "kinosteer_analyze " << name << ": " << e.what() << "\n\n" << it->second.usage;
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "kinosteer_analyze " << name << ": error: " << e.what() << "\n";
        return 1;
    }
}
