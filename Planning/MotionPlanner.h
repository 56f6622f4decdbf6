#ifndef RAPTOR_MOTION_PLANNER_H
#define RAPTOR_MOTION_PLANNER_H

// Plans MoveIt-style problems (a PlanningScene and a MotionPlanRequest) for any URDF arm
// covered by spheres: collision-free seeds, trajectory optimization from several of them in
// parallel, a timed rest-to-rest B-spline within position, velocity, acceleration and torque
// limits, checked before it is returned. See Planning/README.md ("Motion planning").

#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "BSplineCurves.h"
#include "CollisionAvoidance.h"
#include "CollisionGeometry.h"
#include "IpoptSetup.h"
#include "JointSpaceSeeds.h"
#include "MotionPlanRequest.h"
#include "Optimizer.h"
#include "PlanningScene.h"
#include "PoseInverseKinematics.h"
#include "SphereCollisionChecker.h"

namespace RAPTOR {

/// The limits a plan keeps, by the model's DOFs (dim nv each; symmetric velocity, acceleration
/// and torque; +inf: that joint unbounded). Empty torque: not checked.
struct MotionLimits {
    VecX q_lower, q_upper, velocity, acceleration, torque;
};

struct MotionPlannerSettings {
    /// A request's pose goal (PoseGoal) becomes a joint-space goal by solve_pose_goal from the
    /// start, accepting only configurations clear of the scene (spheres, and meshes when set).
    PoseIkSettings inverse_kinematics;
    /// The trajectory: a clamped uniform B-spline (BSplineCurves) of this degree and number of
    /// control points per joint; three equal control points at each end make it rest to rest.
    int degree = 5;
    int control_points = 16;
    /// Instances of the collision rows in the path optimization (uniform over the path), before
    /// the fine-grid repair adds the instants where it fails.
    int instances = 24;
    /// m: the optimization keeps every checked pair this far apart (less where the start or
    /// the goal is nearer than that); the returned trajectory is checked at margin 0.
    double safety_margin = 0.01;
    /// m: sphere pairs (sphere-obstacle and sphere-sphere) that stay farther apart than this
    /// along a seed get no rows in its optimization (CollisionSettings::keep_row); the
    /// check after each solve looks at every pair, and the pairs that came near get rows in
    /// the re-solve, with the failing instants added to the grid.
    double activation_distance = 0.05;
    /// A pair that came near gets rows only at the instances within this fraction of the motion
    /// of the places where it came near (along the seed, and at the checks that failed):
    /// infinity gives it rows at every instance.
    double activation_window = 0.1;
    /// The same for the minimum-time stage, whose faster paths move further from the places
    /// where pairs came near. Wider trades plan time for motion time (MotionBenchMaker, full
    /// runs: 0.25 gave mean motion 1.758 s against 1.776-1.778 s, plan median 0.501 s against
    /// 0.482-0.487 s, mean 0.721 s against 0.681-0.687 s); the default keeps the path's.
    double duration_activation_window = 0.1;
    /// Self-collision rows between spheres of different links that neither the robot's nor
    /// the scene's allowed collisions exempt (an SRDF lists the adjacent links it exempts).
    bool self_collision = true;
    /// Skip self pairs of parent and child bodies even when no SRDF exempts them.
    bool skip_adjacent_bodies = false;

    /// Seeds tried: the straight joint-space line first, then sampled paths (seed_path, with
    /// random seeds 1, 2, ...), at most max_seeds, over `threads` threads, until one passes
    /// the final check or the time limit (s, from the start of plan()) is reached.
    int max_seeds = 12;
    /// Whether the straight line is seed 0; without it the seeds are the sampled paths 1 ..
    /// max_seeds - 1.
    bool straight_line_seed = true;
    int threads = 1;
    double time_limit = 10.0;
    /// s: the most one seed may take (from its start; +inf: up to time_limit), so that a seed
    /// stuck in a narrow passage leaves time for the next ones. Measured on MotionBenchMaker's
    /// cage family (60 problems, 2 threads, 10 s): 55 solved without, 57 at 2 s, 59 at 3 s, 58
    /// at 5 s.
    double seed_time_limit = 3.0;
    SeedPathSettings seed_path;
    /// m: the sampled paths keep this clearance (less where the start or the goal is nearer).
    /// 0 by default: a margin closes the narrow passages of cages and shelves to the sampler,
    /// and the optimization adds safety_margin anyway.
    double seed_clearance = 0.0;

