// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_DLL_USE_STD_FS 1
#include "harness/PluginLoader.h"

#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "kinosteer/PluginDirs.h"

namespace kinosteer::harness
{
    namespace
    {
        void splitInto(const std::string &list, std::vector<std::string> &out)
        {
            std::stringstream in(list);
            std::string item;
            while (std::getline(in, item, ':'))
                if (!item.empty())
                    out.push_back(item);
        }

        /// <dir of libkinosteer>/kinosteer/plugins: where `cmake --install` puts the plugins,
        /// wherever the prefix is (found at run time, so a relocated install still works).
        std::string installedPluginDir()
        {
            Dl_info info{};
            if (dladdr(reinterpret_cast<void *>(&installedPluginDir), &info) == 0 || !info.dli_fname)
                return KINOSTEER_INSTALL_PLUGIN_DIR;
            return (std::filesystem::path(info.dli_fname).parent_path() / "kinosteer" / "plugins").string();
        }

        const char *kPrefix = "kinosteer_system_";
        const char *kSuffix = ".so";
    }  // namespace

    PluginLoader::PluginLoader(const std::string &explicitPath)
    {
        splitInto(explicitPath, dirs_);
        if (const char *env = std::getenv("KINOSTEER_PLUGIN_PATH"))
            splitInto(env, dirs_);
        dirs_.push_back(KINOSTEER_BUILD_PLUGIN_DIR);
        dirs_.push_back(installedPluginDir());
        if (dirs_.back() != KINOSTEER_INSTALL_PLUGIN_DIR)
            dirs_.push_back(KINOSTEER_INSTALL_PLUGIN_DIR);
    }

