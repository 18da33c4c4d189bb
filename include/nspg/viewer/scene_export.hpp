#pragma once
/// \file viewer/scene_export.hpp
/// What a browser viewer needs to draw a robot through a sequence of postures with no URDF
/// parser and no kinematics of its own: the robot's visual meshes (from the URDF's <visual>
/// elements), the collision geometry the checker uses (convex hulls and primitive shapes), the
/// obstacles, and, at every step of the sequence (each posture and interpolated steps between
/// consecutive ones), the world placement of every geometry, of chosen frames and the CoM.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"

namespace nspg::viewer {

enum class ShapeType { Mesh, ConvexHull, Box, Cylinder, Sphere, Capsule };

/// A shape in its geometry frame.
struct Shape {
  ShapeType type = ShapeType::Box;
  /// x y z per vertex: a mesh's vertices, or the vertices of a convex hull (whose faces are
  /// the hull's, for the viewer to rebuild).
  std::vector<float> vertices;
  std::vector<std::uint32_t> triangles;  ///< a mesh's triangles, 3 vertex indices each
  /// Box: full edge lengths; cylinder and capsule: (radius, radius, length along z); sphere:
  /// (radius, radius, radius). Unused for meshes and hulls.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

/// One geometry object of the robot, attached to a link.
struct SceneGeometry {
  std::string name;  ///< unique among the visual (or collision) geometries: Pinocchio's name
  std::string link;
  Shape shape;
  Eigen::Vector4d color = Eigen::Vector4d(0.75, 0.75, 0.78, 1.0);  ///< RGBA in [0, 1]
  std::string uri;       ///< the mesh URI as the URDF writes it; "" for a primitive shape
  bool missing = false;  ///< the visual mesh file was not found: `shape` is a placeholder box
};

/// A visual mesh the URDF names that could not be found.
struct MissingMesh {
  std::string link;
  std::string uri;
  std::vector<std::string> tried;  ///< every path looked at
};

/// One posture of the sequence; `connected`: the viewer interpolates into it from the
/// previous keyframe (false for the first one and where a new repetition starts).
struct SceneKeyframe {
  Eigen::VectorXd q;
  bool connected = true;
};

struct SceneOptions {
  /// Steps from a keyframe to the next connected one (the keyframe itself included).
  int substeps = 8;
  /// Budget of visual triangles over all meshes; larger meshes are simplified to fit.
  std::size_t max_triangles = 300000;
  /// Frames whose world placements are recorded at every step (e.g. the contact frames).
  std::vector<std::string> frames;
};

/// A step of the timeline: q = q_k ⊕ t (q_{k+1} ⊖ q_k), k = keyframe, t in [0, 1).
struct SceneStep {
  int keyframe = 0;
  double t = 0.0;
};

struct RobotScene {
  std::vector<SceneGeometry> visual;
  std::vector<SceneGeometry> collision;  ///< the checker's shapes, in the model's order
  std::vector<MissingMesh> missing_meshes;
  std::vector<std::string> frames;  ///< SceneOptions::frames
  std::vector<SceneStep> steps;
  std::vector<int> keyframe_steps;  ///< index in `steps` of each keyframe
  /// [step][geometry or frame]: world placements.
  std::vector<std::vector<Eigen::Isometry3d>> visual_placements;
  std::vector<std::vector<Eigen::Isometry3d>> collision_placements;
  std::vector<std::vector<Eigen::Isometry3d>> frame_placements;
  std::vector<Eigen::Vector3d> com;         ///< [step]
  std::size_t visual_triangles_loaded = 0;  ///< in the mesh files
  std::size_t visual_triangles = 0;         ///< after simplification
};

/// The robot's geometry and its placements along the keyframes. A visual mesh that can't be
/// found or read is not an error: its geometry gets a placeholder box and is listed in
/// `missing_meshes`. Throws nspg::Error for a keyframe of the wrong size or an unknown frame.
RobotScene exportRobotScene(const Robot& robot, const std::vector<SceneKeyframe>& keyframes,
                            const SceneOptions& options = {});

/// One obstacle of the environment, ready to draw.
struct SceneObstacle {
  std::string name;
  ObstacleType type = ObstacleType::Box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< as Obstacle::pose
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< box: full edge lengths
  Shape mesh;                    ///< mesh obstacle: its triangles in its frame, scale applied
  std::vector<float> points;     ///< point cloud: world points, x y z each, evenly thinned out
  std::size_t total_points = 0;  ///< point cloud: points in the cloud before thinning
};

/// The environment's obstacles; a point cloud keeps at most `max_points` of its points.
std::vector<SceneObstacle> exportEnvironmentScene(const Environment& env,
                                                  std::size_t max_points = 200000);

const char* toString(ShapeType type);

}  // namespace nspg::viewer
