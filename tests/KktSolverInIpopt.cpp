// RAPTOR's KKT solver inside Ipopt: every example problem solves with it to the same result as
// with MUMPS (status, objective, iterations), and two solves in two threads at once give what
// each gives alone (all solver state lives in each Ipopt instance's own arrays).
#include <boost/test/unit_test.hpp>
#include <thread>

#include "KinovaProblems.h"
#include "PlannerProblems.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_KktSolverInIpopt)

using namespace RAPTOR;

namespace {

struct Outcome {
    Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
    int iterations = 0;
    double objective = 0.0;
    VecX solution;
};

Ipopt::SmartPtr<Optimizer> example_problem(const std::string& which, double& tol) {
    if (which == "panda_task" || which == "kinova_task") {
        tol = 1e-6;
        return bench::planner_problem(which);
    }
    return bench::kinova_problem(which, bench::kinova(), tol);
}

Outcome solve(const std::string& which, const std::string& linear_solver) {
    double tol = 1e-6;
    Ipopt::SmartPtr<Optimizer> problem = example_problem(which, tol);
    SolverSettings settings;
    settings.tol = tol;
    settings.quiet = true;
    settings.linear_solver = linear_solver;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_ipopt(settings);
    Outcome out;
    out.status = app->OptimizeTNLP(problem);
    out.iterations = problem->iterations;
    out.objective = problem->obj_value;
    out.solution = problem->solution;
    return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_example_solves_to_the_same_result_as_with_mumps) {
    BOOST_REQUIRE(register_kkt_solver_with_ipopt());
    for (const std::string which : {"armour", "polynomial", "inverse_kinematics", "minimum_torque",
                                    "panda_task", "kinova_task"}) {
        const Outcome mumps = solve(which, "mumps");
        const Outcome raptor = solve(which, "raptor");
        BOOST_TEST_MESSAGE(which << ": MUMPS " << mumps.iterations << " iterations, objective "
                                 << mumps.objective << "; RAPTOR " << raptor.iterations
                                 << " iterations, objective " << raptor.objective);
        BOOST_TEST(mumps.status == Ipopt::Solve_Succeeded, which);
        BOOST_TEST(raptor.status == Ipopt::Solve_Succeeded, which);
        BOOST_TEST(std::abs(raptor.objective - mumps.objective) <=
                       1e-6 * std::max(1.0, std::abs(mumps.objective)),
                   which << ": objectives " << raptor.objective << " and " << mumps.objective);
        BOOST_TEST(
            std::abs(raptor.iterations - mumps.iterations) <= 3,
            which << ": " << raptor.iterations << " and " << mumps.iterations << " iterations");
    }
}

BOOST_AUTO_TEST_CASE(two_solves_in_two_threads_at_once) {
    const Outcome polynomial_alone = solve("polynomial", "raptor");
    const Outcome panda_alone = solve("panda_task", "raptor");
    Outcome polynomial, panda;
    std::thread first([&] { polynomial = solve("polynomial", "raptor"); });
    std::thread second([&] { panda = solve("panda_task", "raptor"); });
    first.join();
    second.join();
    BOOST_TEST(polynomial.status == Ipopt::Solve_Succeeded);
    BOOST_TEST(panda.status == Ipopt::Solve_Succeeded);
    // Deterministic arithmetic on private state: the same numbers to the last bit.
    BOOST_TEST(polynomial.iterations == polynomial_alone.iterations);
    BOOST_TEST(panda.iterations == panda_alone.iterations);
    BOOST_TEST((polynomial.solution - polynomial_alone.solution).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST((panda.solution - panda_alone.solution).cwiseAbs().maxCoeff() == 0.0);
}

BOOST_AUTO_TEST_CASE(a_linear_solver_ipopt_refuses_is_a_clear_error) {
    SolverSettings settings;
    settings.quiet = true;
    settings.linear_solver = "no_such_solver";
    try {
        make_ipopt(settings);
        BOOST_FAIL("no error");
    } catch (const RaptorError& e) {
        BOOST_TEST(std::string(e.what()).find("'no_such_solver'") != std::string::npos, e.what());
    }
}

BOOST_AUTO_TEST_SUITE_END()
