// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file IniConfig.h
/// The ini format of OMPL.app's `ompl_benchmark` configs, with Boost.Program_options'
/// rules: `[section]` headers and `key = value` lines, spaces around both ignored, `#`
/// starts a comment anywhere on a line (and a line starting with `;` is a comment). A key
/// appears once per section, except in `[planner]`, where lines repeat (each `name=` line is
/// one more planner instance). Every entry remembers its file and line, so every error can
/// name them; every key must be consumed or is reported unknown, with the nearest valid key
/// suggested. A UTF-8 byte order mark is skipped; a NUL byte is an error.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinosteer::harness
{
    /// A config error; what() reads "FILE:LINE: message".
    class ConfigError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// One `key = value` line.
    struct IniEntry
    {
        std::string section;
        std::string key;
        std::string value;
        int line{0};
    };

    /// The section whose keys may repeat: OMPL.app's `[planner]`.
    inline constexpr const char *kRepeatableSection = "planner";

    /// A parsed config file.
    class IniConfig
    {
    public:
        /// Reads and parses @p path.
        /// @throws ConfigError if the file cannot be read or a line is malformed (a line that
        ///         is neither a section, a comment nor key = value; a key given twice
        ///         outside [planner]; a section given twice).
        static IniConfig load(const std::string &path);
        /// Parses @p text as if read from @p path (for configs embedded in tests).
        static IniConfig parse(const std::string &text, const std::string &path);

        const std::string &path() const { return path_; }
        /// The directory of the file ("." for a bare name): where OMPL.app resolves meshes first.
        std::string directory() const;

        bool has(const std::string &section, const std::string &key) const;
        const IniEntry *find(const std::string &section, const std::string &key) const;
        /// All entries of a section, in file order.
        std::vector<const IniEntry *> section(const std::string &section) const;
        bool hasSection(const std::string &section) const;
        /// @throws ConfigError "FILE:LINE: unknown section [X]" for the first section not in
        ///         @p known (names are case-sensitive, as in OMPL.app, so `[Benchmark]` is
        ///         unknown and the message says so).
        void rejectSectionsOtherThan(const std::vector<std::string> &known) const;

        /// The value of section.key; records the key as used.
        /// @throws ConfigError naming the file and the missing key.
        std::string requireString(const std::string &section, const std::string &key) const;
        std::string string(const std::string &section, const std::string &key, const std::string &fallback) const;
        /// A finite number; @throws ConfigError "FILE:LINE: key 'k': 'text' is not a number".
        double requireNumber(const std::string &section, const std::string &key) const;
        double number(const std::string &section, const std::string &key, double fallback) const;
        /// A positive whole number.
        long integer(const std::string &section, const std::string &key, long fallback) const;
        bool boolean(const std::string &section, const std::string &key, bool fallback) const;

        /// "FILE:LINE" of an entry, for messages.
        std::string where(const IniEntry &e) const;

        /// Marks a key as understood without reading it (e.g. a key a plugin will read).
        void use(const std::string &section, const std::string &key) const;
        /// @throws ConfigError for the first entry of @p section that nothing used, naming
        ///         it and suggesting the nearest of @p known.
        void rejectUnused(const std::string &section, const std::vector<std::string> &known) const;

    private:
        std::string path_;
        std::vector<IniEntry> entries_;
        mutable std::map<std::pair<std::string, std::string>, bool> used_;
        std::vector<std::pair<std::string, int>> sections_;  ///< name, line of the header
    };

    /// Levenshtein distance, for "did you mean" suggestions.
    std::size_t editDistance(const std::string &a, const std::string &b);
    /// The entry of @p candidates nearest to @p word, if one is close enough to suggest.
    std::optional<std::string> nearest(const std::string &word, const std::vector<std::string> &candidates);
}  // namespace kinosteer::harness
