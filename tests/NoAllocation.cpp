#define BOOST_TEST_MODULE NoAllocation
// Ipopt's callbacks allocate nothing once the problem has been evaluated at one point: every
// workspace is sized in a constructor or on the first call. Counted by interposing glibc's
// malloc family in this test executable (Eigen allocates with malloc, operator new calls it).
#include <atomic>
#include <boost/test/unit_test.hpp>
#include <cstddef>

#include "DynamicsFixtures.h"
#include "InverseKinematicsProblem.h"
#include "KinovaTrajectoryOptimizer.h"
#include "KktSolver.h"
#include "MinimumTorqueProblem.h"

namespace {
std::atomic<long> allocations{0};
}

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
    allocations++;
    return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
    allocations++;
    return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
    allocations++;
    return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
    allocations++;
    return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
    allocations++;
    *out = __libc_memalign(alignment, size);
    return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
}

using namespace RAPTOR;
using Ipopt::Index;

namespace {

/// One full round of Ipopt's callbacks at a new point: f, grad f, g, Jacobian values, Hessian.
void callbacks(Optimizer& nlp, const VecX& x, const VecX& lambda, Index nnz_jac, Index nnz_h,
               std::vector<double>& buffer) {
    const Index n = static_cast<Index>(x.size()), m = static_cast<Index>(lambda.size());
    double f = 0.0;
    BOOST_REQUIRE(nlp.eval_f(n, x.data(), true, f));
    BOOST_REQUIRE(nlp.eval_grad_f(n, x.data(), false, buffer.data()));
    BOOST_REQUIRE(nlp.eval_g(n, x.data(), false, m, buffer.data()));
    BOOST_REQUIRE(nlp.eval_jac_g(n, x.data(), false, m, nnz_jac, nullptr, nullptr, buffer.data()));
    BOOST_REQUIRE(nlp.eval_h(n, x.data(), false, 1.0, m, lambda.data(), true, nnz_h, nullptr,
                             nullptr, buffer.data()));
}

/// Two rounds at two new points; the second must not allocate.
void check_no_allocation(Optimizer& nlp, const std::string& what, unsigned seed) {
    Index n, m, nnz_jac, nnz_h;
    Ipopt::TNLP::IndexStyleEnum style;
    BOOST_REQUIRE(nlp.get_nlp_info(n, m, nnz_jac, nnz_h, style));
    std::vector<double> buffer(std::max({n, m, nnz_jac, nnz_h}) + 1);
    std::vector<Index> rows(std::max(nnz_jac, nnz_h)), cols(rows.size());
    BOOST_REQUIRE(nlp.eval_jac_g(n, nullptr, false, m, nnz_jac, rows.data(), cols.data(), nullptr));
    BOOST_REQUIRE(nlp.eval_h(n, nullptr, false, 1.0, m, nullptr, false, nnz_h, rows.data(),
                             cols.data(), nullptr));
    std::mt19937 rng(seed);
    const VecX lambda = test::random_state(m, rng, 1.0);
    VecX x = nlp.initial_guess + 0.01 * test::random_state(n, rng, 1.0);
    callbacks(nlp, x, lambda, nnz_jac, nnz_h, buffer);  // sizes what is sized lazily
    x += 0.01 * test::random_state(n, rng, 1.0);
    const long before = allocations.load();
    callbacks(nlp, x, lambda, nnz_jac, nnz_h, buffer);
    const long during = allocations.load() - before;
    BOOST_TEST(during == 0, what << ": " << during << " allocations in one round of callbacks");
}

}  // namespace

BOOST_AUTO_TEST_CASE(callbacks_do_not_allocate_after_the_first_point) {
    for (bool polynomial : {false, true}) {
        for (int threads : {1, 2}) {
            Kinova::TrajectoryTask task = Kinova::TrajectoryTask::default_scene();
            task.polynomial = polynomial;
            task.N = 6;
            task.threads = threads;
            Ipopt::SmartPtr<Kinova::TrajectoryOptimizer> nlp = new Kinova::TrajectoryOptimizer();
            nlp->set_parameters(test::kinova(), task);
            check_no_allocation(*nlp,
                                std::string(polynomial ? "polynomial" : "armour") + ", " +
                                    std::to_string(threads) + " threads",
                                threads);
        }
    }
    const Kinova::TrajectoryTask scene = Kinova::TrajectoryTask::default_scene();
    Ipopt::SmartPtr<Kinova::InverseKinematicsProblem> ik = new Kinova::InverseKinematicsProblem();
    ik->set_parameters(test::kinova(), scene.q0, Kinova::inverse_kinematics_target_position(),
                       Kinova::inverse_kinematics_target_rotation(), scene.boxes);
    check_no_allocation(*ik, "inverse kinematics", 3);
    Ipopt::SmartPtr<Kinova::MinimumTorqueProblem> torque = new Kinova::MinimumTorqueProblem();
    torque->set_parameters(test::kinova(), Kinova::minimum_torque_start(),
                           Kinova::minimum_torque_end(), 6);
    check_no_allocation(*torque, "minimum torque", 4);
}

// The KKT solver never allocates in a factorization or a solve once its arrays are sized
// (here a KKT matrix with equality rows, whose zero pivots are deferred to the dense block).
BOOST_AUTO_TEST_CASE(kkt_factorization_and_solve_do_not_allocate) {
    const int nx = 12, mc = 4, md = 80, n = nx + md + mc + md;
    std::vector<int> rows, cols;
    std::vector<double> values;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto add = [&](int i, int j, double v) {
        rows.push_back(i);
        cols.push_back(j);
        values.push_back(v);
    };
    for (int i = 0; i < nx; i++) {
        for (int j = 0; j <= i; j++) {
            add(i, j, u(rng) + (i == j ? 3.0 : 0.0));
        }
    }
    for (int k = 0; k < md; k++) {
        add(nx + k, nx + k, std::pow(10.0, 6.0 * u(rng)));
        add(nx + md + mc + k, nx + k, -1.0);
        for (int j = 0; j < nx; j++) {
            add(nx + md + mc + k, j, u(rng));
        }
    }
    for (int k = 0; k < mc; k++) {
        add(nx + md + k, nx + md + k, 0.0);
        for (int j = 0; j < nx; j++) {
            add(nx + md + k, j, u(rng));
        }
    }
    KktSolver solver;
    solver.analyse(n, rows, cols);
    BOOST_REQUIRE((solver.factorize(values.data()) == KktSolver::Status::Success));
    std::vector<double> rhs(n, 1.0);
    solver.solve(rhs.data());
    for (double& v : values) {
        v *= 1.0 + 1e-3 * u(rng);  // the next iterate's values
    }
    const long before = allocations.load();
    BOOST_REQUIRE((solver.factorize(values.data()) == KktSolver::Status::Success));
    solver.solve(rhs.data());
    const long during = allocations.load() - before;
    BOOST_TEST(during == 0, during << " allocations in a factorization and a solve");
}
