#ifndef RAPTOR_POLYNOMIAL_PIECES_H
#define RAPTOR_POLYNOMIAL_PIECES_H

#include <string>
#include <vector>

#include "Interval.h"
#include "Trajectories.h"

namespace RAPTOR {

/// One polynomial piece of one joint in the Bernstein basis: for t in [start, start + length],
///   x(t) = sum_{i=0}^{n} coefficients[i] C(n, i) u^i (1 - u)^(n - i),  u = (t - start) / length.
/// Each coefficient is an interval holding the exact one (the conversion from the class's own
/// parameters is done in outward-rounded interval arithmetic); start and length are intervals
/// too (a B-spline's knots times a free duration). By the convex-hull property x(t) lies between
/// the smallest and largest coefficient on the whole piece; coefficients[0] and [n] are the
/// exact values at its two ends.
struct BernsteinPiece {
    Interval start, length;
    std::vector<Interval> coefficients;

    int degree() const { return static_cast<int>(coefficients.size()) - 1; }
    /// The time derivative: degree n - 1, n (c_{i+1} - c_i) / length (a constant 0 when n = 0).
    BernsteinPiece derivative() const;
    /// An enclosure of x at u in [0, 1] (de Casteljau in interval arithmetic).
    Interval at(double u) const;
    /// The two halves at u = 1/2 (de Casteljau): each a piece of the same degree on half the span.
    void split(BernsteinPiece& left, BernsteinPiece& right) const;
};

/// A trajectory's joints as polynomial pieces in t over [0, T]: joints[j] lists joint j's pieces
/// in time order. Empty with `unsupported` set when the class has no polynomial form.
struct PolynomialPieces {
    std::vector<std::vector<BernsteinPiece>> joints;
    /// Why there are no pieces ("FourierCurves: not a polynomial in t"); empty on success.
    std::string unsupported;
    /// The derivative of order 0, 1 or 2 of every piece (positions, velocities, accelerations).
    PolynomialPieces derivative(int order) const;
};

/// The exact pieces of `traj` at z, for the classes that are polynomials in t on each piece:
/// Polynomial (monomials in t), BezierCurves, ArmourBezierCurves (its fixed start points
/// computed in intervals), BSplineCurves (each knot span's Bezier points from the blossom, in
/// intervals) and TimeScaled around any of them (the path's pieces stretched by T = z's last
/// entry). Other classes (FourierCurves, FixedFrequencyFourierCurves, Plain, TrajectoryGroup, a
/// user's class) come back with `unsupported` naming them. RaptorError when z has the wrong
/// size or is not finite.
PolynomialPieces polynomial_pieces(const Trajectories& traj, const Eigen::VectorXd& z);

}  // namespace RAPTOR

#endif
