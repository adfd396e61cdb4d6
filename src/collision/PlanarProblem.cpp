// SPDX-License-Identifier: BSD-3-Clause
// The geometry of a planar problem from its already parsed [problem] keys; its world and robot.

#include "kinosteer/collision/PlanarProblem.h"

#include <cmath>

#include "detail/Parse.h"

namespace kinosteer::collision
{
    namespace
    {
        /// The largest |coordinate| or size of a start, goal, volume or obstacle: beyond it
        /// the workspace's doubles no longer resolve a robot's size (README, limits).
        constexpr double kMaxCoordinate = 1e9;

        double number(const std::map<std::string, std::string> &keys, const std::string &key,
                      const std::string &source)
        {
            const auto it = keys.find(key);
            if (it == keys.end())
                throw std::invalid_argument(source + ": [problem] has no '" + key + "'");
            double v = 0.0;
            const ParsedNumber parsed = parseDouble(it->second, v);  // locale-independent
            if (parsed == ParsedNumber::NotANumber)
                throw std::invalid_argument(source + ": '" + key + " = " + it->second + "' is not a number");
            if (parsed == ParsedNumber::NotFinite)
                throw std::invalid_argument(source + ": '" + key + " = " + it->second + "' is not finite");
            if (!(std::fabs(v) <= kMaxCoordinate))
                throw std::invalid_argument(source + ": '" + key + " = " + it->second +
                                            "' is out of range: coordinates are finite with |value| <= 1e9");
            return v;
        }
    }  // namespace

    ResourceResolver PlanarProblem::resolver(std::vector<std::string> extra) const
    {
        if (configPath.empty())
            return ResourceResolver(std::string(), std::move(extra));
        return ResourceResolver::forConfig(configPath, std::move(extra));
    }

    PlanarProblem planarProblemFromKeys(std::map<std::string, std::string> keys, const std::string &configPath,
                                        const std::string &source)
    {
        PlanarProblem p;
        p.configPath = configPath;
        p.keys = std::move(keys);
        if (auto it = p.keys.find("name"); it != p.keys.end())
            p.name = it->second;
        p.start = {number(p.keys, "start.x", source), number(p.keys, "start.y", source),
                   number(p.keys, "start.theta", source)};
        p.goal = {number(p.keys, "goal.x", source), number(p.keys, "goal.y", source),
                  number(p.keys, "goal.theta", source)};
        const char *vol[] = {"volume.min.x", "volume.min.y", "volume.max.x", "volume.max.y"};
        int present = 0;
        for (const char *k : vol)
            present += p.keys.count(k) ? 1 : 0;
        if (present == 4)
        {
            Bounds2 b{number(p.keys, vol[0], source), number(p.keys, vol[1], source), number(p.keys, vol[2], source),
                      number(p.keys, vol[3], source)};
            requireValid(b, source + ": volume");
            p.bounds = b;
        }
        else if (present != 0)
            throw std::invalid_argument(source + ": volume.min/max.x/y must be given all four or not at all");
        return p;
    }

    World loadWorld(const PlanarProblem &problem, const ResourceResolver &resolver)
    {
        World w;
        if (auto it = problem.keys.find("world.primitives"); it != problem.keys.end())
            w = World::fromString(it->second, resolver,
                                  (problem.configPath.empty() ? std::string("<config>") : problem.configPath) +
                                      " [problem] world.primitives");
        else if (auto jt = problem.keys.find("world"); jt != problem.keys.end())
            w = World::fromFile(jt->second, resolver);
        else
            throw std::invalid_argument("config '" + problem.configPath +
                                        "': [problem] has neither 'world' nor 'world.primitives'");
        if (const auto e = w.extent();
            e && !(std::fabs(e->xmin) <= kMaxCoordinate && std::fabs(e->ymin) <= kMaxCoordinate &&
                   std::fabs(e->xmax) <= kMaxCoordinate && std::fabs(e->ymax) <= kMaxCoordinate))
        {
            const bool inline_ = problem.keys.count("world.primitives") != 0;
            throw GeometryError((problem.configPath.empty() ? std::string("<config>") : problem.configPath) +
                                " [problem] " + (inline_ ? "world.primitives" : "world = " + problem.keys.at("world")) +
                                ": an obstacle reaches out to (" + formatDouble(e->xmin) + ", " + formatDouble(e->ymin) +
                                ") – (" + formatDouble(e->xmax) + ", " + formatDouble(e->ymax) +
                                "): obstacle coordinates and sizes must be finite with |value| <= 1e9");
        }
        if (problem.bounds)
            w.setBounds(*problem.bounds);
        return w;
    }

    Footprint loadFootprint(const PlanarProblem &problem, const ResourceResolver &resolver, Footprint::MeshMode mode)
    {
        if (auto it = problem.keys.find("robot.footprint"); it != problem.keys.end())
            return Footprint::fromString(it->second, resolver);
        if (auto jt = problem.keys.find("robot"); jt != problem.keys.end())
            return Footprint::fromMesh(resolver.resolve(jt->second), mode);
        throw std::invalid_argument("config '" + problem.configPath +
                                    "': [problem] has neither 'robot' nor 'robot.footprint'");
    }
}  // namespace kinosteer::collision
