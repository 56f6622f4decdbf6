#include "ControlPointLimits.h"

#include <cmath>

namespace RAPTOR {

namespace {

const char* kName = "ControlPointLimits";

/// The B-spline that carries the control points: traj itself, or a TimeScaled's path.
const BSplineCurves* spline_of(const std::shared_ptr<Trajectories>& traj) {
    if (!traj) {
        throw RaptorError(std::string(kName) + ": trajectory is null");
    }
    if (auto spline = std::dynamic_pointer_cast<BSplineCurves>(traj)) {
        return spline.get();
    }
    if (auto scaled = std::dynamic_pointer_cast<TimeScaled>(traj)) {
        if (auto spline = std::dynamic_pointer_cast<BSplineCurves>(scaled->path)) {
            return spline.get();
        }
    }
    throw RaptorError(std::string(kName) +
                      ": needs a BSplineCurves or a TimeScaled around one, got " + traj->name());
}

/// Column c: the derivative control points of the unit vector e_c (joint 0; every joint
/// shares the knots), (control_points - order) x control_points.
MatX control_point_map(const std::shared_ptr<Trajectories>& traj, int order) {
    const BSplineCurves* spline = spline_of(traj);
    const int C = spline->control_points;
    MatX M = MatX::Zero(C - order, C);
    VecX unit = VecX::Zero(spline->varLength);
    for (int c = 0; c < C; c++) {
        unit(c) = 1.0;
        M.col(c) = spline->derivative_control_points(unit, order).row(0).transpose();
        unit(c) = 0.0;
    }
    return M.unaryExpr([](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; });
}

void check_order(const std::string& who, const BSplineCurves& spline, int order, int highest) {
    if (order < 1 || order > std::min(spline.degree, highest)) {
        throw RaptorError(who + ": order " + std::to_string(order) +
                          " (1: velocity, 2: acceleration) must be within 1 .. " +
                          (highest < spline.degree
                               ? std::to_string(highest)
                               : "the degree " + std::to_string(spline.degree)));
    }
}

int count_rows(const std::string& who, const std::shared_ptr<Trajectories>& traj, int order,
               const VecX& limit, int points) {
    const BSplineCurves* spline = spline_of(traj);
    check_order(who, *spline, order, spline->degree);
    check_size(who, "limit", limit.size(), traj->Nact);
    int bounded = 0;
    for (int j = 0; j < traj->Nact; j++) {
        if (!(limit(j) > 0.0)) {
            throw RaptorError(who + ": the limit of joint " + std::to_string(j) + " is " +
                              to_string(limit(j)) + ", must be > 0 (+inf: unbounded)");
        }
        bounded += std::isfinite(limit(j));
    }
    const int sides = traj->duration_index() >= 0 ? 2 : 1;
    return bounded * points * sides;
}

/// Row i, column c: the order-th derivative of basis function c at instants(i) (joint 0).
MatX instant_map(const std::shared_ptr<Trajectories>& traj, int order, const VecX& instants) {
    const BSplineCurves* spline = spline_of(traj);
    const std::string who = "SampledDerivativeLimits";
    check_order(who, *spline, order, 2);
    const double end = spline->tspan(spline->N - 1);
    const int C = spline->control_points;
    MatX M = MatX::Zero(instants.size(), C);
    VecX unit = VecX::Zero(spline->varLength), q, q_d, q_dd;
    for (int i = 0; i < instants.size(); i++) {
        if (!(instants(i) >= 0.0 && instants(i) <= end)) {
            throw RaptorError(who + ": instant " + std::to_string(i) + " = " +
                              to_string(instants(i)) + " is outside the B-spline's span [0, " +
                              to_string(end) + "]");
        }
        for (int c = 0; c < C; c++) {
            unit(c) = 1.0;
            spline->compute(unit, instants(i), q, q_d, q_dd);
            M(i, c) = order == 1 ? q_d(0) : q_dd(0);
            unit(c) = 0.0;
        }
    }
    return M.unaryExpr([](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; });
}

}  // namespace

ControlPointLimits::ControlPointLimits(std::shared_ptr<Trajectories> traj_in, int order_in,
                                       const VecX& limit_in,
                                       std::vector<std::string> joint_names_in)
    : ControlPointLimits(kName, traj_in, order_in, limit_in, std::move(joint_names_in),
                         control_point_map(traj_in, order_in)) {}

ControlPointLimits::ControlPointLimits(std::string name_in, std::shared_ptr<Trajectories> traj_in,
                                       int order_in, const VecX& limit_in,
                                       std::vector<std::string> joint_names_in, MatX M)
    : Constraints(name_in,
                  count_rows(name_in, traj_in, order_in, limit_in, static_cast<int>(M.rows())),
                  traj_in->varLength),
      traj(std::move(traj_in)),
      order(order_in),
      limit(limit_in),
      joint_names(std::move(joint_names_in)),
      M_(std::move(M)) {
    if (!joint_names.empty()) {
        check_size(name, "joint_names", static_cast<Eigen::Index>(joint_names.size()), traj->Nact);
    }
    spline_ = spline_of(traj);
    duration_index_ = traj->duration_index();
    control_points_ = spline_->control_points;
    const int C = control_points_, P = static_cast<int>(M_.rows());
    for (int j = 0; j < traj->Nact; j++) {
        if (!std::isfinite(limit(j))) {
            continue;
        }
        for (int i = 0; i < P; i++) {
            std::vector<int> columns;
            for (int c = 0; c < C; c++) {
                if (M_(i, c) != 0.0) {
                    columns.push_back(j * C + c);
                }
            }
            if (duration_index_ >= 0) {
                columns.push_back(duration_index_);
                for (int side : {+1, -1}) {
                    declare_row(static_cast<int>(rows.size()), columns);
                    rows.push_back({j, i, side});
                }
            } else {
                declare_row(static_cast<int>(rows.size()), columns);
                rows.push_back({j, i, 0});
            }
        }
    }
    finish_pattern();
}

void ControlPointLimits::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    check_size(name + "::compute", "z", z.size(), varLength);
    const int C = control_points_;
    const double T = duration_index_ >= 0 ? z(duration_index_) : 1.0;
    if (duration_index_ >= 0 && !(T > 0.0)) {
        throw RaptorError(name + ": the duration z(" + std::to_string(duration_index_) +
                          ") = " + to_string(T) + " must be > 0 (give it a positive lower bound)");
    }
    const double Tk = std::pow(T, order);
    const double dTk = order * std::pow(T, order - 1);
    const double ddTk = order * (order - 1) * std::pow(T, order - 2);
    for (int k = 0; k < m; k++) {
        const Row& r = rows[k];
        const double D = M_.row(r.point).dot(z.segment(r.joint * C, C));
        g(k) = D - r.side * limit(r.joint) * Tk;
        if (compute_derivatives) {
            pg_pz.row(k).segment(r.joint * C, C) = M_.row(r.point);
            if (r.side != 0) {
                pg_pz(k, duration_index_) = -r.side * limit(r.joint) * dTk;
            }
        }
        if (compute_hessian && r.side != 0) {
            pg_pz_pz(k)(duration_index_, duration_index_) = -r.side * limit(r.joint) * ddTk;
        }
    }
}