    /// With MotionPlanner::meshes: check self pairs on the meshes too (SphereCollisionChecker::
    /// use_meshes(..., true): the exact distance between two links' meshes where their grown
    /// spheres overlap). Off: self pairs are checked on the model's spheres, which may leave
    /// parts of the meshes out (the benchmark Panda's do).
    bool mesh_self_pairs = true;
    /// The duration: first the smallest T at which the convex hull of the path's velocity and
    /// acceleration control points lies within the limits (so they hold for every t); then,
    /// with minimize_duration, the minimum-time stage: T a decision variable, cost
    /// duration_cost_weight T, the same collision rows and the hull rows (ControlPointLimits)
    /// for velocity and acceleration, from that feasible start; its result replaces the first
    /// only when every pair passes the check at check_samples samples (a failing check is
    /// repaired like the path stage's: failing instants, the pairs that came near, grown
    /// spheres; at most duration_rounds solves). Then the exact rule times the path that
    /// stands: the smallest T at which its true velocity and acceleration extremes (Bernstein
    /// refinement, certify_bounds) are within the limits, at most the hull's. Last, T is raised
    /// (x 1.05) until the torques at the check samples are within torque_fraction of the limits.
    bool minimize_duration = true;
    /// The minimum-time stage's cost is this times T. At 1, Ipopt's tol (1e-3, on the
    /// complementarity too) stopped it after 4-5 iterations, 7 % below the hull's T, with the
    /// cost's gradient spread as tiny multipliers over hundreds of far-off limit rows; at 100
    /// it goes on to the minimum (first 8 problems of each MotionBenchMaker family, 2 threads:
    /// mean motion 2.23 s -> 1.86 s; all 420: 2.15 s -> 1.73 s; benchmarks/README.md).
    double duration_cost_weight = 100.0;
    /// The minimum-time stage also costs this times |z' - z|^2, the squared distance of its
    /// control points z' from those of the path that passed the check (ProximityToReference;
    /// 0: off). The cost of T alone leaves every joint that does not set T free to wander, and
    /// the path wandered between the rows into obstacles: the stage's checks failed more
    /// often and its solves took more iterations. Full MotionBenchMaker, 2 threads: 0 gave
    /// median plan 0.216 s, 98th 1.21 s, mean motion 1.542 s; 5, 15 and 40 gave 0.172, 0.165
    /// and 0.155 s, 1.05, 1.05 and 1.11 s, 1.502, 1.508 and 1.522 s (benchmarks/README.md).
    double duration_proximity_weight = 15.0;
    /// Ipopt iterations per minimum-time solve (at most the solver's max_iter): a solve stopped
    /// there keeps its iterate when it is feasible. Repair rounds had taken 66-150 iterations
    /// (up to 1.4 s) for paths that then failed; the same 56 problems, one run each: 40 gave
    /// median plan 0.87 s and mean motion 1.83 s, no cap 0.98 s and 1.82 s, 25 0.78 s and 1.92 s.
    int duration_max_iterations = 40;
    /// A sampled seed goes to the minimum-time stage as it is, without the path optimization
    /// first (with the proximity to its fitted control points); only when no round of it passes
    /// does the seed take the usual two stages. On since the proximity cost: full
    /// MotionBenchMaker, 2 threads, median plan 0.165 -> 0.095 s, 98th 1.05 -> 0.89 s, mean
    /// motion 1.508 -> 1.564 s (with sampled_path_duration_ratio 3). Before that cost it was
    /// slower (median 0.75 s against 0.89 s then, but 417 solved against 419, motion 1.73 s).
    bool time_sampled_paths_first = true;
    /// A sampled seed timed first whose duration (the exact rule's, before torques) is more than
    /// this times the floor (no joint faster than its own rest-to-rest move at its limits, x 0.9)
    /// also takes the path optimization, started from the checked timed path, and the faster of
    /// the two stands (the timed one as well when the path stage fails). The timed stage keeps
    /// its path near the sampled one, detours and all: bookshelf_small 0017 from seed 1 came out
    /// at 3.07 s against 1.29 s through the path stage. Full runs: never retried, median 0.098
    /// s, 98th 0.58 s, motion 1.601 s; 3: 0.100 s, 0.88 s, 1.561 s; 2: 0.103 s, 1.14 s, 1.521 s.
    /// The minimum-time stage also goes on from a checked solve its iteration cap stopped while
    /// still above this ratio (infinity: never).
    double sampled_path_duration_ratio = 3.0;
    /// Minimum-time solves per seed (its first and the repairs of failing checks). A seed whose
    /// rounds all fail keeps the path stage's slower trajectory (about 2.3 s of motion where
    /// the stage gives 1.4 s). Full MotionBenchMaker, 2 threads: 3 rounds gave mean motion
    /// 1.590 s and median plan 0.248 s (69 motions over 2 s), 5 rounds 1.558 s and 0.256 s (55).
    int duration_rounds = 5;
    /// A repair round of the path stage starts where the last round ended, with its multipliers
    /// (Ipopt's warm start: a kept row's multiplier found by its pair and place, zero for a new
    /// row, the bounds'), instead of Ipopt's cold start that pushes the iterate 0.1 into its
    /// bounds. MotionBenchMaker, first 8 problems per family, 2 threads: mean motion 1.87 s ->
    /// 1.75 s (16 problems faster, 7 slower) at the same solve time.
    bool warm_start_repairs = true;
    double torque_fraction = 0.98;
    /// Samples of the final check (uniform over [0, T], both ends included).
    int check_samples = 1000;
    /// A path between solves is first checked at this many samples (off at 0 or at least
    /// check_samples): a failing one is repaired from those failures (its worst instants, the
    /// pairs that came near), and only a path that passes them is checked at all check_samples
    /// (only that check accepts one). Full MotionBenchMaker, 2 threads, two runs each: 64 gave
    /// median plan 0.237 / 0.236 s and mean motion 1.541 / 1.543 s, 125 (the default before)
    /// 0.246 / 0.241 s and 1.554 / 1.554 s.
    int coarse_check_samples = 64;

