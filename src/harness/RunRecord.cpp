// SPDX-License-Identifier: BSD-3-Clause
// The binary wire form of a RunRecord: length-prefixed strings and lists, doubles as bytes.

#include "harness/RunRecord.h"

#include <cstring>

namespace kinosteer::harness
{
    namespace
    {
        constexpr char kMagic[4] = {'K', 'S', 'R', 'R'};
        constexpr std::uint32_t kVersion = 3;
        /// Magic, version and payload length before the payload; the checksum after it.
        constexpr std::size_t kHeaderBytes = 4 + 4 + 8, kTrailerBytes = 8;

        /// FNV-1a, 64 bits: catches a corrupted payload whose length is still right.
        std::uint64_t checksum(const char *data, std::size_t size)
        {
            std::uint64_t h = 1469598103934665603ull;
            for (std::size_t i = 0; i < size; ++i)
                h = (h ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
            return h;
        }

        class Writer
        {
        public:
            template <typename T>
            void raw(const T &v)
            {
                char b[sizeof(T)];
                std::memcpy(b, &v, sizeof(T));
                out.append(b, sizeof(T));
            }
            void count(std::size_t n) { raw(static_cast<std::uint64_t>(n)); }
            void string(const std::string &s)
            {
                count(s.size());
                out += s;
            }
            void map(const std::map<std::string, std::string> &m)
            {
                count(m.size());
                for (const auto &[k, v] : m)
                {
                    string(k);
                    string(v);
                }
            }
            std::string out;
        };

        class Reader
        {
        public:
            Reader(const char *data, std::size_t size) : data_(data), size_(size) {}
            template <typename T>
            T raw()
            {
                need(sizeof(T));
                T v;
                std::memcpy(&v, data_ + at_, sizeof(T));
                at_ += sizeof(T);
                return v;
            }
            /// A count of items of at least @p itemBytes each: more than the bytes left is corrupt.
            std::size_t count(std::size_t itemBytes)
            {
                const auto n = raw<std::uint64_t>();
                if (itemBytes > 0 && n > (size_ - at_) / itemBytes)
                    throw RecordError("run record: a count of " + std::to_string(n) + " at byte " +
                                      std::to_string(at_ - 8) + " exceeds the message");
                return static_cast<std::size_t>(n);
            }
            std::string string()
            {
                const std::size_t n = count(1);
                std::string s(data_ + at_, n);
                at_ += n;
                return s;
            }
            std::map<std::string, std::string> map()
            {
                std::map<std::string, std::string> m;
                for (std::size_t n = count(16); n > 0; --n)
                {
                    std::string k = string();
                    m[std::move(k)] = string();
                }
                return m;
            }
            bool done() const { return at_ == size_; }
            std::size_t at() const { return at_; }

        private:
            void need(std::size_t n) const
            {
                if (n > size_ - at_)
                    throw RecordError("run record truncated at byte " + std::to_string(at_) + " of " +
                                      std::to_string(size_));
            }
            const char *data_;
            std::size_t size_, at_{0};
        };
    }  // namespace

    std::string serialize(const RunRecord &r)
    {
        Writer w;
        w.map(r.props);
        w.count(r.progress.size());
        for (const auto &row : r.progress)
        {
            w.count(row.size());
            for (const auto &v : row)
                w.string(v);
        }
        w.count(r.poses.size());
        for (const auto &p : r.poses)
            for (double c : p)
                w.raw(c);
        w.map(r.params);
        w.string(r.savedPath);
        w.string(r.error);
        w.count(r.console.size());
        for (const auto &m : r.console)
        {
            w.raw(static_cast<std::int32_t>(m.level));
            w.string(m.text);
        }
        for (std::uint64_t n : {r.consoleDropped, r.warnings, r.errors})
            w.raw(n);
        for (double d : {r.solveTime, r.plannerDataTime, r.pathLength, r.cost, r.residentAtStop, r.residentAtStart})
            w.raw(d);
        w.raw(static_cast<std::uint8_t>((r.solved ? 1 : 0) | (r.ok ? 2 : 0) | (r.memoryExceeded ? 4 : 0) |
                                        (r.stoppedAtGrace ? 8 : 0)));

        Writer frame;
        frame.out.append(kMagic, sizeof kMagic);
        frame.raw(kVersion);
        frame.count(w.out.size());
        frame.out += w.out;
        frame.raw(checksum(w.out.data(), w.out.size()));
        return frame.out;
    }

    RunRecord deserialize(const std::string &bytes)
    {
        if (bytes.size() < kHeaderBytes + kTrailerBytes)
            throw RecordError("run record truncated: " + std::to_string(bytes.size()) + " bytes");
        if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
            throw RecordError("not a run record (bad magic)");
        Reader header(bytes.data() + 4, kHeaderBytes - 4);
        const auto version = header.raw<std::uint32_t>();
        if (version != kVersion)
            throw RecordError("run record version " + std::to_string(version) + ", expected " +
                              std::to_string(kVersion));
        const auto length = header.raw<std::uint64_t>();
        if (length != bytes.size() - kHeaderBytes - kTrailerBytes)
            throw RecordError("run record of " + std::to_string(bytes.size()) + " bytes announces a payload of " +
                              std::to_string(length) + " (truncated or trailing bytes)");
        const char *payload = bytes.data() + kHeaderBytes;
        std::uint64_t sum = 0;
        std::memcpy(&sum, payload + length, sizeof sum);
        if (sum != checksum(payload, static_cast<std::size_t>(length)))
            throw RecordError("run record checksum mismatch (corrupt message)");

        Reader in(payload, static_cast<std::size_t>(length));
        RunRecord r;
        r.props = in.map();
        r.progress.resize(in.count(8));
        for (auto &row : r.progress)
        {
            row.resize(in.count(8));
            for (auto &v : row)
                v = in.string();
        }
        r.poses.resize(in.count(24));
        for (auto &p : r.poses)
            for (double &c : p)
                c = in.raw<double>();
        r.params = in.map();
        r.savedPath = in.string();
        r.error = in.string();
        r.console.resize(in.count(12));
        for (auto &m : r.console)
        {
            m.level = in.raw<std::int32_t>();
            m.text = in.string();
        }
        for (std::uint64_t *n : {&r.consoleDropped, &r.warnings, &r.errors})
            *n = in.raw<std::uint64_t>();
        for (double *d : {&r.solveTime, &r.plannerDataTime, &r.pathLength, &r.cost, &r.residentAtStop, &r.residentAtStart})
            *d = in.raw<double>();
        const auto flags = in.raw<std::uint8_t>();
        if (flags > 15)
            throw RecordError("run record has bad flags " + std::to_string(flags));
        r.solved = (flags & 1) != 0;
        r.ok = (flags & 2) != 0;
        r.memoryExceeded = (flags & 4) != 0;
        r.stoppedAtGrace = (flags & 8) != 0;
        if (!in.done())
            throw RecordError("run record has " + std::to_string(length - in.at()) + " unread payload bytes");
        return r;
    }
}  // namespace kinosteer::harness
