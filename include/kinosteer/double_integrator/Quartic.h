#pragma once
/// @file Quartic.h
/// Real roots of the depressed quartic x⁴ + p·x² + q·x + r = 0 (Ferrari's method with a
/// trigonometric/Cardano resolvent cubic, Newton-polished), allocation-free: the kernel
/// of the fixed-final-state double-integrator connection.

namespace kinosteer
{
    /// Finds the real roots of x⁴ + p·x² + q·x + r = 0 and writes them (ascending, each
    /// polished by Newton steps on the quartic) to @p roots. Double roots may be reported
    /// once or twice. Inputs must be finite.
    /// @return the number of roots written (0–4).
    int solveDepressedQuartic(double p, double q, double r, double roots[4]);
}  // namespace kinosteer
