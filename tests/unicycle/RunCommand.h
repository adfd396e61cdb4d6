// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file RunCommand.h
/// Runs a shell command for the command-line tests and captures stdout, stderr and the exit
/// code (POSIX popen; stderr goes through a temporary file).

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace kinosteer::test
{
    struct CommandResult
    {
        int exitCode{-1};
        std::string out;
        std::string err;
    };

    /// Runs `command` with /bin/sh.
    inline CommandResult runCommand(const std::string &command)
    {
        CommandResult r;
        char path[] = "/tmp/kinosteer_cli_stderr_XXXXXX";
        const int fd = mkstemp(path);
        if (fd < 0)
            return r;
        close(fd);
        FILE *pipe = popen((command + " 2>" + path).c_str(), "r");
        if (!pipe)
            return r;
        std::array<char, 4096> buf{};
        std::size_t n;
        while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0)
            r.out.append(buf.data(), n);
        const int status = pclose(pipe);
        r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        std::ifstream in(path);
        std::stringstream ss;
        ss << in.rdbuf();
        r.err = ss.str();
        std::remove(path);
        return r;
    }

    /// The number after "key": in a JSON text, or NaN when the key is absent.
    inline double jsonNumber(const std::string &json, const std::string &key)
    {
        std::smatch m;
        const std::regex re("\"" + key + "\":(-?[0-9.eE+-]+)");
        if (std::regex_search(json, m, re))
            return std::strtod(m[1].str().c_str(), nullptr);
        return std::nan("");
    }

    /// True when the text has a NaN or infinity spelled the way printf/iostreams spell them.
    inline bool hasNonFinite(const std::string &text)
    {
        return std::regex_search(text, std::regex("(^|[^a-zA-Z_])(nan|NaN|inf|Inf)([^a-zA-Z_]|$)"));
    }
}  // namespace kinosteer::test
