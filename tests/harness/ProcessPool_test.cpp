// SPDX-License-Identifier: BSD-3-Clause
// The process pool: every task runs in its own child; bytes come back; an exception, a
// signal, a time overrun, resident memory past its limit and an address-space limit are
// reported, and the pool goes on; each child's peak resident memory and CPU time are measured.

#include "harness/ProcessPool.h"
#include "harness/RunRecord.h"

#include <gtest/gtest.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <cstdlib>
#include <map>
#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

namespace
{
    using kinosteer::harness::ChildOutcome;
    using kinosteer::harness::ProcessLimits;

    std::map<std::size_t, ChildOutcome> runAll(std::size_t count, const ProcessLimits &limits,
                                               const kinosteer::harness::ChildTask &task)
    {
        std::map<std::size_t, ChildOutcome> out;
        kinosteer::harness::runInChildren(count, limits, task, [&](ChildOutcome o) {
            const std::size_t i = o.task;
            EXPECT_TRUE(out.emplace(i, std::move(o)).second) << "task " << i << " reported twice";
        });
        return out;
    }
}  // namespace

TEST(ProcessPool, EveryTaskRunsOnceAndItsBytesComeBack)
{
    ProcessLimits limits;
    limits.jobs = 3;
    // More than a pipe buffer (64 KiB) from some children, with NUL bytes.
    const auto out = runAll(7, limits, [](std::size_t i) { return std::string(i * 40000 + 1, static_cast<char>(i)); });
    ASSERT_EQ(out.size(), 7u);
    for (const auto &[i, o] : out)
    {
        EXPECT_TRUE(o.finished()) << i << ": " << o.describe();
        EXPECT_EQ(o.bytes, std::string(i * 40000 + 1, static_cast<char>(i))) << i;
    }
}

TEST(ProcessPool, CrashesAreReportedAndThePoolGoesOn)
{
    ProcessLimits limits;
    limits.jobs = 2;
    const auto out = runAll(4, limits, [](std::size_t i) -> std::string {
        if (i == 0)
            std::abort();
        if (i == 1)
            throw std::runtime_error("escaped");
        if (i == 2)
            std::_Exit(7);
        return "fine";
    });
    ASSERT_EQ(out.size(), 4u);
    EXPECT_FALSE(out.at(0).finished());
    EXPECT_EQ(out.at(0).signal, SIGABRT);
    EXPECT_EQ(out.at(0).describe(), "died of signal Aborted");
    EXPECT_TRUE(out.at(1).exited);
    EXPECT_EQ(out.at(1).exitCode, 3);  // an escaping exception: exit code 3, nothing sent
    EXPECT_TRUE(out.at(1).bytes.empty());
    EXPECT_EQ(out.at(2).exitCode, 7);
    EXPECT_EQ(out.at(2).describe(), "exited with code 7");
    EXPECT_TRUE(out.at(3).finished());
    EXPECT_EQ(out.at(3).bytes, "fine");
}

TEST(ProcessPool, AChildPastItsTimeIsKilled)
{
    ProcessLimits limits;
    limits.killAfterSeconds = 0.2;
    const auto out = runAll(1, limits, [](std::size_t) -> std::string {
        for (;;)
            std::this_thread::sleep_for(std::chrono::seconds(1));
    });
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out.at(0).killed);
    EXPECT_FALSE(out.at(0).finished());
    EXPECT_EQ(out.at(0).describe(), "was killed after its time limit");
}

#if !defined(__SANITIZE_ADDRESS__)
TEST(ProcessPool, TheAddressSpaceLimitHoldsInTheChild)
{
    ProcessLimits limits;
    limits.addressSpaceMB = 512;
    const auto out = runAll(1, limits, [](std::size_t) -> std::string {
        try
        {
            std::vector<char> big(std::size_t(2) << 30, 1);  // 2 GiB
            return "allocated " + std::to_string(big.size());
        }
        catch (const std::bad_alloc &)
        {
            return "bad_alloc";
        }
    });
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out.at(0).bytes, "bad_alloc");
}
#endif

namespace
{
    /// This process's resident memory, MB (a child starts with at most this much).
    double selfResidentMB()
    {
        long size = 0, resident = 0;
        std::FILE *f = std::fopen("/proc/self/statm", "r");
        if (f)
        {
            if (std::fscanf(f, "%ld %ld", &size, &resident) != 2)
                resident = 0;
            std::fclose(f);
        }
        return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
    }

    /// Touches @p mb MB (resident), then sleeps until killed (or returns after 60 s).
    std::string touchAndWait(std::size_t mb)
    {
        static std::vector<char> *keep = new std::vector<char>();
        keep->assign(mb << 20, 1);
        std::this_thread::sleep_for(std::chrono::seconds(60));
        return "survived with " + std::to_string(keep->size() >> 20) + " MB";
    }
}  // namespace

