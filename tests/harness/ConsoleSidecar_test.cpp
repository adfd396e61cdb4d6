// SPDX-License-Identifier: BSD-3-Clause
// Reading the console sidecar (STEM.console) back: every text consoleText writes reads back
// into the same runs and the same text; each kind of bad line is refused with FILE:LINE and
// what was expected.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "harness/BenchmarkLogReader.h"
#include "harness/ConsoleSidecar.h"

using namespace kinosteer::harness;

namespace
{
    const std::string kHeader = "# kinosteer console 1: planner\trun\tlevel\tmessage\n";

    std::vector<RunConsole> read(const std::string &text, std::vector<std::size_t> *lines = nullptr)
    {
        std::istringstream in(text);
        return readConsole(in, "x.console", lines);
    }

    /// The message readConsole throws for @p text ("" when it reads).
    std::string refusal(const std::string &text)
    {
        try
        {
            read(text);
        }
        catch (const LogFormatError &e)
        {
            return e.what();
        }
        return "";
    }

    bool same(const std::vector<RunConsole> &a, const std::vector<RunConsole> &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i].planner != b[i].planner || a[i].run != b[i].run || !(a[i].messages == b[i].messages) ||
                a[i].dropped != b[i].dropped)
                return false;
        return true;
    }
}  // namespace

TEST(ConsoleSidecar, EveryWrittenTextReadsBackIntoTheSameRunsAndText)
{
    using namespace ompl::msg;
    const std::vector<std::vector<RunConsole>> files = {
        {},
        {{"geometric_RRT[analytical]", 0, {{LOG_INFO, "a\tb\nc\\d\r"}, {LOG_ERROR, "bad"}}, 0},
         {"geometric_RRT[analytical]", 1, {{LOG_WARN, "\\t is not a tab"}}, 0},
         {"control_KPIECE1[sampled]", 3, {{LOG_DEBUG, ""}}, 12}},
        {{"only dropped", 4294967295u, {}, 18446744073709551615ull}},
        {{"p\\q\tr", 7, {{LOG_INFO, "trailing backslash \\"}, {LOG_INFO, "# not a comment"}}, 1},
         {"p\\q\tr", 8, {{LOG_WARN, std::string("nul \0 kept", 10)}}, 0}}};
    for (const auto &runs : files)
    {
        const std::string text = consoleText(runs);
        std::vector<std::size_t> lines;
        const std::vector<RunConsole> back = read(text, &lines);
        EXPECT_TRUE(same(back, runs)) << text;
        EXPECT_EQ(consoleText(back), text);
        EXPECT_EQ(lines.size(), runs.size());
    }
    // The first line of each run, and comments after the header are skipped.
    std::vector<std::size_t> lines;
    const auto runs = read(kHeader + "# a comment\nA\t0\tinfo\tx\nA\t0\tinfo\ty\n#\nB\t2\tdropped\t3\n", &lines);
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(lines, (std::vector<std::size_t>{3, 6}));
    EXPECT_EQ(runs[0].messages.size(), 2u);
    EXPECT_EQ(runs[1].dropped, 3u);
    EXPECT_TRUE(runs[1].messages.empty());
    EXPECT_EQ(runs[0].messages[0].level, LOG_INFO);
    EXPECT_EQ(levelName(read(kHeader + "A\t0\tdebug\tx\n")[0].messages[0].level), "debug");
    EXPECT_EQ(read(kHeader + "A\t0\twarning\tx\n")[0].messages[0].level, LOG_WARN);
}

