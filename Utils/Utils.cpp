#include "Utils.h"

#include <cmath>
#include <sstream>

namespace RAPTOR {

void check_size(const std::string& where, const std::string& what, Eigen::Index actual,
                Eigen::Index expected) {
    if (actual != expected) {
        throw RaptorError(where + ": " + what + " has size " + std::to_string(actual) +
                          ", expected " + std::to_string(expected));
    }
}

void check_finite(const std::string& where, const std::string& what, const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); i++) {
        if (!std::isfinite(v(i))) {
            if (what == "z") {  // so that a composite trajectory can restate the index
                throw DecisionVectorError(where, static_cast<long>(i),
                                          "is " + to_string(v(i)) + ", expected a finite number");
            }
            throw RaptorError(where + ": " + what + "(" + std::to_string(i) + ") is " +
                              to_string(v(i)) + ", expected a finite number");
        }
    }
}

std::string to_string(double value) {
    std::ostringstream out;
    out.precision(10);
    out << value;
    return out.str();
}

}  // namespace RAPTOR
