#ifndef RAPTOR_UTILS_H
#define RAPTOR_UTILS_H

#include <Eigen/Dense>
#include <string>

#include "RaptorError.h"

namespace RAPTOR {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

/// Sign with sign(0) = 0, as used for Coulomb friction.
inline double sign(double x) {
    return (x > 0.0) - (x < 0.0);
}

/// Throws RaptorError "<where>: <what> has size <actual>, expected <expected>" unless equal.
/// The const char* form builds no string unless it throws (for hot paths).
void check_size(const std::string& where, const std::string& what, Eigen::Index actual,
                Eigen::Index expected);
inline void check_size(const char* where, const char* what, Eigen::Index actual,
                       Eigen::Index expected) {
    if (actual != expected) {
        check_size(std::string(where), std::string(what), actual, expected);
    }
}

/// Throws RaptorError naming the first non-finite entry of v.
void check_finite(const std::string& where, const std::string& what, const Eigen::VectorXd& v);

/// Throws RaptorError "<owner>::<caller>: z has size ..., expected varLength" or "... z(k) is nan"
/// unless z has varLength finite entries; builds no string when z is fine (a hot path).
inline void check_decision_vector(const std::string& owner, const char* caller,
                                  const Eigen::VectorXd& z, Eigen::Index varLength) {
    if (z.size() != varLength || !z.allFinite()) {
        check_size(owner + "::" + caller, "z", z.size(), varLength);
        check_finite(owner + "::" + caller, "z", z);
    }
}

/// Formats a number compactly for messages ("1.5", "-inf", "nan").
std::string to_string(double value);

}  // namespace RAPTOR

#endif
