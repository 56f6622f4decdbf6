// raptor._Problem (an Optimizer composed from Python), the solve result, and the URDF planner.
#include "BindBlocks.h"
#include "Certify.h"
#include "IpoptClock.h"
#include "Planner.h"

namespace RAPTOR {
namespace python {

namespace {

/// An Optimizer whose blocks Python adds; with a builder (a Python callable taking the problem
/// and a grid), the fine-grid verification and repair rebuild it on other grids.
class PythonProblem : public Optimizer {
  public:
    bool build_on_grid(const VecX& tspan) override {
        if (!builder_) {
            // Composed imperatively: the library rebuilds the blocks (their on_grid hooks).
            return Optimizer::build_on_grid(tspan);
        }
        py::gil_scoped_acquire gil;
        try {
            builder_(owner_, tspan);
        } catch (...) {
            record_python_error();
            throw;
        }
        return true;
    }
    bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                               Number, Number, Number, Index, const Ipopt::IpoptData*,
                               Ipopt::IpoptCalculatedQuantities*) override {
        return !python_error_pending();  // a Python block raised: stop here
    }
    py::handle owner_;    // the Python raptor.Problem (borrowed: it owns this)
    py::object builder_;  // owned, so that a lambda given to Problem(...) lives on
};

/// A fine-grid verdict as a types.SimpleNamespace.
py::object verdict(const FineGridVerdict& v) {
    py::dict out;
    out["checked"] = v.checked;
    out["not_checked"] = v.not_checked;
    out["ok"] = v.ok;
    out["samples"] = v.samples;
    out["failing_rows"] = v.failing_rows;
    out["worst"] = v.worst;
    out["worst_block"] = v.worst_block;
    out["worst_where"] = v.worst_where;
    out["worst_time"] = v.worst_time;
    out["block_worst"] = v.block_worst;
    out["unverified"] = v.unverified;
    return name_space(out);
}

/// What a solve gives back, as a types.SimpleNamespace.
py::object solve_result(Optimizer& p, Ipopt::ApplicationReturnStatus status) {
    py::list blocks;
    for (const auto& block : p.constraints) {
        int row = -1;
        const double worst = block->m > 0 ? block->max_violation(&row) : 0.0;
        py::dict entry;
        entry["name"] = block->name;
        entry["rows"] = block->m;
        entry["worst_violation"] = worst;
        entry["where"] = row >= 0 && worst > 0.0 ? block->row_description(row) : std::string();
        blocks.append(entry);
    }
    py::dict out;
    out["solution"] = p.solution;
    out["status"] = describe_status(status);
    out["success"] =
        status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    out["objective"] = p.obj_value;
    out["iterations"] = p.iterations;
    out["iterations_all_rounds"] = p.iterations_all_rounds;
    out["solve_time"] = p.solve_time;
    out["solve_time_all_rounds"] = p.solve_time_all_rounds;
    out["repair_rounds"] = p.repair_rounds;
    out["best_round"] = p.best_round;
    out["unverified"] = p.unverified_summary();
    out["grid_size"] = p.final_grid_size;
    out["max_violation"] = p.max_violation;
    out["max_violation_block"] = p.max_violation_block;
    out["max_violation_where"] = p.max_violation_where;
    out["feasible"] = p.ifFeasible;
    out["blocks"] = blocks;
    out["fine_grid"] = verdict(p.fine_grid);
    py::dict timing;
    for (const auto& entry : p.timing) {
        timing[entry.name] = py::make_tuple(entry.calls, entry.seconds);
    }
    out["callback_time"] = timing;
    return name_space(out);
}

SolverSettings solver_settings(const py::dict& options, bool quiet) {
    SolverSettings s;
    s.quiet = quiet;
    if (quiet) {
        s.string_options["sb"] = "yes";  // no Ipopt banner either
    }
    for (const auto& [key, value] : options) {
        const std::string name = py::str(key);
        if (name == "linear_solver") {
            s.linear_solver = value.cast<std::string>();
        } else if (py::isinstance<py::bool_>(value)) {
            s.string_options[name] = value.cast<bool>() ? "yes" : "no";
        } else if (py::isinstance<py::int_>(value)) {
            s.integer_options[name] = value.cast<int>();
        } else if (py::isinstance<py::float_>(value)) {
            s.numeric_options[name] = value.cast<double>();
        } else if (py::isinstance<py::str>(value)) {
            s.string_options[name] = value.cast<std::string>();
        } else {
            throw RaptorError("ipopt_options['" + name +
                              "']: expected a str, int, float or bool, got " +
                              std::string(py::str(value.get_type())));
        }
    }
    // Ipopt's tol is also RAPTOR's constr_viol_tol.
    if (s.numeric_options.count("tol") > 0) {
        s.tol = s.numeric_options.at("tol");
    }
    return s;
}

RepairSettings repair_settings(bool repair, int max_rounds, int samples) {
    RepairSettings r;
    r.warn_unverified = false;  // raptor.Problem.solve raises a RuntimeWarning instead
    r.enabled = repair;
    r.max_rounds = max_rounds;
    r.samples = samples;
    return r;
}

/// Ipopt's status, after re-raising what a Python block raised during the solve.
/// Runs `work` without the GIL; then re-raises the Python exception a Python block raised in it
/// (the original one, also when the C++ side threw its own error on the way out), so that none
/// is left on the thread.
template <typename Work>
auto without_gil(Work work) {
    take_python_error();  // nothing left over from an earlier call on this thread
    try {
        py::gil_scoped_release unlocked;
        auto result = work();
        if (python_error_pending()) {
            std::rethrow_exception(take_python_error());
        }
        return result;
    } catch (...) {
        if (const std::exception_ptr error = take_python_error()) {
            std::rethrow_exception(error);
        }
        throw;
    }
}

Ipopt::ApplicationReturnStatus run_solve(Optimizer& p, const SolverSettings& settings,
                                         const RepairSettings& repair) {
    return without_gil([&] { return p.solve(settings, repair); });
}

/// certify()'s report as a namespace: certified, summary, duration, subintervals, seconds and
/// families (dicts: block, family, verdict, margin, margin_attained, joint, joint_name, time,
/// value, bound, undecided_from, undecided_to, reason, subintervals, description).
py::object certification(const CertificationReport& report) {
    py::list families;
    for (const FamilyCertificate& f : report.families) {
        py::dict d;
        d["block"] = f.block;
        d["family"] = f.family;
        d["verdict"] = to_string(f.verdict);
        d["reason"] = f.reason;
        d["subintervals"] = f.subintervals;
        d["description"] = f.describe();
        const bool has_joint = f.reason.empty() && !f.joints.empty();
        d["joint"] = has_joint ? py::cast(f.worst.joint) : py::none();
        d["joint_name"] = has_joint ? py::cast(f.joint_name) : py::none();
        d["margin"] = has_joint ? py::cast(f.worst.margin) : py::none();
        d["margin_attained"] = has_joint ? py::cast(f.worst.margin_attained) : py::none();
        const bool violated = f.verdict == Verdict::Violated;
        d["time"] = violated ? py::cast(f.worst.time) : py::none();
        d["value"] =
            violated ? py::cast(std::make_pair(f.worst.value.lo, f.worst.value.hi)) : py::none();
        d["bound"] = violated ? py::cast(f.worst.bound) : py::none();
        const bool undecided = f.verdict == Verdict::Undecided && has_joint;
        d["undecided_from"] = undecided ? py::cast(f.worst.from) : py::none();
        d["undecided_to"] = undecided ? py::cast(f.worst.to) : py::none();
        families.append(d);
    }
    py::dict out;
    out["certified"] = report.certified();
    out["summary"] = report.summary();
    out["duration"] = report.duration;
    out["subintervals"] = report.subintervals;
    out["seconds"] = report.seconds;
    out["families"] = families;
    return name_space(out);
}

/// A holder that keeps the Optimizer alive the way Ipopt counts references.
struct ProblemHandle {
    Ipopt::SmartPtr<PythonProblem> p = new PythonProblem();
};

py::object plan(const planner::PlannerTask& task_in, int instances, double duration, bool quiet,
                const py::dict& ipopt_options, bool repair, int samples) {
    planner::PlanOptions options;
    options.instances = instances;
    options.duration = duration;
    options.solver = solver_settings(ipopt_options, quiet);
    options.repair = repair_settings(repair, 4, 1000);
    Ipopt::SmartPtr<planner::Planner> problem = planner::make_planner(task_in, options);
    const planner::PlannerTask& task = problem->task;
    const Ipopt::ApplicationReturnStatus status =
        without_gil([&] { return planner::solve_planner(*problem, options); });
    py::object result = solve_result(*problem, status);
    // The motion on a fine uniform grid, and its torques.
    ViewerSamples s;
    {
        py::gil_scoped_release unlocked;
        std::shared_ptr<Trajectories> fine = problem->make_trajectory(samples, Uniform);
        s = sample_trajectory(*fine, problem->solution);
    }
    const int nv = task.model->nv(), K = static_cast<int>(s.t.size());
    Rnea rnea(task.model);
    std::vector<VecX> tau(K);
    for (int k = 0; k < K; k++) {
        rnea.compute(s.q[k], s.q_d[k], s.q_dd[k]);
        tau[k] = rnea.tau;
    }
    py::dict samples_out;
    samples_out["t"] = s.t;
    samples_out["q"] = stack_vectors(s.q, K, nv);
    samples_out["q_d"] = stack_vectors(s.q_d, K, nv);
    samples_out["q_dd"] = stack_vectors(s.q_dd, K, nv);
    samples_out["tau"] = stack_vectors(tau, K, nv);
    result.attr("samples") = name_space(samples_out);
    result.attr("joint_names") = task.model->joint_names();
    result.attr("model") = std::make_shared<Model>(*task.model);
    result.attr("warnings") = task.warnings;
    result.attr("acceleration_limits") = task.acceleration_limit;
    result.attr("acceleration_source") = task.acceleration_source;
    if (task.free_duration) {
        result.attr("duration") = problem->solution(problem->traj->duration_index());
    } else {
        result.attr("duration") = task.duration;
    }
    return result;
}

}  // namespace

void bind_problem(py::module_& m) {
    py::class_<ProblemHandle>(m, "_Problem")
        .def(py::init<>())
        .def("set_owner",
             [](ProblemHandle& h, py::handle owner, py::object builder) {
                 h.p->owner_ = owner;
                 if (!builder.is_none()) {
                     h.p->builder_ = std::move(builder);
                 }
             })
        .def("set_trajectory",
             [](ProblemHandle& h, std::shared_ptr<Trajectories> traj) { h.p->traj = traj; })
        .def_property_readonly("trajectory", [](ProblemHandle& h) { return h.p->traj; })
        .def("add_constraint",
             [](ProblemHandle& h, std::shared_ptr<Constraints> c) { h.p->add_constraint(c); })
        .def("add_cost", [](ProblemHandle& h, std::shared_ptr<Costs> c,
                            double weight) { h.p->add_cost(c, weight); })
        .def_property(
            "initial_guess", [](ProblemHandle& h) { return h.p->initial_guess; },
            [](ProblemHandle& h, const VecX& z) { h.p->initial_guess = z; })
        .def_property(
            "z_lower", [](ProblemHandle& h) { return h.p->z_lower; },
            [](ProblemHandle& h, const VecX& z) { h.p->z_lower = z; })
        .def_property(
            "z_upper", [](ProblemHandle& h) { return h.p->z_upper; },
            [](ProblemHandle& h, const VecX& z) { h.p->z_upper = z; })
        .def_property_readonly("constraints", [](ProblemHandle& h) { return h.p->constraints; })
        .def_property_readonly("num_constraints",
                               [](ProblemHandle& h) { return h.p->num_constraints(); })
        .def("solve",
             [](ProblemHandle& h, const py::dict& ipopt_options, bool quiet, bool repair,
                int repair_rounds, int samples, bool certify) {
                 if (!h.p->traj) {
                     throw RaptorError("Problem.solve: no trajectory (set_trajectory first)");
                 }
                 RepairSettings settings = repair_settings(repair, repair_rounds, samples);
                 settings.certify = certify;
                 const auto status =
                     run_solve(*h.p, solver_settings(ipopt_options, quiet), settings);
                 py::object result = solve_result(*h.p, status);
                 result.attr("certification") =
                     h.p->certification ? certification(*h.p->certification) : py::none();
                 result.attr("certify_rounds") = h.p->certify_rounds;
                 return result;
             })
        .def("verify_on_fine_grid",
             [](ProblemHandle& h, const VecX& z, int samples) {
                 const RepairSettings r = repair_settings(true, 0, samples);
                 return verdict(without_gil([&] { return h.p->verify_on_fine_grid(z, r); }));
             })
        .def("certify", [](ProblemHandle& h, const VecX& z, int max_depth, int max_subintervals,
                           double extremum_tolerance, double clearance_tolerance,
                           double torque_tolerance, double torque_relative_tolerance) {
            if (!h.p->traj) {
                throw RaptorError("Problem.certify: no trajectory (set_trajectory first)");
            }
            CertifySettings settings;
            settings.max_depth = max_depth;
            settings.max_subintervals = max_subintervals;
            settings.extremum_tolerance = extremum_tolerance;
            settings.clearance_tolerance = clearance_tolerance;
            settings.torque_tolerance = torque_tolerance;
            settings.torque_relative_tolerance = torque_relative_tolerance;
            const CertificationReport report =
                without_gil([&] { return certify(*h.p, z, settings); });
            return certification(report);
        });

    m.def(
        "set_ipopt_clock",
        [](const std::string& which) {
            if (which != "wall" && which != "process") {
                throw RaptorError("set_ipopt_clock: '" + which + "', expected wall or process");
            }
            set_ipopt_clock(which == "wall" ? IpoptClock::Wall : IpoptClock::Process);
        },
        py::arg("which"));
    m.def("ipopt_clock",
          [] { return std::string(ipopt_clock() == IpoptClock::Wall ? "wall" : "process"); });
    m.def(
        "_plan_file",
        [](const std::string& path, int instances, double duration, bool quiet,
           const py::dict& ipopt_options, bool repair, int samples) {
            return plan(planner::load_task(path), instances, duration, quiet, ipopt_options, repair,
                        samples);
        },
        py::arg("path"), py::arg("instances"), py::arg("duration"), py::arg("quiet"),
        py::arg("ipopt_options"), py::arg("repair"), py::arg("samples"));
    m.def(
        "_plan_text",
        [](const std::string& text, const std::string& name, int instances, double duration,
           bool quiet, const py::dict& ipopt_options, bool repair, int samples) {
            return plan(planner::load_task_text(text, name), instances, duration, quiet,
                        ipopt_options, repair, samples);
        },
        py::arg("text"), py::arg("name"), py::arg("instances"), py::arg("duration"),
        py::arg("quiet"), py::arg("ipopt_options"), py::arg("repair"), py::arg("samples"));
}

}  // namespace python
}  // namespace RAPTOR