void ControlPointLimits::weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) {
    check_size(name + "::weighted_hessian", "lambda", lambda.size(), m);
    check_size(name + "::weighted_hessian", "z", z.size(), varLength);
    if (duration_index_ < 0 || order < 2) {
        return;  // linear rows
    }
    const double T = z(duration_index_);
    const double ddTk = order * (order - 1) * std::pow(T, order - 2);
    double sum = 0.0;
    for (int k = 0; k < m; k++) {
        sum += lambda(k) * -rows[k].side * limit(rows[k].joint) * ddTk;
    }
    H(duration_index_, duration_index_) += sum;
}

void ControlPointLimits::fill_bounds() {
    const double inf = std::numeric_limits<double>::infinity();
    for (int k = 0; k < m; k++) {
        const Row& r = rows[k];
        g_lb(k) = r.side == 0 ? -limit(r.joint) : (r.side > 0 ? -inf : 0.0);
        g_ub(k) = r.side == 0 ? limit(r.joint) : (r.side > 0 ? 0.0 : inf);
    }
}

std::string ControlPointLimits::row_description(int k) const {
    const Row& r = rows[k];
    const std::string joint =
        joint_names.empty() ? "joint " + std::to_string(r.joint) : joint_names[r.joint];
    return std::string(order == 1   ? "velocity"
                       : order == 2 ? "acceleration"
                                    : "derivative") +
           " control point " + std::to_string(r.point) + " of " + joint +
           (r.side > 0   ? " (upper side)"
            : r.side < 0 ? " (lower side)"
                         : "") +
           " (all t)";
}

std::shared_ptr<Constraints> ControlPointLimits::on_grid(Regrid& grid) const {
    std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
    return moved ? std::make_shared<ControlPointLimits>(moved, order, limit, joint_names) : nullptr;
}

SampledDerivativeLimits::SampledDerivativeLimits(std::shared_ptr<Trajectories> traj_in,
                                                 int order_in, const VecX& limit_in,
                                                 const VecX& instants_in,
                                                 std::vector<std::string> joint_names_in)
    : ControlPointLimits("SampledDerivativeLimits", traj_in, order_in, limit_in,
                         std::move(joint_names_in), instant_map(traj_in, order_in, instants_in)),
      instants(instants_in) {}

std::string SampledDerivativeLimits::row_description(int k) const {
    const Row& r = rows[k];
    const std::string joint =
        joint_names.empty() ? "joint " + std::to_string(r.joint) : joint_names[r.joint];
    return std::string(order == 1 ? "velocity" : "acceleration") + " of " + joint +
           " at s = " + to_string(instants(r.point)) +
           (r.side > 0   ? " (upper side)"
            : r.side < 0 ? " (lower side)"
                         : "");
}

std::shared_ptr<Constraints> SampledDerivativeLimits::on_grid(Regrid& grid) const {
    std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
    return moved ? std::make_shared<SampledDerivativeLimits>(moved, order, limit, instants,
                                                             joint_names)
                 : nullptr;
}

}  // namespace RAPTOR
