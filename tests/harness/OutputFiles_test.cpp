// SPDX-License-Identifier: BSD-3-Clause
// OutputSet (src/harness/OutputFiles.h): a set of files is written all or nothing: a failing
// add or a failing rename leaves the folder as it was (previous files byte for byte), an
// uncommitted set leaves no temporary, and signals are blocked while the set is renamed.

#include <gtest/gtest.h>
#include <pthread.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/OutputFiles.h"

using namespace kinosteer::harness;
namespace fs = std::filesystem;

namespace
{
    /// A fresh folder of its own for each test.
    fs::path freshDir(const std::string &name)
    {
        const fs::path d = fs::temp_directory_path() / ("kinosteer-outputfiles-" + std::to_string(::getpid()) + "-" + name);
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }

    std::string slurp(const fs::path &p)
    {
        std::ifstream in(p, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }

    void put(const fs::path &p, const std::string &text)
    {
        std::ofstream out(p, std::ios::binary);
        out << text;
    }

    /// The names in @p d (files and folders, not recursive).
    std::set<std::string> names(const fs::path &d)
    {
        std::set<std::string> out;
        for (const auto &e : fs::directory_iterator(d))
            out.insert(e.path().filename().string());
        return out;
    }
}  // namespace

TEST(OutputSet, CommitWritesEveryFile)
{
    const fs::path d = freshDir("commit");
    put(d / "b.txt", "old b");
    OutputSet out;
    out.add((d / "a.txt").string(), "alpha\n");
    out.add((d / "b.txt").string(), std::string("be\0ta", 5));
    // Nothing is in place before commit(): the previous b.txt stands, a.txt does not exist yet.
    EXPECT_EQ(slurp(d / "b.txt"), "old b");
    EXPECT_FALSE(fs::exists(d / "a.txt"));
    out.commit();
    EXPECT_EQ(slurp(d / "a.txt"), "alpha\n");
    EXPECT_EQ(slurp(d / "b.txt"), std::string("be\0ta", 5));
    EXPECT_EQ(names(d), (std::set<std::string>{"a.txt", "b.txt"}));  // no temporary, no backup
    EXPECT_EQ(out.paths().size(), 2u);
    EXPECT_THROW(out.commit(), std::runtime_error);
    fs::remove_all(d);
}

TEST(OutputSet, FailingAddLeavesNothing)
{
    const fs::path d = freshDir("add");
    put(d / "a.txt", "previous a");
    OutputSet out;
    out.add((d / "a.txt").string(), "new a");
    const std::string missing = (d / "no-such-folder" / "b.txt").string();
    try
    {
        out.add(missing, "b");
        FAIL() << "add into a missing folder did not throw";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_NE(std::string(e.what()).find("cannot write " + missing + ": No such file or directory"), std::string::npos)
            << e.what();
    }
    // The temporary of a.txt is gone already, and the previous a.txt stands.
    EXPECT_EQ(names(d), (std::set<std::string>{"a.txt"}));
    EXPECT_EQ(slurp(d / "a.txt"), "previous a");
    fs::remove_all(d);
}

TEST(OutputSet, SamePathTwiceIsRefused)
{
    const fs::path d = freshDir("twice");
    OutputSet out;
    out.add((d / "a.txt").string(), "1");
    EXPECT_THROW(out.add((d / "a.txt").string(), "2"), std::runtime_error);
    EXPECT_TRUE(names(d).empty());
    fs::remove_all(d);
}

TEST(OutputSet, FailingRenameRollsBack)
{
    const fs::path d = freshDir("rename");
    put(d / "a.log", "previous log\n");
    put(d / "keep.txt", "unrelated");
    fs::create_directories(d / "report.html" / "inside");  // a non-empty folder where a file goes
    put(d / "report.html" / "inside" / "x", "x");
    OutputSet out;
    out.add((d / "a.log").string(), "new log\n");       // replaces a file: restored on failure
    out.add((d / "b.paths").string(), "new sidecar\n");  // new: removed on failure
    out.add((d / "report.html").string(), "<html>");    // cannot replace a folder
    out.add((d / "summary.json").string(), "{}");       // never reached
    try
    {
        out.commit();
        FAIL() << "commit over a folder did not throw";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_NE(std::string(e.what()).find("cannot replace " + (d / "report.html").string() + ": it is a directory"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(slurp(d / "a.log"), "previous log\n");
    EXPECT_EQ(slurp(d / "keep.txt"), "unrelated");
    EXPECT_EQ(slurp(d / "report.html" / "inside" / "x"), "x");
    EXPECT_EQ(names(d), (std::set<std::string>{"a.log", "keep.txt", "report.html"}));
    fs::remove_all(d);
}

TEST(OutputSet, DestructorWithoutCommitLeavesNoTemporary)
{
    const fs::path d = freshDir("dtor");
    put(d / "a.txt", "previous");
    {
        OutputSet out;
        out.add((d / "a.txt").string(), "new");
        out.add((d / "b.txt").string(), "new b");
        EXPECT_EQ(names(d).size(), 3u);  // a.txt and two temporaries
        EXPECT_TRUE(fs::exists(d / ("a.txt.tmp." + std::to_string(::getpid()))));
    }
    EXPECT_EQ(names(d), (std::set<std::string>{"a.txt"}));
    EXPECT_EQ(slurp(d / "a.txt"), "previous");
    fs::remove_all(d);
}

TEST(BlockedSignals, SignalWaitsUntilTheBlockEnds)
{
    static volatile sig_atomic_t got = 0;
    struct sigaction sa = {}, old = {};
    sa.sa_handler = [](int) { got = 1; };
    sigemptyset(&sa.sa_mask);
    ASSERT_EQ(sigaction(SIGHUP, &sa, &old), 0);
    {
        const BlockedSignals blocked;
        raise(SIGHUP);
        EXPECT_EQ(got, 0);  // pending, not delivered
        sigset_t pending;
        sigpending(&pending);
        EXPECT_EQ(sigismember(&pending, SIGHUP), 1);
    }
    EXPECT_EQ(got, 1);  // delivered once the mask was restored
    sigset_t now;
    pthread_sigmask(SIG_BLOCK, nullptr, &now);
    EXPECT_EQ(sigismember(&now, SIGINT), 0);
    EXPECT_EQ(sigismember(&now, SIGTERM), 0);
    sigaction(SIGHUP, &old, nullptr);
}

TEST(CreateFolders, CreatesMissingParentsAndRemovesThemWhenEmpty)
{
    const fs::path d = freshDir("folders");
    const std::vector<std::string> created = createFolders((d / "a" / "b" / "c").string());
    ASSERT_EQ(created.size(), 3u);
    EXPECT_EQ(created.front(), (d / "a" / "b" / "c").string());  // deepest first
    EXPECT_TRUE(fs::is_directory(d / "a" / "b" / "c"));
    EXPECT_TRUE(createFolders((d / "a").string()).empty());  // nothing new
    put(d / "a" / "kept.txt", "x");
    removeCreatedFolders(created);
    EXPECT_FALSE(fs::exists(d / "a" / "b"));
    EXPECT_TRUE(fs::exists(d / "a" / "kept.txt"));  // a folder with a file stays
    put(d / "file", "not a folder");
    try
    {
        createFolders((d / "file" / "sub").string());
        FAIL() << "a folder under a file was created";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_NE(std::string(e.what()).find("cannot create output directory " + (d / "file" / "sub").string()),
                  std::string::npos)
            << e.what();
    }
    fs::remove_all(d);
}
