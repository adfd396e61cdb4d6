// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @file Dual.h
/// Forward-mode automatic differentiation with dual numbers a + b·ε, ε² = 0.
///
/// f(x + ε·d) = f(x) + ε·(∂f/∂x)·d: evaluating a function on duals seeded with a direction d
/// gives the directional derivative exactly (to rounding, no step size). Duals nest
/// (Dual<Dual<double>>): the derivative of a derivative, which is what iterated Lie brackets
/// need. Supported: + − × ÷ with duals and doubles, comparisons (on the value), sin, cos, tan,
/// exp, log, sqrt, atan, atan2, pow(x, double), abs.

#include <Eigen/Core>

#include <cmath>

namespace kinosteer::lie
{
    /// A dual number v + d·ε over the scalar type @p T (double or another Dual).
    template <class T>
    struct Dual
    {
        T v{};  ///< value
        T d{};  ///< derivative (coefficient of ε)

        Dual() : v(0.0), d(0.0) {}
        /// A constant (zero derivative).
        Dual(double value) : v(value), d(0.0) {}  // NOLINT: implicit, like a double literal
        Dual(const T &value, const T &derivative) : v(value), d(derivative) {}

        Dual &operator+=(const Dual &o) { v += o.v; d += o.d; return *this; }
        Dual &operator-=(const Dual &o) { v -= o.v; d -= o.d; return *this; }
        Dual &operator*=(const Dual &o) { *this = *this * o; return *this; }
        Dual &operator/=(const Dual &o) { *this = *this / o; return *this; }
    };

    /// The innermost double value of a (nested) dual.
    inline double primal(double x) { return x; }
    template <class T>
    double primal(const Dual<T> &x)
    {
        return primal(x.v);
    }

    template <class T> Dual<T> operator+(const Dual<T> &a, const Dual<T> &b) { return {a.v + b.v, a.d + b.d}; }
    template <class T> Dual<T> operator-(const Dual<T> &a, const Dual<T> &b) { return {a.v - b.v, a.d - b.d}; }
    template <class T> Dual<T> operator-(const Dual<T> &a) { return {-a.v, -a.d}; }
    template <class T> Dual<T> operator+(const Dual<T> &a) { return a; }
    /// (a + a'ε)(b + b'ε) = ab + (a'b + ab')ε
    template <class T> Dual<T> operator*(const Dual<T> &a, const Dual<T> &b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
    /// (a + a'ε)/(b + b'ε) = a/b + (a'b − ab')/b² ε
    template <class T> Dual<T> operator/(const Dual<T> &a, const Dual<T> &b)
    {
        const T q = a.v / b.v;
        return {q, (a.d - q * b.d) / b.v};
    }
    template <class T> Dual<T> operator+(const Dual<T> &a, double b) { return {a.v + b, a.d}; }
    template <class T> Dual<T> operator+(double a, const Dual<T> &b) { return {a + b.v, b.d}; }
    template <class T> Dual<T> operator-(const Dual<T> &a, double b) { return {a.v - b, a.d}; }
    template <class T> Dual<T> operator-(double a, const Dual<T> &b) { return {a - b.v, -b.d}; }
    template <class T> Dual<T> operator*(const Dual<T> &a, double b) { return {a.v * b, a.d * b}; }
    template <class T> Dual<T> operator*(double a, const Dual<T> &b) { return {a * b.v, a * b.d}; }
    template <class T> Dual<T> operator/(const Dual<T> &a, double b) { return {a.v / b, a.d / b}; }
    template <class T> Dual<T> operator/(double a, const Dual<T> &b) { return Dual<T>(a) / b; }

    template <class T> bool operator<(const Dual<T> &a, const Dual<T> &b) { return primal(a) < primal(b); }
    template <class T> bool operator>(const Dual<T> &a, const Dual<T> &b) { return primal(a) > primal(b); }
    template <class T> bool operator<=(const Dual<T> &a, const Dual<T> &b) { return primal(a) <= primal(b); }
    template <class T> bool operator>=(const Dual<T> &a, const Dual<T> &b) { return primal(a) >= primal(b); }
    template <class T> bool operator==(const Dual<T> &a, const Dual<T> &b) { return a.v == b.v && a.d == b.d; }
    template <class T> bool operator!=(const Dual<T> &a, const Dual<T> &b) { return !(a == b); }
    template <class T> bool operator<(const Dual<T> &a, double b) { return primal(a) < b; }
    template <class T> bool operator>(const Dual<T> &a, double b) { return primal(a) > b; }

    /// sin(a + a'ε) = sin a + a' cos a ε
    template <class T> Dual<T> sin(const Dual<T> &a)
    {
        using std::cos;
        using std::sin;
        return {sin(a.v), cos(a.v) * a.d};
    }
    template <class T> Dual<T> cos(const Dual<T> &a)
    {
        using std::cos;
        using std::sin;
        return {cos(a.v), -(sin(a.v) * a.d)};
    }
    /// tan' = 1 + tan²
    template <class T> Dual<T> tan(const Dual<T> &a)
    {
        using std::tan;
        const T t = tan(a.v);
        return {t, (1.0 + t * t) * a.d};
    }
    template <class T> Dual<T> exp(const Dual<T> &a)
    {
        using std::exp;
        const T e = exp(a.v);
        return {e, e * a.d};
    }
    template <class T> Dual<T> log(const Dual<T> &a)
    {
        using std::log;
        return {log(a.v), a.d / a.v};
    }
    template <class T> Dual<T> sqrt(const Dual<T> &a)
    {
        using std::sqrt;
        const T r = sqrt(a.v);
        return {r, a.d / (2.0 * r)};
    }
    template <class T> Dual<T> atan(const Dual<T> &a)
    {
        using std::atan;
        return {atan(a.v), a.d / (1.0 + a.v * a.v)};
    }
    /// atan2(y, x)' = (x y' − y x')/(x² + y²)
    template <class T> Dual<T> atan2(const Dual<T> &y, const Dual<T> &x)
    {
        using std::atan2;
        return {atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / (x.v * x.v + y.v * y.v)};
    }
    /// (a^p)' = p a^{p−1} a'
    template <class T> Dual<T> pow(const Dual<T> &a, double p)
    {
        using std::pow;
        return {pow(a.v, p), p * pow(a.v, p - 1.0) * a.d};
    }
    template <class T> Dual<T> abs(const Dual<T> &a) { return primal(a) < 0.0 ? -a : a; }
    template <class T> bool isfinite(const Dual<T> &a)
    {
        using std::isfinite;
        return isfinite(a.v) && isfinite(a.d);
    }
}  // namespace kinosteer::lie

namespace Eigen
{
    /// Lets Eigen matrices hold duals (element-wise use; no BLAS).
    template <class T>
    struct NumTraits<kinosteer::lie::Dual<T>> : GenericNumTraits<kinosteer::lie::Dual<T>>
    {
        using Real = kinosteer::lie::Dual<T>;
        using NonInteger = kinosteer::lie::Dual<T>;
        using Nested = kinosteer::lie::Dual<T>;
        using Literal = kinosteer::lie::Dual<T>;
        enum
        {
            IsComplex = 0,
            IsInteger = 0,
            IsSigned = 1,
            RequireInitialization = 1,
            ReadCost = 2 * NumTraits<T>::ReadCost,
            AddCost = 2 * NumTraits<T>::AddCost,
            MulCost = 3 * NumTraits<T>::MulCost
        };
        static Real epsilon() { return Real(NumTraits<double>::epsilon()); }
        static Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
        static int digits10() { return NumTraits<double>::digits10(); }
    };
}  // namespace Eigen
