// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file DistanceMemo.h
/// A per-thread memo of recent steering distances, keyed by the exact bits of both poses and
/// the space that computed them. Planners ask the same distance more than once: RRT* asks its
/// nearest-neighbour structure for the k ≈ 64·ln n nearest states (each ranked by its exact
/// distance) and then asks the cost of each of those k motions again. The memo answers the
/// repeat without solving. It is exact: a hit needs every bit of both poses (and the space's
/// id) to be equal, and the steering functions are pure, so a hit returns the value the solver
/// would return. States that change in place (planners reuse sample buffers) are safe, since
/// the key is the content, not the address.
///
/// Direct-mapped, kSlots slots of one cache line each (kSlots · 64 bytes = 256 KiB per thread
/// that uses it, allocated once, on the thread's first distance() call); a new value replaces
/// whatever shared its slot. Each thread has its own table, so concurrent queries need no
/// lock. On a miss it costs ~10 ns beside a solve of 80–170 ns; a hit ~11–15 ns
/// (benchmarks/README.md, the `memo` rows of steering_benchmark).

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>

#include "kinosteer/steering/Pose2.h"

namespace kinosteer::detail
{
    /// The memo of the calling thread.
    class DistanceMemo
    {
    public:
        /// Slots per thread (a power of two).
        static constexpr std::size_t kSlots = 4096;

        /// A fresh id for a space instance (ids are never reused, so a destroyed space's
        /// entries can never be read by a new one at the same address).
        static std::uint64_t newOwner()
        {
            static std::atomic<std::uint64_t> next{1};
            return next.fetch_add(1, std::memory_order_relaxed);
        }

        /// The memoised distance of @p owner from @p a to @p b, or computes it with @p solve
        /// (a callable returning double; if it throws, nothing is stored) and keeps it.
        template <class Solve>
        static double get(std::uint64_t owner, const Pose2 &a, const Pose2 &b, Solve &&solve)
        {
            Key key;
            key.owner = owner;
            std::memcpy(&key.bits[0], &a.x, sizeof(double));
            std::memcpy(&key.bits[1], &a.y, sizeof(double));
            std::memcpy(&key.bits[2], &a.theta, sizeof(double));
            std::memcpy(&key.bits[3], &b.x, sizeof(double));
            std::memcpy(&key.bits[4], &b.y, sizeof(double));
            std::memcpy(&key.bits[5], &b.theta, sizeof(double));
            Slot &slot = table()[index(key)];
            if (slot.key == key)
                return slot.value;
            const double value = solve();
            slot.key = key;
            slot.value = value;
            return value;
        }

    private:
        struct Key
        {
            std::uint64_t owner{0};  ///< 0: empty (ids start at 1)
            std::array<std::uint64_t, 6> bits{};
            bool operator==(const Key &o) const { return owner == o.owner && bits == o.bits; }
        };
        struct alignas(64) Slot
        {
            Key key;
            double value{0.0};
        };

        static std::size_t index(const Key &k)
        {
            std::uint64_t h = k.owner * 0x9E3779B97F4A7C15ull;
            for (std::uint64_t v : k.bits)
                h = (h ^ v) * 0xBF58476D1CE4E5B9ull;
            h ^= h >> 29;
            return static_cast<std::size_t>(h >> 32) & (kSlots - 1);
        }

        /// Allocated on a thread's first use (not in every thread's static TLS block).
        static std::array<Slot, kSlots> &table()
        {
            thread_local std::unique_ptr<std::array<Slot, kSlots>> slots;
            if (!slots)
                slots = std::make_unique<std::array<Slot, kSlots>>();
            return *slots;
        }
    };
}  // namespace kinosteer::detail
