// SPDX-License-Identifier: BSD-3-Clause
#include "harness/IniConfig.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "detail/Parse.h"

namespace kinosteer::harness
{
    namespace
    {
        std::string trim(const std::string &s)
        {
            std::size_t b = 0, e = s.size();
            while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
                ++b;
            while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
                --e;
            return s.substr(b, e - b);
        }
    }  // namespace

    IniConfig IniConfig::load(const std::string &path)
    {
        std::ifstream in(path);
        if (!in)
            throw ConfigError(path + ": cannot open config file (" + std::string(std::strerror(errno)) + ")");
        std::ostringstream text;
        text << in.rdbuf();
        if (in.bad())
            throw ConfigError(path + ": cannot read config file");
        return parse(text.str(), path);
    }

    IniConfig IniConfig::parse(const std::string &text, const std::string &path)
    {
        IniConfig cfg;
        cfg.path_ = path;
        // A UTF-8 byte order mark (editors on some systems write one) is not part of the text.
        const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
        std::istringstream in(bom ? text.substr(3) : text);
        std::string raw, section;
        int lineNo = 0;
        while (std::getline(in, raw))
        {
            ++lineNo;
            if (raw.find('\0') != std::string::npos)
                throw ConfigError(path + ":" + std::to_string(lineNo) + ": the line holds a NUL byte");
            // Boost.Program_options' rule, which OMPL.app's configs follow: '#' starts a
            // comment anywhere on a line. A line starting with ';' is a comment too.
            std::string line = trim(raw.substr(0, raw.find('#')));
            if (line.empty() || line[0] == ';')
                continue;
            if (line[0] == '[')
            {
                if (line.back() != ']' || line.size() < 3)
                    throw ConfigError(path + ":" + std::to_string(lineNo) + ": malformed section header '" + line + "'");
                section = trim(line.substr(1, line.size() - 2));
                for (const auto &[name, where] : cfg.sections_)
                    if (name == section)
                        throw ConfigError(path + ":" + std::to_string(lineNo) + ": section [" + section +
                                          "] given twice (first on line " + std::to_string(where) + ")");
                cfg.sections_.emplace_back(section, lineNo);
                continue;
            }
            const auto eq = line.find('=');
            if (eq == std::string::npos)
                throw ConfigError(path + ":" + std::to_string(lineNo) + ": expected 'key = value', got '" + line + "'");
            if (section.empty())
                throw ConfigError(path + ":" + std::to_string(lineNo) + ": key outside of any [section]");
            IniEntry e{section, trim(line.substr(0, eq)), trim(line.substr(eq + 1)), lineNo};
            if (e.key.empty())
                throw ConfigError(path + ":" + std::to_string(lineNo) + ": empty key");
            // [planner] lines repeat by design (each `name=` is one more instance, OMPL.app's rule).
            if (const IniEntry *prev = section == kRepeatableSection ? nullptr : cfg.find(section, e.key))
                throw ConfigError(path + ":" + std::to_string(lineNo) + ": key '" + e.key + "' already given on line " +
                                  std::to_string(prev->line));
            cfg.entries_.push_back(e);
        }
        return cfg;
    }

    std::string IniConfig::directory() const
    {
        const auto slash = path_.find_last_of('/');
        return slash == std::string::npos ? "." : (slash == 0 ? "/" : path_.substr(0, slash));
    }

    const IniEntry *IniConfig::find(const std::string &section, const std::string &key) const
    {
        for (const auto &e : entries_)
            if (e.section == section && e.key == key)
                return &e;
        return nullptr;
    }

    bool IniConfig::has(const std::string &section, const std::string &key) const { return find(section, key) != nullptr; }

    bool IniConfig::hasSection(const std::string &section) const
    {
        for (const auto &s : sections_)
            if (s.first == section)
                return true;
        return false;
    }

