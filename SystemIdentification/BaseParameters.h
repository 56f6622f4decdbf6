#ifndef RAPTOR_BASE_PARAMETERS_H
#define RAPTOR_BASE_PARAMETERS_H

#include <memory>
#include <string>
#include <vector>

#include "Regressor.h"

namespace RAPTOR {

/// The identifiable (base) parameters of a model, found numerically (Gautier, "Numerical
/// calculation of the base inertial parameters of robots", 1991): the regressor stacked over
/// random states, W (samples nv x P), is factored by column-pivoted Householder QR,
/// W Pi = Q [R11 R12], rank r = the number of pivots above threshold * the largest. The first r
/// pivoted columns are independent; the others are combinations of them, W2 = W1 beta with
/// beta = R11^-1 R12, so that W pi = W1 (pi1 + beta pi2) for every pi:
///   pi_base = K pi,  K = [1 beta] Pi^T  (r x P),  Y pi = Y_base pi_base,
///   Y_base = the columns `independent` of Y (nv x r).
/// The states are uniform within the position limits (+-pi where unbounded), +-the velocity
/// limits (+-2 where unbounded) and +-5 (rad/s^2 or m/s^2), from a fixed seed.
class BaseParameters {
  public:
    explicit BaseParameters(std::shared_ptr<const Model> model, int samples = 200,
                            unsigned seed = 1, double threshold = 1e-9);
    virtual ~BaseParameters() = default;

    int num_parameters() const { return static_cast<int>(K.cols()); }
    int num_base() const { return static_cast<int>(independent.size()); }
    /// Y_base (nv x r) from a full regressor Y (nv x P).
    MatX base_regressor(const MatX& Y) const;
    /// pi_base = K pi.
    VecX base_parameters(const VecX& pi) const { return K * pi; }
    /// Base parameter k in words: "link_2.Izz + 0.09 link_3.m - 0.3 link_3.hz" (terms with
    /// |coefficient| < 1e-6 left out, for reading; K has them all).
    std::string describe(int k) const;

    std::shared_ptr<const Model> model;
    std::vector<int> independent;         // full-parameter index of each base parameter (dim r)
    MatX K;                               // r x P
    std::vector<std::string> full_names;  // parameter_names(model), dim P
};

}  // namespace RAPTOR

#endif
