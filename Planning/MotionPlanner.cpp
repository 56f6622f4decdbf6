#include "MotionPlanner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "CertifyLimits.h"
#include "CollisionGeometry.h"
#include "ControlPointLimits.h"
#include "MinimizeDuration.h"
#include "MinimizeJerk.h"
#include "MinimizePathLength.h"
#include "PlannerTask.h"
#include "PolynomialPieces.h"
#include "ProximityToReference.h"
#include "Rnea.h"
#include "SphereCollisionChecker.h"
#include "Srdf.h"
#include "TimeScaled.h"

namespace RAPTOR {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string fixed(double value, int digits) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(digits) << value;
    return out.str();
}

/// Control points that follow a joint-space path: three at the start, three at the goal (rest
/// to rest) and the others at equal arc-length fractions of the path between them.
VecX control_points_along(const std::vector<VecX>& path, int control_points) {
    const int n = static_cast<int>(path.front().size()), C = control_points;
    VecX z(n * C);
    for (int k = 0; k < C; k++) {
        double s = 0.0;
        if (k >= C - 3) {
            s = 1.0;
        } else if (k > 2) {
            s = static_cast<double>(k - 2) / (C - 5);
        }
        const VecX q = joint_path_point(path, s);
        for (int j = 0; j < n; j++) {
            z(j * C + k) = q(j);
        }
    }
    return z;
}

/// The configurations of the B-spline at `count` uniform parameters.
std::vector<VecX> curve_samples(const BSplineCurves& curve, const VecX& z, int count) {
    std::vector<VecX> qs;
    VecX q, q_d, q_dd;
    for (int i = 0; i < count; i++) {
        curve.compute(z, curve.tspan(curve.N - 1) * i / (count - 1), q, q_d, q_dd);
        qs.push_back(q);
    }
    return qs;
}

/// Every checked pair at `count` uniform parameters of a path: the closest contact and the
/// failing samples as (parameter in [0, 1], clearance) (SphereCollisionChecker::check_samples).
struct PathCheck {
    std::vector<VecX> qs;
    SphereContact closest;
    std::vector<std::pair<double, double>> failing;
    std::vector<SphereContact> mesh_contacts;  // the failing samples' contacts on a mesh
    std::vector<double> mesh_contact_at;       // their parameters in [0, 1]
    int measured = 0;                          // samples whose pairs were measured
    int self_failing = 0;                      // failing samples whose contact is a self pair
    bool stopped = false;                      // the stop request came first: nothing checked
};

PathCheck check_samples_of(SphereCollisionChecker& checker, const BSplineCurves& curve,
                           const VecX& z, int count, const std::atomic<bool>* stop) {
    PathCheck out;
    out.qs = curve_samples(curve, z, count);
    const SampleCheck check = checker.check_samples(out.qs, stop);
    out.stopped = check.stopped;
    out.closest = check.closest;
    out.measured = check.measured;
    const int samples = static_cast<int>(out.qs.size());
    for (size_t k = 0; k < check.failing.size(); k++) {
        const SphereContact& c = check.failing_contacts[k];
        out.failing.emplace_back(static_cast<double>(check.failing[k]) / (samples - 1), c.distance);
        if (c.on_mesh) {
            out.mesh_contacts.push_back(c);
            out.mesh_contact_at.push_back(out.failing.back().first);
        }
        out.self_failing += c.obstacle < 0;
    }
    return out;
}

/// The check of a path: first at `coarse` samples (when 0 < coarse < count), whose failures
/// are enough to repair from; only a path that passes them is checked at all `count`. It
/// returns `stopped` as soon as *stop is true (another seed won).
PathCheck check_path(SphereCollisionChecker& checker, const BSplineCurves& curve, const VecX& z,
                     int count, int coarse, const std::atomic<bool>* stop) {
    if (coarse > 1 && coarse < count) {
        PathCheck first = check_samples_of(checker, curve, z, coarse, stop);
        if (!first.failing.empty() || first.stopped) {
            return first;
        }
    }
    return check_samples_of(checker, curve, z, count, stop);
}

/// The repair of a path grid: the worst sample of each failing stretch joins it (at most
/// max_added). Returns how many instants were added.
int add_failing_instants(VecX& grid, const PathCheck& check, int max_added) {
    std::vector<double> times(grid.data(), grid.data() + grid.size());
    const auto& failing = check.failing;
    const double step = 1.0 / (check.qs.size() - 1);
    int added = 0;
    for (size_t a = 0; a < failing.size() && added < max_added;) {
        size_t b = a, worst = a;
        while (b + 1 < failing.size() && failing[b + 1].first - failing[b].first < 1.5 * step) {
            b++;
            if (failing[b].second < failing[worst].second) {
                worst = b;
            }
        }
        const double t = failing[worst].first;
        bool present = false;
        for (double g : times) {
            present = present || std::abs(g - t) < 1e-9;
        }
        if (!present) {
            times.push_back(t);
            added++;
        }
        a = b + 1;
    }
    std::sort(times.begin(), times.end());
    grid = Eigen::Map<const VecX>(times.data(), static_cast<Eigen::Index>(times.size()));
    return added;
}

/// Where along a path (s in [0, 1]) each pair of a checker came within the activation distance.
/// A pair gets collision rows at the instances within `window` of those places (at all of them
/// when the window is infinite: the rule before windows) and none when it never came near.
class NearPairs {
  public:
    NearPairs(const SphereCollisionChecker& checker, double window)
        : window_(window),
          spheres_(static_cast<int>(checker.spheres.size())),
          obstacles_(checker.obstacles.size()),
          at_(checker.obstacle_pairs.size() + checker.self_pairs.size()),
          obstacle_index_(static_cast<size_t>(spheres_) * obstacles_, -1),
          self_index_(static_cast<size_t>(spheres_) * spheres_, -1) {
        for (size_t k = 0; k < checker.obstacle_pairs.size(); k++) {
            const auto [a, o] = checker.obstacle_pairs[k];
            obstacle_index_[a * obstacles_ + o] = static_cast<int>(k);
        }
        for (size_t k = 0; k < checker.self_pairs.size(); k++) {
            const auto [a, b] = checker.self_pairs[k];
            self_index_[a * spheres_ + b] = self_index_[b * spheres_ + a] =
                static_cast<int>(checker.obstacle_pairs.size() + k);
        }
    }
    /// The same places with another window.
    NearPairs with_window(double window) const {
        NearPairs copy = *this;
        copy.window_ = window;
        return copy;
    }
    /// The pairs near at `count` uniform samples (near_configurations' answer for them).
    void add(const std::vector<std::vector<int>>& near, int count) {
        for (size_t k = 0; k < near.size(); k++) {
            for (int c : near[k]) {
                insert(static_cast<int>(k), count > 1 ? static_cast<double>(c) / (count - 1) : 0.0);
            }
        }
    }
    /// A pair (other >= 0: a self pair) that touched at s.
    void add_pair(int sphere, int obstacle, int other, double s) {
        const int k = index(sphere, obstacle, other);
        if (k >= 0) {
            insert(k, s);
        }
    }
    /// Whether the pair gets a row at s. A pair the checker does not know (none when the
    /// rows' margin is the checker's) keeps its rows.
    bool keeps(double s, int sphere, int obstacle, int other) const {
        const int k = index(sphere, obstacle, other);
        if (k < 0) {
            return true;
        }
        return near(k, s);
    }
    /// How many (pair, instant) rows the grid gets: a repair changed the rows when this grows.
    long rows_on(const VecX& grid) const {
        long rows = 0;
        for (size_t k = 0; k < at_.size(); k++) {
            for (Eigen::Index i = 0; i < grid.size(); i++) {
                rows += near(static_cast<int>(k), grid(i) / grid(grid.size() - 1));
            }
        }
        return rows;
    }
    /// CollisionSettings::keep_row for a solve: a snapshot, so later repairs leave it alone.
    std::function<bool(double, int, int, int)> keep_row() const {
        auto snapshot = std::make_shared<const NearPairs>(*this);
        return [snapshot](double s, int sphere, int obstacle, int other) {
            return snapshot->keeps(s, sphere, obstacle, other);
        };
    }

