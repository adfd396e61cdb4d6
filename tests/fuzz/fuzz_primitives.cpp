// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the world text format (World::fromString) and the footprint text
// (Footprint::fromString). The first byte picks the parser, the rest is the text. Mesh
// lines are skipped (mesh loading is assimp's, on whatever path the text names).
// GeometryError / ResourceNotFoundError (std::invalid_argument) are the documented answers.
#include <stdexcept>
#include <string>

#include "FuzzCommon.h"
#include "kinosteer/collision/Footprint.h"
#include "kinosteer/collision/World.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace kinosteer::collision;
    if (size == 0)
        return 0;
    const std::string text = kinosteer::fuzz::bytes(data + 1, size - 1);
    if (kinosteer::fuzz::loadsFiles(text))
        return 0;
    try
    {
        if (data[0] & 1)
        {
            const World w = World::fromString(text, ResourceResolver(), "fuzz.world");
            w.extent();
        }
        else
            Footprint::fromString(text);
    }
    catch (const std::invalid_argument &)
    {
    }
    return 0;
}
