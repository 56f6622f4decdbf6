#ifndef RAPTOR_EVALUATION_CACHE_H
#define RAPTOR_EVALUATION_CACHE_H

#include <Eigen/Dense>

namespace RAPTOR {

/// The seed API's caching rule, shared by every computing class: remember the last z and how far
/// its evaluation went (1: values, 2: and Jacobians, 3: and Hessians), so that a call asking for
/// no more at the same z does no work, and one asking for more recomputes.
class EvaluationCache {
  public:
    static int order(bool compute_derivatives, bool compute_hessian) {
        return compute_hessian ? 3 : (compute_derivatives ? 2 : 1);
    }
    /// True when z was evaluated at this order or higher. Otherwise the cache is invalid until
    /// store(), so an evaluation that throws half-way is never served.
    bool up_to_date(const Eigen::VectorXd& z, int order) {
        if (level_ >= order && z == z_) {
            return true;
        }
        level_ = 0;
        return false;
    }
    /// Nothing is up to date until the next store() (the storage of z is kept).
    void invalidate() { level_ = 0; }
    void store(const Eigen::VectorXd& z, int order) {
        z_ = z;
        level_ = order;
    }

  private:
    Eigen::VectorXd z_;
    int level_ = 0;
};

}  // namespace RAPTOR

#endif
