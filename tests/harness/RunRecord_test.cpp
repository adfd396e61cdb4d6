// SPDX-License-Identifier: BSD-3-Clause
// The run record's wire form: exact round trips (tabs, newlines, NaN, ±∞, empty lists) and
// every truncated or corrupted message rejected.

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