  private:
    /// Whether pair k came near within the window of s (an infinite window: anywhere).
    bool near(int k, double s) const {
        const std::vector<double>& at = at_[k];
        const auto next = std::lower_bound(at.begin(), at.end(), s - window_);
        return next != at.end() && *next <= s + window_;
    }
    int index(int sphere, int obstacle, int other) const {
        if (sphere < 0 || sphere >= spheres_) {
            return -1;
        }
        if (obstacle >= 0) {
            return obstacle < obstacles_ ? obstacle_index_[sphere * obstacles_ + obstacle] : -1;
        }
        return other >= 0 && other < spheres_ ? self_index_[sphere * spheres_ + other] : -1;
    }
    void insert(int k, double s) {
        std::vector<double>& at = at_[k];
        const auto where = std::lower_bound(at.begin(), at.end(), s);
        if (where == at.end() || *where != s) {
            at.insert(where, s);
        }
    }

    double window_;
    int spheres_, obstacles_;
    std::vector<std::vector<double>> at_;  // by checker pair: obstacle pairs, then self pairs
    std::vector<int> obstacle_index_;      // sphere * obstacles_ + obstacle -> pair
    std::vector<int> self_index_;          // a * spheres_ + b -> pair
};

/// A solve's multipliers by what their rows measure, to warm-start the next round of the same
/// stage: its grid may have grown, its rows changed (a row new to it starts at zero).
struct WarmStart {
    std::map<std::tuple<double, int, int, int>, double> collision;  // (s, sphere, obstacle, other)
    VecX other;                                                     // the later blocks' rows
    VecX z_L, z_U;
    bool empty() const { return z_L.size() == 0; }
};

/// The key of a collision row: its place along the motion (a regrid keeps it) and its pair.
std::tuple<double, int, int, int> row_key(const CollisionAvoidance& block, int k) {
    const CollisionAvoidance::Row& row = block.rows[k];
    return {block.row_fraction(k), row.a, row.obstacle, row.b};
}

WarmStart warm_start_of(const Optimizer& problem, const CollisionAvoidance* collision) {
    WarmStart warm;
    if (problem.lambda.size() != problem.num_constraints() || problem.z_L.size() == 0) {
        return warm;
    }
    const int rows = collision != nullptr ? collision->m : 0;
    for (int k = 0; k < rows; k++) {
        warm.collision[row_key(*collision, k)] = problem.lambda(k);
    }
    warm.other = problem.lambda.tail(problem.lambda.size() - rows);
    warm.z_L = problem.z_L;
    warm.z_U = problem.z_U;
    return warm;
}

/// Fills the problem's initial multipliers from warm (true when they fit it).
bool apply_warm_start(const WarmStart& warm, Optimizer& problem,
                      const CollisionAvoidance* collision) {
    const int m = problem.num_constraints(), rows = collision != nullptr ? collision->m : 0;
    if (warm.empty() || warm.other.size() != m - rows ||
        warm.z_L.size() != problem.initial_guess.size()) {
        return false;
    }
    problem.initial_lambda = VecX::Zero(m);
    for (int k = 0; k < rows; k++) {
        const auto found = warm.collision.find(row_key(*collision, k));
        if (found != warm.collision.end()) {
            problem.initial_lambda(k) = found->second;
        }
    }
    problem.initial_lambda.tail(m - rows) = warm.other;
    problem.initial_z_L = warm.z_L;
    problem.initial_z_U = warm.z_U;
    return true;
}

/// What one seed's optimization produced.
struct Outcome {
    bool passed = false;
    std::string why;  // when it did not
    VecX z;
    double duration = 0.0;
    double optimization_time = 0.0;
    SphereContact closest;
    double velocity_ratio = 0.0, acceleration_ratio = 0.0, torque_ratio = 0.0;
    /// When this seed must stop: the plan's deadline or its own seed_time_limit.
    std::chrono::steady_clock::time_point deadline;
    bool own_limit = false;  // the seed's limit comes before the plan's
};

}  // namespace

MotionPlannerSettings::MotionPlannerSettings() {
    solver.quiet = true;
    solver.max_iter = 200;
    // Feasibility matters, optimality little: the smoothness cost only shapes the path.
    solver.tol = 1e-3;
    solver.numeric_options["constr_viol_tol"] = 1e-6;
    solver.numeric_options["acceptable_tol"] = 1e-2;
    // Measured on MotionBenchMaker (28 problems, 2 threads): the quality-function oracle gives
    // faster motions (mean 2.10 s against 2.23-2.46 s over three runs with the probing one) at
    // the same plan time; the project's default (probing) was chosen on the examples.
    solver.mu_oracle = "quality-function";
    repair.max_rounds = 6;
    repair.max_added_per_round = 16;
    repair.warn_unverified = false;
}

MotionLimits model_limits(const Model& model) {
    MotionLimits limits;
    limits.q_lower = model.position_lower();
    limits.q_upper = model.position_upper();
    limits.velocity = model.velocity_limits();
    limits.torque = model.effort_limits();
    limits.acceleration = VecX::Constant(model.nv(), std::numeric_limits<double>::infinity());
    return limits;
}

