#ifndef RAPTOR_MESH_FILES_H
#define RAPTOR_MESH_FILES_H

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace RAPTOR {

/// The file a URDF mesh URI names: "package://NAME/rest" in each of package_dirs, then each
/// folder of ROS_PACKAGE_PATH (each as a folder that holds NAME, or as NAME itself), then the
/// folders above the URDF (a description package usually holds its urdf/ and meshes/ side by
/// side), then NAME/rest in the URDF's folder and each folder above it; "file:///abs/path"; a
/// plain path, relative to the URDF's folder. Returns "" when no
/// such file exists, with the places tried in *tried.
std::string resolve_mesh_uri(const std::string& uri, const std::string& urdf_path,
                             const std::vector<std::string>& package_dirs,
                             std::string* tried = nullptr);

/// The triangles of a binary or ASCII STL file, scaled per axis: 9 floats per triangle
/// (three vertices). Throws RaptorError naming the file for a file that cannot be read, is
/// truncated, or is neither format.
std::vector<float> read_stl(const std::string& path,
                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// The triangles of a Wavefront OBJ file ("v x y z" vertices, "f a b c ..." faces with the
/// a, a/t, a/t/n and a//n forms and negative, relative indices; polygons fanned into
/// triangles), scaled per axis, in read_stl's layout. Throws RaptorError naming the file and the
/// line for a face that names a vertex that does not exist, an unreadable vertex, or no faces.
std::vector<float> read_obj(const std::string& path,
                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// read_stl or read_obj by the file's extension (.stl, .obj in any case); RaptorError naming the
/// file for any other.
std::vector<float> read_mesh(const std::string& path,
                             const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// Whether read_mesh reads this file (its extension).
bool is_readable_mesh(const std::string& path);

}  // namespace RAPTOR

#endif
