// SPDX-License-Identifier: BSD-3-Clause
#include "harness/OutputFiles.h"

#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace kinosteer::harness
{
    BlockedSignals::BlockedSignals()
    {
        sigset_t block;
        sigemptyset(&block);
        sigaddset(&block, SIGINT);
        sigaddset(&block, SIGTERM);
        sigaddset(&block, SIGHUP);
        pthread_sigmask(SIG_BLOCK, &block, &previous_);
    }

    BlockedSignals::~BlockedSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

    std::vector<std::string> createFolders(const std::string &dir)
    {
        namespace fs = std::filesystem;
        std::vector<std::string> created;
        std::error_code ec;
        const fs::path p = fs::absolute(fs::path(dir), ec).lexically_normal();
        if (!ec)
            for (fs::path q = p; !q.empty() && !fs::exists(q, ec); q = q.parent_path())
            {
                created.push_back(q.string());
                if (q == q.parent_path())
                    break;
            }
        if (!ec)
            fs::create_directories(p, ec);
        if (ec || !fs::is_directory(p))
        {
            removeCreatedFolders(created);
            throw std::runtime_error("cannot create output directory " + dir + ": " +
                                     (ec ? ec.message() : std::string("it is not a folder")));
        }
        return created;
    }

    void removeCreatedFolders(const std::vector<std::string> &created) noexcept
    {
        for (const std::string &c : created)
            ::rmdir(c.c_str());  // only an empty folder goes
    }

    OutputSet::~OutputSet()
    {
        if (!committed_)
            discard();
    }

    void OutputSet::discard() noexcept
    {
        for (const Entry &e : entries_)
            ::unlink(e.temp.c_str());
        entries_.clear();
    }

    void OutputSet::add(const std::string &path, const std::string &text)
    {
        if (committed_)
            throw std::runtime_error("cannot write " + path + ": its output set is already committed");
        for (const Entry &e : entries_)
            if (e.path == path)
            {
                discard();
                throw std::runtime_error("cannot write " + path + ": it is written twice");
            }
        const std::string temp = path + ".tmp." + std::to_string(::getpid());
        errno = 0;
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out)
        {
            const int err = errno != 0 ? errno : EIO;
            discard();
            throw std::runtime_error("cannot write " + path + ": " + std::strerror(err));
        }
        entries_.push_back({path, temp});  // from here on, discard() removes it
        out << text;
        out.close();
        if (!out)
        {
            const int err = errno != 0 ? errno : EIO;
            discard();
            throw std::runtime_error("cannot write " + path + ": " + std::strerror(err));
        }
    }

    void OutputSet::commit()
    {
        if (committed_)
            throw std::runtime_error("an output set is committed twice");
        const BlockedSignals blocked;
        const std::string backupSuffix = ".bak." + std::to_string(::getpid());
        struct Done
        {
            const Entry *entry;
            bool backedUp;
        };
        std::vector<Done> done;
        std::string failure;
        for (const Entry &e : entries_)
        {
            struct stat st;
            bool backedUp = false;
            if (::lstat(e.path.c_str(), &st) == 0)
            {
                if (S_ISDIR(st.st_mode))
                {
                    failure = "cannot replace " + e.path + ": it is a directory";
                    break;
                }
                if (std::rename(e.path.c_str(), (e.path + backupSuffix).c_str()) != 0)
                {
                    failure = "cannot replace " + e.path + ": " + std::strerror(errno);
                    break;
                }
                backedUp = true;
            }
            if (std::rename(e.temp.c_str(), e.path.c_str()) != 0)
            {
                failure = "cannot replace " + e.path + ": " + std::strerror(errno);
                if (backedUp)
                    std::rename((e.path + backupSuffix).c_str(), e.path.c_str());
                break;
            }
            done.push_back({&e, backedUp});
        }
        if (!failure.empty())
        {
            // Back to what was there before: replaced targets restored, new ones removed.
            for (auto it = done.rbegin(); it != done.rend(); ++it)
            {
                if (it->backedUp)
                    std::rename((it->entry->path + backupSuffix).c_str(), it->entry->path.c_str());
                else
                    ::unlink(it->entry->path.c_str());
            }
            discard();
            throw std::runtime_error(failure);
        }
        for (const Done &d : done)
            if (d.backedUp)
                ::unlink((d.entry->path + backupSuffix).c_str());
        committed_ = true;
    }

    std::vector<std::string> OutputSet::paths() const
    {
        std::vector<std::string> out;
        for (const Entry &e : entries_)
            out.push_back(e.path);
        return out;
    }
}  // namespace kinosteer::harness
