// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file LieBracket.h
/// Vector fields, their Lie brackets by forward-mode automatic differentiation, and the Lie
/// algebra rank condition (LARC) of driftless control-affine systems ẋ = Σ uᵢ gᵢ(x).
///
/// * A vector field is a C++ callable on Eigen vectors, written once for a generic scalar
///   (`[](const auto &x) { … }`), so that it can be evaluated on doubles and on (nested) dual
///   numbers (Dual.h).
/// * Jacobians and brackets use forward-mode AD: (∂g/∂x)·f at x is the ε-part of
///   g(x + ε f(x)), so
///   @f[ [f, g](x) = \frac{\partial g}{\partial x} f - \frac{\partial f}{\partial x} g
///       = D_\varepsilon\, g(x + \varepsilon f(x)) - D_\varepsilon\, f(x + \varepsilon g(x)). @f]
///   A bracket is itself a vector field; iterated brackets nest duals one level per bracket
///   (exact to rounding, no finite-difference step). Brackets of up to kMaxBracketLength
///   fields are supported.
/// * The brackets generated up to a length k are a Lyndon basis of the free Lie algebra on
///   the fields (Lyndon words with their standard bracketing, Reutenauer 1993): it spans the
///   same as all brackets of length ≤ k with far fewer terms (for two fields 2, 1, 2, 3, 6, 9
///   new terms at lengths 1…6, Witt's formula).
/// * Rank at a state: the bracket values are the columns of an n × N matrix, scaled to unit
///   length (the rank does not depend on column scaling, and brackets of very different
///   magnitudes then count alike); its singular values (Eigen::JacobiSVD) above
///   tolerance = relativeTolerance · σ_max are counted. The growth vector is (r₁, …, r_k), rᵢ =
///   rank of the brackets of length ≤ i.
/// * Verdict (Chow–Rashevskii): a driftless system with inputs in a neighbourhood of 0 is
///   small-time locally controllable (STLC) at x when the rank is n. When the rank is < n and
///   the growth vector has stopped growing (rᵢ = rᵢ₋₁), the brackets of length i add nothing:
///   where that rank is locally constant the distribution is involutive and, by Frobenius, the
///   reachable set lies in an integral manifold of that dimension — not STLC (for analytic
///   fields the LARC is also necessary). If the rank still grows at the last length the
///   answer is undecided at that depth.

#include <Eigen/Core>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kinosteer/analysis/Dual.h"

namespace kinosteer::lie
{
    /// Longest bracket supported, in fields ([g1,[g1,[g1,[g1,[g1,g2]]]]] has 6): each bracket
    /// level nests one dual level, and the fields are compiled for kMaxBracketLength levels.
    inline constexpr int kMaxBracketLength = 6;

    /// Default relative tolerance of the rank test (unitless, relative to the largest singular
    /// value of the unit-column matrix). The brackets are exact to ~1e-15 relative, five orders
    /// below; a singular value below 1e-10 means the state is within ~1e-10 of a rank drop.
    inline constexpr double kRankRelativeTolerance = 1e-10;

    namespace detail
    {
        template <int K>
        struct NestedDual
        {
            using type = Dual<typename NestedDual<K - 1>::type>;
        };
        template <>
        struct NestedDual<0>
        {
            using type = double;
        };
    }  // namespace detail

    /// The scalar of dual nesting level K: double, Dual<double>, Dual<Dual<double>>, …
    template <int K>
    using LieScalar = typename detail::NestedDual<K>::type;
    /// A state or field value at nesting level K.
    template <int K>
    using LieVector = Eigen::Matrix<LieScalar<K>, Eigen::Dynamic, 1>;

    /// A smooth vector field on Rⁿ, evaluable at every nesting level 0 … kMaxBracketLength − 1.
    class VectorField
    {
    public:
        /// A field named @p name on R^@p dimension.
        VectorField(std::string name, int dimension) : name_(std::move(name)), dimension_(dimension) {}
        virtual ~VectorField() = default;

        /// Display name, e.g. "g1" or "[g1,g2]".
        const std::string &name() const { return name_; }
        /// n, the state dimension.
        int dimension() const { return dimension_; }

        /// The field at @p x (any nesting level).
        template <int K>
        LieVector<K> eval(const LieVector<K> &x) const
        {
            LieVector<K> out;
            evaluate(x, out);
            return out;
        }

