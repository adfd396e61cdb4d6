// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a config text through IniConfig::parse, its [problem] keys through
// collision::planarProblemFromKeys (as ProblemBuilder's readPlanarProblem hands them over),
// and, when the problem embeds them, world.primitives and robot.footprint through
// loadWorld / loadFootprint. Not covered: ProblemBuilder's system/planner part (plugins).
// ConfigError, std::invalid_argument (GeometryError, ResourceNotFoundError) are the
// documented answers to bad input; anything else escaping is a finding.
#include <map>
#include <stdexcept>
#include <string>

#include "FuzzCommon.h"
#include "harness/IniConfig.h"
#include "kinosteer/collision/PlanarProblem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace kinosteer;
    const std::string text = fuzz::bytes(data, size);
    try
    {
        const harness::IniConfig cfg = harness::IniConfig::parse(text, "fuzz.cfg");
        // Exercise the lookups the harness makes.
        cfg.directory();
        for (const char *s : {"problem", "benchmark", "planner"})
            for (const harness::IniEntry *e : cfg.section(s))
            {
                cfg.where(*e);
                cfg.string(s, e->key, "");
                try
                {
                    cfg.number(s, e->key, 0.0);
                }
                catch (const harness::ConfigError &)
                {
                }
                try
                {
                    cfg.integer(s, e->key, 1);
                }
                catch (const harness::ConfigError &)
                {
                }
                try
                {
                    cfg.boolean(s, e->key, false);
                }
                catch (const harness::ConfigError &)
                {
                }
            }
        try
        {
            cfg.rejectSectionsOtherThan({"problem", "benchmark", "planner"});
        }
        catch (const harness::ConfigError &)
        {
        }
        std::map<std::string, std::string> keys;
        for (const harness::IniEntry *e : cfg.section("problem"))
            keys[e->key] = e->value;
        const collision::PlanarProblem problem = collision::planarProblemFromKeys(keys, "", "fuzz.cfg");
        const collision::ResourceResolver resolver;
        const auto w = keys.find("world.primitives");
        if (w != keys.end() && !fuzz::loadsFiles(w->second))
            collision::loadWorld(problem, resolver);
        const auto r = keys.find("robot.footprint");
        if (r != keys.end() && !fuzz::loadsFiles(r->second))
            collision::loadFootprint(problem, resolver);
    }
    catch (const harness::ConfigError &)
    {
    }
    catch (const std::invalid_argument &)
    {
    }
    return 0;
}
