// Runs one algorithm a given number of times on random Kinova Gen3 states, for instruction
// counting with callgrind: count_instructions.sh runs it with two iteration counts and divides
// the difference of the totals by the difference of the counts, which removes start-up costs.
//
//   raptor_instruction_counts ALGORITHM ITERATIONS
#include <iostream>
#include <random>
#include <string>

#include "RAPTOR.h"
#ifdef RAPTOR_WITH_EXAMPLE_PROBLEMS
#include "KinovaProblems.h"
#endif

using namespace RAPTOR;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: " << argv[0] << " ALGORITHM ITERATIONS\n";
        return 2;
    }
    const std::string algorithm = argv[1];
    const int iterations = std::atoi(argv[2]);
    const auto model = std::make_shared<const Model>(
        Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf"));
    const int n = model->nv();
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // A small pool of random states, cycled, so that every call works on fresh numbers.
    const int pool = 16;
    std::vector<VecX> q(pool), v(pool), a(pool), lambda(pool);
    for (int k = 0; k < pool; k++) {
        q[k] = VecX::NullaryExpr(n, [&]() { return 3.0 * u(rng); });
        v[k] = VecX::NullaryExpr(n, [&]() { return 2.0 * u(rng); });
        a[k] = VecX::NullaryExpr(n, [&]() { return 4.0 * u(rng); });
        lambda[k] = VecX::NullaryExpr(n, [&]() { return u(rng); });
    }
    double sink = 0.0;
    if (algorithm == "rnea") {
        Rnea solver(model);
        for (int it = 0; it < iterations; it++) {
            solver.compute(q[it % pool], v[it % pool], a[it % pool]);
            sink += solver.tau(0);
        }
    } else if (algorithm == "interval_rnea" || algorithm == "interval_rnea_point") {
        // Certification's interval RNEA on boxes 1e-3 wide (interval_rnea_point: of width 0),
        // to set against "rnea" (Certification/README.md).
        IntervalRnea solver(model);
        const double width = algorithm == "interval_rnea" ? 1e-3 : 0.0;
        std::vector<std::vector<Interval>> qi(pool), vi(pool), ai(pool);
        for (int k = 0; k < pool; k++) {
            for (int j = 0; j < n; j++) {
                qi[k].emplace_back(q[k](j), q[k](j) + width);
                vi[k].emplace_back(v[k](j), v[k](j) + width);
                ai[k].emplace_back(a[k](j), a[k](j) + width);
            }
        }
        for (int it = 0; it < iterations; it++) {
            solver.compute(qi[it % pool], vi[it % pool], ai[it % pool]);
            sink += solver.tau[0].hi;
        }
    } else if (algorithm == "rnea_derivatives") {
        RneaDerivatives solver(model);
        for (int it = 0; it < iterations; it++) {
            solver.compute(q[it % pool], v[it % pool], a[it % pool]);
            sink += solver.dtau_dq(0, 0);
        }
    } else if (algorithm == "rnea_weighted_hessian") {
        RneaSecondDerivatives solver(model);
        for (int it = 0; it < iterations; it++) {
            solver.compute_weighted(q[it % pool], v[it % pool], a[it % pool], lambda[it % pool]);
            sink += solver.H_qq(0, 0);
        }
    } else if (algorithm == "rnea_second_order_tensors") {
        RneaSecondDerivatives solver(model);
        for (int it = 0; it < iterations; it++) {
            solver.compute(q[it % pool], v[it % pool], a[it % pool]);
            sink += solver.d2tau_dq2[0](0, 0);
        }
    } else if (algorithm == "frame_jacobian") {
        FrameKinematics fk(model, "end_effector_link");
        for (int it = 0; it < iterations; it++) {
            fk.compute(q[it % pool], true, false);
            sink += fk.jacobian_position(0, 0);
        }
    } else if (algorithm == "frame_hessian") {
        FrameKinematics fk(model, "end_effector_link");
        for (int it = 0; it < iterations; it++) {
            fk.compute(q[it % pool], true, true);
            sink += fk.hessian_position[0](0, 0);
        }
    } else if (algorithm == "inverse_dynamics_hessian_n16" ||
               algorithm == "inverse_dynamics_weighted_hessian_n16") {
        // Trajectory level, Polynomial degree 5 (42 variables), N = 16 Chebyshev instances:
        // the per-joint Hessians (full tensors), or what eval_h asks (lambda-weighted).
        auto traj = std::make_shared<Polynomial>(1.0, 16, n, Chebyshev, 5);
        InverseDynamics id(model, traj);
        Eigen::Array<VecX, 1, Eigen::Dynamic> multipliers(16);
        for (int i = 0; i < 16; i++) {
            multipliers(i) = lambda[i];
        }
        MatX H = MatX::Zero(traj->varLength, traj->varLength);
        const bool weighted = algorithm == "inverse_dynamics_weighted_hessian_n16";
        for (int it = 0; it < iterations; it++) {
            const VecX z = 0.3 * VecX::NullaryExpr(traj->varLength, [&]() { return u(rng); });
            if (weighted) {
                H.setZero();
                id.weighted_hessian(z, multipliers, H);
                sink += H(0, 0);
            } else {
                id.compute(z, true, true);
                sink += id.ptau_pz_pz(0, 0)(0, 0);
            }
        }
#ifdef RAPTOR_WITH_EXAMPLE_PROBLEMS
    } else if (algorithm.rfind("block_", 0) == 0) {
        // A constraint block of the Kinova trajectory problem (Armour, N = 16): values,
        // Jacobian and weighted Hessian at a fresh z each call. block_0 .. block_3.
        Kinova::TrajectoryOptimizer problem;
        problem.set_parameters(model, Kinova::TrajectoryTask::default_scene());
        const int index = std::atoi(algorithm.c_str() + 6);
        if (index < 0 || index >= static_cast<int>(problem.constraints.size())) {
            std::cerr << "no block " << index << "\n";
            return 2;
        }
        Constraints& block = *problem.constraints[index];
        block.compute_bounds();
        MatX H = MatX::Zero(block.varLength, block.varLength);
        const VecX weights = VecX::Ones(block.m);
        for (int it = 0; it < iterations; it++) {
            const VecX z = problem.task.q0 + 0.1 * lambda[it % pool];
            block.compute(z, true, false);
            block.weighted_hessian(z, weights, H);
            sink += H(0, 0);
        }
    } else if (algorithm.rfind("solve_", 0) == 0) {
        // A full solve of a Kinova example (Ipopt's own instructions included):
        // solve_armour, solve_polynomial, solve_inverse_kinematics, solve_minimum_torque.
        for (int it = 0; it < iterations; it++) {
            double tol = 0.0;
            Ipopt::SmartPtr<Optimizer> problem =
                bench::kinova_problem(algorithm.substr(6), model, tol);
            bench::solve(problem, tol);
            sink += problem->obj_value;
        }
#endif
    } else {
        std::cerr << "unknown algorithm '" << algorithm << "'\n";
        return 2;
    }
    std::cout << "checksum " << sink << "\n";
    return 0;
}
