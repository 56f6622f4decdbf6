// Every library trajectory, constraint and cost rebuilds itself on another time grid of the same
// span (on_grid, through one Regrid): what Optimizer::solve verifies and repairs with when a
// problem does not override build_on_grid. The counterpart must be the block a user would have
// built on that grid: same rows, bounds, sparsity, values, Jacobians and Hessians; shared
// kinematics and dynamics stay shared; pinned instants stay at their times.
#include "Regrid.h"

#include <boost/test/unit_test.hpp>
#include <functional>
#include <limits>

#include "ConstraintChecks.h"
#include "CostChecks.h"
#include "DynamicsFixtures.h"
#include "KinovaCollisionSpheres.h"
#include "RAPTOR.h"
#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_Regrid)

using namespace RAPTOR;

namespace {

constexpr int kJoints = 7;

VecX grid_a() {
    return make_time_grid(1.0, 6, Chebyshev);
}

/// grid_a with two more instants: every instant of grid_a is on it.
VecX grid_b() {
    VecX a = grid_a(), b(a.size() + 2);
    std::vector<double> t(a.data(), a.data() + a.size());
    t.push_back(0.3);
    t.push_back(0.77);
    std::sort(t.begin(), t.end());
    return Eigen::Map<VecX>(t.data(), static_cast<Eigen::Index>(t.size()));
}

/// An interior instant of grid_a is not on it.
VecX grid_c() {
    return VecX::LinSpaced(11, 0.0, 1.0);
}

std::shared_ptr<Trajectories> polynomial(const VecX& tspan) {
    return std::make_shared<Polynomial>(tspan, kJoints, 5);
}

/// The instance of grid `tspan` at time t (it must be there).
int at(const VecX& tspan, double t) {
    for (Eigen::Index i = 0; i < tspan.size(); i++) {
        if (std::abs(tspan(i) - t) < 1e-12) {
            return static_cast<int>(i);
        }
    }
    BOOST_FAIL("no instance at t = " << t);
    return -1;
}

/// Equal to rounding (infinite bounds equal).
void check_same_values(const VecX& a, const VecX& b, const std::string& what) {
    BOOST_TEST_REQUIRE(a.size() == b.size(), what);
    const double scale = 1e-12 * (1.0 + a.cwiseAbs().cwiseMin(1e300).maxCoeff());
    for (Eigen::Index k = 0; k < a.size(); k++) {
        BOOST_TEST((a(k) == b(k) || std::abs(a(k) - b(k)) <= scale), what << " [" << k << "]");
    }
}

/// `moved` (a block's counterpart) is the block `reference` a user builds on the new grid.
void check_same_block(Constraints& moved, Constraints& reference, const VecX& z) {
    const std::string who = reference.name;
    BOOST_TEST_REQUIRE(moved.m == reference.m, who);
    BOOST_TEST(moved.name == reference.name);
    BOOST_TEST(moved.jacobian_pattern == reference.jacobian_pattern, who);
    moved.compute_bounds();
    reference.compute_bounds();
    check_same_values(moved.g_lb, reference.g_lb, who + " lower bounds");
    check_same_values(moved.g_ub, reference.g_ub, who + " upper bounds");
    moved.compute(z, true, false);
    reference.compute(z, true, false);
    check_same_values(moved.g, reference.g, who + " values");
    BOOST_TEST((moved.pg_pz - reference.pg_pz).cwiseAbs().maxCoeff() <=
                   1e-12 * (1.0 + reference.pg_pz.norm()),
               who + " Jacobian");
    const VecX lambda = test::random_vector(reference.m, 4);
    MatX H1 = MatX::Zero(z.size(), z.size()), H2 = H1;
    moved.weighted_hessian(z, lambda, H1);
    reference.weighted_hessian(z, lambda, H2);
    BOOST_TEST((H1 - H2).cwiseAbs().maxCoeff() <= 1e-11 * (1.0 + H2.norm()), who + " Hessian");
    for (int k = 0; k < reference.m; k++) {
        BOOST_TEST(moved.row_instance(k) == reference.row_instance(k), who);
        BOOST_TEST(moved.row_description(k) == reference.row_description(k), who);
    }
}

void check_same_cost(Costs& moved, Costs& reference, const VecX& z) {
    const std::string who = reference.name;
    moved.compute(z, true, true);
    reference.compute(z, true, true);
    BOOST_TEST(moved.name == reference.name);
    BOOST_TEST(std::abs(moved.f - reference.f) <= 1e-12 * (1.0 + std::abs(reference.f)), who);
    check_same_values(moved.grad_f, reference.grad_f, who + " gradient");
    BOOST_TEST((moved.hess_f - reference.hess_f).cwiseAbs().maxCoeff() <=
                   1e-11 * (1.0 + reference.hess_f.norm()),
               who + " Hessian");
}

struct Scene {
    std::shared_ptr<const Model> model = test::kinova();
    std::vector<CollisionSphere> spheres = Kinova::collision_spheres();
    std::vector<BoxObstacle> boxes;
    std::vector<SphereObstacle> balls = {{Eigen::Vector3d(0.3, 0.2, 0.6), 0.1, "ball"}};
    VecX lower = -VecX::Constant(kJoints, 2.0), upper = VecX::Constant(kJoints, 2.5);
    Scene() {
        BoxObstacle box;
        box.center = Eigen::Vector3d(0.45, -0.2, 0.2);
        box.half_sizes = Eigen::Vector3d(0.1, 0.05, 0.2);
        box.rotation = rpy_to_rotation(0.0, 0.1, -0.4);
        box.name = "wall";
        boxes = {box};
    }
};

/// Each library constraint, as a user builds it on a trajectory (and its dynamics).
using BlockMaker = std::function<std::shared_ptr<Constraints>(
    const Scene&, std::shared_ptr<Trajectories>, std::shared_ptr<InverseDynamics>)>;

std::vector<BlockMaker> constraint_makers() {
    std::vector<BlockMaker> makers;
    makers.push_back([](const Scene& s, auto traj, auto) {
        return std::make_shared<JointLimits>(traj, s.lower, s.upper, s.model->joint_names());
    });
    makers.push_back([](const Scene& s, auto traj, auto) {
        return std::make_shared<VelocityLimits>(traj, -s.upper, s.upper);
    });
    makers.push_back([](const Scene& s, auto traj, auto) {
        return std::make_shared<AccelerationLimits>(traj, s.lower, s.upper);
    });
    makers.push_back([](const Scene& s, auto traj, auto) {
        return std::make_shared<TrajectoryLimits>("MyLimits", LimitedQuantity::Velocity, traj,
                                                  s.lower, s.upper);
    });
    makers.push_back([](const Scene&, auto, auto dynamics) {
        return std::make_shared<TorqueLimits>(dynamics, VecX::Constant(kJoints, 30.0));
    });
    makers.push_back([](const Scene& s, auto traj, auto) {
        auto block = std::make_shared<CollisionAvoidance>(s.model, traj, s.spheres, s.boxes,
                                                          s.balls, 0.02, true);
        block->set_num_threads(2);
        return block;
    });
    makers.push_back([](const Scene& s, auto traj, auto) {
        return std::make_shared<TrajectoryTerminalConstraints>(
            traj, s.upper * 0.1, VecX::Zero(kJoints), VecX::Constant(kJoints, 0.5));
    });
    makers.push_back([](const Scene& s, auto traj, auto) {
        return std::make_shared<TrajectoryInitialConstraints>(traj, s.lower * 0.1);
    });
    makers.push_back([](const Scene&, auto traj, auto) {
        MatX A = MatX::Zero(2, traj->varLength);
        A(0, 3) = 1.0;
        A(1, 10) = -2.0;
        return std::make_shared<LinearConstraints>(A, VecX::Constant(2, -1.0),
                                                   VecX::Constant(2, 1.0), "MyRows");
    });
    return makers;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_trajectory_class_moves_to_other_instants) {
    const int n = 3;
    const VecX q0 = VecX::Constant(n, 0.2), v0 = VecX::Constant(n, -0.3),
               a0 = VecX::Constant(n, 1.0);
    std::vector<std::shared_ptr<Trajectories>> classes = {
        std::make_shared<Polynomial>(1.5, 6, n, Chebyshev, 4),
        std::make_shared<BezierCurves>(1.5, 7, n, Uniform, 5),
        std::make_shared<BSplineCurves>(1.5, 7, n, Chebyshev, 3, 8),
        std::make_shared<ArmourBezierCurves>(1.5, 5, n, Chebyshev, q0, v0, a0),
        std::make_shared<FourierCurves>(1.5, 6, n, Chebyshev, 2),
        std::make_shared<FixedFrequencyFourierCurves>(1.5, 5, n, Uniform, 2, 3.0),
        std::make_shared<TrajectoryGroup>(std::vector<std::shared_ptr<Trajectories>>{
            std::make_shared<BezierCurves>(0.6, 4, n, Uniform, 3),
            std::make_shared<Polynomial>(0.9, 5, n, Chebyshev, 3)}),
        std::make_shared<TimeScaled>(std::make_shared<BezierCurves>(1.0, 6, n, Chebyshev, 4), 1.5),
        std::make_shared<TimeScaled>(
            std::make_shared<TrajectoryGroup>(std::vector<std::shared_ptr<Trajectories>>{
                std::make_shared<Polynomial>(0.5, 4, n, Uniform, 3),
                std::make_shared<BezierCurves>(0.5, 4, n, Uniform, 3)}),
            1.2),
    };
    for (const auto& traj : classes) {
        VecX z = test::random_vector(traj->varLength, 7, -0.5, 0.5);
        if (traj->duration_index() >= 0) {
            z(traj->duration_index()) = 1.3;
        }
        if (traj->name() == "FourierCurves") {
            z(traj->varLength - 1) = 2.5;  // w
        }
        traj->compute(z, true, true);  // a TimeScaled trajectory's span is the z's duration
        // 38 instants: none on a group's joining time, where the checker's differences in time
        // would straddle two members.
        const VecX fine = VecX::LinSpaced(38, 0.0, traj->T);
        const std::shared_ptr<Trajectories> moved = traj->on_grid(fine);
        BOOST_TEST_REQUIRE(moved != nullptr, traj->name());
        BOOST_TEST(moved->name() == traj->name());
        BOOST_TEST(moved->varLength == traj->varLength);
        BOOST_TEST(moved->N == 38);
        BOOST_TEST(moved->duration_index() == traj->duration_index());
        moved->compute(z, true, false);
        BOOST_TEST(std::abs(moved->T - traj->T) <= 1e-12, traj->name());
        double worst = 0.0;
        for (int k = 0; k < moved->N; k++) {
            VecX q, q_d, q_dd;
            traj->compute(z, moved->tspan(k), q, q_d, q_dd);
            worst = std::max({worst, (moved->q(k) - q).cwiseAbs().maxCoeff(),
                              (moved->q_d(k) - q_d).cwiseAbs().maxCoeff(),
                              (moved->q_dd(k) - q_dd).cwiseAbs().maxCoeff()});
        }
        BOOST_TEST(worst <= 1e-10, traj->name() << ": " << worst);
        for (int j = 0; j < n; j++) {
            BOOST_TEST(moved->joint_dependencies(j) == traj->joint_dependencies(j));
        }
        // Instance by instance the copy answers for its own instants: the B-spline's active
        // control points at the new time.
        if (traj->name() == "BSplineCurves") {
            const auto& spline = static_cast<const BSplineCurves&>(*moved);
            for (int k = 0; k < moved->N; k++) {
                BasisVector b, b_s, b_ss;
                const int first = bspline_basis(spline.degree, spline.knots,
                                                moved->tspan(k) / moved->T, b, b_s, b_ss);
                BOOST_TEST(moved->instance_dependencies(k, 0).front() == first);
                BOOST_TEST(static_cast<int>(moved->instance_dependencies(k, 0).size()) ==
                           spline.degree + 1);
            }
        }
        test::check_trajectory(*moved, z);
        // The original is untouched: its own grid and results.
        BOOST_TEST(traj->N != 38);
    }
}

BOOST_AUTO_TEST_CASE(a_trajectory_group_keeps_its_joining_times_repeated) {
    auto group = std::make_shared<TrajectoryGroup>(std::vector<std::shared_ptr<Trajectories>>{
        std::make_shared<Polynomial>(0.5, 3, 2, Uniform, 3),
        std::make_shared<Polynomial>(0.5, 3, 2, Uniform, 3)});
    // Its own grid (0, 0.25, 0.5, 0.5, 0.75, 1) with one more instant: the repair's grids.
    VecX grid(7);
    grid << 0.0, 0.25, 0.4, 0.5, 0.5, 0.75, 1.0;
    const auto moved = std::dynamic_pointer_cast<TrajectoryGroup>(group->on_grid(grid));
    BOOST_TEST_REQUIRE(moved != nullptr);
    BOOST_TEST(moved->members[0]->N == 4);
    BOOST_TEST(moved->members[1]->N == 3);
    BOOST_TEST((moved->tspan - grid).cwiseAbs().maxCoeff() <= 1e-15);
    BOOST_TEST(moved->members[0]->T == 0.5);
    // A member without an instant: it cannot move there.
    BOOST_TEST(group->on_grid(VecX::LinSpaced(3, 0.0, 0.4)) == nullptr);
}

BOOST_AUTO_TEST_CASE(a_trajectory_refuses_instants_outside_its_span) {
    Polynomial traj(1.0, 4, 2, Uniform, 3);
    BOOST_CHECK_THROW(traj.on_grid(VecX::LinSpaced(5, 0.0, 1.5)), RaptorError);
    VecX backwards(3);
    backwards << 0.0, 0.6, 0.5;
    BOOST_CHECK_THROW(traj.on_grid(backwards), RaptorError);
}

BOOST_AUTO_TEST_CASE(regrid_maps_instances_by_time) {
    const auto traj = polynomial(grid_a());
    Regrid grid(grid_b());
    for (int i = 0; i < traj->N; i++) {
        BOOST_TEST(grid.tspan()(grid.instance(*traj, i)) == traj->tspan(i));
    }
    Regrid coarse(grid_c());
    BOOST_TEST(coarse.instance(*traj, 0) == 0);
    BOOST_TEST(coarse.instance(*traj, traj->N - 1) == 10);
    BOOST_TEST(coarse.instance(*traj, 2) == -1);  // a Chebyshev node is not on the uniform grid
    BOOST_TEST(coarse.instances(*traj, {0, 2}).empty());
    // Shared once: the same old trajectory gives the same counterpart.
    BOOST_TEST(grid.trajectory(traj) == grid.trajectory(traj));
}

BOOST_AUTO_TEST_CASE(every_constraint_block_is_the_block_built_on_the_new_grid) {
    const Scene scene;
    const VecX z = test::random_vector(polynomial(grid_a())->varLength, 11, -0.4, 0.4);
    for (const VecX& tspan : {grid_a(), grid_b(), grid_c()}) {
        const auto traj = polynomial(grid_a());
        const auto dynamics = std::make_shared<InverseDynamics>(scene.model, traj);
        const auto traj_new = polynomial(tspan);
        const auto dynamics_new = std::make_shared<InverseDynamics>(scene.model, traj_new);
        Regrid grid(tspan);
        for (const auto& make : constraint_makers()) {
            const auto block = make(scene, traj, dynamics);
            const auto moved = block->on_grid(grid);
            BOOST_TEST_REQUIRE(moved != nullptr, block->name);
            const auto reference = make(scene, traj_new, dynamics_new);
            check_same_block(*moved, *reference, z);
            test::check_constraint(*moved, z);
        }
    }
}

BOOST_AUTO_TEST_CASE(pinned_kinematics_rows_stay_at_their_times) {
    // A pose at an interior Chebyshev instant: on a grid that holds it, the block uses that
    // instance of the shared trajectory; on one that does not, a trajectory of its own there.
    const Scene scene;
    const auto traj = polynomial(grid_a());
    const VecX z = test::random_vector(traj->varLength, 12, -0.4, 0.4);
    const int pinned = 2;
    KinematicsConstraints block(scene.model, traj, "end_effector_link", {pinned, 5},
                                Eigen::Vector3d(0.3, 0.1, 0.5), rpy_to_rotation(0.1, 0.2, 0.3),
                                1e-3, 1e-2);
    block.compute_bounds();
    block.compute(z, true, false);
    for (const VecX& tspan : {grid_b(), grid_c()}) {
        Regrid grid(tspan);
        const auto moved = block.on_grid(grid);
        BOOST_TEST_REQUIRE(moved != nullptr);
        moved->compute_bounds();
        moved->compute(z, true, true);
        check_same_values(moved->g, block.g, "pose rows");
        BOOST_TEST((moved->pg_pz - block.pg_pz).cwiseAbs().maxCoeff() <= 1e-12);
        check_same_values(moved->g_lb, block.g_lb, "bounds");
        test::check_constraint(*moved, z);
        const auto* kinematics = dynamic_cast<const KinematicsConstraints*>(moved.get());
        BOOST_TEST_REQUIRE(kinematics != nullptr);
        const bool on_grid = tspan.size() == grid_b().size();
        BOOST_TEST((kinematics->fk.traj == grid.trajectory(traj)) == on_grid);
        if (on_grid) {
            BOOST_TEST(kinematics->time_indices[0] == at(tspan, traj->tspan(pinned)));
        }
    }
}

BOOST_AUTO_TEST_CASE(every_cost_is_the_cost_built_on_the_new_grid) {
    const Scene scene;
    const auto z_of = [](int n) { return test::random_vector(n, 13, -0.4, 0.4); };
    for (const VecX& tspan : {grid_a(), grid_b()}) {
        const auto traj = polynomial(grid_a());
        const auto dynamics = std::make_shared<InverseDynamics>(scene.model, traj);
        const auto traj_new = polynomial(tspan);
        const auto dynamics_new = std::make_shared<InverseDynamics>(scene.model, traj_new);
        const int last = traj->N - 1, last_new = traj_new->N - 1;
        const std::vector<std::pair<std::shared_ptr<Costs>, std::shared_ptr<Costs>>> pairs = {
            {std::make_shared<MinimizeTorque>(dynamics),
             std::make_shared<MinimizeTorque>(dynamics_new)},
            {std::make_shared<MinimizePower>(dynamics),
             std::make_shared<MinimizePower>(dynamics_new)},
            {std::make_shared<MinimizeJerk>(traj), std::make_shared<MinimizeJerk>(traj_new)},
            {std::make_shared<MinimizePathLength>(traj),
             std::make_shared<MinimizePathLength>(traj_new)},
            {std::make_shared<MinimizeInitialVelocity>(traj),
             std::make_shared<MinimizeInitialVelocity>(traj_new)},
            {std::make_shared<MinimizeInitialAcceleration>(traj),
             std::make_shared<MinimizeInitialAcceleration>(traj_new)},
            {std::make_shared<TargetConfiguration>(traj, scene.upper * 0.2, std::vector<int>{last},
                                                   VecX::Constant(kJoints, 2.0)),
             std::make_shared<TargetConfiguration>(traj_new, scene.upper * 0.2,
                                                   std::vector<int>{last_new},
                                                   VecX::Constant(kJoints, 2.0))},
            {std::make_shared<TargetPose>(scene.model, traj, "end_effector_link",
                                          std::vector<int>{last}, Eigen::Vector3d(0.3, 0.1, 0.5),
                                          rpy_to_rotation(0.1, 0.2, 0.3), 10.0, 2.0),
             std::make_shared<TargetPose>(
                 scene.model, traj_new, "end_effector_link", std::vector<int>{last_new},
                 Eigen::Vector3d(0.3, 0.1, 0.5), rpy_to_rotation(0.1, 0.2, 0.3), 10.0, 2.0)},
        };
        Regrid grid(tspan);
        for (const auto& [cost, reference] : pairs) {
            const auto moved = cost->on_grid(grid);
            BOOST_TEST_REQUIRE(moved != nullptr, cost->name);
            check_same_cost(*moved, *reference, z_of(cost->varLength));
        }
    }
    // Free duration: on the path's normalized instants.
    const auto path = std::make_shared<Polynomial>(1.0, 6, kJoints, Chebyshev, 5);
    const auto scaled = std::make_shared<TimeScaled>(path, 1.3);
    const auto dynamics = std::make_shared<InverseDynamics>(scene.model, scaled);
    VecX z = z_of(scaled->varLength);
    z(scaled->duration_index()) = 1.3;
    scaled->compute(z, false);
    const VecX real = VecX::LinSpaced(9, 0.0, 1.3);
    const auto scaled_new =
        std::make_shared<TimeScaled>(std::make_shared<Polynomial>(real / 1.3, kJoints, 5), 1.3);
    const auto dynamics_new = std::make_shared<InverseDynamics>(scene.model, scaled_new);
    Regrid grid(real);
    check_same_cost(*MinimizeDurationAndEffort(dynamics, 0.3).on_grid(grid),
                    *std::make_shared<MinimizeDurationAndEffort>(dynamics_new, 0.3), z);
    check_same_cost(*MinimizeDuration(scaled).on_grid(grid),
                    *std::make_shared<MinimizeDuration>(scaled_new), z);
}

BOOST_AUTO_TEST_CASE(what_blocks_share_stays_shared) {
    // A torque limit and a torque cost on one InverseDynamics, limits and collision on one
    // trajectory: their counterparts share one InverseDynamics on one trajectory, and the
    // dynamics keeps its thread count.
    const Scene scene;
    const auto traj = polynomial(grid_a());
    const auto dynamics = std::make_shared<InverseDynamics>(scene.model, traj);
    dynamics->set_num_threads(2);
    TorqueLimits torque(dynamics, VecX::Constant(kJoints, 30.0));
    MinimizeTorque effort(dynamics);
    JointLimits limits(traj, scene.lower, scene.upper);
    CollisionAvoidance collision(scene.model, traj, scene.spheres, scene.boxes);
    Regrid grid(grid_b());
    const auto t = std::dynamic_pointer_cast<TorqueLimits>(torque.on_grid(grid));
    const auto e = std::dynamic_pointer_cast<MinimizeTorque>(effort.on_grid(grid));
    const auto l = std::dynamic_pointer_cast<JointLimits>(limits.on_grid(grid));
    const auto c = std::dynamic_pointer_cast<CollisionAvoidance>(collision.on_grid(grid));
    BOOST_TEST_REQUIRE((t && e && l && c));
    BOOST_TEST(t->dynamics == e->dynamics);
    BOOST_TEST(t->dynamics->traj == l->traj);
    BOOST_TEST(c->traj == l->traj);
    BOOST_TEST(t->dynamics->num_threads() == 2);
    BOOST_TEST(l->traj->N == grid_b().size());
}

BOOST_AUTO_TEST_CASE(a_block_without_the_hook_says_so) {
    // The default of a user class: nullptr (Optimizer::solve keeps it and names it).
    struct UserBlock : Constraints {
        UserBlock() : Constraints("UserBlock", 1, 3) {
            declare_row(0, {0});
            finish_pattern();
        }
        void evaluate(const VecX& z, bool, bool) override { g(0) = z(0); }
        void fill_bounds() override {
            g_lb = VecX::Zero(1);
            g_ub = VecX::Ones(1);
        }
    };
    struct UserTrajectory : Polynomial {
        UserTrajectory() : Polynomial(1.0, 3, 1, Uniform, 2) {}
        std::string name() const override { return "UserTrajectory"; }
        std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const override {
            return Trajectories::on_grid(tspan);  // the base's: cannot
        }
    };
    Regrid grid(grid_b());
    BOOST_TEST(UserBlock().on_grid(grid) == nullptr);
    BOOST_TEST(UserTrajectory().on_grid(grid_b()) == nullptr);
    const std::shared_ptr<Trajectories> user = std::make_shared<UserTrajectory>();
    BOOST_TEST(grid.trajectory(user) == nullptr);
    JointLimits on_user(user, VecX::Constant(1, -1.0), VecX::Constant(1, 1.0));
    BOOST_TEST(on_user.on_grid(grid) == nullptr);
}

BOOST_AUTO_TEST_SUITE_END()
