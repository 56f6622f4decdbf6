#include "DataPaths.h"

#include <cstdlib>
#include <filesystem>

namespace RAPTOR {

namespace {

std::string& robots_override() {
    static std::string folder;
    return folder;
}

}  // namespace

std::string robots_directory() {
    const char* env = std::getenv("RAPTOR_ROBOTS_DIR");
    if (env != nullptr && env[0] != '\0') {
        return env;
    }
    if (!robots_override().empty()) {
        return robots_override();
    }
    std::error_code error;
    if (std::filesystem::is_directory(RAPTOR_SOURCE_ROBOTS_DIR, error)) {
        return RAPTOR_SOURCE_ROBOTS_DIR;
    }
    return RAPTOR_INSTALLED_ROBOTS_DIR;
}

void set_robots_directory(const std::string& folder) {
    robots_override() = folder;
}

const char* version() {
    return RAPTOR_VERSION_STRING;
}

}  // namespace RAPTOR
