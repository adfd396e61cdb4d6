// SPDX-License-Identifier: BSD-3-Clause
#include "harness/PlannerConfig.h"

#include "harness/Planners.h"

#include <algorithm>
#include <cctype>

namespace kinosteer::harness
{
    namespace
    {
        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        }
    }  // namespace

    PlannerSection readPlannerSection(const IniConfig &config, const std::vector<std::string> &known, bool strict)
    {
        PlannerSection out;
        std::vector<Setting> pending;  // problem.KEY lines before any instance
        std::size_t last = 0;          // 1 + index of the instance the latest line addressed
        std::vector<std::pair<std::string, std::vector<std::string>>> unknown;  // name → message, more lines
        auto lastOf = [&](const std::string &planner) -> std::size_t {
            for (std::size_t i = out.instances.size(); i-- > 0;)
                if (out.instances[i].planner == planner)
                    return i + 1;
            return 0;
        };
        auto create = [&](const std::string &planner, const std::string &where) {
            out.instances.push_back(PlannerInstance{planner, "", where, {}, std::move(pending)});
            pending.clear();
            return out.instances.size();
        };
        for (const IniEntry *e : config.section("planner"))
        {
            config.use("planner", e->key);
            const std::string key = lower(e->key);
            const std::string where = config.where(*e);
            const auto dot = key.find('.');
            const std::string head = key.substr(0, dot);
            const std::string rest = dot == std::string::npos ? "" : key.substr(dot + 1);
            if (head == "problem" && dot != std::string::npos)
            {
                if (rest.empty())
                    throw ConfigError(where + ": 'problem.' names no [problem] key");
                Setting s{rest, e->value, where};
                if (rest == "objective")
                    out.objectives.push_back(s);
                else if (last == 0)
                    pending.push_back(s);
                else
                    out.instances[last - 1].context.push_back(s);
                continue;
            }
            if (std::find(known.begin(), known.end(), head) == known.end())
            {
                std::string msg = where + ": unknown planner '" + head + "' (the nearest known planner is '" +
                                  nearestPlanner(head) + "')";
                if (strict)
                    throw ConfigError(msg);
                // One warning a name, however many lines name it.
                auto it = std::find_if(unknown.begin(), unknown.end(), [&](const auto &u) { return u.first == head; });
                if (it == unknown.end())
                    unknown.emplace_back(head, std::vector<std::string>{msg});
                else
                    it->second.push_back(std::to_string(e->line));
                continue;
            }
            if (dot == std::string::npos)
            {
                last = create(head, where);
                continue;
            }
            if (rest.empty())
                throw ConfigError(where + ": '" + e->key + "' names no parameter of " + head);
            last = lastOf(head);
            if (last == 0)
                last = create(head, where);
            PlannerInstance &p = out.instances[last - 1];
            if (!pending.empty())
            {
                // OMPL.app replaces the instance's overrides by the pending ones here.
                p.context = std::move(pending);
                pending.clear();
            }
            if (rest == "name")
            {
                if (e->value.empty())
                    throw ConfigError(where + ": " + head + ".name needs a name");
                p.name = e->value;
            }
            else
                p.params.push_back(Setting{rest, e->value, where});
        }
        for (const auto &[name, lines] : unknown)
        {
            std::string w = lines.front() + ": skipped, as ompl_benchmark skips it";
            if (lines.size() > 1)
            {
                w += " (also on line";
                for (std::size_t i = 1; i < lines.size(); ++i)
                    w += (i == 1 ? " " : ", ") + lines[i];
                w += ")";
            }
            out.warnings.push_back(w);
        }
        if (!pending.empty())
            out.warnings.push_back(pending.front().where + ": problem." + pending.front().key +
                                   " comes after the last planner and applies to none");
        return out;
    }
}  // namespace kinosteer::harness
