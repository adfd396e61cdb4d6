// SPDX-License-Identifier: BSD-3-Clause
// The run record's wire form: exact round trips (tabs, newlines, NaN, ±∞, empty lists) and
// every truncated or corrupted message rejected; the console messages a run keeps and their
// sidecar text.

#include "harness/ConsoleSidecar.h"
#include "harness/RunRecord.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
    using kinosteer::harness::RecordError;
    using kinosteer::harness::RunRecord;

    RunRecord sample()
    {
        RunRecord r;
        r.props = {{"time REAL", "0.25"}, {"name\twith tab", "value\nwith\nnewlines"}, {"", ""}};
        r.progress = {{"0.1", "inf", ""}, {}, {"a\tb", "c\nd"}};
        r.poses = {{1.0, -2.5, 3.14}, {std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY}};
        r.params = {{"range", "3"}, {"tab\tkey", "x"}};
        r.savedPath = "1 2 3\n4 5 6\n";
        r.error = "bad\talloc\n";
        r.solveTime = 0.125;
        r.plannerDataTime = -0.0;
        r.pathLength = INFINITY;
        r.cost = std::numeric_limits<double>::quiet_NaN();
        r.console = {{1, "RRT: Starting planning with 1 states\nand a tab\t"}, {2, ""}, {3, "error text"}};
        r.consoleDropped = 17;
        r.warnings = 5;
        r.errors = (std::uint64_t(1) << 40) + 3;
        r.memoryExceeded = true;
        r.stoppedAtGrace = true;
        r.residentAtStop = 612.25;
        r.residentAtStart = 30.5;
        r.solved = true;
        r.ok = false;
        return r;
    }

    bool sameDouble(double a, double b)
    {
        return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
    }

    void expectEqual(const RunRecord &a, const RunRecord &b)
    {
        EXPECT_EQ(a.props, b.props);
        EXPECT_EQ(a.progress, b.progress);
        ASSERT_EQ(a.poses.size(), b.poses.size());
        for (std::size_t i = 0; i < a.poses.size(); ++i)
            for (int k = 0; k < 3; ++k)
                EXPECT_TRUE(sameDouble(a.poses[i][k], b.poses[i][k])) << i << " " << k;
        EXPECT_EQ(a.params, b.params);
        EXPECT_EQ(a.savedPath, b.savedPath);
        EXPECT_EQ(a.error, b.error);
        EXPECT_TRUE(sameDouble(a.solveTime, b.solveTime));
        EXPECT_TRUE(sameDouble(a.plannerDataTime, b.plannerDataTime));
        EXPECT_TRUE(sameDouble(a.pathLength, b.pathLength));
        EXPECT_TRUE(sameDouble(a.cost, b.cost));
        EXPECT_EQ(a.solved, b.solved);
        EXPECT_EQ(a.ok, b.ok);
        EXPECT_EQ(a.console, b.console);
        EXPECT_EQ(a.consoleDropped, b.consoleDropped);
        EXPECT_EQ(a.warnings, b.warnings);
        EXPECT_EQ(a.errors, b.errors);
        EXPECT_EQ(a.memoryExceeded, b.memoryExceeded);
        EXPECT_EQ(a.stoppedAtGrace, b.stoppedAtGrace);
        EXPECT_TRUE(sameDouble(a.residentAtStop, b.residentAtStop));
        EXPECT_TRUE(sameDouble(a.residentAtStart, b.residentAtStart));
    }
}  // namespace

TEST(RunRecord, RoundTripKeepsTabsNewlinesNanAndInfinity)
{
    const RunRecord r = sample();
    const RunRecord back = kinosteer::harness::deserialize(kinosteer::harness::serialize(r));
    expectEqual(r, back);
    EXPECT_TRUE(std::isnan(back.poses[1][0]));
    EXPECT_EQ(back.poses[1][1], INFINITY);
    EXPECT_EQ(back.poses[1][2], -INFINITY);
    EXPECT_EQ(back.props.at("name\twith tab"), "value\nwith\nnewlines");
    ASSERT_EQ(back.console.size(), 3u);
    EXPECT_EQ(back.console[0].text, "RRT: Starting planning with 1 states\nand a tab\t");
    EXPECT_EQ(back.console[2].level, 3);
    EXPECT_EQ(back.consoleDropped, 17u);
    EXPECT_EQ(back.errors, (std::uint64_t(1) << 40) + 3);
    EXPECT_TRUE(back.memoryExceeded);
    EXPECT_EQ(back.residentAtStop, 612.25);
}

TEST(RunRecord, RoundTripOfAnEmptyRecord)
{
    const RunRecord empty;
    const RunRecord back = kinosteer::harness::deserialize(kinosteer::harness::serialize(empty));
    expectEqual(empty, back);
    EXPECT_TRUE(back.props.empty());
    EXPECT_TRUE(back.progress.empty());
    EXPECT_TRUE(back.poses.empty());
    EXPECT_FALSE(back.ok);
}

