// Google Benchmark timings (noisy on shared machines: compare ratios within one run, and use
// count_instructions.sh for stable figures). Kinova Gen3, random states.
//
//   raptor_benchmarks [--benchmark_filter=REGEX] [--benchmark_min_time=SECONDS]
#include <benchmark/benchmark.h>
#include <IpIpoptApplication.hpp>

#include <random>

#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaProblems.h"
#include "RAPTOR.h"

using namespace RAPTOR;

namespace {

struct States {
    std::vector<VecX> q, v, a, lambda;
    explicit States(int n, int count = 16) {
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int k = 0; k < count; k++) {
            q.push_back(VecX::NullaryExpr(n, [&]() { return 3.0 * u(rng); }));
            v.push_back(VecX::NullaryExpr(n, [&]() { return 2.0 * u(rng); }));
            a.push_back(VecX::NullaryExpr(n, [&]() { return 4.0 * u(rng); }));
            lambda.push_back(VecX::NullaryExpr(n, [&]() { return u(rng); }));
        }
    }
};

void BM_Rnea(benchmark::State& state) {
    Rnea solver(bench::kinova());
    States s(7);
    int k = 0;
    for (auto _ : state) {
        solver.compute(s.q[k % 16], s.v[k % 16], s.a[k % 16]);
        benchmark::DoNotOptimize(solver.tau.data());
        k++;
    }
}
BENCHMARK(BM_Rnea);

void BM_RneaDerivatives(benchmark::State& state) {
    RneaDerivatives solver(bench::kinova());
    States s(7);
    int k = 0;
    for (auto _ : state) {
        solver.compute(s.q[k % 16], s.v[k % 16], s.a[k % 16]);
        benchmark::DoNotOptimize(solver.dtau_dq.data());
        k++;
    }
}
BENCHMARK(BM_RneaDerivatives);

void BM_RneaWeightedHessian(benchmark::State& state) {
    RneaSecondDerivatives solver(bench::kinova());
    States s(7);
    int k = 0;
    for (auto _ : state) {
        solver.compute_weighted(s.q[k % 16], s.v[k % 16], s.a[k % 16], s.lambda[k % 16]);
        benchmark::DoNotOptimize(solver.H_qq.data());
        k++;
    }
}
BENCHMARK(BM_RneaWeightedHessian);

void BM_RneaSecondOrderTensors(benchmark::State& state) {
    RneaSecondDerivatives solver(bench::kinova());
    States s(7);
    int k = 0;
    for (auto _ : state) {
        solver.compute(s.q[k % 16], s.v[k % 16], s.a[k % 16]);
        benchmark::DoNotOptimize(solver.d2tau_dq2[0].data());
        k++;
    }
}
BENCHMARK(BM_RneaSecondOrderTensors);

void BM_FrameJacobian(benchmark::State& state) {
    FrameKinematics fk(bench::kinova(), "end_effector_link");
    States s(7);
    int k = 0;
    for (auto _ : state) {
        fk.compute(s.q[k % 16], true, false);
        benchmark::DoNotOptimize(fk.jacobian_position.data());
        k++;
    }
}
BENCHMARK(BM_FrameJacobian);

/// Trajectory-level inverse dynamics with Hessian, N = 16: a fresh z each call.
void BM_InverseDynamicsHessianN16(benchmark::State& state) {
    auto traj = std::make_shared<Polynomial>(1.0, 16, 7, Chebyshev, 5);
    InverseDynamics id(bench::kinova(), traj);
    States s(traj->varLength);
    int k = 0;
    for (auto _ : state) {
        id.compute(s.q[k % 16] * 0.3, true, true);
        benchmark::DoNotOptimize(id.ptau_pz_pz(0, 0).data());
        k++;
    }
}
BENCHMARK(BM_InverseDynamicsHessianN16)->Unit(benchmark::kMillisecond);

/// What eval_h asks of the torque block: sum_i lambda(i)^T d2 tau(t_i) / dz2, N = 16.
void BM_InverseDynamicsWeightedHessianN16(benchmark::State& state) {
    auto traj = std::make_shared<Polynomial>(1.0, 16, 7, Chebyshev, 5);
    InverseDynamics id(bench::kinova(), traj);
    States s(traj->varLength);
    States multipliers(7);
    Eigen::Array<VecX, 1, Eigen::Dynamic> lambda(16);
    for (int i = 0; i < 16; i++) {
        lambda(i) = multipliers.lambda[i];
    }
    MatX H = MatX::Zero(traj->varLength, traj->varLength);
    int k = 0;
    for (auto _ : state) {
        H.setZero();
        id.weighted_hessian(s.q[k % 16] * 0.3, lambda, H);
        benchmark::DoNotOptimize(H.data());
        k++;
    }
}
BENCHMARK(BM_InverseDynamicsWeightedHessianN16)->Unit(benchmark::kMicrosecond);

/// Each constraint block of the Kinova trajectory problem: values and Jacobian, then the
/// weighted Hessian, at a fresh z each call.
void BM_ConstraintBlock(benchmark::State& state) {
    Kinova::TrajectoryOptimizer problem;
    problem.set_parameters(bench::kinova(), Kinova::TrajectoryTask::default_scene());
    Constraints& block = *problem.constraints[state.range(0)];
    state.SetLabel(block.name);
    block.compute_bounds();
    States s(7);
    MatX H = MatX::Zero(block.varLength, block.varLength);
    VecX lambda = VecX::Ones(block.m);
    int k = 0;
    for (auto _ : state) {
        const VecX z = problem.task.q0 + 0.1 * s.lambda[k % 16];
        block.compute(z, true, false);
        block.weighted_hessian(z, lambda, H);
        benchmark::DoNotOptimize(H.data());
        k++;
    }
}
BENCHMARK(BM_ConstraintBlock)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

/// A full solve of each Kinova example, with iterations and the share of the solve time spent in
/// RAPTOR's callbacks.
void BM_SolveKinova(benchmark::State& state, const std::string& which) {
    for (auto _ : state) {
        double tol = 0.0;
        Ipopt::SmartPtr<Optimizer> problem = bench::kinova_problem(which, bench::kinova(), tol);
        bench::solve(problem, tol);
        double callbacks = 0.0;
        for (const auto& entry : problem->timing) {
            callbacks += entry.seconds;
        }
        state.counters["iterations"] = problem->iterations;
        state.counters["callbacks_share"] = callbacks / problem->solve_time;
    }
    state.SetLabel(which);
}
BENCHMARK_CAPTURE(BM_SolveKinova, Trajectory, std::string("armour"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_SolveKinova, TrajectoryPolynomial, std::string("polynomial"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_SolveKinova, InverseKinematics, std::string("inverse_kinematics"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_SolveKinova, MinimumTorque, std::string("minimum_torque"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
