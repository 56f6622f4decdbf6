// Prints RAPTOR's C++ results at fixed inputs as JSON, for python/tests to compare the bindings
// with (the same numbers must come out of Python to rounding).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "RAPTOR.h"

using namespace RAPTOR;

namespace {

std::string json(const MatX& M) {
    std::ostringstream out;
    out.precision(17);
    out << "[";
    for (Eigen::Index r = 0; r < M.rows(); r++) {
        out << (r ? "," : "") << "[";
        for (Eigen::Index c = 0; c < M.cols(); c++) {
            out << (c ? "," : "") << M(r, c);
        }
        out << "]";
    }
    out << "]";
    return out.str();
}

VecX ramp(int n, double first, double step) {
    VecX v(n);
    for (int i = 0; i < n; i++) {
        v(i) = first + step * i;
    }
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: reference_values URDF\n";
        return 2;
    }
    std::cout.precision(17);
    const auto model = std::make_shared<const Model>(Model::from_urdf(argv[1]));
    const int n = model->nv();
    const VecX q = ramp(n, 0.1, 0.15), v = ramp(n, -0.3, 0.1), a = ramp(n, 0.5, -0.2),
               lambda = ramp(n, 1.0, -0.3);
    RneaSecondDerivatives s(model);
    s.compute(q, v, a);
    std::cout << "{\"tau\":" << json(s.tau.transpose()) << ",\"dtau_dq\":" << json(s.dtau_dq)
              << ",\"dtau_dv\":" << json(s.dtau_dv) << ",\"dtau_da\":" << json(s.dtau_da)
              << ",\"d2tau_dq2_last\":" << json(s.d2tau_dq2[n - 1]);
    s.compute_weighted(q, v, a, lambda);
    std::cout << ",\"H_qq\":" << json(s.H_qq) << ",\"H_qv\":" << json(s.H_qv);
    FrameKinematics fk(model, model->frames().back().name);
    fk.compute(q, true, true);
    std::cout << ",\"frame\":\"" << model->frames().back().name << "\""
              << ",\"position\":" << json(fk.position.transpose())
              << ",\"rotation\":" << json(fk.rotation)
              << ",\"jacobian_position\":" << json(fk.jacobian_position)
              << ",\"hessian_position_z\":" << json(fk.hessian_position[2]);
    Polynomial poly(1.5, 6, n, Chebyshev, 4);
    const VecX z = ramp(poly.varLength, -0.5, 0.03);
    poly.compute(z, true, true);
    std::cout << ",\"poly_q3\":" << json(poly.q(3).transpose())
              << ",\"poly_pq_dd_pz3\":" << json(poly.pq_dd_pz(3));
    VecX q_t, q_d_t, q_dd_t;
    poly.compute(z, 0.7, q_t, q_d_t, q_dd_t);
    std::cout << ",\"poly_at_q_d\":" << json(q_d_t.transpose());
    auto traj = std::make_shared<Polynomial>(1.5, 6, n, Chebyshev, 4);
    TorqueLimits torque(std::make_shared<InverseDynamics>(model, traj), VecX::Constant(n, 30.0));
    torque.compute(z, true, false);
    MatX H = MatX::Zero(traj->varLength, traj->varLength);
    torque.weighted_hessian(z, ramp(torque.m, 0.2, 0.01), H);
    std::cout << ",\"torque_g\":" << json(torque.g.transpose())
              << ",\"torque_weighted_hessian_row0\":" << json(H.row(0));
    // Every trajectory class at one instance, and the costs and other blocks on the polynomial.
    const VecX zeros = VecX::Zero(n), ones = VecX::Constant(n, 1.0);
    const std::vector<std::pair<std::string, std::shared_ptr<Trajectories>>> families = {
        {"Polynomial", std::make_shared<Polynomial>(1.5, 6, n, Chebyshev, 4)},
        {"BezierCurves", std::make_shared<BezierCurves>(1.5, 6, n, Uniform, 5)},
        {"BSplineCurves", std::make_shared<BSplineCurves>(1.5, 6, n, Chebyshev, 3, 7)},
        {"ArmourBezierCurves",
         std::make_shared<ArmourBezierCurves>(1.5, 6, n, Chebyshev, zeros, ones, zeros)},
        {"FourierCurves", std::make_shared<FourierCurves>(1.5, 6, n, Uniform, 2)},
        {"FixedFrequencyFourierCurves",
         std::make_shared<FixedFrequencyFourierCurves>(1.5, 6, n, Uniform, 2, 2.0)},
        {"TimeScaled",
         std::make_shared<TimeScaled>(std::make_shared<Polynomial>(1.0, 6, n, Chebyshev, 3), 1.5)}};
    for (const auto& [name, t] : families) {
        const VecX zt = ramp(t->varLength, 0.2, 0.01);
        t->compute(zt, true, false);
        std::cout << ",\"" << name << "_q2\":" << json(t->q(2).transpose()) << ",\"" << name
                  << "_pq_d_pz2\":" << json(t->pq_d_pz(2));
    }
    auto dynamics = std::make_shared<InverseDynamics>(model, traj);
    MinimizeTorque effort(dynamics);
    effort.compute(z, true, true);
    MinimizeJerk jerk(traj);
    jerk.compute(z, true, false);
    const std::vector<CollisionSphere> spheres = {
        {model->frames().back().name, Eigen::Vector3d(0, 0, 0.05), 0.05, "tip"}};
    BoxObstacle box;
    box.center = Eigen::Vector3d(0.3, 0.1, 0.4);
    box.half_sizes = Eigen::Vector3d(0.1, 0.2, 0.3);
    CollisionAvoidance collision(model, traj, spheres, {box});
    collision.compute(z, true, false);
    KinematicsConstraints pose(model, traj, model->frames().back().name, {5},
                               Eigen::Vector3d(0.1, 0.2, 0.5), std::nullopt);
    pose.compute(z, true, false);
    std::cout << ",\"effort_f\":" << effort.f
              << ",\"effort_grad\":" << json(effort.grad_f.transpose()) << ",\"jerk_f\":" << jerk.f
              << ",\"collision_g\":" << json(collision.g.transpose())
              << ",\"collision_pg_pz\":" << json(collision.pg_pz)
              << ",\"pose_g\":" << json(pose.g.transpose()) << "}\n";
    return 0;
}
