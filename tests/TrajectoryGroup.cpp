#include "TrajectoryGroup.h"
#include <boost/test/unit_test.hpp>

#include "ArmourBezierCurves.h"
#include "FourierCurves.h"
#include "Polynomial.h"
#include "TrajectoryChecks.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_TrajectoryGroup)

using namespace RAPTOR;

namespace {
std::shared_ptr<TrajectoryGroup> make_group() {
    auto first = std::make_shared<Polynomial>(1.0, 4, 2, Uniform, 3);
    auto second = std::make_shared<FourierCurves>(0.5, 3, 2, Chebyshev, 2);
    auto third =
        std::make_shared<ArmourBezierCurves>(0.8, 5, 2, Uniform, Eigen::Vector2d(0.1, 0.2),
                                             Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(1, 2));
    return std::make_shared<TrajectoryGroup>(
        std::vector<std::shared_ptr<Trajectories>>{first, second, third});
}
Eigen::VectorXd group_z(const TrajectoryGroup& group, unsigned seed) {
    Eigen::VectorXd z = test::random_vector(group.varLength, seed);
    z(group.z_offsets[1] + group.members[1]->varLength - 1) = 2.2;  // Fourier w
    return z;
}
}  // namespace

BOOST_AUTO_TEST_CASE(layout_in_time_and_in_z) {
    const auto group = make_group();
    BOOST_TEST(group->N == 12);
    BOOST_TEST(group->varLength == 8 + 11 + 2);
    BOOST_TEST(group->T == 2.3);
    BOOST_TEST(group->z_offsets[2] == 19);
    BOOST_TEST(group->tspan(4) == 1.0);  // the second member starts where the first ends
    BOOST_TEST(group->tspan(3) == 1.0);
    BOOST_TEST(std::abs(group->tspan(11) - 2.3) < 1e-15);
    const Eigen::VectorXd z = group_z(*group, 1);
    group->compute(z, true, false);
    // The third member at its own first instance: its fixed start state.
    BOOST_TEST((group->q(7) - Eigen::Vector2d(0.1, 0.2)).norm() < 1e-14);
    // Instance 5 belongs to the Fourier member: columns of the other members are zero.
    BOOST_TEST(group->pq_pz(5).leftCols(8).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(group->pq_pz(5).rightCols(2).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(!group->hessian_is_zero());
}

BOOST_AUTO_TEST_CASE(single_time_evaluation_picks_the_member) {
    const auto group = make_group();
    const Eigen::VectorXd z = group_z(*group, 2);
    Eigen::VectorXd q, q_d, q_dd, mq, mq_d, mq_dd;
    group->compute(z, 1.7, q, q_d, q_dd);
    group->members[2]->compute(z.tail(2), 1.7 - 1.5, mq, mq_d, mq_dd);
    BOOST_TEST((q - mq).norm() == 0.0);
    // At a joining time, the earlier member's end.
    group->compute(z, 1.0, q, q_d, q_dd);
    group->members[0]->compute(z.head(8), 1.0, mq, mq_d, mq_dd);
    BOOST_TEST((q - mq).norm() == 0.0);
}

BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences) {
    for (unsigned seed : {1u, 2u, 3u}) {
        const auto group = make_group();
        test::check_trajectory(*group, group_z(*group, seed));
    }
}

BOOST_AUTO_TEST_CASE(members_must_agree) {
    auto a = std::make_shared<Polynomial>(1.0, 4, 2, Uniform, 3);
    auto b = std::make_shared<Polynomial>(1.0, 4, 3, Uniform, 3);
    BOOST_CHECK_THROW(TrajectoryGroup({a, b}), RaptorError);
    BOOST_CHECK_THROW(TrajectoryGroup({}), RaptorError);
}

// An error about one entry of a member's z names that entry's index in the group's z, where
// the caller put it (the member's own index would point at the wrong variable).
BOOST_AUTO_TEST_CASE(errors_name_the_index_in_the_groups_z) {
    auto first = std::make_shared<Polynomial>(1.0, 4, 4, Uniform, 3);        // z(0..15)
    auto second = std::make_shared<FourierCurves>(0.5, 3, 4, Chebyshev, 2);  // z(16..36)
    TrajectoryGroup group({first, second});
    BOOST_TEST(group.varLength == 37);
    Eigen::VectorXd z = Eigen::VectorXd::Constant(37, 0.1);
    z(36) = 0.0;  // the Fourier member's w: its own z(20)
    auto message_of = [&](auto&& call, long index) {
        try {
            call();
        } catch (const DecisionVectorError& e) {
            BOOST_TEST(e.index == index);
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string grid = message_of([&] { group.compute(z, true, false); }, 36);
    BOOST_TEST_MESSAGE(grid);
    BOOST_TEST(grid.find("z(36) = w = 0") != std::string::npos);
    BOOST_TEST(grid.find("z(20)") == std::string::npos);
    BOOST_TEST(grid.find("member 1") != std::string::npos);
    Eigen::VectorXd q, q_d, q_dd;
    const std::string single = message_of([&] { group.compute(z, 1.2, q, q_d, q_dd); }, 36);
    BOOST_TEST(single.find("z(36) = w = 0") != std::string::npos);
    // A NaN is caught by the group itself, at its own index.
    z(36) = 2.0;
    z(20) = std::nan("");
    const std::string nan = message_of([&] { group.compute(z, true, false); }, 20);
    BOOST_TEST(nan.find("z(20) is nan") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
