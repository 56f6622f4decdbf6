#ifndef RAPTOR_POLYNOMIAL_PIECES_H
#define RAPTOR_POLYNOMIAL_PIECES_H

#include <memory>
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
///
/// A class that is not a polynomial in t (FourierCurves) gives pieces that *enclose* it: a
/// Taylor polynomial whose coefficients are widened by its remainder bound (`remainder` true;
/// the hull, the end values and the halves of `split` still enclose x). Differentiating such
/// coefficients would not enclose dx/dt, so those pieces carry the enclosure of the derivative
/// in `rate`, built from the class itself.
struct BernsteinPiece {
    BernsteinPiece() = default;
    BernsteinPiece(const Interval& start, const Interval& length,
                   std::vector<Interval> coefficients)
        : start(start), length(length), coefficients(std::move(coefficients)) {}

    Interval start, length;
    std::vector<Interval> coefficients;
    /// dx/dt on the same span when it cannot come from the coefficients (null: it can).
    std::shared_ptr<const BernsteinPiece> rate;
    /// The coefficients enclose x with a remainder (derivative() then needs `rate`).
    bool remainder = false;

    int degree() const { return static_cast<int>(coefficients.size()) - 1; }
    /// The time derivative: `rate` when set; else degree n - 1, n (c_{i+1} - c_i) / length (a
    /// constant 0 when n = 0). RaptorError for a remainder piece without `rate` (an order of
    /// derivative its class did not enclose).
    BernsteinPiece derivative() const;
    /// An enclosure of x at u in [0, 1] (de Casteljau in interval arithmetic).
    Interval at(double u) const;
    /// The two halves at u = 1/2 (de Casteljau): each a piece of the same degree on half the
    /// span (and `rate` split the same way).
    void split(BernsteinPiece& left, BernsteinPiece& right) const;
    /// The same function on a new time axis, t' = scale t + shift, its values times `factor`:
    /// x'(t') = factor x((t' - shift) / scale) (`rate` follows with factor / scale).
    BernsteinPiece retimed(const Interval& scale, const Interval& shift,
                           const Interval& factor) const;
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

/// The pieces of `traj` at z. Exact for the classes that are polynomials in t on each piece:
/// Polynomial (monomials in t), BezierCurves, ArmourBezierCurves (its fixed start points
/// computed in intervals), BSplineCurves (each knot span's Bezier points from the blossom, in
/// intervals). Enclosing for FourierCurves and FixedFrequencyFourierCurves: pieces on which the
/// highest harmonic turns by at most kFourierTurn rad, each sine and cosine a Taylor polynomial
/// of degree kFourierDegree plus its remainder bound, with `rate` pieces for q_d and q_dd built
/// the same way (q_dd has no rate: no third derivative). TimeScaled around any of them (the
/// path's pieces stretched by T = z's last entry) and TrajectoryGroup of any of them (each
/// member's pieces shifted by its start time). Other classes (Plain, a user's class or
/// subclass) come back with `unsupported` naming them. RaptorError when z has the wrong size or
/// is not finite.
PolynomialPieces polynomial_pieces(const Trajectories& traj, const Eigen::VectorXd& z);

/// Fourier pieces: the Taylor degree, and the angle the highest harmonic turns on one piece
/// (its remainder is then below 0.25^11 / 11! = 6e-15 of the harmonic's amplitude).
constexpr int kFourierDegree = 10;
constexpr double kFourierTurn = 0.25;

}  // namespace RAPTOR

#endif
