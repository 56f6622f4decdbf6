#include "MeshFiles.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "RaptorError.h"

namespace RAPTOR {

namespace {

namespace fs = std::filesystem;

bool is_file(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

std::vector<std::string> split_paths(const char* list) {
    std::vector<std::string> out;
    if (list == nullptr) {
        return out;
    }
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ':')) {
        if (!item.empty()) {
            out.push_back(item);
        }
    }
    return out;
}

}  // namespace

std::string resolve_mesh_uri(const std::string& uri, const std::string& urdf_path,
                             const std::vector<std::string>& package_dirs, std::string* tried) {
    std::vector<fs::path> candidates;
    const fs::path urdf_dir = fs::path(urdf_path).parent_path();
    const std::string package = "package://", file = "file://";
    if (uri.rfind(package, 0) == 0) {
        const std::string rest = uri.substr(package.size());
        const size_t slash = rest.find('/');
        const std::string name = rest.substr(0, slash);
        const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
        std::vector<std::string> roots = package_dirs;
        for (const std::string& r : split_paths(std::getenv("ROS_PACKAGE_PATH"))) {
            roots.push_back(r);
        }
        for (const std::string& root : roots) {
            candidates.push_back(fs::path(root) / name / inside);
            if (fs::path(root).filename() == name) {
                candidates.push_back(fs::path(root) / inside);
            }
        }
        for (fs::path up = urdf_dir; !up.empty() && up != up.parent_path(); up = up.parent_path()) {
            if (up.filename() == name) {
                candidates.push_back(up / inside);
                break;
            }
        }
        // The URDF's folder and those above it as package roots (a folder NAME beside the URDF:
        // MotionBenchMaker's "package://meshes/collision/link1.obj").
        for (fs::path up = urdf_dir; !up.empty() && up != up.parent_path(); up = up.parent_path()) {
            candidates.push_back(up / name / inside);
        }
    } else if (uri.rfind(file, 0) == 0) {
        candidates.push_back(fs::path(uri.substr(file.size())));
    } else {
        candidates.push_back(fs::path(uri).is_absolute() ? fs::path(uri) : urdf_dir / uri);
    }
    std::string list;
    for (const fs::path& c : candidates) {
        if (is_file(c)) {
            return c.string();
        }
        list += (list.empty() ? "" : ", ") + c.string();
    }
    if (tried != nullptr) {
        *tried = list.empty() ? "no package folder given" : list;
    }
    return "";
}

std::vector<float> read_stl(const std::string& path, const Eigen::Vector3d& scale) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw RaptorError(path + ": cannot be opened for reading");
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<float> out;
    auto push = [&](double x, double y, double z) {
        out.push_back(static_cast<float>(x * scale.x()));
        out.push_back(static_cast<float>(y * scale.y()));
        out.push_back(static_cast<float>(z * scale.z()));
    };
    // Binary: 80-byte header, uint32 count, 50 bytes per triangle (normal, 3 vertices, 2 bytes).
    if (bytes.size() >= 84) {
        uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, 4);
        if (bytes.size() == 84 + 50ull * count) {
            out.reserve(9ull * count);
            for (uint32_t k = 0; k < count; k++) {
                const char* tri = bytes.data() + 84 + 50ull * k + 12;
                for (int v = 0; v < 3; v++) {
                    float xyz[3];
                    std::memcpy(xyz, tri + 12 * v, 12);
                    push(xyz[0], xyz[1], xyz[2]);
                }
            }
            return out;
        }
    }
    // ASCII: "solid ... facet normal ... outer loop vertex x y z (x3) endloop endfacet ...".
    std::istringstream text(bytes);
    std::string word;
    if (!(text >> word) || word != "solid") {
        throw RaptorError(path +
                          ": neither a binary STL (size does not match its triangle "
                          "count) nor an ASCII STL (does not start with 'solid')");
    }
    int vertices = 0;
    while (text >> word) {
        if (word == "vertex") {
            double x, y, z;
            if (!(text >> x >> y >> z)) {
                throw RaptorError(path + ": ASCII STL vertex " + std::to_string(vertices) +
                                  " has no three numbers");
            }
            push(x, y, z);
            vertices++;
        }
    }
    if (vertices == 0 || vertices % 3 != 0) {
        throw RaptorError(path + ": ASCII STL with " + std::to_string(vertices) +
                          " vertices, expected a positive multiple of 3");
    }
    return out;
}

std::vector<float> read_obj(const std::string& path, const Eigen::Vector3d& scale) {
    std::ifstream in(path);
    if (!in) {
        throw RaptorError(path + ": cannot be opened for reading");
    }
    std::vector<Eigen::Vector3d> vertices;
    std::vector<float> out;
    std::string line;
    int line_number = 0;
    while (std::getline(in, line)) {
        line_number++;
        std::istringstream words(line);
        std::string kind;
        if (!(words >> kind)) {
            continue;
        }
        const std::string where = path + ":" + std::to_string(line_number);
        if (kind == "v") {
            double x, y, z;
            if (!(words >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) ||
                !std::isfinite(z)) {
                throw RaptorError(where + ": a vertex needs three finite numbers");
            }
            vertices.emplace_back(x * scale.x(), y * scale.y(), z * scale.z());
        } else if (kind == "f") {
            std::vector<int> corners;
            std::string corner;
            while (words >> corner) {
                long index = 0;
                try {
                    index = std::stol(corner.substr(0, corner.find('/')));
                } catch (const std::exception&) {
                    throw RaptorError(where + ": face corner '" + corner + "' is not an index");
                }
                // 1-based; negative indices count back from the last vertex read.
                const long resolved =
                    index < 0 ? static_cast<long>(vertices.size()) + index : index - 1;
                if (index == 0 || resolved < 0 || resolved >= static_cast<long>(vertices.size())) {
                    throw RaptorError(where + ": face corner " + std::to_string(index) +
                                      " names no vertex (" + std::to_string(vertices.size()) +
                                      " read so far)");
                }
                corners.push_back(static_cast<int>(resolved));
            }
            for (size_t k = 2; k < corners.size(); k++) {
                for (int c : {corners[0], corners[k - 1], corners[k]}) {
                    for (int a = 0; a < 3; a++) {
                        out.push_back(static_cast<float>(vertices[c](a)));
                    }
                }
            }
        }
    }
    if (out.empty()) {
        throw RaptorError(path + ": no triangles (no 'f' line with three or more vertices)");
    }
    return out;
}

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext;
}

}  // namespace

bool is_readable_mesh(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".stl" || ext == ".obj";
}

std::vector<float> read_mesh(const std::string& path, const Eigen::Vector3d& scale) {
    const std::string ext = lower_extension(path);
    if (ext == ".stl") {
        return read_stl(path, scale);
    }
    if (ext == ".obj") {
        return read_obj(path, scale);
    }
    throw RaptorError(path + ": not a mesh format RAPTOR reads (STL and OBJ)");
}

}  // namespace RAPTOR
