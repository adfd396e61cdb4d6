// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a drawing sidecar (`STEM.paths`) through harness::readDrawing. The
// std::runtime_error / std::invalid_argument it throws for bad input are fine; anything
// else is a finding.
#include <sstream>
#include <stdexcept>
#include <string>

#include "FuzzCommon.h"
#include "harness/Report.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace kinosteer::harness;
    std::istringstream in(kinosteer::fuzz::bytes(data, size));
    try
    {
        const DrawingSidecar s = readDrawing(in, "fuzz.paths");
        std::ostringstream out;
        writeDrawing(out, s);
    }
    catch (const std::runtime_error &)
    {
    }
    catch (const std::invalid_argument &)
    {
    }
    return 0;
}
