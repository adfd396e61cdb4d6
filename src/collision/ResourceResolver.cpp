// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/collision/ResourceResolver.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace kinosteer::collision
{
    ResourceResolver::ResourceResolver(std::string baseDirectory, std::vector<std::string> extraDirectories)
      : base_(std::move(baseDirectory)), extra_(std::move(extraDirectories))
    {
    }

    ResourceResolver ResourceResolver::forConfig(const std::string &configFile,
                                                 std::vector<std::string> extraDirectories)
    {
        fs::path dir = fs::path(configFile).parent_path();
        return ResourceResolver(dir.empty() ? std::string(".") : dir.string(), std::move(extraDirectories));
    }

    std::vector<std::string> ResourceResolver::searchPath() const
    {
        std::vector<std::string> dirs;
        if (!base_.empty())
            dirs.push_back(base_);
        for (const auto &d : extra_)
            if (!d.empty())
                dirs.push_back(d);
        if (const char *env = std::getenv(kEnvironmentVariable))
        {
            std::stringstream ss(env);
            std::string item;
            while (std::getline(ss, item, ':'))
                if (!item.empty())
                    dirs.push_back(item);
        }
        return dirs;
    }

    namespace
    {
        bool isRegularFile(const fs::path &p)
        {
            std::error_code ec;
            return fs::is_regular_file(p, ec);
        }

        std::string requireReadable(const fs::path &p, const std::string &name)
        {
            std::ifstream in(p, std::ios::binary);
            if (!in)
                throw ResourceNotFoundError("resource '" + name + "' found at '" + p.string() +
                                            "' but it cannot be opened for reading");
            return p.string();
        }
    }  // namespace

    std::string ResourceResolver::resolve(const std::string &name) const
    {
        if (name.empty())
            throw std::invalid_argument("ResourceResolver::resolve: empty resource name");
        const fs::path p(name);
        if (p.is_absolute())
        {
            if (isRegularFile(p))
                return requireReadable(p, name);
            throw ResourceNotFoundError("resource '" + name + "' does not exist (absolute path)");
        }
        const auto dirs = searchPath();
        for (const auto &d : dirs)
        {
            const fs::path candidate = fs::path(d) / p;
            if (isRegularFile(candidate))
                return requireReadable(candidate, name);
        }
        // OMPL.app's configs name meshes inside its resource tree ("2D/Maze_planar_env.dae"
        // from OMPLAPP_RESOURCE_DIR); a search directory that holds the meshes themselves
        // serves them by file name.
        if (p.has_parent_path())
            for (const auto &d : dirs)
            {
                const fs::path candidate = fs::path(d) / p.filename();
                if (isRegularFile(candidate))
                    return requireReadable(candidate, name);
            }
        std::string tried;
        for (const auto &d : dirs)
            tried += (tried.empty() ? "" : ", ") + ("'" + d + "'");
        if (tried.empty())
            tried = "(no directories: no base directory, no extra directories, " + std::string(kEnvironmentVariable) +
                    " unset)";
        throw ResourceNotFoundError("resource '" + name + "' not found; searched " + tried);
    }
}  // namespace kinosteer::collision
