// MoveIt scenes and requests, SRDFs (Planning/PlanningScene.h, MotionPlanRequest.h, Srdf.h).
#include "Convert.h"
#include "MotionPlanRequest.h"
#include "MotionPlanner.h"
#include "PlanningScene.h"
#include "Srdf.h"

namespace RAPTOR {
namespace python {

namespace {

std::vector<std::pair<std::string, std::string>> pair_list(const AllowedCollisions& allowed) {
    return {allowed.pairs().begin(), allowed.pairs().end()};
}

}  // namespace

void bind_planning(py::module_& m) {
    py::class_<PlanningScene>(m, "PlanningScene",
                              "A MoveIt planning scene: obstacles and the allowed collision matrix")
        .def_readonly("name", &PlanningScene::name)
        .def_readonly("file", &PlanningScene::file)
        .def_property_readonly("boxes", [](const PlanningScene& s) { return s.obstacles.boxes; })
        .def_property_readonly("sphere_obstacles",
                               [](const PlanningScene& s) { return s.obstacles.spheres; })
        .def_property_readonly("cylinders",
                               [](const PlanningScene& s) { return s.obstacles.cylinders; })
        .def_readonly("object_ids", &PlanningScene::object_ids)
        .def_property_readonly("allowed_pairs",
                               [](const PlanningScene& s) { return pair_list(s.allowed); })
        .def_property_readonly("allowed_everything",
                               [](const PlanningScene& s) {
                                   return std::vector<std::string>(
                                       s.allowed.allowed_everything().begin(),
                                       s.allowed.allowed_everything().end());
                               })
        .def_readonly("frames", &PlanningScene::frames)
        .def_readonly("robot_state", &PlanningScene::robot_state);
    m.def("read_planning_scene", &read_planning_scene, py::arg("path"));
    m.def("parse_planning_scene", &parse_planning_scene, py::arg("text"),
          py::arg("source") = "<string>");

    py::class_<JointGoal>(m, "JointGoal")
        .def_readonly("joint", &JointGoal::joint)
        .def_readonly("position", &JointGoal::position)
        .def_readonly("tolerance_above", &JointGoal::tolerance_above)
        .def_readonly("tolerance_below", &JointGoal::tolerance_below);
    py::class_<PoseGoal>(m, "PoseGoal")
        .def_readonly("link", &PoseGoal::link)
        .def_readonly("offset", &PoseGoal::offset)
        .def_readonly("position", &PoseGoal::position)
        .def_readonly("position_tolerance", &PoseGoal::position_tolerance)
        .def_readonly("rotation", &PoseGoal::rotation)
        .def_readonly("rotation_tolerance", &PoseGoal::rotation_tolerance);
    py::class_<MotionPlanRequest>(m, "MotionPlanRequest", "A MoveIt motion plan request")
        .def_readonly("file", &MotionPlanRequest::file)
        .def_readonly("group_name", &MotionPlanRequest::group_name)
        .def_readonly("planner_id", &MotionPlanRequest::planner_id)
        .def_readonly("allowed_planning_time", &MotionPlanRequest::allowed_planning_time)
        .def_readonly("start", &MotionPlanRequest::start)
        .def_readonly("joint_goals", &MotionPlanRequest::joint_goals)
        .def_readonly("pose_goal", &MotionPlanRequest::pose_goal)
        .def_readonly("goal_count", &MotionPlanRequest::goal_count);
    m.def("read_motion_plan_request", &read_motion_plan_request, py::arg("path"));
    m.def("parse_motion_plan_request", &parse_motion_plan_request, py::arg("text"),
          py::arg("source") = "<string>");
    py::class_<PlanningQuery>(m, "PlanningQuery", "A request resolved against a model")
        .def_readonly("q_start", &PlanningQuery::q_start)
        .def_readonly("q_goal", &PlanningQuery::q_goal)
        .def_readonly("joint_order", &PlanningQuery::joint_order)
        .def_readonly("dofs", &PlanningQuery::dofs)
        .def_readonly("pose_goal", &PlanningQuery::pose_goal)
        .def_readonly("warnings", &PlanningQuery::warnings);
    m.def(
        "resolve_request",
        [](const MotionPlanRequest& request, std::shared_ptr<Model> model,
           const std::map<std::string, double>& fallback, bool print_warnings) {
            return resolve_request(request, *model, fallback, print_warnings);
        },
        py::arg("request"), py::arg("model"), py::arg("fallback") = std::map<std::string, double>(),
        py::arg("print_warnings") = true);

    py::class_<Srdf>(m, "Srdf", "What RAPTOR reads from an SRDF")
        .def_readonly("file", &Srdf::file)
        .def_readonly("robot_name", &Srdf::robot_name)
        .def_property_readonly("disabled_pairs",
                               [](const Srdf& s) { return pair_list(s.disabled_collisions); })
        .def_readonly("group_states", &Srdf::group_states)
        .def_readonly("chains", &Srdf::chains)
        .def(
            "check_links",
            [](const Srdf& s, std::shared_ptr<Model> model) { s.check_links(*model); },
            py::arg("model"));
    m.def("read_srdf", &read_srdf, py::arg("path"));

    py::class_<MotionPlannerSettings>(m, "MotionPlannerSettings",
                                      "MotionPlanner's settings (Planning/MotionPlanner.h)")
        .def(py::init<>())
        .def_readwrite("degree", &MotionPlannerSettings::degree)
        .def_readwrite("control_points", &MotionPlannerSettings::control_points)
        .def_readwrite("instances", &MotionPlannerSettings::instances)
        .def_readwrite("safety_margin", &MotionPlannerSettings::safety_margin)
        .def_readwrite("activation_distance", &MotionPlannerSettings::activation_distance)
        .def_readwrite("activation_window", &MotionPlannerSettings::activation_window)
        .def_readwrite("duration_activation_window",
                       &MotionPlannerSettings::duration_activation_window)
        .def_readwrite("warm_start_repairs", &MotionPlannerSettings::warm_start_repairs)
        .def_readwrite("self_collision", &MotionPlannerSettings::self_collision)
        .def_readwrite("max_seeds", &MotionPlannerSettings::max_seeds)
        .def_readwrite("threads", &MotionPlannerSettings::threads)
        .def_readwrite("time_limit", &MotionPlannerSettings::time_limit)
        .def_readwrite("seed_time_limit", &MotionPlannerSettings::seed_time_limit)
        .def_readwrite("seed_clearance", &MotionPlannerSettings::seed_clearance)
        .def_readwrite("minimize_duration", &MotionPlannerSettings::minimize_duration)
        .def_readwrite("duration_cost_weight", &MotionPlannerSettings::duration_cost_weight)
        .def_readwrite("duration_proximity_weight",
                       &MotionPlannerSettings::duration_proximity_weight)
        .def_readwrite("duration_max_iterations", &MotionPlannerSettings::duration_max_iterations)
        .def_readwrite("duration_rounds", &MotionPlannerSettings::duration_rounds)
        .def_readwrite("time_sampled_paths_first", &MotionPlannerSettings::time_sampled_paths_first)
        .def_readwrite("sampled_path_duration_ratio",
                       &MotionPlannerSettings::sampled_path_duration_ratio)
        .def_readwrite("straight_line_seed", &MotionPlannerSettings::straight_line_seed)
        .def_readwrite("torque_fraction", &MotionPlannerSettings::torque_fraction)
        .def_readwrite("check_samples", &MotionPlannerSettings::check_samples)
        .def_readwrite("coarse_check_samples", &MotionPlannerSettings::coarse_check_samples)
        .def_readwrite("verbose", &MotionPlannerSettings::verbose);

    py::class_<MotionPlan>(m, "MotionPlan", py::dynamic_attr(),
                           "What MotionPlanner.plan returns: the verdict, the B-spline and its "
                           "report (samples: t, q, q_d, q_dd, tau when it succeeded)")
        .def_readonly("success", &MotionPlan::success)
        .def_readonly("failure", &MotionPlan::failure)
        .def_readonly("warnings", &MotionPlan::warnings)
        .def_readonly("q_start", &MotionPlan::q_start)
        .def_readonly("q_goal", &MotionPlan::q_goal)
        .def_readonly("joint_order", &MotionPlan::joint_order)
        .def_readonly("dofs", &MotionPlan::dofs)
        .def_readonly("degree", &MotionPlan::degree)
        .def_readonly("control_points", &MotionPlan::control_points)
        .def_readonly("z", &MotionPlan::z)
        .def_readonly("duration", &MotionPlan::duration)
        .def_readonly("seed", &MotionPlan::seed)
        .def_readonly("seeds_tried", &MotionPlan::seeds_tried)
        .def_readonly("plan_time", &MotionPlan::plan_time)
        .def_readonly("optimization_time", &MotionPlan::optimization_time)
        .def_readonly("min_clearance", &MotionPlan::min_clearance)
        .def_readonly("closest_pair", &MotionPlan::closest_pair)
        .def_readonly("velocity_ratio", &MotionPlan::velocity_ratio)
        .def_readonly("acceleration_ratio", &MotionPlan::acceleration_ratio)
        .def_readonly("torque_ratio", &MotionPlan::torque_ratio)
        .def_readonly("path_length", &MotionPlan::path_length)
        .def_readonly("max_jerk", &MotionPlan::max_jerk);

    py::class_<MotionPlanner, std::shared_ptr<MotionPlanner>>(
        m, "MotionPlanner",
        "Plans MoveIt scenes and requests for a sphere-covered arm (Planning/README.md, "
        "'Motion planning'); build it with make_motion_planner")
        .def_readonly("settings", &MotionPlanner::settings)
        .def_property_readonly("sphere_count",
                               [](const MotionPlanner& p) { return p.spheres.size(); })
        .def(
            "_plan",
            [](const MotionPlanner& planner, const PlanningScene& scene,
               const MotionPlanRequest& request) {
                py::gil_scoped_release unlocked;
                return planner.plan(scene, request);
            },
            py::arg("scene"), py::arg("request"))
        .def(
            "_sample",
            [](const MotionPlanner& planner, const MotionPlan& plan, int samples) {
                const MotionPlanner::Samples s = planner.sample(plan, samples);
                py::dict out;
                out["t"] = s.t;
                out["q"] = s.q;
                out["q_d"] = s.q_d;
                out["q_dd"] = s.q_dd;
                out["tau"] = s.tau;
                return out;
            },
            py::arg("plan"), py::arg("samples"))
        .def("write_csv", &MotionPlanner::write_csv, py::arg("plan"), py::arg("path"),
             py::arg("samples") = 1000);

    py::class_<MotionPlannerSetup>(m, "MotionPlannerSetup")
        .def_readonly("planner", &MotionPlannerSetup::planner)
        .def_readonly("notes", &MotionPlannerSetup::notes)
        .def_readonly("acceleration_source", &MotionPlannerSetup::acceleration_source)
        .def_readonly("description", &MotionPlannerSetup::description);
    m.def(
        "_make_motion_planner",
        [](const std::string& robot, const std::string& srdf, const std::string& dynamics,
           const std::string& meshes, const std::map<std::string, double>& locks,
           const VecX& acceleration_limits, const MotionPlannerSettings& settings) {
            MotionPlannerFiles files;
            files.robot = robot;
            files.srdf = srdf;
            files.dynamics = dynamics;
            files.meshes = meshes;
            files.locks = locks;
            files.acceleration_limits = acceleration_limits;
            py::gil_scoped_release unlocked;
            return make_motion_planner(files, settings);
        },
        py::arg("robot"), py::arg("srdf"), py::arg("dynamics"), py::arg("meshes"), py::arg("locks"),
        py::arg("acceleration_limits"), py::arg("settings"));
    m.def("parse_srdf", &parse_srdf, py::arg("text"), py::arg("source") = "<string>");
}

}  // namespace python
}  // namespace RAPTOR
