// The clock behind Ipopt's timers (Optimizer/IpoptClock.h): libipopt's own calls reach RAPTOR's
// definitions, so that by default Ipopt's max_cpu_time limits wall time and no timer makes a
// system call; the Process clock restores Ipopt's CPU-time semantics.
#include <IpTNLP.hpp>
#include <IpUtils.hpp>
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <thread>

#include "IpoptClock.h"
#include "IpoptSetup.h"

BOOST_AUTO_TEST_SUITE(test_IpoptClock)

using namespace RAPTOR;

namespace {

/// Rosenbrock's function in two variables from (-1.2, 1): about 20-40 iterations. Each
/// iteration's callback sleeps (wall time passes, CPU time hardly does).
class SleepingRosenbrock : public Ipopt::TNLP {
  public:
    using Index = Ipopt::Index;
    using Number = Ipopt::Number;
    explicit SleepingRosenbrock(double sleep_seconds) : sleep_(sleep_seconds) {}
    int iterations = 0;
    Number x_final[2] = {0.0, 0.0};

    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                      IndexStyleEnum& style) override {
        n = 2;
        m = 0;
        nnz_jac = 0;
        nnz_h = 3;
        style = C_STYLE;
        return true;
    }
    bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number*, Number*) override {
        x_l[0] = x_l[1] = -1e19;
        x_u[0] = x_u[1] = 1e19;
        return true;
    }
    bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                            Number*) override {
        x[0] = -1.2;
        x[1] = 1.0;
        return true;
    }
    bool eval_f(Index, const Number* x, bool, Number& f) override {
        f = 100.0 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1.0 - x[0]) * (1.0 - x[0]);
        return true;
    }
    bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
        g[0] = -400.0 * x[0] * (x[1] - x[0] * x[0]) - 2.0 * (1.0 - x[0]);
        g[1] = 200.0 * (x[1] - x[0] * x[0]);
        return true;
    }
    bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
    bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
        return true;
    }
    bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number*, bool, Index,
                Index* rows, Index* cols, Number* values) override {
        if (values == nullptr) {
            rows[0] = 0, cols[0] = 0;
            rows[1] = 1, cols[1] = 0;
            rows[2] = 1, cols[2] = 1;
            return true;
        }
        values[0] = sigma * (1200.0 * x[0] * x[0] - 400.0 * x[1] + 2.0);
        values[1] = sigma * (-400.0 * x[0]);
        values[2] = sigma * 200.0;
        return true;
    }
    bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                               Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                               Ipopt::IpoptCalculatedQuantities*) override {
        iterations = iter;
        std::this_thread::sleep_for(std::chrono::duration<double>(sleep_));
        return true;
    }
    void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*,
                           const Number*, Index, const Number*, const Number*, Number,
                           const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
        x_final[0] = x[0];
        x_final[1] = x[1];
    }

  private:
    double sleep_;
};

/// Restores the default clock when a test case ends, whatever it checked.
struct ClockGuard {
    ~ClockGuard() { set_ipopt_clock(IpoptClock::Wall); }
};

/// A solve from (-1.2, 1) with 20 ms asleep per iteration (Ipopt owns the problem: SmartPtr).
Ipopt::ApplicationReturnStatus solve(const Ipopt::SmartPtr<SleepingRosenbrock>& problem,
                                     double max_cpu_time) {
    SolverSettings settings;
    settings.quiet = true;
    settings.max_cpu_time = max_cpu_time;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_ipopt(settings);
    return app->OptimizeTNLP(Ipopt::GetRawPtr(problem));
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_default_is_a_wall_clock_and_process_is_cpu_time) {
    ClockGuard guard;
    BOOST_TEST((ipopt_clock() == IpoptClock::Wall));
    const double wall_before = Ipopt::CpuTime();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    BOOST_TEST(Ipopt::CpuTime() - wall_before >= 0.029);
    BOOST_TEST(Ipopt::SysTime() == 0.0);
    set_ipopt_clock(IpoptClock::Process);
    BOOST_TEST((ipopt_clock() == IpoptClock::Process));
    const double cpu_before = Ipopt::CpuTime();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    BOOST_TEST(Ipopt::CpuTime() - cpu_before < 0.02);  // asleep: hardly any CPU time
    BOOST_TEST(Ipopt::SysTime() >= 0.0);
}

BOOST_AUTO_TEST_CASE(ipopts_own_max_cpu_time_check_reads_it) {
    ClockGuard guard;
    // Wall clock: 20 ms asleep per iteration against a limit of 0.1 s stops the solve after
    // about five iterations, long before Rosenbrock's minimum. This is libipopt's own call of
    // CpuTime() (its convergence check), so it proves the interposition, not only our function.
    Ipopt::SmartPtr<SleepingRosenbrock> wall = new SleepingRosenbrock(0.02);
    BOOST_TEST(solve(wall, 0.1) == Ipopt::Maximum_CpuTime_Exceeded);
    BOOST_TEST(wall->iterations < 12);
    // Ipopt's CPU time: the sleeps do not count, and the same solve reaches (1, 1).
    set_ipopt_clock(IpoptClock::Process);
    Ipopt::SmartPtr<SleepingRosenbrock> cpu = new SleepingRosenbrock(0.02);
    BOOST_TEST(solve(cpu, 0.1) == Ipopt::Solve_Succeeded);
    BOOST_TEST(cpu->iterations > wall->iterations);
    BOOST_TEST(std::abs(cpu->x_final[0] - 1.0) < 1e-6);
    BOOST_TEST(std::abs(cpu->x_final[1] - 1.0) < 1e-6);
}

BOOST_AUTO_TEST_SUITE_END()