MotionPlannerSetup make_motion_planner(const MotionPlannerFiles& files,
                                       const MotionPlannerSettings& settings) {
    MotionPlannerSetup setup;
    ModelOptions options;
    options.accept_inconsistent_inertia = true;
    options.print_warnings = false;
    auto model = std::make_shared<const Model>(Model::from_urdf(files.robot, options));
    for (const std::string& w : model->warnings()) {
        setup.notes.push_back(files.robot + ": " + w);
    }
    const Srdf srdf = read_srdf(files.srdf);
    srdf.check_links(*model);
    SphereCoverSettings cover_settings;
    cover_settings.print_warnings = false;
    // The base's spheres: constant against the scene (checked at the start), but arms fold
    // back to it (the Panda's fingers and link6 reach its link0).
    cover_settings.include_base = true;
    SphereCover cover = collision_spheres_from_urdf(*model, cover_settings);
    for (const std::string& w : cover.warnings) {
        setup.notes.push_back(files.robot + ": " + w);
    }
    std::shared_ptr<const MeshSamples> meshes;
    if (!files.meshes.empty()) {
        const Model mesh_model = Model::from_urdf(files.meshes, options);
        auto samples = std::make_shared<MeshSamples>(mesh_samples(cover.spheres, mesh_model));
        for (const std::string& line : samples->report) {
            setup.notes.push_back("the meshes of " + files.meshes + " stick out of the spheres: " +
                                  line + " to contain them (the check uses the meshes)");
        }
        meshes = samples;
    }
    MotionLimits limits = model_limits(*model);
    std::shared_ptr<const Model> dynamics;
    if (!files.dynamics.empty()) {
        ModelOptions dynamics_options;
        dynamics_options.print_warnings = false;
        const Model probe = Model::from_urdf(files.dynamics, dynamics_options);
        std::map<std::string, double> locked;
        for (int j = 0; j < probe.nv(); j++) {
            const std::string& name = probe.joint_names()[j];
            const auto& names = model->joint_names();
            if (std::find(names.begin(), names.end(), name) == names.end()) {
                const double rest =
                    std::min(std::max(0.0, probe.position_lower()(j)), probe.position_upper()(j));
                locked[name] = files.locks.count(name) ? files.locks.at(name) : rest;
            }
        }
        for (const auto& [name, value] : files.locks) {
            if (!locked.count(name)) {
                throw RaptorError("make_motion_planner: lock '" + name + "': not a joint of " +
                                  files.dynamics + " that " + files.robot + " lacks");
            }
        }
        dynamics_options.locked_joints = locked;
        dynamics =
            std::make_shared<const Model>(Model::from_urdf(files.dynamics, dynamics_options));
        for (const auto& [name, value] : locked) {
            setup.notes.push_back("dynamics: " + name + " locked at " + to_string(value) +
                                  " (not a degree of freedom of " + files.robot + ")");
        }
        limits.torque = VecX(model->nv());
        for (int j = 0; j < model->nv(); j++) {
            limits.torque(j) =
                dynamics->effort_limits()(dynamics->joint_id(model->joint_names()[j]));
        }
    }
    setup.acceleration_source = "none";
    if (files.acceleration_limits.size() > 0) {
        if (files.acceleration_limits.size() != model->nv()) {
            throw RaptorError(
                "make_motion_planner: " + std::to_string(files.acceleration_limits.size()) +
                " acceleration limits, " + files.robot + " has " + std::to_string(model->nv()) +
                " joints");
        }
        limits.acceleration = files.acceleration_limits;
        setup.acceleration_source = "given";
    } else {
        for (const std::string& file : {files.dynamics, files.robot}) {
            if (file.empty() || setup.acceleration_source != "none") {
                continue;
            }
            std::string source;
            const VecX known = planner::known_acceleration_limits(file, *model, source);
            if (known.size() > 0) {
                limits.acceleration = known;
                setup.acceleration_source = source;
            }
        }
        if (setup.acceleration_source == "none") {
            setup.notes.push_back("no acceleration limits known for " + files.robot +
                                  ": velocity and torque limits only");
        }
    }
    std::ostringstream description;
    description << "Robot " << files.robot << " (" << model->nv() << " joints, "
                << cover.spheres.size() << " collision spheres"
                << (files.meshes.empty() ? std::string()
                                         : ", checked on the meshes of " + files.meshes)
                << "), SRDF " << files.srdf << " (" << srdf.disabled_collisions.size()
                << " disabled pairs), dynamics "
                << (dynamics ? files.dynamics : std::string("none")) << ", acceleration limits "
                << setup.acceleration_source;
    setup.description = description.str();
    setup.planner = std::make_shared<MotionPlanner>(model, cover.spheres, srdf.disabled_collisions,
                                                    limits, dynamics, settings);
    setup.planner->meshes = meshes;
    return setup;
}

std::shared_ptr<BSplineCurves> MotionPlan::trajectory(int samples) const {
    return std::make_shared<BSplineCurves>(duration, samples, static_cast<int>(q_start.size()),
                                           Uniform, degree, control_points);
}

MotionPlanner::MotionPlanner(std::shared_ptr<const Model> model_in,
                             std::vector<CollisionSphere> spheres_in,
                             AllowedCollisions robot_allowed_in, MotionLimits limits_in,
                             std::shared_ptr<const Model> dynamics_in,
                             MotionPlannerSettings settings_in)
    : model(std::move(model_in)),
      spheres(std::move(spheres_in)),
      robot_allowed(std::move(robot_allowed_in)),
      limits(std::move(limits_in)),
      dynamics(std::move(dynamics_in)),
      settings(std::move(settings_in)) {
    const std::string who = "MotionPlanner";
    if (!model) {
        throw RaptorError(who + ": the model is null");
    }
    if (spheres.empty()) {
        throw RaptorError(who + ": no collision spheres");
    }
    const int n = model->nv();
    auto check_dim = [&](const VecX& v, const std::string& name, bool may_be_empty) {
        if ((v.size() == 0 && may_be_empty) || v.size() == n) {
            return;
        }
        throw RaptorError(who + ": limits." + name + " has dim " + std::to_string(v.size()) +
                          ", the model has nv = " + std::to_string(n));
    };
    check_dim(limits.q_lower, "q_lower", false);
    check_dim(limits.q_upper, "q_upper", false);
    check_dim(limits.velocity, "velocity", false);
    check_dim(limits.acceleration, "acceleration", false);
    check_dim(limits.torque, "torque", true);
    for (int j = 0; j < n; j++) {
        if (!std::isfinite(limits.q_lower(j)) || !std::isfinite(limits.q_upper(j)) ||
            limits.q_lower(j) >= limits.q_upper(j)) {
            throw RaptorError(who + ": joint '" + model->joint_names()[j] +
                              "' needs finite position limits with lower < upper");
        }
        if (!(limits.velocity(j) > 0.0) || !(limits.acceleration(j) > 0.0) ||
            (limits.torque.size() > 0 && !(limits.torque(j) > 0.0))) {
            throw RaptorError(who + ": joint '" + model->joint_names()[j] +
                              "': velocity, acceleration and torque limits must be > 0 (+inf: "
                              "unbounded)");
        }
    }
    if (!std::isfinite(limits.velocity.maxCoeff())) {
        throw RaptorError(who +
                          ": every joint needs a finite velocity limit (the duration "
                          "rule scales the path to it)");
    }
    if (settings.degree < 3 || settings.control_points < settings.degree + 4) {
        throw RaptorError(who + ": degree " + std::to_string(settings.degree) + " and " +
                          std::to_string(settings.control_points) +
                          " control points: need degree >= 3 (rest to rest) and control_points "
                          ">= degree + 4");
    }
    if (settings.instances < 2 || settings.threads < 1 ||
        settings.max_seeds < (settings.straight_line_seed ? 1 : 2) || settings.check_samples < 2 ||
        !(settings.time_limit > 0.0)) {
        throw RaptorError(who +
                          ": instances >= 2, threads >= 1, max_seeds >= 1 (2 without the straight "
                          "line), check_samples "
                          ">= 2 and time_limit > 0 are needed");
    }
    if (!(settings.sampled_path_duration_ratio > 0.0)) {
        throw RaptorError(who + ": sampled_path_duration_ratio = " +
                          to_string(settings.sampled_path_duration_ratio) +
                          " must be > 0 (infinity: never)");
    }
    if (!(settings.duration_proximity_weight >= 0.0) ||
        !std::isfinite(settings.duration_proximity_weight)) {
        throw RaptorError(
            who + ": duration_proximity_weight = " + to_string(settings.duration_proximity_weight) +
            " must be finite and >= 0 (0: off)");
    }
    if (!(settings.activation_window > 0.0) || !(settings.duration_activation_window > 0.0)) {
        throw RaptorError(
            who + ": activation_window = " + to_string(settings.activation_window) +
            " and duration_activation_window = " + to_string(settings.duration_activation_window) +
            " must be > 0 (infinity: rows at every instance)");
    }
    if (dynamics) {
        for (const std::string& joint : model->joint_names()) {
            int dof = -1;
            for (int k = 0; k < dynamics->nv(); k++) {
                if (dynamics->joint_names()[k] == joint) {
                    dof = k;
                }
            }
            if (dof < 0) {
                throw RaptorError(who + ": the dynamics model (" + dynamics->source() +
                                  ") has no degree of freedom '" + joint + "' of " +
                                  model->source());
            }
            dynamics_dofs_.push_back(dof);
        }
        if (dynamics->nv() != n) {
            throw RaptorError(who + ": the dynamics model (" + dynamics->source() + ") has " +
                              std::to_string(dynamics->nv()) + " degrees of freedom, " +
                              model->source() + " has " + std::to_string(n) +
                              " (lock the others: ModelOptions::locked_joints)");
        }
    }
}

