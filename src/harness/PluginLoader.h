// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file PluginLoader.h
/// Finds and loads system plugins by name. Search order: the directories given explicitly
/// (`--plugin-path`, colon-separated), then `KINOSTEER_PLUGIN_PATH`, then the build tree's
/// plugin directory, then the install prefix's `lib/kinosteer/plugins`.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinosteer/plugin/SystemPlugin.h"

namespace kinosteer::harness
{
    /// A plugin could not be found or loaded; what() names the system and the paths tried.
    class PluginError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// A loaded system; keeps its module loaded as long as it lives.
    class LoadedSystem
    {
    public:
        const plugin::System &system() const { return *system_; }
        const std::string &path() const { return path_; }

    private:
        friend class PluginLoader;
        std::shared_ptr<void> module_;  // the shared library, released last
        std::shared_ptr<plugin::System> system_;
        std::string path_;
    };

    /// The descriptor of this harness's own build (what plugins are compared with).
    plugin::PluginDescriptor thisBuildDescriptor();

    /// Every difference between a plugin's descriptor and the harness's, one
    /// "\n  FIELD: plugin X, harness Y" line each; empty when they match. Reads only the
    /// fields @p plugin has (its `size`), so a descriptor from an older header is safe.
    std::string describeMismatch(const plugin::PluginDescriptor *plugin, const plugin::PluginDescriptor &harness);

    class PluginLoader
    {
    public:
        /// @param explicitPath colon-separated directories searched first (may be empty).
        explicit PluginLoader(const std::string &explicitPath = "");

        /// The directories searched, in order.
        const std::vector<std::string> &searchPath() const { return dirs_; }

        /// Loads the plugin of system @p name (module `kinosteer_system_<name>.so`).
        /// @throws PluginError listing the directories searched, or why loading failed.
        std::shared_ptr<LoadedSystem> load(const std::string &name) const;

        /// The names of all plugins found on the search path.
        std::vector<std::string> available() const;

    private:
        std::vector<std::string> dirs_;
    };
}  // namespace kinosteer::harness
