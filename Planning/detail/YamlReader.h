// Internal (not installed): the checked YAML reads that the planner's task files and the MoveIt
// scene and request readers share. Every failure is a RaptorError "FILE: FIELD: REASON".
#ifndef RAPTOR_PLANNING_DETAIL_YAML_READER_H
#define RAPTOR_PLANNING_DETAIL_YAML_READER_H

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "RaptorError.h"
#include "Spatial.h"
#include "Utils.h"

namespace RAPTOR {
namespace detail {

class Reader {
  public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    const std::string& file() const { return file_; }

    [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
        throw RaptorError(file_ + ": " + field + ": " + reason);
    }

    YAML::Node required(const YAML::Node& node, const std::string& key,
                        const std::string& field) const {
        if (!node.IsMap()) {
            const size_t dot = field.rfind('.');
            fail(dot == std::string::npos ? "top level" : field.substr(0, dot),
                 "expected a map (with " + key + ")");
        }
        if (!node[key]) {
            fail(field, "missing");
        }
        return node[key];
    }

    /// An optional map-valued entry: empty when absent, a RaptorError when not a map.
    YAML::Node section(const YAML::Node& node, const std::string& key,
                       const std::string& field) const {
        const YAML::Node value = node.IsMap() ? node[key] : YAML::Node();
        if (value && !value.IsMap()) {
            fail(field, "expected a map");
        }
        return value;
    }

    /// A whole number within [lo, hi] (checked before the conversion to int).
    int integer(const YAML::Node& node, const std::string& field, int lo, int hi) const {
        const double value = number(node, field);
        if (value != std::floor(value) || value < lo || value > hi) {
            fail(field, to_string(value) + ", expected a whole number in [" + std::to_string(lo) +
                            ", " + std::to_string(hi) + "]");
        }
        return static_cast<int>(value);
    }

    double number(const YAML::Node& node, const std::string& field,
                  bool allow_infinite = false) const {
        try {
            const std::optional<double> special = json_special(node);
            const double value = special ? *special : node.as<double>();
            if (std::isnan(value) || (!allow_infinite && std::isinf(value))) {
                fail(field, "not a finite number");
            }
            return value;
        } catch (const YAML::Exception&) {
            fail(field, "expected a number");
        }
    }

    /// A YAML sequence (any length), else a RaptorError "expected a list".
    const YAML::Node& list(const YAML::Node& node, const std::string& field) const {
        if (!node.IsSequence()) {
            fail(field, "expected a list");
        }
        return node;
    }

    VecX vector(const YAML::Node& node, const std::string& field, int size,
                bool allow_infinite = false) const {
        if (!node.IsSequence()) {
            fail(field, "expected a list of " + std::to_string(size) + " numbers");
        }
        if (static_cast<int>(node.size()) != size) {
            fail(field, "has " + std::to_string(node.size()) + " values, expected " +
                            std::to_string(size));
        }
        VecX out(size);
        for (int k = 0; k < size; k++) {
            out(k) = number(node[k], field + "[" + std::to_string(k) + "]", allow_infinite);
        }
        return out;
    }

    std::string text(const YAML::Node& node, const std::string& field) const {
        try {
            return node.as<std::string>();
        } catch (const YAML::Exception&) {
            fail(field, "expected a string");
        }
    }

    Eigen::Matrix3d rotation(const YAML::Node& node, const std::string& field) const {
        const VecX rpy = vector(node, field, 3);
        return rpy_to_rotation(rpy(0), rpy(1), rpy(2));
    }

  private:
    /// JSON writers (Python's json, JavaScript) spell YAML's .inf and .nan Infinity and NaN.
    static std::optional<double> json_special(const YAML::Node& node) {
        if (!node.IsScalar() || node.Tag() == "!") {  // "!": a quoted string
            return std::nullopt;
        }
        const std::string& text = node.Scalar();
        if (text == "Infinity" || text == "+Infinity") {
            return std::numeric_limits<double>::infinity();
        }
        if (text == "-Infinity") {
            return -std::numeric_limits<double>::infinity();
        }
        if (text == "NaN") {
            return std::numeric_limits<double>::quiet_NaN();
        }
        return std::nullopt;
    }

    std::string file_;
};

/// A ROS point or vector: [x, y, z] or {x:, y:, z:} (a key left out is 0, as in ROS messages).
inline Eigen::Vector3d ros_point(const Reader& read, const YAML::Node& node,
                                 const std::string& field) {
    if (!node.IsMap()) {
        return read.vector(node, field, 3);
    }
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    int k = 0;
    for (const char* key : {"x", "y", "z"}) {
        if (node[key]) {
            p(k) = read.number(node[key], field + "." + key);
        }
        k++;
    }
    return p;
}

/// A ROS quaternion [x, y, z, w] or {x:, y:, z:, w:} as a rotation matrix: its norm must be 1
/// (to 1e-3; it is then normalized), else a RaptorError naming the field and the values.
inline Eigen::Matrix3d ros_rotation(const Reader& read, const YAML::Node& node,
                                    const std::string& field) {
    Eigen::Vector4d xyzw;
    if (node.IsMap()) {
        int k = 0;
        for (const char* key : {"x", "y", "z", "w"}) {
            xyzw(k++) = read.number(read.required(node, key, field + "." + key), field + "." + key);
        }
    } else {
        xyzw = read.vector(node, field, 4);
    }
    const double norm = xyzw.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
        read.fail(field, "quaternion [x, y, z, w] = [" + to_string(xyzw(0)) + ", " +
                             to_string(xyzw(1)) + ", " + to_string(xyzw(2)) + ", " +
                             to_string(xyzw(3)) + "] has norm " + to_string(norm) + ", expected 1");
    }
    return Eigen::Quaterniond(xyzw(3), xyzw(0), xyzw(1), xyzw(2)).normalized().toRotationMatrix();
}

/// The YAML document of a file (text == nullptr) or of text, `source` naming it; a file that
/// does not open or text that does not parse is a RaptorError saying so.
inline YAML::Node load_yaml(const std::string* text, const std::string& source, const char* what) {
    try {
        return text != nullptr ? YAML::Load(*text) : YAML::LoadFile(source);
    } catch (const YAML::BadFile&) {
        throw RaptorError(source + ": cannot open the " + what);
    } catch (const YAML::Exception& e) {
        throw RaptorError(source + ": not valid YAML: " + e.what());
    }
}

}  // namespace detail
}  // namespace RAPTOR

#endif