TEST(RunRecord, EveryTruncationIsRejected)
{
    const std::string bytes = kinosteer::harness::serialize(sample());
    for (std::size_t n = 0; n < bytes.size(); ++n)
        EXPECT_THROW(kinosteer::harness::deserialize(bytes.substr(0, n)), RecordError) << "prefix of " << n;
}

TEST(RunRecord, TrailingBytesAndEveryFlippedByteAreRejected)
{
    const std::string bytes = kinosteer::harness::serialize(sample());
    EXPECT_THROW(kinosteer::harness::deserialize(bytes + "x"), RecordError);
    EXPECT_THROW(kinosteer::harness::deserialize(bytes + bytes), RecordError);
    for (std::size_t i = 0; i < bytes.size(); ++i)
    {
        std::string bad = bytes;
        bad[i] = static_cast<char>(bad[i] ^ 0x5a);
        EXPECT_THROW(kinosteer::harness::deserialize(bad), RecordError) << "byte " << i;
    }
}

TEST(RunRecord, TextIsNotARecord)
{
    EXPECT_THROW(kinosteer::harness::deserialize("time REAL\t0.5\nend\t1\n"), RecordError);
    EXPECT_THROW(kinosteer::harness::deserialize(""), RecordError);
}

// The console messages a run keeps, and their sidecar beside the log.
TEST(ConsoleSidecar, CaptureKeepsTheFirstBytesAndCountsEveryWarningAndError)
{
    using namespace kinosteer::harness;
    ConsoleCapture capture(20);
    capture.log("0123456789", ompl::msg::LOG_INFO, "f.cpp", 1);
    capture.log("warn", ompl::msg::LOG_WARN, "f.cpp", 2);
    capture.log("too long for the rest", ompl::msg::LOG_ERROR, "f.cpp", 3);
    capture.log("w", ompl::msg::LOG_WARN, "f.cpp", 4);  // would fit, but the kept ones stay a prefix
    RunRecord r;
    capture.moveInto(r);
    ASSERT_EQ(r.console.size(), 2u);
    EXPECT_EQ(r.console[0], (ConsoleMessage{ompl::msg::LOG_INFO, "0123456789"}));
    EXPECT_EQ(r.console[1], (ConsoleMessage{ompl::msg::LOG_WARN, "warn"}));
    EXPECT_EQ(r.consoleDropped, 2u);
    EXPECT_EQ(r.warnings, 2u);
    EXPECT_EQ(r.errors, 1u);
}

TEST(ConsoleSidecar, OMPLMessagesGoToTheCaptureWhileItIsInstalled)
{
    using namespace kinosteer::harness;
    ConsoleCapture capture;
    ompl::msg::OutputHandler *before = ompl::msg::getOutputHandler();
    {
        const ScopedConsoleCapture scoped(capture);
        OMPL_WARN("planner %s warns", "X");
        OMPL_DEBUG("below LOG_INFO: not kept");
        OMPL_INFORM("informs");
    }
    EXPECT_EQ(ompl::msg::getOutputHandler(), before);
    OMPL_WARN("after: not captured");
    RunRecord r;
    capture.moveInto(r);
    ASSERT_EQ(r.console.size(), 2u);
    EXPECT_EQ(r.console[0].text, "planner X warns");
    EXPECT_EQ(levelName(r.console[0].level), "warning");
    EXPECT_EQ(levelName(r.console[1].level), "info");
    EXPECT_EQ(r.warnings, 1u);
}

TEST(ConsoleSidecar, TextIsOneEscapedLinePerMessageAndThePathFollowsTheLog)
{
    using namespace kinosteer::harness;
    std::vector<RunConsole> runs = {
        {"geometric_RRT[analytical]", 0, {{ompl::msg::LOG_INFO, "a\tb\nc\\d\r"}, {ompl::msg::LOG_ERROR, "bad"}}, 0},
        {"control_KPIECE1[sampled]", 3, {{ompl::msg::LOG_DEBUG, ""}}, 12}};
    EXPECT_EQ(consoleText(runs),
              "# kinosteer console 1: planner\trun\tlevel\tmessage\n"
              "geometric_RRT[analytical]\t0\tinfo\ta\\tb\\nc\\\\d\\r\n"
              "geometric_RRT[analytical]\t0\terror\tbad\n"
              "control_KPIECE1[sampled]\t3\tdebug\t\n"
              "control_KPIECE1[sampled]\t3\tdropped\t12\n");
    EXPECT_EQ(consoleText({}), "# kinosteer console 1: planner\trun\tlevel\tmessage\n");
    EXPECT_EQ(consolePathFor("out/tiny.log"), "out/tiny.console");
    EXPECT_EQ(consolePathFor("out/tiny.shard1of2.log"), "out/tiny.shard1of2.console");
    EXPECT_EQ(consolePathFor("out/tiny"), "out/tiny.console");
}
