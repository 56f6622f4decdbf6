#include "AllowedCollisions.h"

namespace RAPTOR {

namespace {

std::pair<std::string, std::string> ordered_names(const std::string& a, const std::string& b) {
    return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

}  // namespace

void AllowedCollisions::allow(const std::string& a, const std::string& b) {
    pairs_.insert(ordered_names(a, b));
}

void AllowedCollisions::allow_everything(const std::string& name) {
    everything_.insert(name);
}

bool AllowedCollisions::allowed(const std::string& a, const std::string& b) const {
    return everything_.count(a) > 0 || everything_.count(b) > 0 ||
           pairs_.count(ordered_names(a, b)) > 0;
}

void AllowedCollisions::merge(const AllowedCollisions& other) {
    pairs_.insert(other.pairs_.begin(), other.pairs_.end());
    everything_.insert(other.everything_.begin(), other.everything_.end());
}

}  // namespace RAPTOR
