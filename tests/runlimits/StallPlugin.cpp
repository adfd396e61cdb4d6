// SPDX-License-Identifier: BSD-3-Clause
// A test system whose planners never return from solve(): the `stall` system is OMPL's SE(2)
// space whose distance() blocks, forever, after `stall_after` calls in a process (the
// harness's parent, which sets planners up to check them, makes none). What the run
// limits test plans with; never on the harness's plugin path outside that test.

#include <ompl/base/spaces/SE2StateSpace.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "kinosteer/ompl/SE2SteeringStateSpace.h"
#include "kinosteer/plugin/SystemPlugin.h"

namespace
{
    class StallingSE2StateSpace : public ompl::base::SE2StateSpace
    {
    public:
        explicit StallingSE2StateSpace(long after) : after_(after) {}
        double distance(const ompl::base::State *a, const ompl::base::State *b) const override
        {
            if (calls_.fetch_add(1) >= after_)
                for (;;)
                    std::this_thread::sleep_for(std::chrono::seconds(1));
            return SE2StateSpace::distance(a, b);
        }

    private:
        long after_;
        mutable std::atomic<long> calls_{0};
    };

    class StallSystem : public kinosteer::plugin::System
    {
    public:
        std::string name() const override { return "stall"; }
        std::string description() const override
        {
            return "test system: SE(2) whose distance() never returns after stall_after calls";
        }
        std::vector<kinosteer::plugin::KeyDoc> keys() const override
        {
            return {{"stall_after", "distance() calls in a process before it blocks (default 0: the first)"}};
        }
        kinosteer::plugin::SystemSetup create(const kinosteer::plugin::Keys &keys,
                                              const ompl::base::RealVectorBounds &bounds) const override
        {
            const long after = kinosteer::plugin::wholeNumber(keys, "stall_after", 0, 0, 1000000000);
            auto space = std::make_shared<StallingSE2StateSpace>(after);
            space->setBounds(bounds);
            kinosteer::plugin::SystemSetup s;
            s.steeringSpace = space;
            s.pose = [](const ompl::base::State *st) { return kinosteer::poseOf(st); };
            s.setPose = [](ompl::base::State *st, const kinosteer::Pose2 &p) { kinosteer::setPose(st, p); };
            s.symmetric = true;
            s.drivesAlongHeading = false;
            return s;
        }
    };
}  // namespace

KINOSTEER_SYSTEM_PLUGIN(StallSystem)
