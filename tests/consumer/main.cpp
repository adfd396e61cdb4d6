// Uses the installed package the way a downstream planner would.
#include <cstdio>

#include "kinosteer/Version.h"
#include "kinosteer/core/Angle.h"

int main()
{
    std::printf("kinosteer %s, OMPL %s\n", KINOSTEER_VERSION, KINOSTEER_OMPL_VERSION);
    return kinosteer::wrapPi(4.0) < 0.0 ? 0 : 1;
}