    void IniConfig::rejectSectionsOtherThan(const std::vector<std::string> &known) const
    {
        for (const auto &[name, line] : sections_)
        {
            if (std::find(known.begin(), known.end(), name) != known.end())
                continue;
            std::string msg = path_ + ":" + std::to_string(line) + ": unknown section [" + name + "]";
            std::string lower = name;
            std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
            if (std::find(known.begin(), known.end(), lower) != known.end())
                msg += " (section names are lower case: [" + lower + "])";
            else if (auto s = nearest(name, known))
                msg += " (did you mean [" + *s + "]?)";
            std::string list;
            for (const auto &k : known)
                list += (list.empty() ? "" : ", ") + ("[" + k + "]");
            throw ConfigError(msg + "; the sections are " + list);
        }
    }

    std::vector<const IniEntry *> IniConfig::section(const std::string &section) const
    {
        std::vector<const IniEntry *> out;
        for (const auto &e : entries_)
            if (e.section == section)
                out.push_back(&e);
        return out;
    }

    std::string IniConfig::where(const IniEntry &e) const { return path_ + ":" + std::to_string(e.line); }

    void IniConfig::use(const std::string &section, const std::string &key) const { used_[{section, key}] = true; }

    std::string IniConfig::requireString(const std::string &section, const std::string &key) const
    {
        const IniEntry *e = find(section, key);
        if (!e)
            throw ConfigError(path_ + ": missing key '" + key + "' in [" + section + "]");
        use(section, key);
        return e->value;
    }

    std::string IniConfig::string(const std::string &section, const std::string &key, const std::string &fallback) const
    {
        return has(section, key) ? requireString(section, key) : fallback;
    }

    double IniConfig::requireNumber(const std::string &section, const std::string &key) const
    {
        const std::string text = requireString(section, key);
        const IniEntry *e = find(section, key);
        double v = 0.0;
        const ParsedNumber parsed = parseDouble(text, v);
        if (parsed == ParsedNumber::NotANumber)
            throw ConfigError(where(*e) + ": key '" + key + "': '" + text + "' is not a number");
        if (parsed == ParsedNumber::NotFinite)
            throw ConfigError(where(*e) + ": key '" + key + "': '" + text + "' is not finite");
        return v;
    }

    double IniConfig::number(const std::string &section, const std::string &key, double fallback) const
    {
        return has(section, key) ? requireNumber(section, key) : fallback;
    }

    long IniConfig::integer(const std::string &section, const std::string &key, long fallback) const
    {
        if (!has(section, key))
            return fallback;
        const double v = requireNumber(section, key);
        if (v != std::floor(v) || v < 0 || v > 1e9)
            throw ConfigError(where(*find(section, key)) + ": key '" + key + "': '" + find(section, key)->value +
                              "' is not a whole number in [0, 1000000000]");
        return static_cast<long>(v);
    }

    bool IniConfig::boolean(const std::string &section, const std::string &key, bool fallback) const
    {
        if (!has(section, key))
            return fallback;
        std::string v = requireString(section, key);
        std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
        if (v == "1" || v == "true" || v == "yes" || v == "on")
            return true;
        if (v == "0" || v == "false" || v == "no" || v == "off")
            return false;
        throw ConfigError(where(*find(section, key)) + ": key '" + key + "': '" + v + "' is not true/false");
    }

    void IniConfig::rejectUnused(const std::string &section, const std::vector<std::string> &known) const
    {
        for (const auto &e : entries_)
        {
            if (e.section != section || used_.count({section, e.key}))
                continue;
            std::string msg = where(e) + ": unknown key '" + e.key + "' in [" + section + "]";
            if (auto s = nearest(e.key, known))
                msg += " (did you mean '" + *s + "'?)";
            throw ConfigError(msg);
        }
    }

    std::size_t editDistance(const std::string &a, const std::string &b)
    {
        std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j)
            prev[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i)
        {
            cur[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j)
                cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            std::swap(prev, cur);
        }
        return prev[b.size()];
    }

    std::optional<std::string> nearest(const std::string &word, const std::vector<std::string> &candidates)
    {
        std::optional<std::string> best;
        std::size_t bestD = 0;
        for (const auto &c : candidates)
        {
            const std::size_t d = editDistance(word, c);
            if (!best || d < bestD)
            {
                best = c;
                bestD = d;
            }
        }
        if (best && bestD <= std::max<std::size_t>(2, word.size() / 3))
            return best;
        return std::nullopt;
    }
}  // namespace kinosteer::harness
