// SPDX-License-Identifier: BSD-3-Clause
// The process pool: every task runs in its own child; bytes come back; an exception, a
// signal, a time overrun and an address-space limit are reported, and the pool goes on.

#include "harness/ProcessPool.h"
#include "harness/RunRecord.h"

#include <gtest/gtest.h>

#include <csignal>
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
    limits.memoryMB = 512;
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
