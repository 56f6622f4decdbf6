#ifndef RAPTOR_MESH_FILES_H
#define RAPTOR_MESH_FILES_H

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace RAPTOR {

/// The file a URDF mesh URI names: "package://NAME/rest" in each of package_dirs, then each
/// folder of ROS_PACKAGE_PATH (each as a folder that holds NAME, or as NAME itself), then the
/// folders above the URDF (a description package usually holds its urdf/ and meshes/ side by
/// side); "file:///abs/path"; a plain path, relative to the URDF's folder. Returns "" when no
/// such file exists, with the places tried in *tried.
std::string resolve_mesh_uri(const std::string& uri, const std::string& urdf_path,
                             const std::vector<std::string>& package_dirs,
                             std::string* tried = nullptr);

/// The triangles of a binary or ASCII STL file, scaled per axis: 9 floats per triangle
/// (three vertices). Throws RaptorError naming the file for a file that cannot be read, is
/// truncated, or is neither format.
std::vector<float> read_stl(const std::string& path,
                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace RAPTOR

#endif
