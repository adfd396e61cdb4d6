#include "kinosteer/harness/Planners.h"

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/planners/syclop/GridDecomposition.h>
#include <ompl/control/planners/syclop/SyclopEST.h>
#include <ompl/control/planners/syclop/SyclopRRT.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>

#include <map>

namespace kinosteer::harness
{
    namespace og = ompl::geometric;
    namespace oc = ompl::control;
    namespace ob = ompl::base;

    const char *toString(ConnectionMode m) { return m == ConnectionMode::Sampled ? "sampled" : "analytical"; }

    namespace
    {
        template <class P>
        std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)> geo()
        {
            return [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
        }
        using ControlFactory = std::function<ob::PlannerPtr(const oc::SpaceInformationPtr &, const PlannerContext &)>;

        template <class P>
        ControlFactory ctl()
        {
            return [](const oc::SpaceInformationPtr &si, const PlannerContext &) { return std::make_shared<P>(si); };
        }

        /// A grid over the workspace x, y; a full state in a cell keeps the sampled heading
        /// (and whatever else the system's state holds beyond the pose).
        class WorkspaceGrid : public oc::GridDecomposition
        {
        public:
            WorkspaceGrid(const PlannerContext &ctx)
              : GridDecomposition(kSyclopGridCells, 2, bounds(ctx.workspace)), ctx_(ctx)
            {
            }
            void project(const ob::State *s, std::vector<double> &coord) const override
            {
                const Pose2 p = ctx_.pose(s);
                coord.assign({p.x, p.y});
            }
            void sampleFullState(const ob::StateSamplerPtr &sampler, const std::vector<double> &coord,
                                 ob::State *s) const override
            {
                sampler->sampleUniform(s);
                const Pose2 p = ctx_.pose(s);
                ctx_.setPose(s, Pose2{coord[0], coord[1], p.theta});
            }

        private:
            static ob::RealVectorBounds bounds(const std::array<double, 4> &w)
            {
                ob::RealVectorBounds b(2);
                b.setLow(0, w[0]);
                b.setLow(1, w[1]);
                b.setHigh(0, w[2]);
                b.setHigh(1, w[3]);
                return b;
            }
            PlannerContext ctx_;
        };

        template <class P>
        ControlFactory syclop()
        {
            return [](const oc::SpaceInformationPtr &si, const PlannerContext &ctx) {
                return std::make_shared<P>(si, std::make_shared<WorkspaceGrid>(ctx));
            };
        }

        struct Entry
        {
            std::string omplName;
            std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)> geometric;
            ControlFactory control;
            bool controlSteers;  // the control planner extends through a DirectedControlSampler
            bool needsSymmetry;
        };

        const std::map<std::string, Entry> &catalogue()
        {
            static const std::map<std::string, Entry> c = {
                {"rrt", {"RRT", geo<og::RRT>(), ctl<oc::RRT>(), true, false}},
                {"est", {"EST", geo<og::EST>(), ctl<oc::EST>(), true, false}},
                {"pdst", {"PDST", nullptr, ctl<oc::PDST>(), true, false}},
                {"kpiece", {"KPIECE1", geo<og::KPIECE1>(), ctl<oc::KPIECE1>(), false, false}},
                {"sst", {"SST", geo<og::SST>(), ctl<oc::SST>(), false, false}},
                {"sycloprrt", {"SyclopRRT", nullptr, syclop<oc::SyclopRRT>(), true, false}},
                {"syclopest", {"SyclopEST", nullptr, syclop<oc::SyclopEST>(), false, false}},
                {"rrtstar", {"RRTstar", geo<og::RRTstar>(), nullptr, false, false}},
                {"prmstar", {"PRMstar", geo<og::PRMstar>(), nullptr, false, true}},
                {"bitstar", {"BITstar", geo<og::BITstar>(), nullptr, false, true}},
                {"prm", {"PRM", geo<og::PRM>(), nullptr, false, true}},
                {"sbl", {"SBL", geo<og::SBL>(), nullptr, false, true}},
                {"bkpiece", {"BKPIECE1", geo<og::BKPIECE1>(), nullptr, false, true}},
                {"lbkpiece", {"LBKPIECE1", geo<og::LBKPIECE1>(), nullptr, false, true}},
                {"rrtconnect", {"RRTConnect", geo<og::RRTConnect>(), nullptr, false, true}},
            };
            return c;
        }
    }  // namespace

    std::vector<PlannerVariant> plannerVariants(const std::string &configName, ConnectionMode mode)
    {
        std::vector<PlannerVariant> out;
        auto it = catalogue().find(configName);
        if (it == catalogue().end())
            return out;
        const Entry &e = it->second;
        if (mode == ConnectionMode::Sampled)
        {
            if (e.control)
                out.push_back({configName, "control_" + e.omplName + "[sampled]", mode, false, false, false, nullptr,
                               e.control});
        }
        else
        {
            if (e.geometric)
                out.push_back({configName, "geometric_" + e.omplName + "[analytical]", mode, true, false,
                               e.needsSymmetry, e.geometric, nullptr});
            if (e.control && e.controlSteers)
                out.push_back({configName, "control_" + e.omplName + "[steered]", mode, false, true, false, nullptr,
                               e.control});
        }
        return out;
    }

    std::vector<std::string> knownPlanners()
    {
        std::vector<std::string> out;
        for (const auto &kv : catalogue())
            out.push_back(kv.first);
        return out;
    }
}  // namespace kinosteer::harness
