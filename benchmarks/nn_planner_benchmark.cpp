// SPDX-License-Identifier: BSD-3-Clause
// Issue 15 part 2: what exact steering-aware nearest neighbours give the planners, side by
// side in one run. RRT*, PRM*, RRT and BIT* plan on the parking lot of configs/default.cfg and
// on OMPL.app's Maze (Maze_kcar.cfg: the kinematic car's ρ = √3 m), with OMPL's own
// DiscreteMotionValidator and a plain validity checker (DropInRrtStar.h), in three variants:
//   ompl+ompl    OMPL's DubinsStateSpace / ReedsSheppStateSpace, OMPL's default NN
//                (GNAT on the metric Reeds–Shepp space, the approximate SqrtApprox on Dubins)
//   ours+ompl    Kinosteer's space, OMPL's default NN (RRT* only: separates the two effects)
//   ours+ours    Kinosteer's space, kinosteer::SteeringNearestNeighbors
// (BIT* in OMPL 1.5.2 accepts no custom structure: its ours+ours is Kinosteer's space with
// BIT*'s own; PRM* and BIT* need a symmetric distance and run on Reeds–Shepp only.)
// Each run plans for the longest time and samples the iterations (RRT*, BIT*: iterations;
// RRT: tree states; PRM*: milestones) and the best cost at every time asked for; the
// nearest-neighbour calls are timed (their share of the planner's time is reported).
// Prints medians and the ratios ours+ours / ompl+ompl.
//
//   nn_planner_benchmark [--parking configs/default.cfg] [--maze DIR/Maze_kcar.cfg]
//                        [--runs 5] [--times 1,5] [--seed 7] [--planners rrtstar,prmstar,rrt,bitstar]
//                        [--worlds parking,maze] [--cars dubins,reeds_shepp]
//                        [--variants ompl+ompl,ours+ompl,ours+ours]  (ratios are to the first listed)

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <stdexcept>
#include <unistd.h>
#include <sys/wait.h>

#include "DropInRrtStar.h"
#include "detail/Statistics.h"
#include "kinosteer/ompl/SteeringNearestNeighbors.h"

using namespace kinosteer;
using namespace kinosteer::dropin;

namespace
{
    using Clock = std::chrono::steady_clock;

    /// Forwards every call to @p inner and adds the time spent to a shared counter (ns).
    template <class T>
    class TimedNeighbors : public ompl::NearestNeighbors<T>
    {
    public:
        TimedNeighbors(std::shared_ptr<ompl::NearestNeighbors<T>> inner, std::atomic<long long> *ns)
          : inner_(std::move(inner)), ns_(ns)
        {
        }
        void setDistanceFunction(const typename ompl::NearestNeighbors<T>::DistanceFunction &d) override
        {
            ompl::NearestNeighbors<T>::setDistanceFunction(d);
            inner_->setDistanceFunction(d);
        }
        bool reportsSortedResults() const override { return inner_->reportsSortedResults(); }
        void clear() override { inner_->clear(); }
        void add(const T &d) override { timed([&] { inner_->add(d); }); }
        void add(const std::vector<T> &d) override { timed([&] { inner_->add(d); }); }
        bool remove(const T &d) override
        {
            bool r = false;
            timed([&] { r = inner_->remove(d); });
            return r;
        }
        /// Queries so far (nearest, nearestK, nearestR).
        std::uint64_t queries() const { return queries_.load(); }
        /// Exact distance evaluations of the queries, when the inner structure counts them (else −1).
        double evaluations() const
        {
            if (const auto *s = dynamic_cast<const SteeringNearestNeighbors<T> *>(inner_.get()))
                return static_cast<double>(s->distanceEvaluations());
            return -1.0;
        }
        T nearest(const T &d) const override
        {
            T r{};
            const double e0 = evaluations();
            timed([&] { r = inner_->nearest(d); });
            nearestSolves_ += evaluations() - e0;
            ++nearestCalls_;
            return r;
        }
        void nearestK(const T &d, std::size_t k, std::vector<T> &n) const override
        {
            const double e0 = evaluations();
            timed([&] { inner_->nearestK(d, k, n); });
            nearestKSolves_ += evaluations() - e0;
            ++nearestKCalls_;
            kSum_ += static_cast<double>(k);
        }
        /// Exact solves per nearest() and per nearestK() call, and the mean k (ours only).
        /// NaN when there was no such call.
        double solvesPerNearest() const { return nearestCalls_ > 0 ? nearestSolves_ / nearestCalls_ : kNan; }
        double solvesPerNearestK() const { return nearestKCalls_ > 0 ? nearestKSolves_ / nearestKCalls_ : kNan; }
        double meanK() const { return nearestKCalls_ > 0 ? kSum_ / nearestKCalls_ : kNan; }
        void nearestR(const T &d, double r, std::vector<T> &n) const override
        {
            timed([&] { inner_->nearestR(d, r, n); });
        }
        std::size_t size() const override { return inner_->size(); }
        void list(std::vector<T> &d) const override { inner_->list(d); }