TEST(ProcessPool, AChildPastItsResidentMemoryLimitIsKilledAndTheOthersAreNot)
{
    ProcessLimits limits;
    limits.jobs = 2;
    const double base = selfResidentMB();
    limits.residentMB = base + 150;
    const auto out = runAll(2, limits, [](std::size_t i) -> std::string {
        if (i == 0)
            return touchAndWait(400);
        return "small";
    });
    ASSERT_EQ(out.size(), 2u);
    const ChildOutcome &big = out.at(0);
    EXPECT_TRUE(big.memoryKilled);
    EXPECT_FALSE(big.killed);
    EXPECT_FALSE(big.finished());
    EXPECT_EQ(big.signal, SIGKILL);
    EXPECT_GT(big.residentAtKill, base + 150.0);
    EXPECT_GT(big.peakResidentMB, base + 150.0);
    // Killed while it waits, not after its 60 s (touching 400 MB takes seconds on a loaded
    // machine: the bound leaves room for that).
    EXPECT_LT(big.wallTime, 30.0) << "killed at once, not after its 60 s";
    EXPECT_NE(big.describe().find("was killed at "), std::string::npos) << big.describe();
    EXPECT_NE(big.describe().find(" MB resident"), std::string::npos) << big.describe();
    EXPECT_TRUE(out.at(1).finished());
    EXPECT_EQ(out.at(1).bytes, "small");
    EXPECT_FALSE(out.at(1).memoryKilled);
}

TEST(ProcessPool, ALargeAddressSpaceWithLittleResidentMemoryIsNotKilled)
{
    ProcessLimits limits;
    const double base = selfResidentMB();
    limits.residentMB = base + 150;
    const auto out = runAll(1, limits, [](std::size_t) -> std::string {
        // 4 GiB of address space, 8 MB of it touched.
        const std::size_t size = std::size_t(4) << 30;
        void *p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (p == MAP_FAILED)
            return "mmap failed";
        std::memset(p, 1, std::size_t(8) << 20);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));  // polled ~10 times
        return "ok";
    });
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out.at(0).finished()) << out.at(0).describe();
    EXPECT_EQ(out.at(0).bytes, "ok");
    EXPECT_LT(out.at(0).peakResidentMB, base + 150.0);
}

TEST(ProcessPool, PeakResidentMemoryAndCpuTimeOfEachChildAreMeasured)
{
    const auto out = runAll(2, ProcessLimits{}, [](std::size_t i) -> std::string {
        if (i == 0)
        {
            static std::vector<char> *keep = new std::vector<char>(std::size_t(200) << 20, 1);
            return std::to_string(keep->size());
        }
        // 0.3 s of this process's CPU time (however loaded the machine is).
        volatile double x = 0;
        timespec ts{};
        do
        {
            for (int k = 0; k < 100000; ++k)
                x = x + 1.0;
            clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        } while (static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec) < 0.3);
        return "spun";
    });
    ASSERT_EQ(out.size(), 2u);
    EXPECT_GT(out.at(0).peakResidentMB, 200.0);
    EXPECT_LT(out.at(1).peakResidentMB, out.at(0).peakResidentMB - 150.0);
    EXPECT_GE(out.at(1).cpuTime, 0.3);
    EXPECT_LT(out.at(1).cpuTime, 1.5);
    EXPECT_GT(out.at(0).cpuTime, 0.0);  // touching 200 MB takes system time
}

namespace
{
    /// @p sig (SIGINT, SIGTERM or SIGHUP, named @p name) to this process while children run.
    void expectInterruptedBy(int sig, const std::string &name)
    {
        // Each child sends its pid up a shared pipe, then sleeps; the signal reaches this process
        // 0.3 s later: every child is killed and reaped, the pool throws, no more tasks start.
        int pids[2];
        ASSERT_EQ(pipe(pids), 0);
        ProcessLimits limits;
        limits.jobs = 2;
        std::size_t doneCount = 0, startedCount = 0;
        std::thread alarm([sig] {
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
            kill(getpid(), sig);
        });
        const auto t0 = std::chrono::steady_clock::now();
        int caught = 0;
        try
        {
            kinosteer::harness::runInChildren(
                5, limits,
                [&](std::size_t) -> std::string {
                    const pid_t me = getpid();
                    if (write(pids[1], &me, sizeof me) != static_cast<ssize_t>(sizeof me))
                        return "no pid";
                    if (getpgid(0) != me)
                        return "not in its own process group";
                    std::this_thread::sleep_for(std::chrono::seconds(30));
                    return "survived";
                },
                [&](ChildOutcome) { ++doneCount; }, [&](std::size_t) { ++startedCount; });
        }
        catch (const kinosteer::harness::Interrupted &e)
        {
            caught = e.signal();
            EXPECT_NE(std::string(e.what()).find("interrupted by " + name), std::string::npos) << e.what();
        }
        alarm.join();
        EXPECT_EQ(caught, sig);
        EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
        EXPECT_EQ(doneCount, 0u);
        EXPECT_EQ(startedCount, 2u);
        close(pids[1]);
        pid_t pid = 0;
        int children = 0;
        while (read(pids[0], &pid, sizeof pid) == static_cast<ssize_t>(sizeof pid))
        {
            ++children;
            EXPECT_EQ(kill(pid, 0), -1) << "child " << pid << " still exists";
            EXPECT_EQ(errno, ESRCH);
        }
        close(pids[0]);
        EXPECT_EQ(children, 2);
        // The previous handling is back (the default: this process would end), so the pool
        // works again afterwards.
        struct sigaction now;
        sigaction(sig, nullptr, &now);
        EXPECT_EQ(now.sa_handler, SIG_DFL);
        EXPECT_EQ(runAll(1, ProcessLimits{}, [](std::size_t) { return std::string("again"); }).at(0).bytes, "again");
    }
}  // namespace

