// SPDX-License-Identifier: BSD-3-Clause
#include "harness/Planners.h"

#include <cctype>

#include "harness/IniConfig.h"

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/planners/syclop/GridDecomposition.h>
#include <ompl/control/planners/syclop/SyclopEST.h>
#include <ompl/control/planners/syclop/SyclopRRT.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <type_traits>

#include "kinosteer/ompl/SteeringNearestNeighbors.h"

namespace kinosteer::harness
{
    namespace og = ompl::geometric;
    namespace oc = ompl::control;
    namespace ob = ompl::base;

    const char *toString(ConnectionMode m) { return m == ConnectionMode::Sampled ? "sampled" : "analytical"; }

    namespace
    {
        using GeometricFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)>;
        using ControlFactory = std::function<ob::PlannerPtr(const oc::SpaceInformationPtr &, const PlannerContext &)>;

        template <class P>
        GeometricFactory geo()
        {
            return [](const ob::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
        }

        template <class P>
        ControlFactory ctl()
        {
            return [](const oc::SpaceInformationPtr &si, const PlannerContext &) { return std::make_shared<P>(si); };
        }

        /// The element type of a NearestNeighbors<T>.
        template <class NN>
        struct NeighborElement;
        template <class T>
        struct NeighborElement<ompl::NearestNeighbors<T>>
        {
            using type = T;
        };

        /// What the log records of a planner's nearest-neighbour structure.
        template <class T>
        std::string neighborStructureName(const ompl::NearestNeighbors<T> *nn)
        {
            if (dynamic_cast<const SteeringNearestNeighbors<T> *>(nn) != nullptr)
                return "steering";
            if (dynamic_cast<const ompl::NearestNeighborsGNATNoThreadSafety<T> *>(nn) != nullptr)
                return "ompl:GNATNoThreadSafety";
            if (dynamic_cast<const ompl::NearestNeighborsGNAT<T> *>(nn) != nullptr)
                return "ompl:GNAT";
            if (dynamic_cast<const ompl::NearestNeighborsSqrtApprox<T> *>(nn) != nullptr)
                return "ompl:SqrtApprox";
            if (dynamic_cast<const ompl::NearestNeighborsLinear<T> *>(nn) != nullptr)
                return "ompl:Linear";
            return "ompl:other";
        }

        /// Planner P (one whose nearest neighbours live in its protected `nn_`) with
        /// kinosteer::SteeringNearestNeighbors as its default structure on spaces with a
        /// steering bound (OMPL's own default elsewhere), and the planner parameter
        /// `nearest_neighbors`: `steering` (default) or `ompl` (OMPL's default structure,
        /// GNAT on metric spaces, the approximate SqrtApprox otherwise). After setup the
        /// parameter reads the structure in use — `steering`, `ompl:GNATNoThreadSafety`,
        /// `ompl:SqrtApprox`, … —, which is what the log records.
        template <class P>
        class WithSteeringNeighbors : public P
        {
        public:
            explicit WithSteeringNeighbors(const ob::SpaceInformationPtr &si) : P(si)
            {
                this->params().template declareParam<std::string>(
                    "nearest_neighbors", [this](const std::string &v) { choose(v); }, [this] { return current(); });
            }

            void setup() override
            {
                using Element = typename NeighborElement<typename std::decay_t<decltype(this->nn_)>::element_type>::type;
                if (!this->nn_ && ours_ && SteeringNeighborBound::of(*this->si_->getStateSpace()).valid)
                {
                    auto nn = std::make_shared<SteeringNearestNeighbors<Element>>(this->si_->getStateSpace());
                    if constexpr (std::is_same_v<Element, og::PRM::Vertex>)
                    {
                        nn->setStateFunction([this](const Element &v) {
                            return static_cast<const ob::State *>(this->stateProperty_[v]);
                        });
                        // OMPL 1.5.2's PRM::setup() sets the distance function only on the
                        // structure it creates itself.
                        nn->setDistanceFunction(
                            [this](const Element &a, const Element &b) { return this->distanceFunction(a, b); });
                    }
                    this->nn_ = nn;
                }
                P::setup();
            }

        private:
            void choose(const std::string &v)
            {
                if (v == "steering")
                    ours_ = true;
                else if (v == "ompl" || v.rfind("ompl:", 0) == 0)
                {
                    ours_ = false;
                    if (this->nn_ && neighborStructureName(this->nn_.get()) == "steering")
                        this->nn_.reset();
                }
                else
                    throw std::invalid_argument("nearest_neighbors = '" + v + "': expected steering or ompl");
            }

            std::string current() const
            {
                if (this->nn_)
                    return neighborStructureName(this->nn_.get());
                return ours_ ? "steering" : "ompl";
            }

            bool ours_{true};
        };

        /// geo<P>() with Kinosteer's nearest neighbours (WithSteeringNeighbors).
        template <class P>
        GeometricFactory geoNN()
        {
            return [](const ob::SpaceInformationPtr &si) { return std::make_shared<WithSteeringNeighbors<P>>(si); };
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
            /// A uniform state with its position moved into the cell: everything else the
            /// state holds (heading, velocity) stays as sampled. Real-vector states (the double
            /// integrator: position first) are written directly, since a pose has no velocity.
            void sampleFullState(const ob::StateSamplerPtr &sampler, const std::vector<double> &coord,
                                 ob::State *s) const override
            {
                sampler->sampleUniform(s);
                if (ctx_.realVectorState)
                {
                    double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
                    v[0] = coord[0];
                    v[1] = coord[1];
                    return;
                }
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
            GeometricFactory geometric;
            ControlFactory control;
            bool controlSteers;  ///< the control planner extends through a DirectedControlSampler
            PlannerNeeds needs;  ///< of the geometric planner (the control planners need nothing)
            bool omplApp;        ///< a name OMPL.app's ompl_benchmark accepts
            const char *defect = "";  ///< a known defect of the planner in OMPL 1.5.2, measured
        };

        constexpr PlannerNeeds kNone{};
        constexpr PlannerNeeds kSymmetric{true, false, false};
        constexpr PlannerNeeds kSymmetricMetric{true, true, false};
        constexpr PlannerNeeds kMetric{false, true, false};
        constexpr PlannerNeeds kInformed{false, false, true};
        constexpr PlannerNeeds kSymmetricInformed{true, false, true};

        const std::map<std::string, Entry> &catalogue()
        {
            // Needs, from the planners' sources (OMPL 1.5.2): undirected roadmaps (PRM, LazyPRM,
            // SPARS, SPARStwo: boost::undirectedS graphs; LazyLBTRRT's and LBTRRT's lower-bound
            // graphs), two trees joined in the middle (RRTConnect, BiEST, SBL, BKPIECE1,
            // LBKPIECE1, BiTRRT, BFMT*), neighbourhoods reused in both directions (FMT*, BIT*,
            // ABIT*, AIT*'s reverse search), AnytimePathShortening's default RRTConnect
            // instances and undirected path hybridization. RRT*, RRTXstatic and RRT# compute
            // both directions' costs when the space says it is asymmetric. LBT-RRT's
            // approximation bound and SPARS's spanner use the triangle inequality; STRIDE
            // prunes a GNAT with it.
            static const std::map<std::string, Entry> c = {
                {"rrt", {"RRT", geoNN<og::RRT>(), ctl<oc::RRT>(), true, kNone, true}},
                {"est", {"EST", geo<og::EST>(), ctl<oc::EST>(), true, kNone, true}},
                {"pdst", {"PDST", geo<og::PDST>(), ctl<oc::PDST>(), true, kNone, true}},
                {"kpiece", {"KPIECE1", geo<og::KPIECE1>(), ctl<oc::KPIECE1>(), false, kNone, true}},
                {"sst", {"SST", geoNN<og::SST>(), ctl<oc::SST>(), false, kNone, true}},
                {"sycloprrt", {"SyclopRRT", nullptr, syclop<oc::SyclopRRT>(), true, kNone, true}},
                {"syclopest", {"SyclopEST", nullptr, syclop<oc::SyclopEST>(), false, kNone, true}},
                {"rrtconnect", {"RRTConnect", geo<og::RRTConnect>(), nullptr, false, kSymmetric, true}},
                {"lazyrrt", {"LazyRRT", geoNN<og::LazyRRT>(), nullptr, false, kNone, true}},
                {"rrtstar", {"RRTstar", geoNN<og::RRTstar>(), nullptr, false, kNone, true}},
                {"lbtrrt", {"LBTRRT", geoNN<og::LBTRRT>(), nullptr, false, kSymmetricMetric, true}},
                {"lazylbtrrt",
                 {"LazyLBTRRT", geo<og::LazyLBTRRT>(), nullptr, false, kSymmetricMetric, true,
                  "OMPL 1.5.2's LazyLBTRRT aborts on an assertion of LPAstarOnGraph::removeEdge in about 2 of 5 "
                  "runs, on OMPL's own SE2StateSpace too (20 seeded 0.5 s runs around a wall: 8 aborted); the "
                  "harness records those runs as crashed"}},
                {"trrt", {"TRRT", geo<og::TRRT>(), nullptr, false, kNone, true}},
                {"rrtxstatic", {"RRTXstatic", geoNN<og::RRTXstatic>(), nullptr, false, kNone, true}},
                {"bitstar", {"BITstar", geo<og::BITstar>(), nullptr, false, kSymmetricInformed, true}},
                {"abitstar", {"ABITstar", geo<og::ABITstar>(), nullptr, false, kSymmetricInformed, true}},
                {"aitstar", {"AITstar", geo<og::AITstar>(), nullptr, false, kSymmetricInformed, true}},
                {"biest", {"BiEST", geo<og::BiEST>(), nullptr, false, kSymmetric, true}},
                {"projest", {"ProjEST", geo<og::ProjEST>(), nullptr, false, kNone, true}},
                {"sbl", {"SBL", geo<og::SBL>(), nullptr, false, kSymmetric, true}},
                {"bkpiece", {"BKPIECE1", geo<og::BKPIECE1>(), nullptr, false, kSymmetric, true}},
                {"lbkpiece", {"LBKPIECE1", geo<og::LBKPIECE1>(), nullptr, false, kSymmetric, true}},
                {"prm", {"PRM", geoNN<og::PRM>(), nullptr, false, kSymmetric, true}},
                {"lazyprm", {"LazyPRM", geo<og::LazyPRM>(), nullptr, false, kSymmetric, true}},
                {"prmstar", {"PRMstar", geoNN<og::PRMstar>(), nullptr, false, kSymmetric, true}},
                {"lazyprmstar", {"LazyPRMstar", geo<og::LazyPRMstar>(), nullptr, false, kSymmetric, true}},
                {"spars", {"SPARS", geo<og::SPARS>(), nullptr, false, kSymmetricMetric, true}},
                {"spars2", {"SPARStwo", geo<og::SPARStwo>(), nullptr, false, kSymmetricMetric, true}},
                {"stride", {"STRIDE", geo<og::STRIDE>(), nullptr, false, kMetric, true}},
                {"fmt", {"FMT", geo<og::FMT>(), nullptr, false, kSymmetric, true}},
                {"bfmt", {"BFMT", geo<og::BFMT>(), nullptr, false, kSymmetric, true}},
                {"anytimepathshortening",
                 {"APS", geo<og::AnytimePathShortening>(), nullptr, false, kSymmetric, true}},
                {"cforest", {"CForest", geo<og::CForest>(), nullptr, false, kNone, true}},
                {"informedrrtstar", {"InformedRRTstar", geoNN<og::InformedRRTstar>(), nullptr, false, kInformed, false}},
                {"sorrtstar", {"SORRTstar", geoNN<og::SORRTstar>(), nullptr, false, kInformed, false}},
                {"rrtsharp", {"RRT#", geoNN<og::RRTsharp>(), nullptr, false, kNone, false}},
                {"bitrrt", {"BiTRRT", geo<og::BiTRRT>(), nullptr, false, kSymmetric, false}},
            };
            return c;
        }
    }  // namespace

    std::string variantLabel(const PlannerVariant &v, const std::string &name)
    {
        if (v.geometric)
            return "geometric_" + name + "[analytical]";
        return "control_" + name + (v.steered ? "[steered]" : "[sampled]");
    }

    std::vector<PlannerVariant> plannerVariants(const std::string &configName, ConnectionMode mode)
    {
        std::vector<PlannerVariant> out;
        auto it = catalogue().find(configName);
        if (it == catalogue().end())
            return out;
        const Entry &e = it->second;
        auto add = [&](bool geometric, bool steered) {
            PlannerVariant v{configName, e.omplName, "", mode, geometric, steered, geometric ? e.needs : kNone,
                             geometric ? e.defect : "", geometric ? e.geometric : nullptr,
                             geometric ? nullptr : e.control};
            v.label = variantLabel(v, e.omplName);
            out.push_back(std::move(v));
        };
        if (mode == ConnectionMode::Sampled)
        {
            if (e.control)
                add(false, false);
        }
        else
        {
            if (e.geometric)
                add(true, false);
            if (e.control && e.controlSteers)
                add(false, true);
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

    std::string nearestPlanner(const std::string &word)
    {
        auto lower = [](std::string t) {
            std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
            return t;
        };
        std::string best;
        std::size_t bestDistance = 0;
        for (const auto &[name, e] : catalogue())
        {
            if (lower(e.omplName) == lower(word))
                return name;
            const std::size_t d = editDistance(lower(word), name);
            if (best.empty() || d < bestDistance)
            {
                best = name;
                bestDistance = d;
            }
        }
        return best;
    }

    const std::vector<std::string> &omplAppPlanners()
    {
        static const std::vector<std::string> names = [] {
            std::vector<std::string> out;
            for (const auto &kv : catalogue())
                if (kv.second.omplApp)
                    out.push_back(kv.first);
            return out;
        }();
        return names;
    }

    std::string refusalReason(const PlannerVariant &v, bool symmetric, bool metric,
                              const std::string &informedUnsupported)
    {
        if (v.needs.symmetric && !symmetric)
            return v.configName + " needs a symmetric distance and this system's is asymmetric";
        if (v.needs.metric && !metric)
            return v.configName + " relies on the triangle inequality, which this system's distance does not satisfy";
        if (v.needs.informed && !informedUnsupported.empty())
            return v.configName + " samples an informed set, and informed sampling is not admissible here: " +
                   informedUnsupported;
        return "";
    }
}  // namespace kinosteer::harness