    private:
        template <class F>
        void timed(F &&f) const
        {
            queries_.fetch_add(1, std::memory_order_relaxed);
            const auto t0 = Clock::now();
            f();
            ns_->fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count(),
                           std::memory_order_relaxed);
        }
        std::shared_ptr<ompl::NearestNeighbors<T>> inner_;
        std::atomic<long long> *ns_;
        mutable std::atomic<std::uint64_t> queries_{0};
        static constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
        // Planners query from one thread; these are diagnostics only.
        mutable double nearestSolves_{0}, nearestKSolves_{0}, nearestCalls_{0}, nearestKCalls_{0}, kSum_{0};
    };

    /// The element type of a NearestNeighbors<T>.
    template <class NN>
    struct NeighborElement;
    template <class T>
    struct NeighborElement<ompl::NearestNeighbors<T>>
    {
        using type = T;
    };

    /// Planner P with its `nn_` timed, holding SteeringNearestNeighbors (@p ours) or OMPL's default.
    template <class P>
    class Instrumented : public P
    {
    public:
        Instrumented(const ompl::base::SpaceInformationPtr &si, bool ours) : P(si), ours_(ours) {}
        void setup() override
        {
            if (!this->nn_)
            {
                using NN = typename std::decay_t<decltype(this->nn_)>::element_type;
                using Element = typename NeighborElement<NN>::type;
                std::shared_ptr<NN> inner;
                if (ours_)
                    inner = makeOurs<Element>();
                else
                    inner.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Element>(this));
                this->nn_ = std::make_shared<TimedNeighbors<Element>>(inner, &nnNanoseconds);
                // OMPL 1.5.2's PRM::setup() sets the distance function only on a structure it creates.
                if constexpr (std::is_same_v<Element, ompl::geometric::PRM::Vertex>)
                    this->nn_->setDistanceFunction(
                        [this](const Element &a, const Element &b) { return this->distanceFunction(a, b); });
            }
            P::setup();
        }
        std::atomic<long long> nnNanoseconds{0};
        /// Exact solves of SteeringNearestNeighbors per nearest() call, per nearestK() call, and
        /// the mean k of nearestK() (NaN for OMPL's structures).
        std::array<double, 3> solves() const
        {
            using NN = typename std::decay_t<decltype(this->nn_)>::element_type;
            using E = typename NeighborElement<NN>::type;
            const double nan = std::numeric_limits<double>::quiet_NaN();
            const auto *t = dynamic_cast<const TimedNeighbors<E> *>(this->nn_.get());
            if (t == nullptr || t->evaluations() < 0.0 || t->queries() == 0)
                return {nan, nan, nan};
            return {t->solvesPerNearest(), t->solvesPerNearestK(), t->meanK()};
        }
        /// Elements in the structure (RRT's tree size).
        double treeSize() const { return this->nn_ ? static_cast<double>(this->nn_->size()) : 0.0; }

    private:
        template <class E>
        std::shared_ptr<ompl::NearestNeighbors<E>> makeOurs()
        {
            auto nn = std::make_shared<SteeringNearestNeighbors<E>>(this->si_->getStateSpace());
            if constexpr (std::is_same_v<E, ompl::geometric::PRM::Vertex>)
                nn->setStateFunction([this](const E &v) { return static_cast<const ompl::base::State *>(this->stateProperty_[v]); });
            return nn;
        }
        bool ours_;
    };

    /// Solves per call, one decimal.
    std::string formatSolves(double solves)
    {
        char b[32];
        std::snprintf(b, sizeof b, "%.1f", solves);
        return b;
    }

    /// "S (k)": solves per nearestK call and the mean k.
    std::string formatSolvesK(double solves, double k)
    {
        char b[48];
        std::snprintf(b, sizeof b, "%.1f (%.0f)", solves, k);
        return b;
    }

    /// Medians over the finite values (a run without a solution has no cost).
    double median(const std::vector<double> &v) { return kinosteer::detail::finiteMedian(v); }

    enum class NnVariant
    {
        OmplOmpl,
        OursOmpl,
        OursOurs
    };
    const char *name(NnVariant v)
    {
        return v == NnVariant::OmplOmpl ? "ompl+ompl" : v == NnVariant::OursOmpl ? "ours+ompl" : "ours+ours";
    }

    struct Sample
    {
        double iterations{0};
        double cost{std::numeric_limits<double>::infinity()};
    };
    struct RunResult
    {
        std::vector<Sample> at;  ///< one per time
        double nnShare{0};       ///< NN time / planning time
        bool solvedExactly{false};
        /// Ours only: exact solves per nearest() and per nearestK() call, and nearestK's mean k.
        std::array<double, 3> solves{{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::quiet_NaN()}};
        /// States in the planner's structure when it stopped (RRT, RRT*: the tree; PRM*: the
        /// roadmap; NaN for BIT*): with an approximate structure fewer samples become states.
        double states{std::numeric_limits<double>::quiet_NaN()};
        /// The run's process ended abnormally (Debian's OMPL aborts on its own Dubins
        /// assertions); it counts as unsolved with no iterations.
        bool crashed{false};
    };

    /// One seeded run: samples at every time of @p times (ascending), stops at the last.
    RunResult runInProcess(const ParkingLot &lot, bool parking, Car car, const std::string &planner, NnVariant variant,
                  std::uint32_t seed, const std::vector<double> &times)
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;
        const auto level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(seed);
        ompl::msg::setLogLevel(level);
        const bool oursSpace = variant != NnVariant::OmplOmpl;
        const bool oursNN = variant == NnVariant::OursOurs;
        const ob::StateSpacePtr space = makeCarSpace(lot, car, oursSpace);
        og::SimpleSetup ss(space);
        const ob::SpaceInformationPtr &si = ss.getSpaceInformation();
        ss.setStateValidityChecker(std::make_shared<UserValidityChecker>(si, lot.checker, parking ? kUserMargin : 0.0));
        si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
        ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
        start->setXY(lot.problem.start.x, lot.problem.start.y);
        start->setYaw(lot.problem.start.theta);
        const Pose2 g = car == Car::Dubins && parking ? dubinsGoal(lot) : lot.problem.goal;
        goal->setXY(g.x, g.y);
        goal->setYaw(g.theta);
        ss.setStartAndGoalStates(start, goal, lot.goalTolerance);
        ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

        std::function<double()> iterations;
        std::function<double()> states = [] { return std::numeric_limits<double>::quiet_NaN(); };
        std::function<std::array<double, 3>()> solves = [] {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            return std::array<double, 3>{{nan, nan, nan}};
        };
        std::atomic<long long> *nnNs = nullptr;
        ob::PlannerPtr p;
        if (planner == "rrtstar")
        {
            auto q = std::make_shared<Instrumented<og::RRTstar>>(si, oursNN);
            solves = [q] { return q->solves(); };
            states = [q] { return q->treeSize(); };
            iterations = [q] { return static_cast<double>(q->numIterations()); };
            nnNs = &q->nnNanoseconds;
            p = q;
        }
        else if (planner == "rrt")
        {
            auto q = std::make_shared<Instrumented<og::RRT>>(si, oursNN);
            solves = [q] { return q->solves(); };
            // RRT has no iteration counter: its tree size (states added).
            iterations = [q] { return q->treeSize(); };
            states = [q] { return q->treeSize(); };
            nnNs = &q->nnNanoseconds;
            p = q;
        }
        else if (planner == "prmstar")
        {
            auto q = std::make_shared<Instrumented<og::PRMstar>>(si, oursNN);
            solves = [q] { return q->solves(); };
            iterations = [q] { return static_cast<double>(q->milestoneCount()); };
            states = [q] { return static_cast<double>(q->milestoneCount()); };
            nnNs = &q->nnNanoseconds;
            p = q;
        }
        else
        {
            auto q = std::make_shared<og::BITstar>(si);
            iterations = [q] { return static_cast<double>(q->numIterations()); };
            p = q;
        }
        ss.setPlanner(p);
        ss.setup();
        RunResult r;
        r.at.resize(times.size());
        std::atomic<bool> done{false};
        const auto t0 = Clock::now();
        std::thread sampler([&] {
            for (std::size_t i = 0; i < times.size(); ++i)
            {
                while (!done && std::chrono::duration<double>(Clock::now() - t0).count() < times[i])
                    std::this_thread::sleep_for(std::chrono::milliseconds(2));
                r.at[i].iterations = iterations();
                // The planner's own "best cost" progress property where it has one (read while
                // it plans, as OMPL's Benchmark does); else (RRT, which stops at its first
                // solution) the solution once solve() has returned.
                bool found = false;
                for (const auto &[key, get] : p->getPlannerProgressProperties())
                    if (key.rfind("best cost", 0) == 0)
                    {
                        const double c = std::strtod(get().c_str(), nullptr);
                        r.at[i].cost = std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
                        found = true;
                    }
                const auto pdef = ss.getProblemDefinition();
                if (!found && done && pdef->hasExactSolution())
                    r.at[i].cost = pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value();
            }
        });
        const ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(times.back()));
        const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
        done = true;
        r.solvedExactly = status == ob::PlannerStatus::EXACT_SOLUTION;
        sampler.join();
        r.solves = solves();
        r.states = states();
        if (nnNs != nullptr)
            r.nnShare = static_cast<double>(nnNs->load()) * 1e-9 / elapsed;
        return r;
    }
    /// runInProcess() in a child process, whose result comes back through a pipe: an abort
    /// inside OMPL ends that run only (recorded as crashed).
    RunResult run(const ParkingLot &lot, bool parking, Car car, const std::string &planner, NnVariant variant,
                  std::uint32_t seed, const std::vector<double> &times)
    {
        // The result as doubles: per time (iterations, cost), then share, solved, 3 solve
        // figures, states.
        const std::size_t n = 2 * times.size() + 6;
        int fds[2];
        if (pipe(fds) != 0)
            throw std::runtime_error("nn_planner_benchmark: pipe failed");
        std::fflush(stdout);
        const pid_t pid = fork();
        if (pid < 0)
            throw std::runtime_error("nn_planner_benchmark: fork failed");
        if (pid == 0)
        {
            close(fds[0]);
            const RunResult r = runInProcess(lot, parking, car, planner, variant, seed, times);
            std::vector<double> out;
            for (const Sample &a : r.at)
            {
                out.push_back(a.iterations);
                out.push_back(a.cost);
            }
            out.push_back(r.nnShare);
            out.push_back(r.solvedExactly ? 1.0 : 0.0);
            out.insert(out.end(), r.solves.begin(), r.solves.end());
            out.push_back(r.states);
            const char *p = reinterpret_cast<const char *>(out.data());
            std::size_t left = out.size() * sizeof(double);
            while (left > 0)
            {
                const ssize_t w = write(fds[1], p, left);
                if (w <= 0)
                    _exit(3);
                p += w;
                left -= static_cast<std::size_t>(w);
            }
            _exit(0);
        }
        close(fds[1]);
        std::vector<double> in(n, 0.0);
        char *p = reinterpret_cast<char *>(in.data());
        std::size_t got = 0;
        while (got < n * sizeof(double))
        {
            const ssize_t r = read(fds[0], p + got, n * sizeof(double) - got);
            if (r <= 0)
                break;
            got += static_cast<std::size_t>(r);
        }
        close(fds[0]);
        int status = 0;
        waitpid(pid, &status, 0);
        RunResult r;
        r.at.resize(times.size());
        if (got != n * sizeof(double) || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        {
            // Left out of the iteration medians, counted as unsolved.
            r.crashed = true;
            for (Sample &a : r.at)
                a.iterations = std::numeric_limits<double>::quiet_NaN();
            r.nnShare = std::numeric_limits<double>::quiet_NaN();
            return r;
        }
        for (std::size_t i = 0; i < times.size(); ++i)
        {
            r.at[i].iterations = in[2 * i];
            r.at[i].cost = in[2 * i + 1];
        }
        r.nnShare = in[2 * times.size()];
        r.solvedExactly = in[2 * times.size() + 1] != 0.0;
        for (std::size_t j = 0; j < 3; ++j)
            r.solves[j] = in[2 * times.size() + 2 + j];
        r.states = in[2 * times.size() + 5];
        return r;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string src = ".";
    if (const char *s = std::getenv("KINOSTEER_SOURCE_DIR"))
        src = s;
    std::string parkingConfig = src + "/configs/default.cfg";
    std::string mazeConfig = src + "/../shared/data/omplapp/Maze_kcar.cfg";
    int runs = 5;
    unsigned int seed = 7;
    std::vector<double> times{1.0, 5.0};
    auto split = [](const std::string &v) {
        std::vector<std::string> out;
        std::stringstream ss(v);
        std::string item;
        while (std::getline(ss, item, ','))
            out.push_back(item);
        return out;
    };
    std::vector<std::string> planners{"rrtstar", "prmstar", "rrt", "bitstar"}, worlds{"parking", "maze"},
        cars{"reeds_shepp", "dubins"}, variantNames{"ompl+ompl", "ours+ompl", "ours+ours"};
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--parking")
            parkingConfig = value;
        else if (key == "--maze")
            mazeConfig = value;
        else if (key == "--runs")
            runs = std::stoi(value);
        else if (key == "--seed")
            seed = static_cast<unsigned int>(std::stoul(value));
        else if (key == "--planners")
            planners = split(value);
        else if (key == "--worlds")
            worlds = split(value);
        else if (key == "--cars")
            cars = split(value);
        else if (key == "--variants")
            variantNames = split(value);
        else if (key == "--times")
        {
            times.clear();
            for (const auto &t : split(value))
                times.push_back(std::stod(t));
        }
        else
        {
            std::cerr << "unknown option " << key << "\n";
            return 2;
        }
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // RRT* warns about the asymmetric Dubins distance
    std::printf("| world | car | planner | variant | t (s) | median iterations | ratio | median cost | cost ratio | "
                "solved | NN share | solves/nearest | solves/nearestK (k) | states (end) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string &world : worlds)
    {
        const bool parking = world == "parking";
        ParkingLot lot = loadParkingLot(parking ? parkingConfig : mazeConfig);
        if (!parking && lot.problem.keys.find("turningradius") == lot.problem.keys.end())
            lot.turningRadius = std::sqrt(3.0);  // OMPL.app's kinematic car (README: control = kinematic_car)
        for (const std::string &carName : cars)
        {
            const Car car = carName == "dubins" ? Car::Dubins : Car::ReedsShepp;
            for (const std::string &planner : planners)
            {
                if (car == Car::Dubins && (planner == "prmstar" || planner == "bitstar"))
                    continue;  // they need a symmetric distance
                std::vector<NnVariant> variants;
                for (NnVariant v : {NnVariant::OmplOmpl, NnVariant::OursOmpl, NnVariant::OursOurs})
                    if (std::find(variantNames.begin(), variantNames.end(), name(v)) != variantNames.end() &&
                        (v != NnVariant::OursOmpl || planner == "rrtstar"))
                        variants.push_back(v);
                if (variants.empty())
                    continue;
                std::map<NnVariant, std::vector<RunResult>> results;
                for (int k = 0; k < runs; ++k)
                    for (NnVariant v : variants)
                        results[v].push_back(run(lot, parking, car, planner, v, seed + static_cast<unsigned>(k), times));
                for (std::size_t t = 0; t < times.size(); ++t)
                {
                    double baseIt = 0, baseCost = 0;
                    for (NnVariant v : variants)
                    {
                        std::vector<double> it, cost, share, solves1, solvesK, meanK, states;
                        int solved = 0, crashed = 0;
                        for (const RunResult &r : results[v])
                        {
                            it.push_back(r.at[t].iterations);
                            cost.push_back(r.at[t].cost);
                            share.push_back(r.nnShare);
                            solves1.push_back(r.solves[0]);
                            solvesK.push_back(r.solves[1]);
                            meanK.push_back(r.solves[2]);
                            states.push_back(r.states);
                            solved += std::isfinite(r.at[t].cost) ? 1 : 0;
                            crashed += r.crashed ? 1 : 0;
                        }
                        const double mi = median(it), mc = median(cost);
                        if (v == variants.front())
                        {
                            baseIt = mi;
                            baseCost = mc;
                        }
                        // Solves per nearest() and per nearestK() (with the mean k), ours only.
                        const double s1 = median(solves1), sk = median(solvesK), mk = median(meanK);
                        char solveText[96];
                        std::snprintf(solveText, sizeof solveText, "%s | %s",
                                      std::isfinite(s1) ? formatSolves(s1).c_str() : "–",
                                      std::isfinite(sk) && std::isfinite(mk) ? formatSolvesK(sk, mk).c_str() : "–");
                        const std::string solvedText = std::to_string(solved) + "/" + std::to_string(runs) +
                                                       (crashed > 0 ? " (" + std::to_string(crashed) + " crashed)" : "");
                        const double ms = median(states);
                        const std::string statesText = std::isfinite(ms) ? std::to_string(std::lround(ms)) : "–";
                        const auto fixed3 = [](double x) {
                            char b[32] = "–";
                            if (std::isfinite(x))
                                std::snprintf(b, sizeof b, "%.3f", x);
                            return std::string(b);
                        };
                        std::printf("| %s | %s | %s | %s | %g | %.0f | %.2f | %s | %s | %s | %s | %s | %s |\n", world.c_str(),
                                    name(car), planner.c_str(), name(v), times[t], mi, mi / baseIt, fixed3(mc).c_str(),
                                    fixed3(mc / baseCost).c_str(),
                                    solvedText.c_str(),
                                    planner == "bitstar" ? "n/a"
                                                         : (std::to_string(static_cast<int>(std::lround(100 * median(share)))) + " %")
                                                               .c_str(),
                                    solveText, statesText.c_str());
                        std::fflush(stdout);
                    }
                }
            }
        }
    }
    return 0;
}
