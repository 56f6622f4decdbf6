// MoveIt scenes and requests, SRDFs (Planning/PlanningScene.h, MotionPlanRequest.h, Srdf.h).
#include "Convert.h"
#include "MotionPlanRequest.h"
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
    m.def("parse_srdf", &parse_srdf, py::arg("text"), py::arg("source") = "<string>");
}

}  // namespace python
}  // namespace RAPTOR