TEST(ConsoleSidecar, EachKindOfBadLineIsRefusedWithFileLineAndWhatWasExpected)
{
    const std::string ok = "A\t0\tinfo\tx\n";
    struct Case
    {
        std::string text, message;
    };
    const std::vector<Case> cases = {
        {"", "x.console:1: expected the header '# kinosteer console 1: planner\trun\tlevel\tmessage', got the end of the file"},
        {"# kinosteer console 2: planner\trun\tlevel\tmessage\n", "x.console:1: expected the header"},
        {ok, "x.console:1: expected the header"},
        {kHeader.substr(0, kHeader.size() - 1), "x.console:1: expected a newline at the end of the line"},
        {kHeader + ok + "A\t0\tinfo\tno newline", "x.console:3: expected a newline at the end of the line, got 'A\t0\tinfo\tno newline'"},
        {kHeader + "A\t0\tinfo\n", "x.console:2: expected 4 tab-separated fields planner<TAB>run<TAB>level<TAB>message, got 'A\t0\tinfo'"},
        {kHeader + ok + "\n", "x.console:3: expected 4 tab-separated fields"},
        {kHeader + "A\t0\tinfo\tx\ty\n", "x.console:2: expected 4 tab-separated fields planner<TAB>run<TAB>level<TAB>message (a tab in the message written as \\t)"},
        {kHeader + "\t0\tinfo\tx\n", "x.console:2: expected a planner (the variant's log label) in the first field"},
        {kHeader + "A\t-1\tinfo\tx\n", "x.console:2: expected the run as a whole number (0 to 4294967295, no sign or leading zero) in the second field, got 'A\t-1\tinfo\tx'"},
        {kHeader + "A\t01\tinfo\tx\n", "x.console:2: expected the run as a whole number"},
        {kHeader + "A\t4294967296\tinfo\tx\n", "x.console:2: expected the run as a whole number"},
        {kHeader + "A\t1.5\tinfo\tx\n", "x.console:2: expected the run as a whole number"},
        {kHeader + "A\t\tinfo\tx\n", "x.console:2: expected the run as a whole number"},
        {kHeader + ok + "A\t0\tINFO\tx\n", "x.console:3: expected the level debug, info, warning, error or dropped in the third field, got 'A\t0\tINFO\tx'"},
        {kHeader + "A\t0\tinfo\ta\\x\n", "x.console:2: expected the message with \\\\, \\t, \\r or \\n after each backslash, not \\x"},
        {kHeader + "A\t0\tinfo\ta\\\n", "x.console:2: expected the message with \\\\, \\t, \\r or \\n after each backslash (it ends in one)"},
        {kHeader + "A\\\t0\tinfo\tx\n", "x.console:2: expected the planner with"},
        {kHeader + "A\t0\tinfo\tx\r\n", "x.console:2: expected the message with a carriage return written as \\r"},
        {kHeader + "A\t0\tdropped\t0\n", "x.console:2: expected the count of dropped messages as a whole number of at least 1"},
        {kHeader + "A\t0\tdropped\tmany\n", "x.console:2: expected the count of dropped messages"},
        {kHeader + "A\t0\tdropped\t18446744073709551616\n", "x.console:2: expected the count of dropped messages"},
        {kHeader + "A\t0\tdropped\t2\n" + ok, "x.console:3: expected no line of planner A run 0 after its 'dropped' line (the run's last), got 'A\t0\tinfo\tx'"},
        {kHeader + ok + "B\t0\tinfo\tx\n" + ok, "x.console:4: expected the lines of planner A run 0 together (the run came before, other runs in between)"},
    };
    for (const Case &c : cases)
    {
        const std::string got = refusal(c.text);
        EXPECT_EQ(got.rfind(c.message, 0), 0u) << "input: " << c.text << "\ngot: " << got;
    }
}

TEST(ConsoleSidecar, FilesAreReadByPathAndAMissingOneIsNamed)
{
    const std::string path = ::testing::TempDir() + "ConsoleSidecar_test.console";
    const std::vector<RunConsole> runs = {{"A", 2, {{ompl::msg::LOG_INFO, "x"}}, 0}};
    writeConsoleFile(path, runs);
    std::vector<std::size_t> lines;
    EXPECT_TRUE(same(readConsoleFile(path, &lines), runs));
    EXPECT_EQ(lines, (std::vector<std::size_t>{2}));
    {
        std::ofstream out(path, std::ios::app);
        out << "A\t2\tnope\tx\n";
    }
    try
    {
        readConsoleFile(path);
        ADD_FAILURE() << "a bad line read";
    }
    catch (const LogFormatError &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind(path + ":3: expected the level", 0), 0u) << e.what();
    }
    std::remove(path.c_str());
    // A folder of that name: named, not the stream's bare message.
    std::filesystem::create_directory(path);
    try
    {
        readConsoleFile(path);
        ADD_FAILURE() << "a folder read";
    }
    catch (const LogFormatError &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot read the console sidecar", 0), 0u) << e.what();
    }
    std::filesystem::remove(path);
    try
    {
        readConsoleFile(path);
        ADD_FAILURE() << "a missing file read";
    }
    catch (const LogFormatError &e)
    {
        EXPECT_EQ(std::string(e.what()), path + ": cannot open the console sidecar: No such file or directory");
    }
}