std::vector<VecX> MotionPlanner::torques(const Trajectories& traj, const VecX& z) const {
    return torques(traj, traj.tspan, z);
}

std::vector<VecX> MotionPlanner::torques(const Trajectories& traj, const VecX& times,
                                         const VecX& z) const {
    std::vector<VecX> out;
    const std::shared_ptr<const Model> source = dynamics ? dynamics : model;
    if (source->total_mass() <= 0.0) {
        return out;
    }
    Rnea rnea(source);
    VecX q, q_d, q_dd;
    const int n = model->nv();
    VecX dq(n), dv(n), da(n);
    for (Eigen::Index i = 0; i < times.size(); i++) {
        traj.compute(z, times(i), q, q_d, q_dd);
        if (dynamics) {
            for (int j = 0; j < n; j++) {
                dq(dynamics_dofs_[j]) = q(j);
                dv(dynamics_dofs_[j]) = q_d(j);
                da(dynamics_dofs_[j]) = q_dd(j);
            }
            rnea.compute(dq, dv, da);
            VecX tau(n);
            for (int j = 0; j < n; j++) {
                tau(j) = rnea.tau(dynamics_dofs_[j]);
            }
            out.push_back(tau);
        } else {
            rnea.compute(q, q_d, q_dd);
            out.push_back(rnea.tau);
        }
    }
    return out;
}

MotionPlan MotionPlanner::plan(const PlanningScene& scene, const MotionPlanRequest& request) const {
    const auto started = Clock::now();
    const PlanningQuery query = resolve_request(request, *model, scene.robot_state, false);
    if (!query.pose_goal && query.q_goal.size() == 0) {
        throw RaptorError(request.file + ": the request has no goal");
    }
    VecX q_goal = query.q_goal;
    std::string ik_note;
    if (query.pose_goal) {
        // The joint-space goal from the pose: nearest the start first, clear of the scene.
        // Clear as plan() requires the goal: on the spheres (the rows) and, with meshes, on them.
        SphereCollisionChecker on_spheres = checker_for(scene.obstacles, scene.allowed, false);
        SphereCollisionChecker on_meshes = checker_for(scene.obstacles, scene.allowed, true);
        const PoseIkResult ik = solve_pose_goal(
            model, *query.pose_goal, query.q_start,
            [&](const VecX& q) {
                return on_spheres.closest(q).distance > 0.0 &&
                       (!meshes || on_meshes.closest(q).distance > 0.0);
            },
            settings.inverse_kinematics);
        if (!ik.success) {
            MotionPlan failed;
            failed.q_start = query.q_start;
            failed.joint_order = query.joint_order;
            failed.dofs = query.dofs;
            failed.failure = "goal: " + ik.failure;
            failed.warnings = query.warnings;
            failed.plan_time = seconds_since(started);
            return failed;
        }
        q_goal = ik.q;
        std::ostringstream note;
        note << "goal from the pose of '" << query.pose_goal->link << "' by inverse kinematics ("
             << ik.attempts << " starts): " << ik.position_error * 1e3 << " mm";
        if (query.pose_goal->rotation) {
            note << ", " << ik.rotation_error << " rad";
        }
        note << " from it";
        ik_note = note.str();
    }
    MotionPlan result = plan(scene.obstacles, scene.allowed, query.q_start, q_goal);
    if (!ik_note.empty()) {
        result.warnings.insert(result.warnings.begin(), ik_note);
    }
    if (!query.joint_order.empty()) {  // a pose goal names no joints: the model's order stays
        result.joint_order = query.joint_order;
        result.dofs = query.dofs;
    }
    result.warnings.insert(result.warnings.begin(), query.warnings.begin(), query.warnings.end());
    result.plan_time = seconds_since(started);
    return result;
}

CollisionSettings MotionPlanner::collision_settings(const AllowedCollisions& scene_allowed) const {
    CollisionSettings check_settings;
    check_settings.self_collision = settings.self_collision;
    check_settings.skip_adjacent_bodies = settings.skip_adjacent_bodies;
    check_settings.allowed = robot_allowed;
    check_settings.allowed.merge(scene_allowed);
    return check_settings;
}

SphereCollisionChecker MotionPlanner::checker_for(const Obstacles& obstacles,
                                                  const AllowedCollisions& scene_allowed,
                                                  bool with_meshes) const {
    SphereCollisionChecker checker(model, spheres, obstacles, collision_settings(scene_allowed));
    if (with_meshes && meshes) {
        std::lock_guard<std::mutex> lock(mesh_mutex_);
        if (!prepared_meshes_ || prepared_meshes_->samples != meshes) {
            prepared_meshes_ = SphereCollisionChecker::prepare_meshes(*model, spheres, meshes);
        }
        checker.use_meshes(prepared_meshes_, settings.mesh_self_pairs);
    }
    return checker;
}

