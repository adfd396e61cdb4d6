#include "kinosteer/double_integrator/Quartic.h"

#include <algorithm>
#include <cmath>

namespace kinosteer
{
    namespace
    {
        /// |q| below this (the coefficients are scaled to O(1) first) takes the
        /// biquadratic branch, where Ferrari's split s = √(2m − p) → 0 would divide by it.
        constexpr double kBiquadratic = 1e-12;
        /// Newton steps that polish each root (quadratic convergence from ~1e-10 errors).
        constexpr int kPolishSteps = 3;

        /// The largest real root of 8m³ − 4pm² − 8rm + 4pr − q² = 0 (Ferrari's resolvent).
        double largestResolventRoot(double p, double q, double r)
        {
            // Monic: m³ + a2·m² + a1·m + a0.
            const double a2 = -0.5 * p, a1 = -r, a0 = 0.5 * p * r - 0.125 * q * q;
            // m = y − a2/3: y³ + P·y + Q = 0.
            const double P = a1 - a2 * a2 / 3.0;
            const double Q = 2.0 * a2 * a2 * a2 / 27.0 - a2 * a1 / 3.0 + a0;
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
                const double c = rho > 0.0 ? std::clamp(-0.5 * Q / (rho * rho * rho), -1.0, 1.0) : 0.0;
                y = 2.0 * rho * std::cos(std::acos(c) / 3.0);
            }
            double m = y - a2 / 3.0;
            for (int i = 0; i < 2; ++i)
            {
                const double g = ((m + a2) * m + a1) * m + a0;
                const double dg = (3.0 * m + 2.0 * a2) * m + a1;
                if (dg == 0.0)
                    break;
                m -= g / dg;
            }
            return m;
        }

        int quadraticRoots(double b, double c, double *out)
        {
            // x² + b·x + c = 0, with the cancellation-free form.
            const double disc = b * b - 4.0 * c;
            if (disc < 0.0)
                return 0;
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
        if (std::fabs(qs) <= kBiquadratic)
        {
            double z[2];
            if (quadraticRoots(ps, rs, z) == 2)
                for (double zz : z)
                    if (zz >= 0.0)
                    {
                        y[n++] = std::sqrt(zz);
                        y[n++] = -std::sqrt(zz);
                    }
        }
        else
        {
            const double m = largestResolventRoot(ps, qs, rs);
            const double s = std::sqrt(std::max(2.0 * m - ps, 0.0));
            if (s > 0.0)
            {
                // (y² + m)² = (s·y − q/(2s))²  ⇒  y² ∓ s·y + m ± q/(2s) = 0.
                n += quadraticRoots(-s, m + qs / (2.0 * s), y + n);
                n += quadraticRoots(s, m - qs / (2.0 * s), y + n);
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
}  // namespace kinosteer
