#pragma once
// Private: the URDF's <visual> geometry, read without Pinocchio's geometry parser so that a
// mesh that can't be found is reported instead of aborting the load.

#include <Eigen/Geometry>
#include <vector>

#include "nspg/robot/robot_model.hpp"
#include "nspg/viewer/scene_export.hpp"
#include "util/file_cache.hpp"

namespace nspg::viewer {

/// A visual geometry and where it hangs: `origin` is its placement in the frame `frame_id`
/// (the link's Pinocchio BODY frame).
struct VisualGeometry {
  SceneGeometry geometry;
  /// A loaded mesh's content key (a hash of its file's bytes and the scale); "" otherwise.
  std::string mesh_key;
  int frame_id = 0;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

/// Every <visual> of every link, in Pinocchio's frame order and named as Pinocchio names
/// them (`LINK_i`, i counting the link's visuals from 0). Meshes are loaded with Coal's
/// loader, scale applied; one that can't be found or read becomes a placeholder box and is
/// appended to `missing`. A mesh is read from `cache` when it holds the same file's triangles
/// (entries "visual-mesh-KEY.bin"), and stored there after loading otherwise.
std::vector<VisualGeometry> loadVisualGeometry(const RobotModel& robot,
                                               std::vector<MissingMesh>& missing,
                                               const FileCache& cache);

/// A mesh's vertices and triangles as a cache payload (floats as their raw bytes).
std::string encodeMesh(const Shape& mesh);
/// The mesh encodeMesh wrote; false when the bytes are not a consistent mesh.
bool decodeMesh(const std::string& bytes, Shape& mesh);

}  // namespace nspg::viewer
