#include "PoseInverseKinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "FrameKinematics.h"

namespace RAPTOR {

namespace {

/// The rotation vector (axis times angle) of R, angle in [0, pi].
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

}  // namespace

PoseIkResult solve_pose_goal(std::shared_ptr<const Model> model, const PoseGoal& goal,
                             const VecX& q_near, const std::function<bool(const VecX&)>& accept,
                             const PoseIkSettings& settings) {
    if (!model) {
        throw RaptorError("solve_pose_goal: no model");
    }
    const int n = model->nv();
    if (q_near.size() != n) {
        throw RaptorError("solve_pose_goal: q_near has size " + std::to_string(q_near.size()) +
                          ", the model has nv = " + std::to_string(n));
    }
    // RaptorError naming the link when the model has no such frame.
    FrameKinematics fk(model, goal.link, Transform(Eigen::Matrix3d::Identity(), goal.offset));
    const bool oriented = goal.rotation.has_value();
    const double position_aim = std::max(settings.floor, settings.aim * goal.position_tolerance);
    const double rotation_aim = std::max(settings.floor, settings.aim * goal.rotation_tolerance);
    const double position_ok = std::max(settings.floor, goal.position_tolerance);
    const double rotation_ok = std::max(settings.floor, goal.rotation_tolerance);
    VecX lower = model->position_lower(), upper = model->position_upper();
    for (int j = 0; j < n; j++) {
        if (!std::isfinite(lower(j)) || !std::isfinite(upper(j))) {
            lower(j) = -M_PI;  // a continuous joint: one turn covers it
            upper(j) = M_PI;
        }
    }
    std::mt19937 rng(settings.seed);
    PoseIkResult result;
    double best_position = std::numeric_limits<double>::infinity(), best_rotation = 0.0;
    const int rows = oriented ? 6 : 3;
    VecX error(rows);
    MatX J(rows, n);
    auto errors = [&](const VecX& q) {
        fk.compute(q, true);
        error.head<3>() = goal.position - fk.position;
        if (oriented) {
            error.tail<3>() = rotation_vector(*goal.rotation * fk.rotation.transpose());
        }
    };
    for (int attempt = 0; attempt < std::max(1, settings.attempts); attempt++) {
        VecX q(n);
        if (attempt == 0) {
            q = q_near.cwiseMax(lower).cwiseMin(upper);
        } else {
            for (int j = 0; j < n; j++) {
                q(j) = std::uniform_real_distribution<double>(lower(j), upper(j))(rng);
            }
        }
        result.attempts = attempt + 1;
        for (int step = 0; step <= settings.iterations; step++) {
            errors(q);
            const double pe = error.head<3>().norm(), re = oriented ? error.tail<3>().norm() : 0.0;
            if (pe < best_position) {
                best_position = pe;
                best_rotation = re;
            }
            if (pe <= position_aim && re <= rotation_aim) {
                break;
            }
            if (step == settings.iterations) {
                break;
            }
            J.topRows<3>() = fk.jacobian_position;
            if (oriented) {
                J.bottomRows<3>() = fk.jacobian_rotation;
            }
            // dq = J^T (J J^T + lambda^2 I)^-1 e: the damped least-squares step.
            const MatX JJt = J * J.transpose() + settings.damping * MatX::Identity(rows, rows);
            const VecX dq = J.transpose() * JJt.ldlt().solve(error);
            q = (q + dq).cwiseMax(lower).cwiseMin(upper);
        }
        errors(q);
        const double pe = error.head<3>().norm(), re = oriented ? error.tail<3>().norm() : 0.0;
        if (pe <= position_ok && re <= rotation_ok) {
            if (!accept || accept(q)) {
                result.success = true;
                result.q = q;
                result.position_error = pe;
                result.rotation_error = re;
                return result;
            }
            result.rejected++;
        }
    }
    std::ostringstream why;
    why << "no inverse kinematics solution for link '" << goal.link << "' after " << result.attempts
        << " starts: ";
    if (result.rejected > 0) {
        why << result.rejected << " reached the pose within its tolerances but were refused "
            << "(in collision)";
    } else {
        why << "the closest reached " << best_position * 1e3 << " mm";
        if (oriented) {
            why << " and " << best_rotation << " rad";
        }
        why << " from the goal (tolerances " << goal.position_tolerance * 1e3 << " mm";
        if (oriented) {
            why << ", " << goal.rotation_tolerance << " rad";
        }
        why << ")";
    }
    result.failure = why.str();
    result.position_error = best_position;
    result.rotation_error = best_rotation;
    return result;
}

}  // namespace RAPTOR
