#ifndef RAPTOR_ALLOWED_COLLISIONS_H
#define RAPTOR_ALLOWED_COLLISIONS_H

#include <set>
#include <string>
#include <utility>

namespace RAPTOR {

/// Pairs of names that are never checked against each other: robot links against robot links
/// (an SRDF's <disable_collisions>, a scene's allowed collision matrix) and robot links against
/// obstacles (a scene's matrix may name objects). Unordered: allow(a, b) also allows (b, a).
/// A robot sphere is named by its frame (CollisionSphere::frame, a link name for the spheres of
/// collision_spheres_from_urdf), an obstacle by its name.
class AllowedCollisions {
  public:
    void allow(const std::string& a, const std::string& b);
    /// A name never checked against anything (MoveIt's default entries).
    void allow_everything(const std::string& name);
    bool allowed(const std::string& a, const std::string& b) const;
    /// Adds every pair (and every allow_everything name) of other.
    void merge(const AllowedCollisions& other);
    /// The number of pairs (allow_everything names not counted).
    int size() const { return static_cast<int>(pairs_.size()); }
    bool empty() const { return pairs_.empty() && everything_.empty(); }
    /// The pairs, each as (smaller name, larger name).
    const std::set<std::pair<std::string, std::string>>& pairs() const { return pairs_; }

    const std::set<std::string>& allowed_everything() const { return everything_; }

  private:
    std::set<std::pair<std::string, std::string>> pairs_;
    std::set<std::string> everything_;
};

}  // namespace RAPTOR

#endif