        /// out = f(x) at nesting level 0 … 5, one overload per level (derive from
        /// detail::VectorFieldImpl, or use makeVectorField, to implement all six at once).
        virtual void evaluate(const LieVector<0> &x, LieVector<0> &out) const = 0;
        virtual void evaluate(const LieVector<1> &x, LieVector<1> &out) const = 0;
        virtual void evaluate(const LieVector<2> &x, LieVector<2> &out) const = 0;
        virtual void evaluate(const LieVector<3> &x, LieVector<3> &out) const = 0;
        virtual void evaluate(const LieVector<4> &x, LieVector<4> &out) const = 0;
        virtual void evaluate(const LieVector<5> &x, LieVector<5> &out) const = 0;

    private:
        std::string name_;
        int dimension_;
    };
    static_assert(kMaxBracketLength == 6, "VectorField declares one evaluate() per nesting level 0…5");

    using VectorFieldPtr = std::shared_ptr<const VectorField>;

    namespace detail
    {
        /// Implements the six evaluate() overloads with Derived::apply<K>.
        template <class Derived>
        class VectorFieldImpl : public VectorField
        {
        public:
            using VectorField::VectorField;
            void evaluate(const LieVector<0> &x, LieVector<0> &o) const override { self().template apply<0>(x, o); }
            void evaluate(const LieVector<1> &x, LieVector<1> &o) const override { self().template apply<1>(x, o); }
            void evaluate(const LieVector<2> &x, LieVector<2> &o) const override { self().template apply<2>(x, o); }
            void evaluate(const LieVector<3> &x, LieVector<3> &o) const override { self().template apply<3>(x, o); }
            void evaluate(const LieVector<4> &x, LieVector<4> &o) const override { self().template apply<4>(x, o); }
            void evaluate(const LieVector<5> &x, LieVector<5> &o) const override { self().template apply<5>(x, o); }

        private:
            const Derived &self() const { return static_cast<const Derived &>(*this); }
        };

        /// A field given by a generic callable.
        template <class F>
        class CallableField : public VectorFieldImpl<CallableField<F>>
        {
        public:
            CallableField(std::string name, int dimension, F f)
              : VectorFieldImpl<CallableField<F>>(std::move(name), dimension), f_(std::move(f))
            {
            }
            template <int K>
            void apply(const LieVector<K> &x, LieVector<K> &out) const
            {
                out = f_(x);
                if (out.size() != this->dimension())
                    throw std::logic_error("vector field " + this->name() + " returned " +
                                           std::to_string(out.size()) + " components, expected " +
                                           std::to_string(this->dimension()));
            }

        private:
            F f_;
        };

        /// [f, g](x) = D_ε g(x + ε f(x)) − D_ε f(x + ε g(x)).
        class BracketField : public VectorFieldImpl<BracketField>
        {
        public:
            BracketField(VectorFieldPtr f, VectorFieldPtr g)
              : VectorFieldImpl<BracketField>("[" + f->name() + "," + g->name() + "]", f->dimension()),
                f_(std::move(f)), g_(std::move(g))
            {
            }
            template <int K>
            void apply(const LieVector<K> &x, LieVector<K> &out) const
            {
                if constexpr (K + 1 < kMaxBracketLength)
                {
                    using Next = LieScalar<K + 1>;
                    const Eigen::Index n = x.size();
                    const LieVector<K> fx = f_->template eval<K>(x);
                    const LieVector<K> gx = g_->template eval<K>(x);
                    LieVector<K + 1> y(n);
                    for (Eigen::Index i = 0; i < n; ++i)
                        y[i] = Next(x[i], fx[i]);
                    const LieVector<K + 1> gAlongF = g_->template eval<K + 1>(y);  // ε-part: (∂g/∂x)·f
                    for (Eigen::Index i = 0; i < n; ++i)
                        y[i] = Next(x[i], gx[i]);
                    const LieVector<K + 1> fAlongG = f_->template eval<K + 1>(y);  // ε-part: (∂f/∂x)·g
                    out.resize(n);
                    for (Eigen::Index i = 0; i < n; ++i)
                        out[i] = gAlongF[i].d - fAlongG[i].d;
                }
                else
                {
                    (void)x;
                    (void)out;
                    throw std::length_error("Lie bracket " + name() + " nests deeper than kMaxBracketLength = " +
                                            std::to_string(kMaxBracketLength));
                }
            }

        private:
            VectorFieldPtr f_;
            VectorFieldPtr g_;
        };
    }  // namespace detail

