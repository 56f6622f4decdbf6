// Boost.Test's main for raptor_tests (tests/CMakeLists.txt): the first file of the executable, so
// that in a unity batch the module is defined before any test file includes Boost.Test.
#define BOOST_TEST_MODULE RAPTOR
#include <boost/test/unit_test.hpp>
