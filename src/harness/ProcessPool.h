// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ProcessPool.h
/// Runs tasks each in its own forked child process, a few at once: the child's address
/// space is limited (RLIMIT_AS), a child far past its time is killed, a child's bytes come
/// back through a pipe, and a crash (a signal, an exit code) is reported, not fatal. It
/// knows nothing of what the tasks do.

#include <cstddef>
#include <functional>
#include <string>

namespace kinosteer::harness
{
    /// Limits of every child.
    struct ProcessLimits
    {
        unsigned int jobs{1};          ///< children at once (0 counts as 1)
        double killAfterSeconds{0.0};  ///< a child running longer is killed (SIGKILL); ≤ 0: never
        double memoryMB{0.0};          ///< address-space limit of each child, MB; ≤ 0: none
    };

    /// How a child ended.
    struct ChildOutcome
    {
        std::size_t task{0};   ///< the task's index
        std::string bytes;     ///< everything the child wrote (its result if it completed)
        bool killed{false};    ///< killed for running past killAfterSeconds
        bool exited{false};    ///< exited normally (WIFEXITED)
        int exitCode{0};       ///< its exit code, if it exited
        int signal{0};         ///< the signal that ended it, if one did (WIFSIGNALED)
        double wallTime{0.0};  ///< fork to end, seconds
        /// A child that exited with code 0: it finished its task.
        bool finished() const { return exited && exitCode == 0 && !killed; }
        /// "died of signal Segmentation fault", "exited with code 3", "killed after its time limit".
        std::string describe() const;
    };

    /// A task, in the child: returns the bytes to send back. An exception that escapes it
    /// ends the child with exit code 3 (nothing sent). The child leaves with _exit, without
    /// running destructors of what the task left behind.
    using ChildTask = std::function<std::string(std::size_t task)>;

    /// Called in the parent as each child ends, in the order they end.
    using ChildDone = std::function<void(ChildOutcome)>;

    /// Runs tasks 0 … @p count − 1, at most limits.jobs at once, each in a fresh child.
    /// @throws std::system_error if a pipe or fork fails.
    void runInChildren(std::size_t count, const ProcessLimits &limits, const ChildTask &task, const ChildDone &done);
}  // namespace kinosteer::harness
