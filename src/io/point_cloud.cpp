// Point-cloud files by extension: PLY, PCD v0.7, XYZ text. Points with a NaN coordinate are
// skipped (PCD marks invalid returns that way); an infinite coordinate is an error.

#include "nspg/io/point_cloud.hpp"

#include <filesystem>
#include <system_error>

#include "io/point_cloud_source.hpp"
#include "nspg/core/error.hpp"

namespace nspg {

std::vector<Eigen::Vector3d> readPointCloud(const std::string& path) {
  const std::string ext = io::cloud::lower(std::filesystem::path(path).extension().string());
  if (ext != ".ply" && ext != ".pcd" && ext != ".xyz" && ext != ".txt" && ext != ".pts")
    throw Error(path + ": unknown point-cloud extension '" + ext +
                "' (.ply, .pcd, or .xyz/.txt/.pts for x y z text)");
  io::cloud::Source src(path);
  if (ext == ".ply") return io::cloud::readPly(src);
  if (ext == ".pcd") return io::cloud::readPcd(src);
  return io::cloud::readXyz(src);
}

Obstacle withPointCloud(Obstacle o) {
  if (o.type != ObstacleType::PointCloud || !o.points.empty()) return o;
  if (o.file.empty()) throw Error(describeObstacle(o) + ": no file given");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.file, ec))
    throw Error(describeObstacle(o) + ": file '" + o.file + "' not found");
  o.points = readPointCloud(o.file);
  if (o.points.empty())
    throw Error(o.file + ": the point cloud of " + describeObstacle(o) + " has no points");
  return o;
}

Environment loadEnvironment(const std::vector<Obstacle>& obstacles, const std::string& where) {
  Environment env;
  for (const auto& o : obstacles) {
    try {
      env.add(withPointCloud(o));
    } catch (const Error& e) {
      throw Error(where + ", obstacle '" + o.name + "': " + e.what());
    }
  }
  return env;
}

}  // namespace nspg