    /// Ipopt's settings for the path optimizations (quiet, at most 200 iterations, tol 1e-3 with
    /// constr_viol_tol 1e-6: feasibility matters, the cost only shapes the path; the
    /// quality-function mu oracle, measured to give faster motions here).
    SolverSettings solver;
    /// The planner's own repair after each solve (its collision check at check_samples samples,
    /// not Optimizer's): at most max_rounds solves per seed, max_added_per_round instants added
    /// per round (the worst of each failing stretch).
    RepairSettings repair;
    /// Print each seed's search and each solve on stderr.
    bool verbose = false;
    MotionPlannerSettings();
};

/// What plan() returns. On success the trajectory is BSplineCurves(duration, degree,
/// control_points) with control points `z`: at rest at both ends, collision-free at every
/// one of check_samples samples, its position, velocity and acceleration limits hold for all
/// t (convex hull), its torques within the limits at every sample.
struct MotionPlan {
    bool success = false;
    /// Why it failed: "start in collision: panda_link5 (sphere ...) against box 'shelf', 4.1 mm
    /// deep", "no seed passed: ...", "time limit 10 s reached after 6 seeds: ...".
    std::string failure;
    std::vector<std::string> warnings;

    VecX q_start, q_goal;                  // dim nv
    std::vector<std::string> joint_order;  // the request's goal joint order (CSV columns)
    std::vector<int> dofs;                 // their model DOF indices

