#ifndef RAPTOR_POLYNOMIAL_H
#define RAPTOR_POLYNOMIAL_H

#include "Trajectories.h"

namespace RAPTOR {

/// Each joint follows a polynomial in time of the given degree:
///   q_j(t) = sum_{k=0}^{degree} z[j*(degree+1) + k] t^k.
/// varLength = Nact * (degree + 1). Linear in z: all Hessians are zero.
class Polynomial : public Trajectories {
  public:
    Polynomial(double T, int N, int Nact, TimeDiscretization discretization, int degree);
    Polynomial(const VecX& tspan, int Nact, int degree);

    std::string name() const override { return "Polynomial"; }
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
