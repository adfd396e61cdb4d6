// SPDX-License-Identifier: BSD-3-Clause
// harness_log_roundtrip LOG OUT: reads an OMPL benchmark log and writes it again, for the
// byte-identity check of the reader on the logs of real kinosteer_benchmark runs.

#include <iostream>

#include "harness/BenchmarkLogReader.h"

int main(int argc, char **argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: harness_log_roundtrip LOG OUT\n";
        return 2;
    }
    try
    {
        kinosteer::harness::writeLogFile(argv[2], kinosteer::harness::readLogFile(argv[1]));
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "harness_log_roundtrip: " << e.what() << "\n";
        return 1;
    }
}