    int degree = 0, control_points = 0;
    VecX z;  // control points, joint by joint (BSplineCurves' layout)
    double duration = 0.0;
    std::string seed;                // the seed that passed: "straight line" or "RRTConnect #3"
    int seeds_tried = 0;             // seeds whose optimization started
    double plan_time = 0.0;          // s: from the start of plan() to the checked trajectory
    double optimization_time = 0.0;  // s: Ipopt's, summed over the winning seed's solves

    // The final check (check_samples samples).
    /// m, the closest pair the check measured (SphereCollisionChecker::check_samples): the
    /// least clearance of all samples when below 1 mm; every sample clears by at least
    /// min(min_clearance, 1 mm).
    double min_clearance = 0.0;
    std::string closest_pair;
    double velocity_ratio = 0.0, acceleration_ratio = 0.0, torque_ratio = 0.0;  // max |x| / limit
    double path_length = 0.0;  // rad: sum over the samples of |q(t_k+1) - q(t_k)|
    double max_jerk = 0.0;     // rad/s^3: the largest |d3q/dt3| of any joint at the samples

    /// The trajectory (degree, control_points, duration) on a uniform grid of `samples` points.
    std::shared_ptr<BSplineCurves> trajectory(int samples) const;
};

/// A planner for one robot: its kinematic model and collision spheres, the link pairs it never
/// checks (an SRDF's disable_collisions), its limits and, optionally, a second model for the
/// torques (a URDF with published inertial parameters; its DOFs matched to the first by joint
/// name). Thread-safe: plan() may run on several threads at once.
class MotionPlanner {
  public:
    MotionPlanner(std::shared_ptr<const Model> model, std::vector<CollisionSphere> spheres,
                  AllowedCollisions robot_allowed, MotionLimits limits,
                  std::shared_ptr<const Model> dynamics, MotionPlannerSettings settings);

    /// A scene's obstacles and allowed collisions, a request's start and joint goal (resolved
    /// with resolve_request; the scene's robot_state supplies joints the start leaves out).
    /// A pose goal becomes the joint-space goal by solve_pose_goal (settings.inverse_kinematics:
    /// from the start, clear of the scene; the plan's first warning says how far from the pose);
    /// when none is found the plan fails with the reason.
    MotionPlan plan(const PlanningScene& scene, const MotionPlanRequest& request) const;
    /// The same from configurations (dim nv).
    MotionPlan plan(const Obstacles& obstacles, const AllowedCollisions& scene_allowed,
                    const VecX& q_start, const VecX& q_goal) const;

    /// Torques of the trajectory at its grid (dim nv per instance), from the dynamics model
    /// (or the kinematic one when there is none); empty when neither has inertias.
    std::vector<VecX> torques(const Trajectories& traj, const VecX& z) const;
    /// The same at the given times (within traj's span), whatever its grid: a curve on a
    /// two-point grid serves a thousand samples without its grid's derivative arrays.
    std::vector<VecX> torques(const Trajectories& traj, const VecX& times, const VecX& z) const;

    /// The plan's trajectory on a uniform grid of `samples` points over [0, T]: t (dim samples)
    /// and q, q_d, q_dd, tau (samples x joints, column k the joint plan.joint_order[k]; tau NaN
    /// when no model has inertias). RaptorError for a plan that did not succeed.
    struct Samples {
        VecX t;
        MatX q, q_d, q_dd, tau;
    };
    Samples sample(const MotionPlan& plan, int samples = 1000) const;

