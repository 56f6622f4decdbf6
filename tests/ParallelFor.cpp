#include "ParallelFor.h"

#include <boost/test/unit_test.hpp>
#include <vector>

#include "RaptorError.h"

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_ParallelFor)

using namespace RAPTOR;

BOOST_AUTO_TEST_CASE(every_index_runs_once_on_any_pool) {
    for (int threads : {1, 2, 3}) {
        ParallelFor pool(threads);
        for (int round = 0; round < 50; round++) {
            const int count = 1 + (round * 7) % 40;
            std::vector<int> visits(count, 0), worker_of(count, -1);
            pool.run(count, [&](int i, int worker) {
                visits[i]++;
                worker_of[i] = worker;
            });
            for (int i = 0; i < count; i++) {
                BOOST_TEST(visits[i] == 1);
                BOOST_TEST((worker_of[i] >= 0 && worker_of[i] < threads));
            }
        }
    }
    BOOST_CHECK_THROW(ParallelFor(0), RaptorError);
}

BOOST_AUTO_TEST_SUITE_END()
