#ifndef RAPTOR_BSPLINE_CURVES_H
#define RAPTOR_BSPLINE_CURVES_H

#include "Trajectories.h"

namespace RAPTOR {

/// The clamped uniform knot vector of a B-spline of degree p with n control points (n >= p + 1):
/// p + 1 zeros, the interior knots k / (n - p), k = 1 .. n - p - 1, and p + 1 ones (n + p + 1
/// knots on [0, 1]).
VecX clamped_uniform_knots(int degree, int control_points);

/// The p + 1 B-spline basis functions of degree p that are nonzero at s in [0, 1] (knots:
/// clamped_uniform_knots), with their first and second derivatives in s; returns the index of
/// the first (b(k) multiplies control point first + k). Outside [0, 1] the end spans' polynomials
/// continue. Cox-de Boor recursion with the
/// derivative triangle of Piegl and Tiller (The NURBS Book, algorithm A2.3), written here.
int bspline_basis(int degree, const VecX& knots, double s, BasisVector& b, BasisVector& b_s,
                  BasisVector& b_ss);

/// Each joint follows a clamped uniform B-spline of the given degree with `control_points`
/// control points over [0, T], s = t / T:
///   q_j(t) = sum_k N_{k,degree}(s) z[j * control_points + k],
/// z holds the control points of joint 0, then of joint 1, ... Local support: at any time only
/// degree + 1 control points per joint act, so a long path is followed by adding control
/// points without raising the degree. The curve starts at the first control point and ends at
/// the last; q_d(0) = degree (n - degree) (P_1 - P_0) / T, so rest to rest is P_0 = P_1 = P_2 at
/// the start (and the last three equal at the end). With control_points = degree + 1 it is the
/// Bezier curve of that degree. Linear in z. varLength = Nact * control_points.
///
/// Between samples, the convex hull bounds the motion: q_j(t) lies between the smallest and
/// largest of joint j's control points, q_d and q_dd between those of derivative_control_points.
class BSplineCurves : public Trajectories {
  public:
    BSplineCurves(double T, int N, int Nact, TimeDiscretization discretization, int degree,
                  int control_points);
    /// T is the last time of tspan.
    BSplineCurves(const VecX& tspan, int Nact, int degree, int control_points);

    std::string name() const override { return "BSplineCurves"; }
    std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override {
        return copy_on_grid(*this, tspan);
    }
    bool hessian_is_zero() const override { return true; }
    std::vector<int> joint_dependencies(int j) const override {
        return z_range(j * control_points, control_points);
    }
    /// The degree + 1 control points of joint j whose basis functions act at tspan(i).
    std::vector<int> instance_dependencies(int i, int j) const override;

    /// The control points of the order-th time derivative (order 1: q_d, 2: q_dd), Nact x
    /// (control_points - order): the derivative is a B-spline of degree - order on the inner
    /// knots, so its values at every t in [0, T] lie between the row's smallest and largest
    /// entries. Order 0 gives z's control points themselves. Zero columns when order > degree.
    MatX derivative_control_points(const VecX& z, int order) const;

    int degree = 0;
    int control_points = 0;
    VecX knots;  // clamped_uniform_knots(degree, control_points)

  protected:
    void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq, MatX* pq_d,
                  MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const override;
};

}  // namespace RAPTOR

#endif