MotionPlan MotionPlanner::plan(const Obstacles& obstacles, const AllowedCollisions& scene_allowed,
                               const VecX& q_start, const VecX& q_goal) const {
    const auto started = Clock::now();
    const int n = model->nv(), C = settings.control_points, p = settings.degree;
    MotionPlan result;
    result.q_start = q_start;
    result.q_goal = q_goal;
    result.degree = p;
    result.control_points = C;
    for (int j = 0; j < n; j++) {
        result.joint_order.push_back(model->joint_names()[j]);
        result.dofs.push_back(j);
    }
    if (q_start.size() != n || q_goal.size() != n) {
        throw RaptorError("MotionPlanner::plan: start and goal have dims " +
                          std::to_string(q_start.size()) + " and " + std::to_string(q_goal.size()) +
                          ", the model has nv = " + std::to_string(n));
    }
    for (int j = 0; j < n; j++) {
        for (const auto& [name, value] :
             {std::pair<const char*, double>{"start", q_start(j)}, {"goal", q_goal(j)}}) {
            if (!(value >= limits.q_lower(j) - 1e-9 && value <= limits.q_upper(j) + 1e-9)) {
                result.failure = std::string(name) + " outside the position limits: joint '" +
                                 model->joint_names()[j] + "' at " + fixed(value, 4) +
                                 " rad, limits [" + fixed(limits.q_lower(j), 4) + ", " +
                                 fixed(limits.q_upper(j), 4) + "]";
                result.plan_time = seconds_since(started);
                return result;
            }
        }
    }
    // The rows are on the spheres, so the ends must be clear on them; with meshes, on the
    // meshes as well (the check every trajectory passes).
    const CollisionSettings check_settings = collision_settings(scene_allowed);
    SphereCollisionChecker probe = checker_for(obstacles, scene_allowed, false);
    const SphereContact at_start = probe.closest(q_start), at_goal = probe.closest(q_goal);
    SphereCollisionChecker checker = checker_for(obstacles, scene_allowed, true);
    SphereCollisionChecker mesh_probe = checker;
    const SphereContact mesh_start = mesh_probe.closest(q_start);
    const SphereContact mesh_goal = mesh_probe.closest(q_goal);
    for (const auto& [name, contact, on] :
         {std::make_tuple("start", at_start, &probe), std::make_tuple("goal", at_goal, &probe),
          std::make_tuple("start", mesh_start, &mesh_probe),
          std::make_tuple("goal", mesh_goal, &mesh_probe)}) {
        if (contact.sphere >= 0 && contact.distance < 0.0) {
            result.failure = std::string(name) + " in collision: " + on->describe(contact);
            result.plan_time = seconds_since(started);
            return result;
        }
    }
    if (settings.verbose) {
        std::cerr << "start and goal checked after " << seconds_since(started) << " s\n";
    }
    const double end_clearance = std::min(at_start.distance, at_goal.distance);
    const double margin = std::max(0.0, std::min(settings.safety_margin, end_clearance - 1e-6));
    const double seed_margin =
        std::max(0.0, std::min(settings.seed_clearance, end_clearance - 1e-6));

    // The position limits hold for all t when every control point is inside them (convex
    // hull); the first and last three are the start and the goal.
    VecX z_lower(n * C), z_upper(n * C);
    for (int j = 0; j < n; j++) {
        z_lower.segment(j * C, C).setConstant(limits.q_lower(j));
        z_upper.segment(j * C, C).setConstant(limits.q_upper(j));
        for (int k : {0, 1, 2}) {
            z_lower(j * C + k) = z_upper(j * C + k) = q_start(j);
            z_lower(j * C + C - 1 - k) = z_upper(j * C + C - 1 - k) = q_goal(j);
        }
    }

    std::atomic<bool> stop{false};
    std::atomic<int> next_seed{settings.straight_line_seed ? 0 : 1}, started_seeds{0};
    std::mutex mutex;
    Outcome winner;
    std::string winner_seed;
    std::vector<std::string> failures;
    const auto deadline = started + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(settings.time_limit));

    auto seed_name = [&](int k) {
        return k == 0 ? std::string("straight line")
                      : settings.seed_path.planner + " #" + std::to_string(k);
    };

    // The duration rule: the smallest T at which the convex hull of the velocity and
    // acceleration control points lies within the limits (at T = 1 they are the path's; at T
    // they scale by 1 / T and 1 / T^2).
    auto hull_duration = [&](const BSplineCurves& unit_curve, const VecX& z) {
        const MatX D1 = unit_curve.derivative_control_points(z, 1);
        const MatX D2 = unit_curve.derivative_control_points(z, 2);
        double T = 1e-3;
        for (int j = 0; j < n; j++) {
            T = std::max(T, D1.row(j).cwiseAbs().maxCoeff() / limits.velocity(j));
            if (std::isfinite(limits.acceleration(j))) {
                T = std::max(T,
                             std::sqrt(D2.row(j).cwiseAbs().maxCoeff() / limits.acceleration(j)));
            }
        }
        return T;
    };
    // The exact rule for a path: its velocity and acceleration extremes over s in [0, 1] (upper
    // bounds by Bernstein refinement of the B-spline's pieces, Certification/CertifyLimits.h,
    // within 1e-9) give the smallest uniform time scale that keeps both within the limits for
    // every t; the control points' hull overestimates them. peaks(z): dim 2 x n, |p'| and |p''|.
    auto peaks = [&](const VecX& z) {
        const PolynomialPieces pieces =
            polynomial_pieces(BSplineCurves(1.0, 2, n, Uniform, p, C), z);
        const double inf = std::numeric_limits<double>::infinity();
        MatX out(2, n);
        for (int order = 1; order <= 2; order++) {
            const PolynomialPieces d = pieces.derivative(order);
            for (int j = 0; j < n; j++) {
                const JointCertificate c =
                    certify_bounds(d.joints[j], -inf, inf, CertifySettings());
                out(order - 1, j) = std::max(c.maximum.hi, -c.minimum.lo);
            }
        }
        return out;
    };
    auto exact_duration = [&](const VecX& z) {
        const MatX peak = peaks(z);
        double T = 1e-3;
        for (int j = 0; j < n; j++) {
            T = std::max(T, peak(0, j) / limits.velocity(j));
            if (std::isfinite(limits.acceleration(j))) {
                T = std::max(T, std::sqrt(peak(1, j) / limits.acceleration(j)));
            }
        }
        return T * (1.0 + 1e-12);  // the divisions' rounding
    };
    // No path is faster than each joint's own rest-to-rest move at its velocity and
    // acceleration limits: a lower bound for the minimum-time stage.
    double duration_floor = 1e-3;
    for (int j = 0; j < n; j++) {
        const double distance = std::abs(q_goal(j) - q_start(j));
        duration_floor = std::max(duration_floor, 0.9 * distance / limits.velocity(j));
        if (std::isfinite(limits.acceleration(j))) {
            duration_floor =
                std::max(duration_floor, 0.9 * 2.0 * std::sqrt(distance / limits.acceleration(j)));
        }
    }

    // One Ipopt solve of either stage: collision rows on `traj` for the pairs and places `near`
    // keeps (on `row_spheres`), the stage's own blocks and costs (add_blocks), the bounds and the
    // guess (clamped into them), the time left of the plan's limit; Ipopt's time joins the
    // outcome's.
    RepairSettings no_repair;  // the planner repairs on its own check, not Optimizer's
    no_repair.enabled = false;
    no_repair.warn_unverified = false;
    auto solve_stage = [&](const std::shared_ptr<Trajectories>& traj,
                           const std::vector<CollisionSphere>& row_spheres,
                           const CollisionSettings& rows, const NearPairs& near,
                           const std::function<void(Optimizer&)>& add_blocks, const VecX& lower,
                           const VecX& upper, const VecX& guess, Outcome& out, int max_iterations,
                           WarmStart* warm) {
        CollisionSettings optimized = rows;
        optimized.keep_row = near.keep_row();
        Ipopt::SmartPtr<Optimizer> problem = new Optimizer();
        problem->traj = traj;
        auto collision =
            std::make_shared<CollisionAvoidance>(model, traj, row_spheres, obstacles, optimized);
        const CollisionAvoidance* with_rows = collision->m > 0 ? collision.get() : nullptr;
        if (with_rows != nullptr) {
            problem->add_constraint(collision);
        }
        add_blocks(*problem);
        problem->z_lower = lower;
        problem->z_upper = upper;
        problem->initial_guess = guess.cwiseMax(lower).cwiseMin(upper);
        problem->stop_request = &stop;
        SolverSettings solver = settings.solver;
        solver.max_iter = std::min(solver.max_iter, max_iterations);
        solver.max_cpu_time = std::max(
            0.01, std::min(solver.max_cpu_time,
                           std::chrono::duration<double>(out.deadline - Clock::now()).count()));
        // A warm start keeps the iterate where the last round left it (pushed 1e-6 inside its
        // bounds), with that round's multipliers.
        if (warm != nullptr && apply_warm_start(*warm, *problem, with_rows)) {
            solver.string_options["warm_start_init_point"] = "yes";
            for (const char* option :
                 {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
                  "warm_start_slack_bound_frac", "warm_start_mult_bound_push"}) {
                solver.numeric_options[option] = 1e-6;
            }
        }
        problem->solve(solver, no_repair);
        if (warm != nullptr) {
            *warm = warm_start_of(*problem, with_rows);
        }
        out.optimization_time += problem->solve_time;
        return problem;
    };

    // One seed: its path, the path optimization at T = 1 with the repair on its fine grid, the
    // check of every pair at check_samples samples (failing pairs get rows and it re-solves),
    // then the duration rule and the torque check.
    auto attempt = [&](int k, SphereCollisionChecker& mine) -> Outcome {
        Outcome out;
        out.deadline = deadline;
        if (std::isfinite(settings.seed_time_limit)) {
            const auto own =
                Clock::now() +
                std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(std::max(0.0, settings.seed_time_limit)));
            out.own_limit = own < deadline;
            out.deadline = std::min(own, deadline);
        }
        // Past the seed's deadline: "stopped" when the plan's came (not a failure of its own).
        auto out_of_time = [&]() {
            out.why = out.own_limit && !stop.load()
                          ? "its time limit of " + fixed(settings.seed_time_limit, 1) + " s reached"
                          : "stopped";
            return out;
        };
        std::vector<VecX> path;
        if (k == 0) {
            path = {q_start, q_goal};
        } else {
            SeedPathSettings seeding = settings.seed_path;
            seeding.seed = static_cast<unsigned>(k);
            seeding.time_limit = std::min(
                seeding.time_limit, std::max(0.01, settings.time_limit - seconds_since(started)));
            const SeedPath seed = plan_joint_space_path(
                [&](const VecX& q) { return mine.is_clear(q, seed_margin); }, limits.q_lower,
                limits.q_upper, q_start, q_goal, seeding, &stop);
            if (settings.verbose) {
                std::cerr << "[" << fixed(seconds_since(started), 3) << " s] seed " << k << ": "
                          << seed.status << " " << seed.planning_time << " s, "
                          << seed.states_checked << " checks, " << seed.waypoints.size()
                          << " waypoints\n";
            }
            if (!seed.found) {
                out.why = "no sampled path (" + seed.status + " after " +
                          fixed(seed.planning_time, 3) + " s)";
                return out;
            }
            path = seed.waypoints;
        }
        VecX z = control_points_along(path, C);
        // The spheres of the rows: a sphere whose share of the mesh touches an obstacle at the
        // check grows (against obstacles only) for the re-solve.
        std::vector<CollisionSphere> row_spheres = spheres;
        const double activation = settings.activation_distance;
        VecX grid = make_time_grid(1.0, settings.instances, Uniform);
        auto path_curve = std::make_shared<BSplineCurves>(grid, n, p, C);
        CollisionSettings rows = check_settings;
        rows.safety_margin = margin;
        // Pairs that stay far from contact along the seed get no rows, the others only near
        // where they came near (activation_window); a pair that comes near later (the check
        // below) gets them in the next round.
        NearPairs near(mine, settings.activation_window);
        near.add(mine.near_configurations(curve_samples(*path_curve, z, 64), activation), 64);
        // After a failing check: the worst sample of each failing stretch joins the grid, the
        // pairs that came near get rows, and spheres whose share of the mesh touched grow.
        // False when none of it changed anything (another solve would repeat this one).
        auto repair_rows = [&](const PathCheck& check, VecX& grid, NearPairs& near,
                               std::vector<CollisionSphere>& row_spheres) {
            const long rows_before = near.rows_on(grid);
            const int added =
                add_failing_instants(grid, check, settings.repair.max_added_per_round);
            near.add(mine.near_configurations(check.qs, activation),
                     static_cast<int>(check.qs.size()));
            // A mesh contact: its sphere grows by the depth and 2 mm (no further than its
            // clearance at the start and the goal allows: the rows there are fixed), and the
            // pair gets rows.
            bool grew = false;
            std::map<int, double> depth;  // sphere: its share's deepest contact
            std::map<std::pair<int, int>, double> self_depth;  // self pair: the same
            for (size_t m = 0; m < check.mesh_contacts.size(); m++) {
                const SphereContact& c = check.mesh_contacts[m];
                near.add_pair(c.sphere, c.obstacle, c.obstacle >= 0 ? -1 : c.other,
                              check.mesh_contact_at[m]);
                if (c.obstacle >= 0) {
                    depth[c.sphere] = std::max(depth[c.sphere], -c.distance);
                } else {
                    auto& d = self_depth[{c.sphere, c.other}];
                    d = std::max(d, -c.distance);
                }
            }
            // A self contact of two meshes: both spheres' self radii grow by half the depth and
            // 1 mm, as far as the pair's clearance at the start and the goal allows.
            for (const auto& [pair, deepest] : self_depth) {
                const auto [a, b] = pair;
                CollisionSphere &sa = row_spheres[a], &sb = row_spheres[b];
                const double grown = sa.self_collision_radius() + sb.self_collision_radius() -
                                     spheres[a].self_collision_radius() -
                                     spheres[b].self_collision_radius();
                const double room = std::min(mine.self_pair_clearance(q_start, a, b),
                                             mine.self_pair_clearance(q_goal, a, b)) -
                                    grown - margin - 1e-6;
                const double growth = std::min(deepest + 0.002, room);
                if (growth > 1e-4) {
                    sa.self_radius = sa.self_collision_radius() + 0.5 * growth;
                    sb.self_radius = sb.self_collision_radius() + 0.5 * growth;
                    grew = true;
                }
            }
            for (const auto& [k, deepest] : depth) {
                CollisionSphere& sphere = row_spheres[k];
                const double room =
                    std::min(mine.sphere_clearance(q_start, k), mine.sphere_clearance(q_goal, k)) -
                    (sphere.radius - spheres[k].radius) - margin - 1e-6;
                const double growth = std::min(deepest + 0.002, room);
                if (growth > 1e-4) {
                    if (sphere.self_radius < 0.0) {
                        sphere.self_radius = spheres[k].radius;
                    }
                    sphere.radius += growth;
                    grew = true;
                }
            }
            return added > 0 || grew || near.rows_on(grid) != rows_before;
        };
        // The minimum-time stage on the path z stands for (grid, near, row_spheres: its rows);
        // true when a faster path passed the check and replaced z. With go_on, a checked solve
        // that the iteration cap stopped while still slower than sampled_path_duration_ratio
        // times the floor is a new start for the next round.
        auto minimize_time = [&](bool go_on) {
            double T = hull_duration(*path_curve, z);
            // The fastest motion near this path: T free (TimeScaled around the path B-spline),
            // the same collision rows, the hull of the velocity and acceleration control points
            // within the limits for every t (ControlPointLimits), cost duration_cost_weight T
            // plus duration_proximity_weight |z' - z|^2 (the checked path's control points z).
            // It starts from (z, T), which is feasible after the path optimization (a sampled
            // seed timed first need not be), and replaces z only when it passes the check of
            // every pair at the check samples; a failing check is repaired (repair_rows) for the
            // next of duration_rounds, which starts from (z, T) again: from the failing solution
            // (a faster path through obstacles) the solve mostly ran out of iterations before it
            // was feasible again, and the seed fell back to the slower path.
            VecX time_grid = grid;
            NearPairs time_near = near.with_window(settings.duration_activation_window);
            std::vector<CollisionSphere> time_spheres = row_spheres;
            VecX guess = VecX(n * C + 1);
            guess << z, T;
            bool improved = false;  // some round passed the check and replaced z
            for (int round = 0; round < settings.duration_rounds; round++) {
                if (stop.load() || Clock::now() > out.deadline) {
                    break;
                }
                auto path = std::make_shared<BSplineCurves>(time_grid, n, p, C);
                auto timed = std::make_shared<TimeScaled>(path, T);
                VecX lower(n * C + 1), upper(n * C + 1);
                lower << z_lower, std::max(duration_floor, 1e-3 * T);
                upper << z_upper, T;
                const auto t_solve = Clock::now();
                const Ipopt::SmartPtr<Optimizer> problem = solve_stage(
                    timed, time_spheres, rows, time_near,
                    [&](Optimizer& o) {
                        o.add_constraint(std::make_shared<ControlPointLimits>(
                            timed, 1, limits.velocity, model->joint_names()));
                        if (limits.acceleration.array().isFinite().any()) {
                            o.add_constraint(std::make_shared<ControlPointLimits>(
                                timed, 2, limits.acceleration, model->joint_names()));
                        }
                        o.add_cost(std::make_shared<MinimizeDuration>(timed),
                                   settings.duration_cost_weight);
                        if (settings.duration_proximity_weight > 0.0) {
                            VecX reference(n * C + 1), weights = VecX::Ones(n * C + 1);
                            reference << z, T;
                            weights(n * C) = 0.0;  // T is free
                            o.add_cost(std::make_shared<ProximityToReference>(reference, weights),
                                       settings.duration_proximity_weight);
                        }
                    },
                    lower, upper, guess, out, settings.duration_max_iterations, nullptr);
                if (settings.verbose) {
                    std::cerr << "[" << fixed(seconds_since(started), 3) << " s] seed " << k
                              << " duration round " << round << ": rows "
                              << problem->num_constraints() << ", solve " << seconds_since(t_solve)
                              << " s (" << problem->iterations << " it, "
                              << problem->restoration_iterations << " restoration) "
                              << describe_status(problem->solve_status) << ", T " << T << " -> "
                              << (problem->solution.size() == n * C + 1 ? problem->solution(n * C)
                                                                        : NAN)
                              << " (floor " << duration_floor << ")\n";
                }
                if (problem->solution.size() != n * C + 1 || !problem->ifFeasible) {
                    break;  // keep the rule's duration
                }
                const VecX z_fast = problem->solution.head(n * C);
                const double T_fast = problem->solution(n * C);
                if (!(T_fast < T)) {
                    break;
                }
                const auto t_check = Clock::now();
                const PathCheck check =
                    check_path(mine, BSplineCurves(time_grid, n, p, C), z_fast,
                               settings.check_samples, settings.coarse_check_samples, &stop);
                if (check.stopped) {
                    return false;  // another seed won: the caller stops too
                }
                if (settings.verbose) {
                    std::cerr << "[" << fixed(seconds_since(started), 3) << " s] seed " << k
                              << " duration round " << round << " check: " << check.failing.size()
                              << " failing, " << check.measured << " samples measured, "
                              << seconds_since(t_check) << " s\n";
                }
                if (check.failing.empty()) {
                    z = z_fast;  // its duration: the exact rule below
                    out.closest = check.closest;
                    improved = true;
                    if (!go_on || problem->solve_status != Ipopt::Maximum_Iterations_Exceeded ||
                        T_fast <= settings.sampled_path_duration_ratio * duration_floor) {
                        return true;
                    }
                    // Stopped by the iteration cap on its way down and still slow, but checked:
                    // the next round goes on from it (its start, bound and reference).
                    T = T_fast;
                    guess << z, T;
                    continue;
                }
                if (!repair_rows(check, time_grid, time_near, time_spheres)) {
                    break;
                }
            }
            return improved;
        };
        // A sampled path may go to the minimum-time stage as it is (its rows repair it there);
        // only when that fails does it take the path optimization first.
        bool timed_first = k > 0 && settings.minimize_duration &&
                           settings.time_sampled_paths_first && minimize_time(false);
        // A sampled path timed first stays near the sampled one, detours and all: when it is
        // slower than sampled_path_duration_ratio times the floor, the path optimization runs
        // from it too (it starts checked), and the faster of the two stands.
        VecX z_timed;
        SphereContact closest_timed;
        const double timed_duration = timed_first ? exact_duration(z) : 0.0;
        if (timed_first && timed_duration > settings.sampled_path_duration_ratio * duration_floor) {
            z_timed = z;
            closest_timed = out.closest;
            timed_first = false;
        }
        // The path stage failed or ran out of the seed's time: a checked timed path stands.
        auto keep_timed = [&]() {
            if (z_timed.size() == 0 || stop.load()) {
                return false;
            }
            z = z_timed;
            out.closest = closest_timed;
            return true;
        };
        if (!timed_first) {
            WarmStart path_warm;
            bool path_failed = false;
            for (int round = 0;; round++) {
                if (stop.load() || Clock::now() > out.deadline) {
                    if (keep_timed()) {
                        path_failed = true;
                        break;
                    }
                    return out_of_time();
                }
                path_curve = std::make_shared<BSplineCurves>(grid, n, p, C);
                const auto t_solve = Clock::now();
                const Ipopt::SmartPtr<Optimizer> problem = solve_stage(
                    path_curve, row_spheres, rows, near,
                    [&](Optimizer& o) {
                        o.add_cost(std::make_shared<MinimizePathLength>(path_curve), 1.0);
                        o.add_cost(std::make_shared<MinimizeJerk>(path_curve), 1e-7);
                    },
                    z_lower, z_upper, z, out, settings.solver.max_iter,
                    settings.warm_start_repairs ? &path_warm : nullptr);
                if (settings.verbose) {
                    std::cerr << "[" << fixed(seconds_since(started), 3) << " s] seed " << k
                              << " round " << round << ": rows " << problem->num_constraints()
                              << ", solve " << seconds_since(t_solve) << " s (ipopt "
                              << problem->solve_time << " s, " << problem->iterations << " it, "
                              << problem->restoration_iterations << " restoration, grid "
                              << grid.size() << ") " << describe_status(problem->solve_status)
                              << "\n";
                }
                if (problem->solution.size() != n * C || !problem->ifFeasible) {
                    if (keep_timed()) {
                        path_failed = true;
                        break;
                    }
                    out.why = "path optimization: " + describe_status(problem->solve_status) +
                              ", infeasible (" + problem->max_violation_where + ")";
                    return out;
                }
                z = problem->solution;
                // Every pair, at the check samples.
                const auto t_check = Clock::now();
                const PathCheck check = check_path(mine, *path_curve, z, settings.check_samples,
                                                   settings.coarse_check_samples, &stop);
                if (check.stopped) {
                    return out_of_time();  // "stopped": another seed won
                }
                if (settings.verbose) {
                    std::cerr << "[" << fixed(seconds_since(started), 3) << " s] seed " << k
                              << " round " << round << " check: " << check.failing.size()
                              << " failing (" << check.self_failing << " self), " << check.measured
                              << " samples measured, " << seconds_since(t_check) << " s\n";
                }
                out.closest = check.closest;
                if (check.failing.empty()) {
                    break;
                }
                const bool last = round + 1 >= settings.repair.max_rounds;
                if (last || !repair_rows(check, grid, near, row_spheres)) {
                    const std::string why =
                        last ? "collision at the check samples after " + std::to_string(round) +
                                   " repair rounds: " + mine.describe(out.closest)
                             : "collision at the check samples: " + mine.describe(out.closest);
                    if (keep_timed()) {
                        path_failed = true;
                        break;
                    }
                    out.why = why;
                    return out;
                }
            }
            if (settings.minimize_duration && !path_failed) {
                minimize_time(true);
            }
            if (!path_failed && z_timed.size() > 0 && !stop.load() &&
                timed_duration < exact_duration(z)) {
                keep_timed();
            }
        }
        if (stop.load()) {
            return out_of_time();  // another seed won while this one checked or solved
        }

        // The path's exact extremes set T (at most the hull's, which the minimum-time rows used:
        // the same path, scaled a little faster); the torques are checked at the samples and T
        // raised until they are within torque_fraction of the limits.
        const auto t_timing = Clock::now();
        double T = exact_duration(z) * (1.0 + 1e-9);
        for (int raise = 0; raise < 60; raise++) {
            // Evaluated per sample: a curve on the check grid would zero 3 x 1000 z-Jacobians.
            const BSplineCurves timed(make_time_grid(T, 2, Uniform), n, p, C);
            const std::vector<VecX> tau =
                torques(timed, make_time_grid(T, settings.check_samples, Uniform), z);
            double ratio = 0.0;
            if (limits.torque.size() > 0) {
                for (const VecX& t : tau) {
                    ratio = std::max(ratio, (t.cwiseAbs().cwiseQuotient(limits.torque)).maxCoeff());
                }
            }
            out.torque_ratio = ratio;
            if (ratio <= settings.torque_fraction) {
                break;
            }
            if (raise == 59) {
                out.why = "torque limits: " + fixed(100 * ratio, 1) +
                          " % of a limit at T = " + fixed(T, 3) + " s";
                return out;
            }
            T *= 1.05;
        }
        out.duration = T;
        const MatX peak = peaks(z);  // rigorous: the ratios hold for every t
        out.velocity_ratio = 0.0;
        out.acceleration_ratio = 0.0;
        for (int j = 0; j < n; j++) {
            out.velocity_ratio = std::max(out.velocity_ratio, peak(0, j) / T / limits.velocity(j));
            if (std::isfinite(limits.acceleration(j))) {
                out.acceleration_ratio =
                    std::max(out.acceleration_ratio, peak(1, j) / (T * T) / limits.acceleration(j));
            }
        }
        out.z = z;
        out.passed = true;
        if (settings.verbose) {
            std::cerr << "[" << fixed(seconds_since(started), 3) << " s] seed " << k
                      << ": timed (exact rule, torques) in " << seconds_since(t_timing) << " s\n";
        }
        return out;
    };

    auto worker = [&]() {
        SphereCollisionChecker mine = checker;
        while (!stop.load() && Clock::now() < deadline) {
            const int k = next_seed.fetch_add(1);
            if (k >= settings.max_seeds) {
                return;
            }
            started_seeds++;
            Outcome out;
            try {
                out = attempt(k, mine);
            } catch (const std::exception& e) {
                out.why = std::string("error: ") + e.what();
            }
            std::lock_guard<std::mutex> lock(mutex);
            if (out.passed && !stop.load()) {
                winner = out;
                winner_seed = seed_name(k);
                stop = true;
            } else if (!out.passed && out.why != "stopped") {
                failures.push_back(seed_name(k) + ": " + out.why);
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < settings.threads; t++) {
        pool.emplace_back(worker);
    }
    worker();
    for (std::thread& thread : pool) {
        thread.join();
    }
    if (settings.verbose) {
        std::cerr << "[" << fixed(seconds_since(started), 3) << " s] seeds joined\n";
    }

    result.seeds_tried =
        std::min(started_seeds.load(), settings.max_seeds - (settings.straight_line_seed ? 0 : 1));
    if (!winner.passed) {
        std::string reasons;
        for (const std::string& f : failures) {
            reasons += (reasons.empty() ? "" : "; ") + f;
        }
        result.failure = (Clock::now() >= deadline
                              ? "time limit " + fixed(settings.time_limit, 1) + " s reached after "
                              : "no seed passed of ") +
                         std::to_string(result.seeds_tried) + " seeds" +
                         (reasons.empty() ? "" : ": " + reasons);
        result.plan_time = seconds_since(started);
        return result;
    }
    result.success = true;
    result.z = winner.z;
    result.duration = winner.duration;
    result.seed = winner_seed;
    result.optimization_time = winner.optimization_time;
    result.min_clearance = winner.closest.distance;
    result.closest_pair = checker.describe(winner.closest);
    result.velocity_ratio = winner.velocity_ratio;
    result.acceleration_ratio = winner.acceleration_ratio;
    result.torque_ratio = winner.torque_ratio;
    // Path length and jerk at the check samples; the jerk is the second derivative of the
    // velocity's B-spline (degree p - 1 on the inner knots, control points D1).
    // Both curves on two-point grids, evaluated per sample (see the torques above).
    const VecX ends = make_time_grid(result.duration, 2, Uniform);
    const VecX times = make_time_grid(result.duration, settings.check_samples, Uniform);
    const BSplineCurves timed(ends, n, p, C);
    const MatX D1 = timed.derivative_control_points(result.z, 1);
    VecX z_velocity(n * (C - 1));
    for (int j = 0; j < n; j++) {
        z_velocity.segment(j * (C - 1), C - 1) = D1.row(j).transpose();
    }
    const BSplineCurves velocity(ends, n, p - 1, C - 1);
    VecX q, q_d, q_dd, previous, v, v_d, v_dd;  // v_dd: the jerk
    for (Eigen::Index i = 0; i < times.size(); i++) {
        timed.compute(result.z, times(i), q, q_d, q_dd);
        if (i > 0) {
            result.path_length += (q - previous).norm();
        }
        previous = q;
        velocity.compute(z_velocity, times(i), v, v_d, v_dd);
        result.max_jerk = std::max(result.max_jerk, v_dd.cwiseAbs().maxCoeff());
    }
    result.plan_time = seconds_since(started);
    if (settings.verbose) {
        std::cerr << "planned in " << result.plan_time << " s\n";
    }
    return result;
}

MotionPlanner::Samples MotionPlanner::sample(const MotionPlan& plan, int samples) const {
    if (!plan.success) {
        throw RaptorError("MotionPlanner: the plan did not succeed (" + plan.failure + ")");
    }
    if (samples < 2) {
        throw RaptorError("MotionPlanner::sample: " + std::to_string(samples) +
                          " samples, need >= 2");
    }
    const std::shared_ptr<BSplineCurves> traj = plan.trajectory(samples);
    traj->compute(plan.z, false);
    const std::vector<VecX> tau = torques(*traj, plan.z);
    const int joints = static_cast<int>(plan.dofs.size());
    Samples out;
    out.t = traj->tspan;
    out.q = out.q_d = out.q_dd = MatX(samples, joints);
    out.tau = MatX::Constant(samples, joints, NAN);
    for (int i = 0; i < samples; i++) {
        for (int k = 0; k < joints; k++) {
            const int dof = plan.dofs[k];
            out.q(i, k) = traj->q(i)(dof);
            out.q_d(i, k) = traj->q_d(i)(dof);
            out.q_dd(i, k) = traj->q_dd(i)(dof);
            if (!tau.empty()) {
                out.tau(i, k) = tau[i](dof);
            }
        }
    }
    return out;
}

void MotionPlanner::write_csv(const MotionPlan& plan, const std::string& path, int samples) const {
    const Samples s = sample(plan, samples);
    std::ofstream out(path);
    if (!out) {
        throw RaptorError("MotionPlanner::write_csv: cannot write " + path);
    }
    out << "t";
    // The examples' layout: q1 is the first joint of plan.joint_order.
    for (const char* prefix : {"q", "q_d", "q_dd", "tau"}) {
        for (size_t k = 0; k < plan.dofs.size(); k++) {
            out << "," << prefix << k + 1;
        }
    }
    out << "\n" << std::setprecision(10);
    for (int i = 0; i < s.t.size(); i++) {
        out << s.t(i);
        for (const MatX* m : {&s.q, &s.q_d, &s.q_dd, &s.tau}) {
            for (int k = 0; k < m->cols(); k++) {
                out << "," << (*m)(i, k);
            }
        }
        out << "\n";
    }
    if (!out) {
        throw RaptorError("MotionPlanner::write_csv: writing " + path + " failed");
    }
}

}  // namespace RAPTOR
