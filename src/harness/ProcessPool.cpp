// SPDX-License-Identifier: BSD-3-Clause
// Child processes: fork, limits, a pipe back, poll over all of them, reap.

#include "harness/ProcessPool.h"

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <system_error>
#include <thread>
#include <vector>

namespace kinosteer::harness
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        struct Child
        {
            pid_t pid;
            int fd;
            std::size_t task;
            std::string bytes;
            Clock::time_point started;
        };

        /// Writes all of @p bytes (retrying short writes and interrupts); false on failure.
        bool writeAll(int fd, const std::string &bytes)
        {
            std::size_t done = 0;
            while (done < bytes.size())
            {
                const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
                if (w < 0 && errno == EINTR)
                    continue;
                if (w <= 0)
                    return false;
                done += static_cast<std::size_t>(w);
            }
            return true;
        }

        /// The signal that interrupted the pool (0: none yet).
        volatile std::sig_atomic_t gInterrupt = 0;

        extern "C" void onInterrupt(int sig) { gInterrupt = sig; }

        /// The signals that interrupt the pool.
        constexpr int kInterruptSignals[] = {SIGINT, SIGTERM, SIGHUP};

        /// SIGINT, SIGTERM and SIGHUP → gInterrupt while it lives; the previous handlers after.
        class InterruptGuard
        {
        public:
            InterruptGuard()
            {
                gInterrupt = 0;
                struct sigaction sa;
                std::memset(&sa, 0, sizeof sa);
                sa.sa_handler = onInterrupt;
                sigemptyset(&sa.sa_mask);
                for (std::size_t i = 0; i < std::size(kInterruptSignals); ++i)
                {
                    sigaction(kInterruptSignals[i], nullptr, &old_[i]);
                    // A signal the caller ignores stays ignored (SIGHUP under nohup).
                    if (old_[i].sa_handler != SIG_IGN)
                        sigaction(kInterruptSignals[i], &sa, nullptr);
                }
            }
            ~InterruptGuard()
            {
                for (std::size_t i = 0; i < std::size(kInterruptSignals); ++i)
                    sigaction(kInterruptSignals[i], &old_[i], nullptr);
            }
            InterruptGuard(const InterruptGuard &) = delete;
            InterruptGuard &operator=(const InterruptGuard &) = delete;

        private:
            struct sigaction old_[std::size(kInterruptSignals)];
        };

        /// In a child: the pipe to the parent (−1 in the parent), and whether a result is
        /// being sent (the task's own, or finishChildEarly's; the first to claim it sends).
        int gChildFd = -1;
        std::atomic<bool> gChildSending{false};

        /// The child's side: its own process group, default signal handling, limits, the
        /// task, its bytes down the pipe, _exit.
        [[noreturn]] void childMain(int fd, std::size_t index, const ProcessLimits &limits, const ChildTask &task)
        {
            setpgid(0, 0);
            for (int sig : kInterruptSignals)
            {
                struct sigaction now;
                if (sigaction(sig, nullptr, &now) == 0 && now.sa_handler != SIG_IGN)
                    signal(sig, SIG_DFL);
            }
            gChildFd = fd;
            if (limits.addressSpaceMB > 0)
            {
                struct rlimit rl;
                rl.rlim_cur = rl.rlim_max = static_cast<rlim_t>(limits.addressSpaceMB * 1024.0 * 1024.0);
                setrlimit(RLIMIT_AS, &rl);
            }
            int code = 3;
            try
            {
                std::string bytes = task(index);
                if (gChildSending.exchange(true))
                    for (;;)  // finishChildEarly is sending its result; it ends the process
                        std::this_thread::sleep_for(std::chrono::seconds(1));
                code = writeAll(fd, bytes) ? 0 : 4;
            }
            catch (...)
            {
                if (gChildSending.exchange(true))
                    for (;;)
                        std::this_thread::sleep_for(std::chrono::seconds(1));
            }
            close(fd);
            _exit(code);
        }

        Child spawn(std::size_t index, const ProcessLimits &limits, const ChildTask &task)
        {
            int fds[2];
            if (pipe(fds) != 0)
                throw std::system_error(errno, std::generic_category(), "pipe");
            std::cout.flush();
            std::cerr.flush();
            const pid_t pid = fork();
            if (pid < 0)
            {
                const int err = errno;
                close(fds[0]);
                close(fds[1]);
                throw std::system_error(err, std::generic_category(), "fork");
            }
            if (pid == 0)
            {
                close(fds[0]);
                childMain(fds[1], index, limits, task);
            }
            setpgid(pid, pid);  // also here: no window in which the child is in ours
            close(fds[1]);
            return Child{pid, fds[0], index, std::string(), Clock::now()};
        }

        /// Resident memory of process @p pid, MB (/proc/PID/statm); 0 if it cannot be read.
        double residentOf(pid_t pid)
        {
            char path[64];
            std::snprintf(path, sizeof path, "/proc/%d/statm", static_cast<int>(pid));
            std::FILE *f = std::fopen(path, "r");
            if (!f)
                return 0.0;
            long size = 0, resident = 0;
            const int n = std::fscanf(f, "%ld %ld", &size, &resident);
            std::fclose(f);
            if (n != 2)
                return 0.0;
            static const double pageMB = static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
            return static_cast<double>(resident) * pageMB;
        }

        ChildOutcome reap(Child &c, bool killed, double residentAtKill)
        {
            close(c.fd);
            int status = 0;
            struct rusage ru;
            std::memset(&ru, 0, sizeof ru);
            while (wait4(c.pid, &status, 0, &ru) < 0 && errno == EINTR)
            {
            }
            ChildOutcome o;
            o.task = c.task;
            o.bytes = std::move(c.bytes);
            o.killed = killed;
            o.memoryKilled = residentAtKill > 0.0;
            o.residentAtKill = residentAtKill;
            o.peakResidentMB = static_cast<double>(ru.ru_maxrss) / 1024.0;  // kB on Linux
            o.cpuTime = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                        1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
            o.exited = WIFEXITED(status);
            o.exitCode = o.exited ? WEXITSTATUS(status) : 0;
            o.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
            o.wallTime = std::chrono::duration<double>(Clock::now() - c.started).count();
            return o;
        }
    }  // namespace

    namespace
    {
        /// One decimal: "812.4".
        std::string formatMB(double mb)
        {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.1f", mb);
            return buf;
        }
    }  // namespace

    Interrupted::Interrupted(int sig)
      : std::runtime_error(std::string("interrupted by ") +
                           (sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : strsignal(sig)) +
                           ": every run's process was killed"),
        signal_(sig)
    {
    }

    bool inChildProcess() { return gChildFd >= 0; }

    bool finishChildEarly(const std::string &bytes)
    {
        if (gChildFd < 0 || gChildSending.exchange(true))
            return false;
        const bool sent = writeAll(gChildFd, bytes);
        close(gChildFd);
        _exit(sent ? 0 : 4);
    }

    std::string ChildOutcome::describe() const
    {
        if (killed)
            return "was killed after its time limit";
        if (memoryKilled)
            return "was killed at " + formatMB(residentAtKill) + " MB resident";
        if (signal != 0)
            return std::string("died of signal ") + strsignal(signal);
        return "exited with code " + std::to_string(exitCode);
    }

    void runInChildren(std::size_t count, const ProcessLimits &limits, const ChildTask &task, const ChildDone &done,
                       const ChildStarted &started, const std::function<void()> &tick)
    {
        std::vector<Child> running;
        const InterruptGuard guard;
        // Whatever ends the loop early (a signal, a failed fork, a callback that throws)
        // leaves no child behind.
        struct KillAll
        {
            std::vector<Child> &running;
            ~KillAll()
            {
                for (Child &c : running)
                {
                    kill(-c.pid, SIGKILL);  // its process group: whatever it started too
                    kill(c.pid, SIGKILL);
                    close(c.fd);
                    while (waitpid(c.pid, nullptr, 0) < 0 && errno == EINTR)
                    {
                    }
                }
            }
        } killAll{running};
        std::size_t next = 0;
        const std::size_t jobs = limits.jobs > 0 ? limits.jobs : 1;
        while (next < count || !running.empty())
        {
            if (gInterrupt != 0)
                throw Interrupted(static_cast<int>(gInterrupt));
            while (next < count && running.size() < jobs)
            {
                running.push_back(spawn(next++, limits, task));
                if (started)
                    started(next - 1);
            }
            // Wait for output from any child at once (a child that finishes is reaped at
            // once, whichever it is); stop children past their time.
            std::vector<pollfd> fds(running.size());
            for (std::size_t i = 0; i < running.size(); ++i)
                fds[i] = pollfd{running[i].fd, POLLIN, 0};
            poll(fds.data(), fds.size(), 20);
            if (tick)
                tick();
            std::vector<bool> closed(running.size(), false), killed(running.size(), false);
            std::vector<double> residentAtKill(running.size(), 0.0);
            for (std::size_t i = 0; i < running.size(); ++i)
            {
                Child &c = running[i];
                if (fds[i].revents & (POLLIN | POLLHUP | POLLERR))
                {
                    char buf[65536];
                    const ssize_t n = read(c.fd, buf, sizeof buf);
                    if (n > 0)
                        c.bytes.append(buf, static_cast<std::size_t>(n));
                    else if (!(n < 0 && errno == EINTR))
                        closed[i] = true;
                }
                const double age = std::chrono::duration<double>(Clock::now() - c.started).count();
                if (!closed[i] && limits.killAfterSeconds > 0 && age > limits.killAfterSeconds)
                {
                    kill(c.pid, SIGKILL);
                    closed[i] = killed[i] = true;
                }
                if (!closed[i] && limits.residentMB > 0)
                {
                    const double rss = residentOf(c.pid);
                    if (rss > limits.residentMB)
                    {
                        kill(c.pid, SIGKILL);
                        closed[i] = true;
                        residentAtKill[i] = rss;
                    }
                }
            }
            for (std::size_t i = running.size(); i-- > 0;)
                if (closed[i])
                {
                    ChildOutcome o = reap(running[i], killed[i], residentAtKill[i]);
                    running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
                    done(std::move(o));
                }
        }
    }
}  // namespace kinosteer::harness
