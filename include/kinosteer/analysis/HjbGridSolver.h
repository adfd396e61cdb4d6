// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file HjbGridSolver.h
/// A grid solver of the stationary Hamilton–Jacobi–Bellman equation of a two-dimensional
/// system with one scalar control,
/// @f[ \min_{u \in [u_{min}, u_{max}]} \{ \ell(x, u) + \nabla V(x) \cdot f(x, u) \} = 0,
///     \quad V(x_{target}) = 0, @f]
/// by semi-Lagrangian value iteration (Falcone 1987; Bardi & Capuzzo-Dolcetta 1997, ch. VI):
/// @f[ V(x_{ij}) = \min_u \{ \int_0^{\Delta t} \ell(\phi(x_{ij}, u, s), u)\,ds + V[\phi(x_{ij}, u, \Delta t)] \} @f]
/// where φ is the flow of the system over Δt seconds under the constant control u and V[·]
/// is bilinear interpolation on the grid. The time step of each node and control is
/// Δt = courant · h / ‖f(x, u)‖∞, so the foot of every characteristic lands one cell away
/// and interpolation diffusion stays O(h). Iteration is Gauss–Seidel in four alternating
/// sweep orders, started from V = 0 so that values rise monotonically to the fixed point.
/// Backups may follow one control for several steps (HjbProblem::maxArcSteps), which is
/// the same dynamic-programming principle over a longer horizon.
/// Characteristics that leave the grid are inadmissible (a state constraint): values are
/// exact only where optimal trajectories stay inside, so choose the grid larger than the
/// region you evaluate. Pure Eigen, no OMPL.

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace kinosteer::analysis
{
    /// The system and cost of a 2-D HJB problem.
    struct HjbProblem
    {
        /// φ(x, u, dt): the state after holding control u for dt seconds from x (use the
        /// exact flow where one exists).
        std::function<Eigen::Vector2d(const Eigen::Vector2d &x, double u, double dt)> flow;
        /// ‖f(x, u)‖∞, the largest state rate (units of x per second); sets Δt.
        std::function<double(const Eigen::Vector2d &x, double u)> speed;
        /// Running cost ℓ(x, u) ≥ 0 per second (1 for minimum time).
        std::function<double(const Eigen::Vector2d &x, double u)> runningCost;
        /// Optional ∫₀ᵗ ℓ(φ(x, u, s), u) ds in closed form. When empty the solver integrates
        /// ℓ along the flow with Simpson's rule on each time step (exact for the quartic
        /// integrand of a quadratic cost on a double integrator up to O(Δt⁵)).
        std::function<double(const Eigen::Vector2d &x, double u, double t)> arcCost;
        double uMin{-1.0};
        double uMax{1.0};
        /// Number of evenly spaced control samples in [uMin, uMax] (≥ 2).
        int controlSamples{3};
        /// Refine the best sample by golden-section search between its neighbours
        /// (for continuous optimal controls such as LQR; bang-bang problems do not need it).
        bool refineControl{false};
        /// Longest constant-control arc of one backup, in time steps: the backup is
        /// min over k = 1…maxArcSteps of ∫₀^{kΔt} ℓ(φ(x, u, s), u) ds + V[φ(x, u, kΔt)].
        /// 1 is the classic one-step scheme. Bang-bang problems (minimum time) need long
        /// arcs: each interpolation across the switching curve, where V is only
        /// ½-Hölder, costs O(√h), so one-step backups accumulate O(1) error along the
        /// curve while an arc that follows it interpolates once.
        int maxArcSteps{1};
        /// The state where V = 0; it must be a grid node.
        Eigen::Vector2d target{0.0, 0.0};
        /// Human-readable name, used in SVG titles.
        std::string name{"hjb"};
    };

    /// A rectangular grid of nodes[0] × nodes[1] nodes covering [low, high].
    struct HjbGrid
    {
        Eigen::Vector2d low{-1.0, -1.0};
        Eigen::Vector2d high{1.0, 1.0};
        int nodes[2]{101, 101};
        /// Node spacing along axis @p k.
        double spacing(int k) const { return (high(k) - low(k)) / (nodes[k] - 1); }
    };

    /// Iteration controls.
    struct HjbOptions
    {
        int maxSweeps{4000};
        /// Stop when no node value changes by more than this in a sweep (units of V).
        double tolerance{1e-10};
        /// Δt = courant · min(h₀, h₁) / ‖f‖∞; 1 lands every foot one cell away.
        double courant{1.0};
        /// Value of nodes with no admissible control (every characteristic leaves the grid).
        double unreachable{1e6};
    };

    /// What solve() did.
    struct HjbReport
    {
        int sweeps{0};
        double lastChange{0.0};  ///< largest node change of the last sweep
        bool converged{false};
    };

    /// The semi-Lagrangian HJB solver (see the file comment).
    class HjbGridSolver
    {
    public:
        /// @throws std::invalid_argument when a callback is missing, the grid has fewer than
        ///         3 nodes per axis or an empty box, uMin > uMax, controlSamples < 2, the
        ///         target is not a grid node, or an option is not positive.
        HjbGridSolver(HjbProblem problem, HjbGrid grid, HjbOptions options = {});

        /// Runs value iteration to convergence (or maxSweeps).
        HjbReport solve();

        /// Bilinear interpolation of V at @p x; +∞ outside the grid.
        double value(const Eigen::Vector2d &x) const;
        /// V at node (i, j).
        double nodeValue(int i, int j) const { return values_[index(i, j)]; }
        /// Coordinates of node (i, j).
        Eigen::Vector2d node(int i, int j) const;
        const HjbGrid &grid() const { return grid_; }
        const HjbProblem &problem() const { return problem_; }

        /// The minimising control at @p x (any point inside the grid) and its time step.
        double optimalControl(const Eigen::Vector2d &x, double *dt = nullptr) const;

        /// Follows the optimal feedback from @p start: each step applies optimalControl()
        /// for its Δt, until within @p stopRadius of the target or after @p maxTime seconds.
        /// Returns the visited states (start first); @p time receives the elapsed time.
        std::vector<Eigen::Vector2d> trajectory(const Eigen::Vector2d &start, double maxTime, double stopRadius,
                                                double *time = nullptr) const;

        /// Writes V as an SVG heat map (values above @p clip drawn in the top colour) with
        /// @p path drawn on top when not empty, at most @p maxCells cells per axis.
        /// @throws std::runtime_error when the file cannot be written.
        void writeSvg(const std::string &file, const std::vector<Eigen::Vector2d> &path, double clip,
                      int maxCells = 120) const;

    private:
        std::size_t index(int i, int j) const
        {
            return static_cast<std::size_t>(j) * static_cast<std::size_t>(grid_.nodes[0]) +
                   static_cast<std::size_t>(i);
        }
        /// min over arc lengths k of the cost of holding u for kΔt plus V at the foot
        /// (+∞ if every foot leaves the grid); @p dt receives Δt, @p bound prunes arcs
        /// whose running cost alone already exceeds it.
        double backup(const Eigen::Vector2d &x, double u, double &dt, double bound) const;
        /// min over controls of backup(); returns the argmin in @p uBest.
        double bestBackup(const Eigen::Vector2d &x, double &uBest, double &dtBest) const;

        HjbProblem problem_;
        HjbGrid grid_;
        HjbOptions options_;
        double h_[2];
        double hMin_;
        int target_[2];
        std::vector<double> values_;
    };
}  // namespace kinosteer::analysis