    /// Writes "t, q1..qn, q_d1..q_dn, q_dd1..q_ddn, tau1..taun" (the examples' CSV layout) on a
    /// uniform grid of `samples` rows over [0, T], joint k being plan.joint_order[k - 1];
    /// RaptorError when the file cannot be written.
    void write_csv(const MotionPlan& plan, const std::string& path, int samples = 1000) const;

    std::shared_ptr<const Model> model;
    std::vector<CollisionSphere> spheres;
    AllowedCollisions robot_allowed;
    MotionLimits limits;
    std::shared_ptr<const Model> dynamics;
    MotionPlannerSettings settings;
    /// The robot's collision meshes as samples shared out among the spheres (mesh_samples):
    /// when set, the start, the goal and every check of a trajectory measure sphere-obstacle
    /// pairs on the meshes (SphereCollisionChecker::use_meshes), and a sphere whose share
    /// touches an obstacle grows in the rows of the re-solve. nullptr: the spheres decide.
    std::shared_ptr<const MeshSamples> meshes;

  private:
    /// The planner's self-collision settings with robot_allowed and the scene's matrix merged.
    CollisionSettings collision_settings(const AllowedCollisions& scene_allowed) const;
    /// The checker every plan uses: the planner's self-collision settings, robot_allowed and
    /// the scene's matrix; on the meshes too when `meshes` are set.
    SphereCollisionChecker checker_for(const Obstacles& obstacles,
                                       const AllowedCollisions& scene_allowed,
                                       bool with_meshes) const;

    std::vector<int> dynamics_dofs_;  // the dynamics model's DOF of each model DOF
    /// `meshes` in the checker's form, made on the first plan() that uses them (they are the
    /// same for every scene); remade when `meshes` is replaced.
    mutable std::mutex mesh_mutex_;
    mutable std::shared_ptr<const SphereCollisionChecker::MeshShares> prepared_meshes_;
};

/// The default limits of a model: its URDF position, velocity and effort limits, no
/// acceleration limits.
MotionLimits model_limits(const Model& model);

/// What make_motion_planner reads: the robot's URDF (read with accept_inconsistent_inertia; its
/// collision elements become the spheres: collision_spheres_from_urdf, so a spherized URDF is
/// taken as it is), its SRDF (the disable_collisions pairs) and, optionally, a dynamics URDF
/// (published inertial parameters) whose DOFs that the robot lacks are locked: at `locks`,
/// else at 0 clamped to their limits. acceleration_limits (dim nv): empty takes the known
/// limits beside the dynamics URDF, then beside the robot's (known_acceleration_limits).
/// meshes: a URDF of the same robot whose collision elements are meshes (links matched by
/// name): every check against obstacles is made on them (MotionPlanner::meshes, mesh_samples
/// with samples 2 mm apart), so a hand-made sphere model that leaves parts of the meshes out
/// still gives trajectories clear on the meshes.
struct MotionPlannerFiles {
    std::string robot, srdf, dynamics, meshes;
    std::map<std::string, double> locks;
    VecX acceleration_limits;
};

/// A planner built from files, and what was decided on the way.
struct MotionPlannerSetup {
    std::shared_ptr<MotionPlanner> planner;
    /// The model's and the sphere cover's warnings, the locked dynamics joints ("dynamics:
    /// panda_finger_joint1 locked at 0 (not a degree of freedom of ...)"), missing limits.
    std::vector<std::string> notes;
    /// Where the acceleration limits came from: "given", the file read, or "none".
    std::string acceleration_source;
    /// One line for reports: robot, joints, spheres, SRDF pairs, dynamics, acceleration source.
    std::string description;
};

/// RaptorError naming the file for anything that does not load or match (an SRDF naming links
/// the robot lacks, a dynamics model without one of the robot's joints, limits of a wrong size).
MotionPlannerSetup make_motion_planner(const MotionPlannerFiles& files,
                                       const MotionPlannerSettings& settings);

}  // namespace RAPTOR

#endif
