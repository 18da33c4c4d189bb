#include "viewer/scene_json.hpp"

#include <cstdint>

namespace nspg::viewer {
namespace {

/// [step][i] placements as float32 [x y z qx qy qz qw] per placement, base64.
std::string placementsBase64(const std::vector<std::vector<Eigen::Isometry3d>>& steps) {
  std::vector<float> f;
  for (const auto& step : steps)
    for (const auto& T : step) {
      const Eigen::Quaterniond q(T.linear());
      for (int a = 0; a < 3; ++a) f.push_back(static_cast<float>(T.translation()[a]));
      for (int a = 0; a < 4; ++a) f.push_back(static_cast<float>(q.coeffs()[a]));
    }
  return base64(f);
}

}  // namespace

std::string base64(const void* data, std::size_t n) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve(4 * ((n + 2) / 3));
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t v = (std::uint32_t(b[i]) << 16) |
                            (i + 1 < n ? std::uint32_t(b[i + 1]) << 8 : 0u) |
                            (i + 2 < n ? std::uint32_t(b[i + 2]) : 0u);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < n ? kAlphabet[v & 63] : '=';
  }
  return out;
}

json::Json placementsJson(const RobotScene& scene) {
  std::vector<float> com;
  for (const auto& c : scene.com)
    for (int a = 0; a < 3; ++a) com.push_back(static_cast<float>(c[a]));
  return {{"count", scene.steps.size()},
          {"visual", placementsBase64(scene.visual_placements)},
          {"collision", placementsBase64(scene.collision_placements)},
          {"frames", placementsBase64(scene.frame_placements)},
          {"com", base64(com)}};
}

}  // namespace nspg::viewer
