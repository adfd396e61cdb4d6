// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"

#include <boost/program_options.hpp>

#include <sstream>

#include "kinosteer/Version.h"

namespace po = boost::program_options;

namespace kinosteer::tools
{
    std::string versionText(const std::string &program)
    {
        return program + " " KINOSTEER_VERSION " (Kinosteer " KINOSTEER_VERSION ", OMPL " KINOSTEER_OMPL_VERSION ")\n";
    }

    const std::string &ParsedCommandLine::require(const std::string &key) const
    {
        auto it = values_.find(key);
        if (it == values_.end())
            throw UsageError("missing required option --" + key);
        return it->second;
    }

    std::string ParsedCommandLine::get(const std::string &key, const std::string &fallback) const
    {
        auto it = values_.find(key);
        return it == values_.end() ? fallback : it->second;
    }

    struct CommandLine::Impl
    {
        std::string program;
        po::options_description options{"options"};
        std::map<std::string, bool> takesValue;  ///< every option by name: valued or a flag
        int maxPositionals{0};
    };

    namespace
    {
        /// The positional arguments' internal name (not a valid option name, so never clashes).
        const char *const kPositional = " positional";
    }  // namespace

    CommandLine::CommandLine(std::string program) : impl_(std::make_unique<Impl>())
    {
        impl_->program = std::move(program);
        flag("help", "print this help and exit");
        flag("version", "print the Kinosteer and OMPL versions and exit");
    }

    CommandLine::~CommandLine() = default;
    CommandLine::CommandLine(CommandLine &&) noexcept = default;
    CommandLine &CommandLine::operator=(CommandLine &&) noexcept = default;

    CommandLine &CommandLine::flag(const std::string &name, const std::string &help)
    {
        if (impl_->takesValue.count(name))
            return *this;  // declared twice (a subcommand's flag that every command has): one entry
        impl_->takesValue[name] = false;
        impl_->options.add_options()(name.c_str(), po::value<std::string>()->zero_tokens()->implicit_value(""),
                                     help.c_str());
        return *this;
    }

    CommandLine &CommandLine::option(const std::string &name, const std::string &valueName, const std::string &help)
    {
        if (impl_->takesValue.count(name))
            throw std::logic_error(impl_->program + ": option --" + name + " declared twice");
        impl_->takesValue[name] = true;
        impl_->options.add_options()(name.c_str(), po::value<std::string>()->value_name(valueName), help.c_str());
        return *this;
    }

    CommandLine &CommandLine::positionals(int max)
    {
        impl_->maxPositionals = max;
        return *this;
    }

    ParsedCommandLine CommandLine::parse(int argc, const char *const *argv) const
    {
        return parse(std::vector<std::string>(argv + (argc > 0 ? 1 : 0), argv + argc));
    }

    ParsedCommandLine CommandLine::parse(const std::vector<std::string> &args) const
    {
        // Long options only (no short ones, no abbreviations), --k=v and --k v alike.
        const int style = po::command_line_style::allow_long | po::command_line_style::long_allow_adjacent |
                          po::command_line_style::long_allow_next;
        po::options_description all;
        all.add(impl_->options);
        all.add_options()(kPositional, po::value<std::vector<std::string>>());
        po::positional_options_description positional;
        positional.add(kPositional, -1);
        po::parsed_options parsed(&all);
        try
        {
            parsed = po::command_line_parser(args).options(all).positional(positional).style(style).run();
        }
        catch (const po::unknown_option &e)
        {
            throw UsageError("unknown option " + e.get_option_name());
        }
        catch (const po::invalid_command_line_syntax &e)
        {
            const std::string name = e.get_option_name();
            if (e.kind() == po::invalid_command_line_syntax::extra_parameter)
                throw UsageError("option " + name + " takes no value");
            if (e.kind() == po::invalid_command_line_syntax::missing_parameter)
                throw UsageError("option " + name + " needs a value");
            throw UsageError(e.what());
        }
        catch (const po::error &e)
        {
            throw UsageError(e.what());
        }

        ParsedCommandLine out;
        for (const po::option &o : parsed.options)
        {
            if (o.string_key == kPositional)
            {
                for (const std::string &v : o.value)
                {
                    if (v == "-h")
                        out.values_["help"] = "";
                    else if (v.size() > 1 && v[0] == '-')
                        throw UsageError("unknown option " + v);  // a short option: there are none
                    else
                        out.positionals_.push_back(v);
                }
                continue;
            }
            if (out.values_.count(o.string_key))
                throw UsageError("option --" + o.string_key + " given twice");
            out.values_[o.string_key] = o.value.empty() ? std::string() : o.value.front();
        }
        if (impl_->maxPositionals >= 0 && out.positionals_.size() > static_cast<std::size_t>(impl_->maxPositionals))
            throw UsageError("unexpected argument '" + out.positionals_[impl_->maxPositionals] + "'");
        return out;
    }

    std::string CommandLine::optionTable() const
    {
        std::ostringstream s;
        s << impl_->options;
        return s.str();
    }
}  // namespace kinosteer::tools