    /// Wraps a generic callable `f(const LieVector<K> &x) -> Eigen vector of LieScalar<K>` as
    /// a vector field on R^@p dimension.
    /// @throws std::invalid_argument when dimension < 1.
    template <class F>
    VectorFieldPtr makeVectorField(std::string name, int dimension, F f)
    {
        if (dimension < 1)
            throw std::invalid_argument("vector field dimension must be >= 1, got " + std::to_string(dimension));
        return std::make_shared<detail::CallableField<F>>(std::move(name), dimension, std::move(f));
    }

    /// The bracket [f, g] as a vector field (named "[f,g]").
    /// @throws std::invalid_argument when the dimensions differ or a field is null.
    VectorFieldPtr lieBracket(const VectorFieldPtr &f, const VectorFieldPtr &g);

    /// f(x) as doubles. @throws std::invalid_argument when x has the wrong size.
    Eigen::VectorXd evaluate(const VectorField &f, const Eigen::VectorXd &x);

    /// (∂f/∂x)(x)·d by one forward-mode pass.
    Eigen::VectorXd directionalDerivative(const VectorField &f, const Eigen::VectorXd &x, const Eigen::VectorXd &d);

    /// The Jacobian ∂f/∂x at x (n forward-mode passes, one per column).
    Eigen::MatrixXd jacobian(const VectorField &f, const Eigen::VectorXd &x);

    /// Lyndon words over the letters 0 … alphabet−1 of length 1 … maxLength, by length then
    /// lexicographically (Duval's algorithm).
    std::vector<std::vector<int>> lyndonWords(int alphabet, int maxLength);

    /// One element of the bracket basis.
    struct BracketTerm
    {
        std::vector<int> word;  ///< Lyndon word (indices of the fields)
        VectorFieldPtr field;   ///< its standard bracketing, e.g. [g1,[g1,g2]]
        int length() const { return static_cast<int>(word.size()); }
    };

    /// The Lyndon basis of brackets of @p fields up to @p depth fields per bracket.
    /// @throws std::invalid_argument when fields is empty, dimensions differ, or depth is not
    ///         in [1, kMaxBracketLength].
    std::vector<BracketTerm> bracketBasis(const std::vector<VectorFieldPtr> &fields, int depth);

    /// Numerical rank of the columns of a matrix.
    struct RankResult
    {
        int rank{0};
        Eigen::VectorXd singularValues;  ///< of the unit-column matrix, descending
        double tolerance{0.0};           ///< relativeTolerance · σ_max: the rank threshold used
    };

    /// Rank of the columns of @p m after scaling each to unit length (columns shorter than
    /// relativeTolerance × the longest are dropped as zero).
    /// @throws std::invalid_argument when relativeTolerance is not in (0, 1) or m is not finite.
    RankResult columnRank(const Eigen::MatrixXd &m, double relativeTolerance = kRankRelativeTolerance);

    /// What the LARC says at a state.
    enum class LarcVerdict
    {
        Controllable,     ///< rank n: STLC by Chow–Rashevskii
        NotControllable,  ///< rank < n and the growth vector stopped growing
        Undecided         ///< rank < n but still growing at the last depth
    };

    /// "controllable", "not controllable", "undecided".
    const char *toString(LarcVerdict v);

    /// The LARC at one state.
    struct LarcReport
    {
        Eigen::VectorXd state;
        std::vector<BracketTerm> brackets;  ///< the basis used, by length
        Eigen::MatrixXd values;             ///< n × N, column j = brackets[j] at state
        RankResult rank;                    ///< of all columns
        std::vector<int> growth;            ///< r₁ … r_depth
        int dimension{0};                   ///< n
        LarcVerdict verdict{LarcVerdict::Undecided};
        int stagnationLength{0};            ///< first i with rᵢ = rᵢ₋₁ < n, else 0
    };

    /// Evaluates @p basis at @p x and applies the rank condition.
    /// @throws std::invalid_argument when x has the wrong size or is not finite, or the
    ///         basis is empty; std::domain_error when a bracket is not finite at x (e.g. a car
    ///         at steering angle π/2), naming the bracket.
    LarcReport analyzeLarc(const std::vector<BracketTerm> &basis, const Eigen::VectorXd &x,
                           double relativeTolerance = kRankRelativeTolerance);

    /// Human-readable verdict of a report, one sentence.
    std::string verdictText(const LarcReport &report);
}  // namespace kinosteer::lie
