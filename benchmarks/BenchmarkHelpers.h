// Small helpers the benchmark programs (and the tests that reuse their problems) share.
#ifndef RAPTOR_BENCHMARKS_BENCHMARK_HELPERS_H
#define RAPTOR_BENCHMARKS_BENCHMARK_HELPERS_H

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Model.h"

namespace RAPTOR {
namespace bench {

/// The project's Kinova Gen3, loaded once.
inline std::shared_ptr<const Model> kinova() {
    static const auto model = std::make_shared<const Model>(
        Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf"));
    return model;
}

/// "a,b,c" -> {"a", "b", "c"}.
inline std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ',')) {
        out.push_back(item);
    }
    return out;
}

}  // namespace bench
}  // namespace RAPTOR

#endif
