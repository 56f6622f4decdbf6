#ifndef RAPTOR_BEZIER_CURVES_H
#define RAPTOR_BEZIER_CURVES_H

#include "Trajectories.h"

namespace RAPTOR {

/// Bernstein basis of degree n at s, b_k = C(n, k) s^k (1 - s)^(n - k), k = 0..n, and its first
/// and second derivatives with respect to s (de Casteljau recursion, stable on [0, 1]).
void bernstein_basis(int n, double s, BasisVector& b, BasisVector& b_s, BasisVector& b_ss);

/// Each joint follows a Bezier curve of the given degree over [0, T] with s = t / T:
///   q_j(t) = sum_{k=0}^{degree} B_{k,degree}(s) z[j*(degree+1) + k],
/// so z holds the control points of joint 0, then of joint 1, ... The curve starts at the
/// first control point and ends at the last. varLength = Nact * (degree + 1). Linear in z.
class BezierCurves : public Trajectories {
  public:
    BezierCurves(double T, int N, int Nact, TimeDiscretization discretization, int degree);
    /// T is the last time of tspan.
    BezierCurves(const VecX& tspan, int Nact, int degree);

    std::string name() const override { return "BezierCurves"; }
    std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override {
        return copy_on_grid(*this, tspan);
    }
    bool hessian_is_zero() const override { return true; }
    std::vector<int> joint_dependencies(int j) const override {
        return z_range(j * (degree + 1), degree + 1);
    }

    int degree = 0;

  protected:
    void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq, MatX* pq_d,
                  MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const override;
};

}  // namespace RAPTOR

#endif
