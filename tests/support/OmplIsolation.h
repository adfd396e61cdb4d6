// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file OmplIsolation.h
/// Runs OMPL reference computations in a child process. Debian's OMPL 1.5.2 is built with
/// assertions on, and its Dubins solver aborts the whole process about once in 5·10⁶
/// random calls (an assert in dubinsLSL/LSR). A long property run would die with it; here
/// the child computes the reference paths and streams them through a pipe, and when it
/// aborts the parent records that case as "OMPL aborts" and restarts after it.

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <vector>

#include "kinosteer/steering/CarPath.h"

namespace kinosteer::test
{
    struct ReferencePath
    {
        CarPath path;
        bool aborted = false;  ///< the reference implementation aborted on this case
    };

    /// Computes @p compute(i) for i in [0, n) in child processes; returns the results.
    inline std::vector<ReferencePath> isolatedReference(std::size_t n, const std::function<CarPath(std::size_t)> &compute)
    {
        std::vector<ReferencePath> out(n);
        std::size_t next = 0;
        while (next < n)
        {
            int fd[2];
            if (pipe(fd) != 0)
                throw std::runtime_error("pipe failed");
            std::fflush(nullptr);
            const pid_t pid = fork();
            if (pid < 0)
                throw std::runtime_error("fork failed");
            if (pid == 0)
            {
                close(fd[0]);
                for (std::size_t i = next; i < n; ++i)
                {
                    const CarPath p = compute(i);
                    if (write(fd[1], &p, sizeof p) != static_cast<ssize_t>(sizeof p))
                        _exit(3);
                }
                close(fd[1]);
                _exit(0);
            }
            close(fd[1]);
            CarPath p;
            std::size_t got = 0;
            char *buf = reinterpret_cast<char *>(&p);
            for (;;)
            {
                const ssize_t r = read(fd[0], buf + got, sizeof p - got);
                if (r <= 0)
                    break;
                got += static_cast<std::size_t>(r);
                if (got == sizeof p)
                {
                    out[next++].path = p;
                    got = 0;
                }
            }
            close(fd[0]);
            int status = 0;
            waitpid(pid, &status, 0);
            if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
                break;
            // The child died on case `next`: record it and go on after it.
            if (next < n)
                out[next++].aborted = true;
        }
        return out;
    }
}  // namespace kinosteer::test
