// SPDX-License-Identifier: BSD-3-Clause
#include "kinosteer/steering/Quartic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinosteer
{
    namespace
    {
        constexpr double kEps = std::numeric_limits<double>::epsilon();
        /// Newton steps that polish each quartic root (quadratic convergence from ~1e-10 errors).
        constexpr int kPolishSteps = 3;
        /// Newton steps that polish the resolvent root z (the closed form is accurate to
        /// ~ε of the coefficient scale; two steps bring a tiny root to full relative precision).
        constexpr int kResolventSteps = 3;
        /// A quadratic factor's discriminant above −kDoubleRoot·(its terms) counts as zero: the
        /// rounding of z and u is a few ulps, and a real pair of the quartic must not be lost
        /// to it (such a pair is a near-double root, reported twice).
        constexpr double kDoubleRoot = 64.0 * kEps;
        /// Iteration cap of the monotone Newton runs of minimizeFreeTimeCost(). Far starts
        /// converge at worst linearly (ratio ≤ 3/4 for the x⁴ branch, ½ near a double root);
        /// 200 steps are never reached in practice and only bound the loop.
        constexpr int kMaxMonotoneSteps = 200;

        /// The largest real root of the monic cubic z³ + a·z² + b·z + c, polished on the
        /// unshifted cubic so that a root much smaller than the coefficients keeps its
        /// relative precision (Cardano's shift z = y − a/3 alone would cancel it away).
        double largestCubicRoot(double a, double b, double c)
        {
            // z = y − a/3: y³ + P·y + Q = 0.
            const double P = b - a * a / 3.0;
            const double Q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
            const double disc = 0.25 * Q * Q + P * P * P / 27.0;
            double y;
            if (disc > 0.0)
            {
                // One real root; the sign choice avoids cancellation (Numerical Recipes 5.6).
                const double A = -std::copysign(std::cbrt(std::fabs(0.5 * Q) + std::sqrt(disc)), Q);
                y = A + (A != 0.0 ? -P / (3.0 * A) : 0.0);
            }
            else
            {
                // Three real roots y_k = 2√(−P/3)·cos(φ/3 − 2πk/3); k = 0 is the largest.
                const double rho = std::sqrt(std::max(-P / 3.0, 0.0));
                const double cs = rho > 0.0 ? std::clamp(-0.5 * Q / (rho * rho * rho), -1.0, 1.0) : 0.0;
                y = 2.0 * rho * std::cos(std::acos(cs) / 3.0);
            }
            double z = y - a / 3.0;
            // Newton on g(z) = ((z + a)z + b)z + c: Horner in z has rounding ~ε·(|b·z| + |c|)
            // near a small root, so the step resolves it relatively. A step is kept only if
            // it does not increase |g| (a guard near the double roots of g, where g′ → 0).
            double g = ((z + a) * z + b) * z + c;
            for (int i = 0; i < kResolventSteps && g != 0.0; ++i)
            {
                const double dg = (3.0 * z + 2.0 * a) * z + b;
                if (dg == 0.0)
                    break;
                const double zn = z - g / dg;
                const double gn = ((zn + a) * zn + b) * zn + c;
                if (!(std::fabs(gn) <= std::fabs(g)))
                    break;
                z = zn;
                g = gn;
            }
            return z;
        }

        /// Real roots of x² + b·x + c = 0 (cancellation-free form). A discriminant negative
        /// by no more than @p slack counts as zero (a double root).
        int quadraticRoots(double b, double c, double slack, double *out)
        {
            double disc = b * b - 4.0 * c;
            if (disc < 0.0)
            {
                if (disc < -slack)
                    return 0;
                disc = 0.0;
            }
            const double s = std::sqrt(disc);
            const double t = -0.5 * (b + std::copysign(s, b));
            if (t == 0.0)
            {
                out[0] = 0.0;
                out[1] = 0.0;
                return 2;
            }
            out[0] = t;
            out[1] = c / t;
            return 2;
        }
    }  // namespace

    int solveDepressedQuartic(double p, double q, double r, double roots[4])
    {
        // Scale x = σ·y so the coefficients are O(1): y⁴ + (p/σ²)y² + (q/σ³)y + r/σ⁴.
        const double sigma = std::max({std::sqrt(std::fabs(p)), std::cbrt(std::fabs(q)), std::sqrt(std::sqrt(std::fabs(r)))});
        if (sigma == 0.0)
        {
            roots[0] = 0.0;
            return 1;
        }
        const double ps = p / (sigma * sigma), qs = q / (sigma * sigma * sigma), rs = r / (sigma * sigma * sigma * sigma);
        double y[4];
        int n = 0;
        // Ferrari: y⁴ + p·y² + q·y + r = (y² + s·y + u)(y² − s·y + w) with
        //   w + u = p + s²,  s·(w − u) = q,  u·w = r,
        // and z = s² a root of the resolvent z³ + 2p·z² + (p² − 4r)·z − q² = 0 (it has one
        // in [0, ∞): −q² ≤ 0 at z = 0). Solving for z itself, not for m = (z + p)/2 as the
        // textbook form does, keeps z ≈ q²/(p² − 4r) exact when q is tiny: 2m − p would
        // cancel it to 0 (or to noise of ~ε·|p|), losing every root.
        const double z = qs != 0.0 ? largestCubicRoot(2.0 * ps, ps * ps - 4.0 * rs, -qs * qs) : 0.0;
        if (z > 0.0)
        {
            const double s = std::sqrt(z);
            const double h = 0.5 * (ps + z), d = 0.5 * qs / s;  // u = h − d, w = h + d
            // The sum without cancellation, the other from u·w = r.
            double u, w;
            if ((h >= 0.0) == (d >= 0.0))
            {
                w = h + d;
                u = w != 0.0 ? rs / w : h - d;
            }
            else
            {
                u = h - d;
                w = u != 0.0 ? rs / u : h + d;
            }
            n += quadraticRoots(s, u, kDoubleRoot * (z + 4.0 * std::fabs(u)), y + n);
            n += quadraticRoots(-s, w, kDoubleRoot * (z + 4.0 * std::fabs(w)), y + n);
        }
        else
        {
            // q = 0 (or q² below the smallest double): the biquadratic y⁴ + p·y² + r.
            double zz[2];
            if (quadraticRoots(ps, rs, kDoubleRoot * (ps * ps + 4.0 * std::fabs(rs)), zz) == 2)
                for (double v : zz)
                    if (v >= 0.0)
                    {
                        y[n++] = std::sqrt(v);
                        y[n++] = -std::sqrt(v);
                    }
        }
        for (int i = 0; i < n; ++i)
        {
            double x = y[i];
            for (int k = 0; k < kPolishSteps; ++k)
            {
                const double x2 = x * x;
                const double f = (x2 + ps) * x2 + qs * x + rs;
                const double df = (4.0 * x2 + 2.0 * ps) * x + qs;
                if (df == 0.0)
                    break;
                const double step = f / df;
                x -= step;
                if (std::fabs(step) <= 1e-16 * std::fabs(x))
                    break;
            }
            roots[i] = x * sigma;
        }
        std::sort(roots, roots + n);
        return n;
    }

    FreeTimeCostMinimum minimizeFreeTimeCost(double alpha, double beta, double gamma)
    {
        // f = τ⁴·c′(τ) = τ⁴ − ατ² + 2βτ − 3γ and its derivative, in Horner form.
        auto f = [&](double t) { return ((t * t - alpha) * t + 2.0 * beta) * t - 3.0 * gamma; };
        auto df = [&](double t) { return (4.0 * t * t - 2.0 * alpha) * t + 2.0 * beta; };
        auto cost = [&](double t) { return t + ((gamma / t - beta) / t + alpha) / t; };
        if (!(alpha > 0.0) && !(gamma > 0.0))
            return {0.0, 0.0};

        // f″ = 12τ² − 2α: concave on (0, τᵢ), convex beyond.
        const double tauI = std::sqrt(alpha / 6.0);
        double cand[2];
        bool found[2] = {false, false};

        // Convex part: start at the root of the biquadratic (exact when β = 0, the case of a
        // tiny linear term), τ_b² = α/2 + √(α²/4 + 3γ) ≥ α > τᵢ². If f′(τ_b) ≤ 0 we are left
        // of the increasing branch; then B = max(√(3α), ∛(6|β|), ⁴√(9γ)) is: there
        // B⁴ ≥ 3·max(αB², 2|β|B, 3γ) gives f(B) ≥ 0 and f′(B) ≥ 3B³ > 0.
        {
            double x = std::sqrt(0.5 * alpha + std::sqrt(0.25 * alpha * alpha + 3.0 * gamma));
            double fx = f(x), dfx = df(x);
            if (!(dfx > 0.0))
            {
                x = std::max({std::sqrt(3.0 * alpha), std::cbrt(6.0 * std::fabs(beta)), std::sqrt(std::sqrt(9.0 * gamma))});
                fx = f(x);
                dfx = df(x);
            }
            // Below the root on the convex increasing branch, the tangent step lands above it.
            if (fx < 0.0 && dfx > 0.0)
            {
                x -= fx / dfx;
                fx = f(x);
                dfx = df(x);
            }
            // From above, with f·f″ > 0: monotone decrease to the largest root. Leaving the
            // convex increasing branch (f′ ≤ 0 or τ < τᵢ) means it has no root there.
            for (int i = 0; i < kMaxMonotoneSteps && dfx > 0.0 && x > tauI; ++i)
            {
                const double xn = x - fx / dfx;
                if (!(xn < x))
                {
                    found[0] = true;
                    break;
                }
                x = xn;
                fx = f(x);
                dfx = df(x);
            }
            cand[0] = x;
        }

        // Concave part (a root there needs f′(0) = 2β > 0): from 0, where f = −3γ < 0 and
        // f·f″ > 0, the iterates increase monotonically to the smallest root; passing τᵢ or
        // meeting f′ ≤ 0 means no root on (0, τᵢ].
        if (beta > 0.0 && gamma > 0.0)
        {
            double x = 0.0, fx = -3.0 * gamma, dfx = 2.0 * beta;
            for (int i = 0; i < kMaxMonotoneSteps && dfx > 0.0; ++i)
            {
                const double xn = x - fx / dfx;
                if (!(xn > x))
                {
                    found[1] = x > 0.0;
                    break;
                }
                if (xn > tauI)
                    break;
                x = xn;
                fx = f(x);
                dfx = df(x);
            }
            cand[1] = x;
        }

        // The cheaper of the local minima found. (Neither found cannot happen in exact
        // arithmetic; then the cheaper positive end point of the runs is the answer.)
        FreeTimeCostMinimum best{0.0, std::numeric_limits<double>::infinity()};
        const bool any = found[0] || found[1];
        for (int k = 0; k < 2; ++k)
        {
            if (any ? !found[k] : !(k == 0 || beta > 0.0))
                continue;
            const double t = cand[k];
            if (!(t > 0.0) || !std::isfinite(t))
                continue;
            const double c = cost(t);
            if (c < best.cost)
                best = {t, c};
        }
        if (!(best.tau > 0.0))
        {
            const double t = std::max({std::sqrt(3.0 * alpha), std::cbrt(6.0 * std::fabs(beta)), std::sqrt(std::sqrt(9.0 * gamma))});
            best = {t, cost(t)};
        }
        return best;
    }
}  // namespace kinosteer
