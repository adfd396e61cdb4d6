// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file
/// All-or-nothing output of a tool: every file of a set (an OMPL log, its sidecars, the
/// report) is written to a temporary name beside its target first, and only when all are
/// written are they renamed into place; when any step fails, nothing of the set is left
/// (temporaries removed, targets already replaced restored from their backups). While the
/// set is renamed, SIGINT, SIGTERM and SIGHUP are blocked, so that a signal cannot cut it
/// in half (a signal that comes meanwhile is delivered once the set is complete).

#include <csignal>
#include <string>
#include <vector>

namespace kinosteer::harness
{
    /// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread while it lives
    /// (pthread_sigmask); the previous mask is restored by the destructor, and a signal that
    /// came meanwhile is delivered then.
    class BlockedSignals
    {
    public:
        BlockedSignals();
        ~BlockedSignals();
        BlockedSignals(const BlockedSignals &) = delete;
        BlockedSignals &operator=(const BlockedSignals &) = delete;

    private:
        sigset_t previous_;
    };

    /// Creates the folder @p dir and its missing parents; returns those it created, deepest
    /// first, for removeCreatedFolders.
    /// @throws std::runtime_error "cannot create output directory DIR: REASON" (having removed
    /// what it created).
    std::vector<std::string> createFolders(const std::string &dir);

    /// Removes the folders of @p created (deepest first) where they are empty.
    void removeCreatedFolders(const std::vector<std::string> &created) noexcept;

    /// A set of output files written all or nothing.
    /// @code
    ///   OutputSet out;
    ///   out.add(dir + "/tiny.log", logText);   // written to dir/tiny.log.tmp.PID
    ///   out.add(dir + "/report.html", html);
    ///   out.commit();                          // both renamed into place, or neither
    /// @endcode
    class OutputSet
    {
    public:
        OutputSet() = default;
        /// Removes the temporaries of a set that was not committed.
        ~OutputSet();
        OutputSet(const OutputSet &) = delete;
        OutputSet &operator=(const OutputSet &) = delete;

        /// Writes @p text to `PATH.tmp.PID` beside @p path.
        /// @throws std::runtime_error "cannot write PATH: REASON" (nothing of the set is
        /// left then: the temporaries written so far are removed), also for a path given twice
        /// or a set already committed.
        void add(const std::string &path, const std::string &text);

        /// Renames every temporary into place, signals blocked meanwhile. An existing target
        /// is moved to `PATH.bak.PID` first and the backups are removed once all are in place.
        /// @throws std::runtime_error "cannot replace PATH: REASON" when a rename fails (a
        /// target that is a directory is refused): the targets already replaced get their
        /// previous contents back, new ones are removed, and no temporary or backup is left.
        void commit();

        /// The targets added, in order.
        std::vector<std::string> paths() const;

    private:
        /// One file of the set.
        struct Entry
        {
            std::string path;  ///< the target
            std::string temp;  ///< where its text is until commit()
        };
        /// Removes every temporary.
        void discard() noexcept;

        std::vector<Entry> entries_;
        bool committed_{false};
    };
}  // namespace kinosteer::harness
