// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file FuzzCommon.h
/// Helpers shared by the libFuzzer targets of tests/fuzz (built with -DKINOSTEER_FUZZ=ON).

#include <cstddef>
#include <cstdint>
#include <string>

namespace kinosteer::fuzz
{
    /// The fuzzer's bytes as a string (embedded NUL bytes kept).
    inline std::string bytes(const std::uint8_t *data, std::size_t size)
    {
        return std::string(reinterpret_cast<const char *>(data), size);
    }

    /// Whether @p text names a mesh or file to load: the world and footprint targets leave
    /// mesh loading (assimp on arbitrary paths, e.g. /dev/zero) out, they fuzz the text.
    inline bool loadsFiles(const std::string &text)
    {
        return text.find("mesh") != std::string::npos;
    }
}  // namespace kinosteer::fuzz
