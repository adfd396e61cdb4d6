// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a matrix argument of kinosteer_analyze ("1 2; 3 4", …) through
// cli::parseMatrix and formatMatrix. UsageError is the documented answer to bad input.
#include <string>

#include "Command.h"
#include "FuzzCommon.h"
#include "MatrixArg.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    try
    {
        const Eigen::MatrixXd m = kinosteer::cli::parseMatrix(kinosteer::fuzz::bytes(data, size), "--A");
        kinosteer::cli::formatMatrix(m, "  ");
    }
    catch (const kinosteer::tools::UsageError &)
    {
    }
    return 0;
}
