// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/analysis/LieBracket.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace kinosteer::lie
{
    namespace
    {
        void requireSize(const VectorField &f, const Eigen::VectorXd &x, const char *what)
        {
            if (x.size() != f.dimension())
                throw std::invalid_argument(std::string(what) + " has " + std::to_string(x.size()) +
                                            " entries, the field " + f.name() + " needs " +
                                            std::to_string(f.dimension()));
        }

        std::string format(const Eigen::VectorXd &x)
        {
            std::ostringstream os;
            os.precision(17);
            os << '(';
            for (Eigen::Index i = 0; i < x.size(); ++i)
                os << (i ? ", " : "") << x[i];
            os << ')';
            return os.str();
        }

        /// w is a Lyndon word iff it is strictly smaller than each of its proper suffixes.
        bool isLyndon(const std::vector<int> &w, std::size_t begin, std::size_t end)
        {
            for (std::size_t s = begin + 1; s < end; ++s)
                if (!std::lexicographical_compare(w.begin() + static_cast<long>(begin), w.begin() + static_cast<long>(end),
                                                  w.begin() + static_cast<long>(s), w.begin() + static_cast<long>(end)))
                    return false;
            return true;
        }

        /// Standard bracketing: w = u·v with v the longest proper Lyndon suffix, [w] = [[u],[v]].
        VectorFieldPtr standardBracket(const std::vector<VectorFieldPtr> &fields, const std::vector<int> &w,
                                       std::map<std::vector<int>, VectorFieldPtr> &memo)
        {
            auto it = memo.find(w);
            if (it != memo.end())
                return it->second;
            VectorFieldPtr result;
            if (w.size() == 1)
                result = fields[static_cast<std::size_t>(w[0])];
            else
            {
                std::size_t split = 1;
                for (; split < w.size(); ++split)
                    if (isLyndon(w, split, w.size()))
                        break;
                const std::vector<int> u(w.begin(), w.begin() + static_cast<long>(split));
                const std::vector<int> v(w.begin() + static_cast<long>(split), w.end());
                result = lieBracket(standardBracket(fields, u, memo), standardBracket(fields, v, memo));
            }
            memo[w] = result;
            return result;
        }
    }  // namespace

    VectorFieldPtr lieBracket(const VectorFieldPtr &f, const VectorFieldPtr &g)
    {
        if (!f || !g)
            throw std::invalid_argument("lieBracket: null vector field");
        if (f->dimension() != g->dimension())
            throw std::invalid_argument("lieBracket: " + f->name() + " has dimension " +
                                        std::to_string(f->dimension()) + " but " + g->name() + " has " +
                                        std::to_string(g->dimension()));
        return std::make_shared<detail::BracketField>(f, g);
    }

    Eigen::VectorXd evaluate(const VectorField &f, const Eigen::VectorXd &x)
    {
        requireSize(f, x, "state");
        return f.eval<0>(x);
    }

    Eigen::VectorXd directionalDerivative(const VectorField &f, const Eigen::VectorXd &x, const Eigen::VectorXd &d)
    {
        requireSize(f, x, "state");
        requireSize(f, d, "direction");
        LieVector<1> y(x.size());
        for (Eigen::Index i = 0; i < x.size(); ++i)
            y[i] = LieScalar<1>(x[i], d[i]);
        const LieVector<1> fy = f.eval<1>(y);
        Eigen::VectorXd out(fy.size());
        for (Eigen::Index i = 0; i < fy.size(); ++i)
            out[i] = fy[i].d;
        return out;
    }

    Eigen::MatrixXd jacobian(const VectorField &f, const Eigen::VectorXd &x)
    {
        requireSize(f, x, "state");
        const Eigen::Index n = x.size();
        Eigen::MatrixXd j(n, n);
        for (Eigen::Index c = 0; c < n; ++c)
            j.col(c) = directionalDerivative(f, x, Eigen::VectorXd::Unit(n, c));
        return j;
    }

    std::vector<std::vector<int>> lyndonWords(int alphabet, int maxLength)
    {
        if (alphabet < 1)
            throw std::invalid_argument("lyndonWords: alphabet must be >= 1, got " + std::to_string(alphabet));
        if (maxLength < 1)
            throw std::invalid_argument("lyndonWords: maxLength must be >= 1, got " + std::to_string(maxLength));
        std::vector<std::vector<int>> words;
        // Duval (1988): successive Lyndon words of length ≤ n in lexicographic order.
        std::vector<int> w{0};
        while (!w.empty())
        {
            words.push_back(w);
            const std::size_t m = w.size();
            while (w.size() < static_cast<std::size_t>(maxLength))
                w.push_back(w[w.size() - m]);
            while (!w.empty() && w.back() == alphabet - 1)
                w.pop_back();
            if (!w.empty())
                ++w.back();
        }
        std::stable_sort(words.begin(), words.end(),
                         [](const std::vector<int> &a, const std::vector<int> &b) { return a.size() < b.size(); });
        return words;
    }

    std::vector<BracketTerm> bracketBasis(const std::vector<VectorFieldPtr> &fields, int depth)
    {
        if (fields.empty())
            throw std::invalid_argument("bracketBasis: no vector fields");
        if (depth < 1 || depth > kMaxBracketLength)
            throw std::invalid_argument("bracket depth must be in [1, " + std::to_string(kMaxBracketLength) +
                                        "], got " + std::to_string(depth));
        for (const auto &f : fields)
            if (!f || f->dimension() != fields.front()->dimension())
                throw std::invalid_argument("bracketBasis: the fields must be non-null and of one dimension");
        std::map<std::vector<int>, VectorFieldPtr> memo;
        std::vector<BracketTerm> basis;
        for (const auto &w : lyndonWords(static_cast<int>(fields.size()), depth))
            basis.push_back(BracketTerm{w, standardBracket(fields, w, memo)});
        return basis;
    }

    RankResult columnRank(const Eigen::MatrixXd &m, double relativeTolerance)
    {
        if (!(relativeTolerance > 0.0 && relativeTolerance < 1.0))
            throw std::invalid_argument("rank tolerance must be in (0, 1), got " + std::to_string(relativeTolerance));
        if (!m.allFinite())
            throw std::invalid_argument("columnRank: the matrix has a non-finite entry");
        RankResult r;
        if (m.size() == 0)
            return r;
        const Eigen::VectorXd norms = m.colwise().norm().transpose();
        const double longest = norms.maxCoeff();
        Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(m.rows(), m.cols());
        if (longest > 0.0)
            for (Eigen::Index c = 0; c < m.cols(); ++c)
                if (norms[c] > relativeTolerance * longest)
                    unit.col(c) = m.col(c) / norms[c];
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(unit);
        r.singularValues = svd.singularValues();
        const double sMax = r.singularValues.size() ? r.singularValues[0] : 0.0;
        r.tolerance = relativeTolerance * std::max(sMax, 1.0);
        for (Eigen::Index i = 0; i < r.singularValues.size(); ++i)
            if (r.singularValues[i] > r.tolerance)
                ++r.rank;
        return r;
    }

    const char *toString(LarcVerdict v)
    {
        switch (v)
        {
            case LarcVerdict::Controllable: return "controllable";
            case LarcVerdict::NotControllable: return "not controllable";
            case LarcVerdict::Undecided: return "undecided";
        }
        return "undecided";
    }

    LarcReport analyzeLarc(const std::vector<BracketTerm> &basis, const Eigen::VectorXd &x, double relativeTolerance)
    {
        if (basis.empty())
            throw std::invalid_argument("analyzeLarc: empty bracket basis");
        const VectorField &first = *basis.front().field;
        requireSize(first, x, "state");
        if (!x.allFinite())
            throw std::invalid_argument("state " + format(x) + " has a non-finite entry");
        LarcReport rep;
        rep.state = x;
        rep.brackets = basis;
        rep.dimension = static_cast<int>(x.size());
        rep.values.resize(x.size(), static_cast<Eigen::Index>(basis.size()));
        int depth = 0;
        for (std::size_t j = 0; j < basis.size(); ++j)
        {
            const Eigen::VectorXd v = evaluate(*basis[j].field, x);
            if (!v.allFinite())
                throw std::domain_error("the bracket " + basis[j].field->name() + " is not finite at state " +
                                        format(x));
            rep.values.col(static_cast<Eigen::Index>(j)) = v;
            depth = std::max(depth, basis[j].length());
        }
        rep.rank = columnRank(rep.values, relativeTolerance);
        // Growth: rank of the brackets of length ≤ i, same relative tolerance.
        for (int i = 1; i <= depth; ++i)
        {
            Eigen::Index cols = 0;
            while (cols < rep.values.cols() && basis[static_cast<std::size_t>(cols)].length() <= i)
                ++cols;
            rep.growth.push_back(columnRank(rep.values.leftCols(cols), relativeTolerance).rank);
        }
        for (std::size_t i = 1; i < rep.growth.size(); ++i)
            if (rep.growth[i] == rep.growth[i - 1] && rep.growth[i] < rep.dimension)
            {
                rep.stagnationLength = static_cast<int>(i) + 1;
                break;
            }
        if (rep.rank.rank == rep.dimension)
            rep.verdict = LarcVerdict::Controllable;
        else if (rep.stagnationLength > 0)
            rep.verdict = LarcVerdict::NotControllable;
        else
            rep.verdict = LarcVerdict::Undecided;
        return rep;
    }

    std::string verdictText(const LarcReport &r)
    {
        const std::string rank = std::to_string(r.rank.rank) + " of " + std::to_string(r.dimension);
        switch (r.verdict)
        {
            case LarcVerdict::Controllable:
                return "small-time locally controllable (Chow-Rashevskii: the Lie algebra rank condition holds, rank " +
                       rank + ")";
            case LarcVerdict::NotControllable:
                return "NOT small-time locally controllable: the Lie algebra rank condition fails (rank " + rank +
                       ") and brackets of length " + std::to_string(r.stagnationLength) +
                       " add no direction, so the distribution is involutive where its rank is constant and the "
                       "reachable set lies in a lower-dimensional integral manifold (Frobenius)";
            case LarcVerdict::Undecided:
                break;
        }
        return "undecided: rank " + rank + " at depth " + std::to_string(r.growth.size()) +
               " and still growing; try a larger --depth";
    }
}  // namespace kinosteer::lie
