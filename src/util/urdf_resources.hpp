#pragma once
// Private: reading a URDF with urdfdom (its messages captured for our errors) and
// resolving the mesh URIs it names.

#include <memory>
#include <string>
#include <vector>

namespace urdf {
class ModelInterface;
}

namespace nspg {

/// Parses a URDF file; throws nspg::Error naming the file and urdfdom's complaint.
std::shared_ptr<urdf::ModelInterface> readUrdf(const std::string& path);

/// Resolves a mesh URI as Pinocchio does: `package://P/rest` as DIR/P/rest for each package
/// directory in turn, `file://ABS` and absolute paths as they are, relative paths against
/// the URDF's folder. Returns the empty string when nothing exists; `tried` receives every
/// path looked at.
std::string resolveMeshUri(const std::string& uri, const std::string& urdf_dir,
                           const std::vector<std::string>& package_dirs,
                           std::vector<std::string>* tried = nullptr);

struct CollisionMesh {
  std::string link;
  std::string uri;
  std::string path;  ///< resolved
};

/// Every collision mesh of the URDF, resolved; throws nspg::Error naming the URDF, the link,
/// the URI and every path tried when one can't be found.
std::vector<CollisionMesh> resolveCollisionMeshes(const urdf::ModelInterface& urdf,
                                                  const std::string& urdf_path,
                                                  const std::vector<std::string>& package_dirs);

}  // namespace nspg
