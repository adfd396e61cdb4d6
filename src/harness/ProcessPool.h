// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file ProcessPool.h
/// Runs tasks each in its own forked child process, a few at once: a child whose resident
/// memory (RSS, polled from /proc/PID/statm every 20 ms) grows past a limit is killed, a
/// child far past its time is killed, a child's bytes come back through a pipe, a crash (a
/// signal, an exit code) is reported, not fatal, and each child's peak resident memory and
/// CPU time come from wait4. An address-space limit (RLIMIT_AS) is an option, off unless
/// asked for. Each child is in its own process group; SIGINT or SIGTERM to the parent while
/// children run kills every child, reaps it and throws Interrupted. It knows nothing of what
/// the tasks do. SIGHUP is handled as SIGINT and SIGTERM are; a signal ignored when the pool
/// starts (SIGHUP under nohup) stays ignored, in the parent and in the children. A task may end its child early
/// with a result of its own making (finishChildEarly), e.g. from a watchdog thread.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace kinosteer::harness
{
    /// Limits of every child.
    struct ProcessLimits
    {
        unsigned int jobs{1};          ///< children at once (0 counts as 1)
        double killAfterSeconds{0.0};  ///< a child running longer is killed (SIGKILL); ≤ 0: never
        /// Resident memory (RSS) of each child, MB: a child found above it is killed
        /// (SIGKILL); ≤ 0: none. The parent polls it every 20 ms, so a child that allocates
        /// faster can overshoot it by what it allocates in 20 ms.
        double residentMB{0.0};
        /// Address-space limit (RLIMIT_AS) of each child, MB; ≤ 0: none (the default).
        /// Thread stacks and malloc arenas count, so it is only a backstop; an allocation
        /// past it throws std::bad_alloc in the child.
        double addressSpaceMB{0.0};
    };

    /// How a child ended.
    struct ChildOutcome
    {
        std::size_t task{0};   ///< the task's index
        std::string bytes;     ///< everything the child wrote (its result if it completed)
        bool killed{false};    ///< killed for running past killAfterSeconds
        bool memoryKilled{false};  ///< killed for resident memory past residentMB
        double residentAtKill{0.0};  ///< the resident memory that got it killed, MB (memoryKilled)
        double peakResidentMB{0.0};  ///< the child's peak resident memory (wait4 ru_maxrss), MB
        double cpuTime{0.0};   ///< the child's user + system CPU time (wait4), seconds
        bool exited{false};    ///< exited normally (WIFEXITED)
        int exitCode{0};       ///< its exit code, if it exited
        int signal{0};         ///< the signal that ended it, if one did (WIFSIGNALED)
        double wallTime{0.0};  ///< fork to end, seconds
        /// A child that exited with code 0: it finished its task.
        bool finished() const { return exited && exitCode == 0 && !killed && !memoryKilled; }
        /// "died of signal Segmentation fault", "exited with code 3", "was killed after its
        /// time limit", "was killed at 812.4 MB resident".
        std::string describe() const;
    };

    /// A task, in the child: returns the bytes to send back. An exception that escapes it
    /// ends the child with exit code 3 (nothing sent). The child leaves with _exit, without
    /// running destructors of what the task left behind.
    using ChildTask = std::function<std::string(std::size_t task)>;

    /// Called in the parent as each child ends, in the order they end.
    using ChildDone = std::function<void(ChildOutcome)>;

    /// SIGINT, SIGTERM or SIGHUP reached the parent during runInChildren: every child was
    /// killed and reaped, no task after it started.
    class Interrupted : public std::runtime_error
    {
    public:
        /// @p signal: the signal that came (SIGINT, SIGTERM, SIGHUP).
        explicit Interrupted(int signal);
        int signal() const { return signal_; }  ///< the signal that came

    private:
        int signal_;
    };

    /// Called in the parent as each child starts, with its task's index.
    using ChildStarted = std::function<void(std::size_t task)>;

    /// Runs tasks 0 … @p count − 1 (started in that order), at most limits.jobs at once, each
    /// in a fresh child; @p started (if set) is told of each start, @p tick (if set) is called
    /// every 20 ms or so while children run.
    /// SIGINT, SIGTERM and SIGHUP are caught meanwhile (the previous handlers are restored after).
    /// @throws std::system_error if a pipe or fork fails (the children started are killed).
    /// @throws Interrupted on SIGINT, SIGTERM or SIGHUP, once every child is killed and reaped.
    void runInChildren(std::size_t count, const ProcessLimits &limits, const ChildTask &task, const ChildDone &done,
                       const ChildStarted &started = {}, const std::function<void()> &tick = {});

    /// True in a child process of runInChildren (while its task runs).
    bool inChildProcess();

    /// In a child of runInChildren, from any thread: sends @p bytes as the task's result and
    /// ends the child at once (exit code 0; 4 if the pipe fails), without waiting for the
    /// task. Returns false, doing nothing, outside a child or once the task's own result (or
    /// another early one) is being sent — the child then ends with that one.
    bool finishChildEarly(const std::string &bytes);
}  // namespace kinosteer::harness
