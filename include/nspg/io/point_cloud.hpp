#pragma once
/// \file io/point_cloud.hpp
/// Point-cloud files (a scan of the robot's surroundings): PLY, PCD and XYZ text.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"

namespace nspg {

/// Reads a point cloud, by extension: .ply (ascii, binary little / big endian; x y z float
/// or double vertex properties, other properties and elements skipped by their types), .pcd
/// (v0.7, DATA ascii or binary; x y z fields float32 or float64, other fields skipped;
/// binary_compressed is refused) or .xyz / .txt / .pts (x y z text: the first three numbers
/// of a line, separated by spaces, tabs or commas; '#' starts a comment; blank lines skipped).
/// Points with a NaN coordinate are skipped (PCD marks invalid returns so); an infinite one
/// is an error. Throws nspg::Error naming the file and the problem (and the line, for text).
std::vector<Eigen::Vector3d> readPointCloud(const std::string& path);

/// The obstacle with its `points` read from its `file` (a point-cloud obstacle whose points
/// are not given yet; any other obstacle as it is). Errors name the obstacle and the file.
Obstacle withPointCloud(Obstacle obstacle);

/// An environment of the obstacles, point clouds read from their files; every error begins
/// "WHERE, obstacle 'NAME': " (`where`: the file, and the key when there is one).
Environment loadEnvironment(const std::vector<Obstacle>& obstacles, const std::string& where);

}  // namespace nspg
