// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ResourceResolver.h
/// Finds resource files (meshes, world files) named by a configuration: first relative to
/// the configuration's directory, then in an explicit list of directories, then in the
/// colon-separated directories of the KINOSTEER_RESOURCE_PATH environment variable.

#include <stdexcept>
#include <string>
#include <vector>

namespace kinosteer::collision
{
    /// Thrown when a named resource exists in none of the searched directories, or cannot be
    /// read. The message names the file and every directory tried.
    class ResourceNotFoundError : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;  ///< constructs from the message
    };

    /// A search path for resource files.
    ///
    /// resolve(name): an absolute @p name is used as is; a relative one is tried against, in
    /// order, the base directory (the config file's folder), each extra directory, and each
    /// entry of KINOSTEER_RESOURCE_PATH (read at resolve() time; empty entries are skipped);
    /// a relative name with folders (OMPL.app's "2D/Maze_planar_env.dae", relative to its
    /// resource tree) that none of them holds is then tried by its file name alone in each.
    /// Thread-safe for concurrent const use.
    class ResourceResolver
    {
    public:
        /// The environment variable holding extra search directories, colon-separated.
        static constexpr const char *kEnvironmentVariable = "KINOSTEER_RESOURCE_PATH";

        /// A resolver that searches only KINOSTEER_RESOURCE_PATH (and takes absolute paths as is).
        ResourceResolver() = default;
        /// @param baseDirectory searched first (usually the config file's directory); may be empty.
        /// @param extraDirectories searched next, in order.
        explicit ResourceResolver(std::string baseDirectory, std::vector<std::string> extraDirectories = {});

        /// A resolver whose base directory is the directory of @p configFile.
        static ResourceResolver forConfig(const std::string &configFile,
                                          std::vector<std::string> extraDirectories = {});

        /// Appends a directory to the explicit list.
        void addDirectory(const std::string &dir) { extra_.push_back(dir); }

        /// All directories in search order (base, extra, environment).
        std::vector<std::string> searchPath() const;

        /// The path of the first readable regular file called @p name in the search path.
        /// @throws ResourceNotFoundError naming @p name and the directories tried if none has
        ///         it, or if the file exists but cannot be opened for reading.
        /// @throws std::invalid_argument if @p name is empty.
        std::string resolve(const std::string &name) const;

        /// The directory searched first.
        const std::string &baseDirectory() const { return base_; }

    private:
        std::string base_;
        std::vector<std::string> extra_;
    };
}  // namespace kinosteer::collision
