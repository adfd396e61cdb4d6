// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the run record's wire form (harness::deserialize), the bytes a child
// process sends its parent. Odd first byte: the rest is the whole message as it arrived.
// Even first byte: the rest is a payload, framed here with the right magic, version, length
// and FNV-1a checksum, so that mutations reach the payload reader instead of stopping at the
// checksum. A record that reads must round-trip through serialize. RecordError is the
// documented answer to bad bytes; anything else (a crash, a huge allocation from an
// untrusted count) is a finding.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "FuzzCommon.h"
#include "harness/RunRecord.h"

namespace
{
    template <class T>
    void put(std::string &out, T v)
    {
        char b[sizeof v];
        std::memcpy(b, &v, sizeof v);
        out.append(b, sizeof v);
    }

    std::string frame(const std::string &payload)
    {
        std::uint64_t h = 14695981039346656037ull;
        for (const char c : payload)
            h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        std::string out = "KSRR";
        put<std::uint32_t>(out, 2);
        put<std::uint64_t>(out, payload.size());
        out += payload;
        put<std::uint64_t>(out, h);
        return out;
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace kinosteer::harness;
    if (size == 0)
        return 0;
    const std::string rest = kinosteer::fuzz::bytes(data + 1, size - 1);
    const std::string message = (data[0] & 1) ? rest : frame(rest);
    RunRecord r;
    try
    {
        r = deserialize(message);
    }
    catch (const RecordError &)
    {
        return 0;
    }
    const std::string once = serialize(r);
    std::string twice;
    try
    {
        twice = serialize(deserialize(once));
    }
    catch (const RecordError &e)
    {
        std::fprintf(stderr, "serialize wrote a record deserialize refuses: %s\n", e.what());
        std::abort();
    }
    if (once != twice)
    {
        std::fprintf(stderr, "serialize/deserialize round trip differs\n");
        std::abort();
    }
    return 0;
}