    std::shared_ptr<LoadedSystem> PluginLoader::load(const std::string &name) const
    {
        const bool valid = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
        });
        if (!valid)
            throw PluginError("invalid system name '" + name + "' (letters, digits and _ only)");
        const std::string file = kPrefix + name + kSuffix;
        std::string tried;
        for (const auto &dir : dirs_)
        {
            const std::filesystem::path p = std::filesystem::path(dir) / file;
            tried += "\n  " + p.string();
            std::error_code ec;
            if (!std::filesystem::exists(p, ec))
                continue;
            auto lib = std::make_shared<boost::dll::shared_library>();
            boost::dll::fs::error_code lec;
            lib->load(p, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local, lec);
            if (lec)
                throw PluginError("cannot load plugin " + p.string() + ": " + lec.message());
            if (!lib->has("kinosteer_plugin_create"))
                throw PluginError(p.string() + " is not a Kinosteer system plugin (no KINOSTEER_SYSTEM_PLUGIN export)");
            if (!lib->has("kinosteer_plugin_descriptor"))
            {
                const std::string abi = lib->has("kinosteer_plugin_abi")
                                            ? std::to_string(lib->get<int()>("kinosteer_plugin_abi")())
                                            : std::string("unknown");
                throw PluginError(p.string() + " has no build descriptor: it was built for plugin ABI " + abi +
                                  ", this harness has plugin ABI " + std::to_string(plugin::kPluginAbi) +
                                  ": rebuild the plugin against this Kinosteer");
            }
            const plugin::PluginDescriptor *theirs =
                lib->get<const plugin::PluginDescriptor *()>("kinosteer_plugin_descriptor")();
            const std::string mismatch = describeMismatch(theirs, thisBuildDescriptor());
            if (!mismatch.empty())
                throw PluginError(p.string() + " was built differently from this harness:" + mismatch +
                                  "\nrebuild the plugin against this Kinosteer and OMPL");
            auto loaded = std::make_shared<LoadedSystem>();
            plugin::System *sys = lib->get<plugin::System *()>("kinosteer_plugin_create")();
            // The system is destroyed before the module is unloaded: the deleter holds the library.
            loaded->system_ = std::shared_ptr<plugin::System>(sys, [lib](plugin::System *s) { delete s; });
            loaded->module_ = lib;
            loaded->path_ = p.string();
            if (loaded->system_->name() != name)
                throw PluginError(p.string() + " provides system '" + loaded->system_->name() + "', not '" + name + "'");
            return loaded;
        }
        std::string msg = "no plugin for system '" + name + "'; looked for" + tried;
        const auto names = available();
        if (!names.empty())
        {
            msg += "\navailable systems:";
            for (const auto &n : names)
                msg += " " + n;
        }
        throw PluginError(msg);
    }

    plugin::PluginDescriptor thisBuildDescriptor()
    {
        return plugin::makeDescriptor<plugin::SystemSetup, plugin::KeyDoc>();
    }

    std::string describeMismatch(const plugin::PluginDescriptor *plugin, const plugin::PluginDescriptor &harness)
    {
        if (plugin == nullptr)
            return "\n  descriptor: the plugin returned none";
        if (plugin->magic != plugin::kDescriptorMagic)
            return "\n  descriptor: not a Kinosteer plugin descriptor (magic " + std::to_string(plugin->magic) + ")";
        std::string out;
        const auto line = [&out](const std::string &what, const std::string &theirs, const std::string &ours) {
            if (theirs != ours)
                out += "\n  " + what + ": plugin " + theirs + ", harness " + ours;
        };
        // Only the fields the plugin's descriptor has are read (descriptors only grow).
        const auto has = [plugin](std::size_t offset) { return offset < plugin->size; };
        const auto text = [](const char *field, std::size_t n) { return std::string(field, strnlen(field, n)); };
        line("plugin ABI", std::to_string(plugin->abi), std::to_string(harness.abi));
        if (plugin->size < sizeof(plugin::PluginDescriptor))
            line("descriptor size", std::to_string(plugin->size), std::to_string(harness.size));
#define KINOSTEER_FIELD_OFFSET(field) offsetof(plugin::PluginDescriptor, field)
        if (has(KINOSTEER_FIELD_OFFSET(kinosteerVersion)))
            line("Kinosteer version", text(plugin->kinosteerVersion, sizeof plugin->kinosteerVersion),
                 text(harness.kinosteerVersion, sizeof harness.kinosteerVersion));
        if (has(KINOSTEER_FIELD_OFFSET(omplVersion)))
            line("OMPL version", text(plugin->omplVersion, sizeof plugin->omplVersion),
                 text(harness.omplVersion, sizeof harness.omplVersion));
        if (has(KINOSTEER_FIELD_OFFSET(compilerFamily)) &&
            text(plugin->compilerFamily, sizeof plugin->compilerFamily) !=
                text(harness.compilerFamily, sizeof harness.compilerFamily))
            line("compiler", text(plugin->compiler, sizeof plugin->compiler),
                 text(harness.compiler, sizeof harness.compiler));
        const std::pair<const char *, std::size_t> sizes[] = {
            {"C++ string ABI (_GLIBCXX_USE_CXX11_ABI)", KINOSTEER_FIELD_OFFSET(cxx11StringAbi)},
            {"sizeof(void *)", KINOSTEER_FIELD_OFFSET(sizeofPointer)},
            {"sizeof(std::string)", KINOSTEER_FIELD_OFFSET(sizeofString)},
            {"sizeof(std::function)", KINOSTEER_FIELD_OFFSET(sizeofFunction)},
            {"sizeof(std::shared_ptr)", KINOSTEER_FIELD_OFFSET(sizeofSharedPtr)},
            {"sizeof(std::vector)", KINOSTEER_FIELD_OFFSET(sizeofVector)},
            {"sizeof(Pose2)", KINOSTEER_FIELD_OFFSET(sizeofPose2)},
            {"sizeof(SystemSetup)", KINOSTEER_FIELD_OFFSET(sizeofSystemSetup)},
            {"sizeof(KeyDoc)", KINOSTEER_FIELD_OFFSET(sizeofKeyDoc)},
        };
#undef KINOSTEER_FIELD_OFFSET
        for (const auto &[what, offset] : sizes)
        {
            if (!has(offset))
                continue;
            std::uint32_t theirs, ours;
            std::memcpy(&theirs, reinterpret_cast<const char *>(plugin) + offset, sizeof theirs);
            std::memcpy(&ours, reinterpret_cast<const char *>(&harness) + offset, sizeof ours);
            line(what, std::to_string(theirs), std::to_string(ours));
        }
        return out;
    }

    std::vector<std::string> PluginLoader::available() const
    {
        std::vector<std::string> out;
        for (const auto &dir : dirs_)
        {
            std::error_code ec;
            for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
            {
                const std::string f = it->path().filename().string();
                const std::string prefix = kPrefix, suffix = kSuffix;
                if (f.size() > prefix.size() + suffix.size() && f.rfind(prefix, 0) == 0 &&
                    f.compare(f.size() - suffix.size(), suffix.size(), suffix) == 0)
                {
                    const std::string n = f.substr(prefix.size(), f.size() - prefix.size() - suffix.size());
                    if (std::find(out.begin(), out.end(), n) == out.end())
                        out.push_back(n);
                }
            }
        }
        std::sort(out.begin(), out.end());
        return out;
    }
}  // namespace kinosteer::harness