TEST(ProcessPool, SigintKillsEveryChildAndThrowsInterrupted) { expectInterruptedBy(SIGINT, "SIGINT"); }
TEST(ProcessPool, SigtermKillsEveryChildAndThrowsInterrupted) { expectInterruptedBy(SIGTERM, "SIGTERM"); }
TEST(ProcessPool, SighupKillsEveryChildAndThrowsInterrupted) { expectInterruptedBy(SIGHUP, "SIGHUP"); }

TEST(ProcessPool, AnIgnoredSignalStaysIgnored)
{
    // Under nohup SIGHUP is ignored: a hangup while children run neither interrupts the pool
    // nor ends a child, and it is still ignored afterwards.
    struct sigaction ignore, before;
    std::memset(&ignore, 0, sizeof ignore);
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    ASSERT_EQ(sigaction(SIGHUP, &ignore, &before), 0);
    ProcessLimits limits;
    limits.jobs = 2;
    std::thread hangup([] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        kill(getpid(), SIGHUP);
    });
    std::map<std::size_t, ChildOutcome> out;
    EXPECT_NO_THROW(out = runAll(2, limits, [](std::size_t) -> std::string {
                        std::this_thread::sleep_for(std::chrono::milliseconds(100));
                        kill(getpid(), SIGHUP);  // the child's own hangup: ignored too
                        std::this_thread::sleep_for(std::chrono::milliseconds(400));
                        return "done";
                    }));
    hangup.join();
    ASSERT_EQ(out.size(), 2u);
    for (const auto &[i, o] : out)
        EXPECT_EQ(o.bytes, "done") << i << ": " << o.describe();
    struct sigaction now;
    sigaction(SIGHUP, nullptr, &now);
    EXPECT_EQ(now.sa_handler, SIG_IGN);
    sigaction(SIGHUP, &before, nullptr);
}

TEST(ProcessPool, AChildCanFinishEarlyWithItsOwnResultFromAnotherThread)
{
    // Task 0: a watchdog thread sends "early" while the task itself never returns; task 1
    // returns its own result as usual. Outside a child finishChildEarly does nothing.
    EXPECT_FALSE(kinosteer::harness::inChildProcess());
    EXPECT_FALSE(kinosteer::harness::finishChildEarly("ignored"));
    ProcessLimits limits;
    limits.jobs = 2;
    limits.killAfterSeconds = 20.0;
    const auto t0 = std::chrono::steady_clock::now();
    const auto out = runAll(2, limits, [](std::size_t i) -> std::string {
        if (!kinosteer::harness::inChildProcess())
            return "not in a child";
        if (i == 0)
        {
            std::thread([] {
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
                kinosteer::harness::finishChildEarly("early");
            }).detach();
            std::this_thread::sleep_for(std::chrono::seconds(30));
            return "late";
        }
        return "own";
    });
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out.at(0).bytes, "early");
    EXPECT_TRUE(out.at(0).finished()) << out.at(0).describe();
    EXPECT_EQ(out.at(1).bytes, "own");
    EXPECT_TRUE(out.at(1).finished()) << out.at(1).describe();
}

TEST(ProcessPool, StartsAreToldInOrderAndTicksComeWhileChildrenRun)
{
    std::vector<std::size_t> started;
    int ticks = 0;
    ProcessLimits limits;
    limits.jobs = 2;
    kinosteer::harness::runInChildren(
        3, limits,
        [](std::size_t) {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            return std::string("x");
        },
        [](ChildOutcome) {}, [&](std::size_t i) { started.push_back(i); }, [&] { ++ticks; });
    EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_GE(ticks, 10);  // ≥ 0.4 s of children, a tick every ≤ 20 ms
}

TEST(ProcessPool, ATruncatedRecordFromAChildIsRejected)
{
    kinosteer::harness::RunRecord r;
    r.props["time REAL"] = "0.5";
    r.ok = true;
    const std::string whole = kinosteer::harness::serialize(r);
    const auto out = runAll(1, ProcessLimits{}, [&](std::size_t) { return whole.substr(0, whole.size() - 3); });
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out.at(0).finished());
    EXPECT_THROW(kinosteer::harness::deserialize(out.at(0).bytes), kinosteer::harness::RecordError);
}
