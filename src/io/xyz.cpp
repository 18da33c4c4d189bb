// XYZ text point clouds: the first three numbers of a line, separated by spaces, tabs or
// commas; '#' starts a comment; blank lines skipped.

#include "io/point_cloud_source.hpp"

namespace nspg::io::cloud {

std::vector<Eigen::Vector3d> readXyz(Source& src) {
  std::vector<Eigen::Vector3d> out;
  std::string line;
  while (src.line(line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char& c : line)
      if (c == ',' || c == ';') c = ' ';
    const auto t = split(line);
    if (t.empty()) continue;
    if (t.size() < 3)
      src.failLine("expected three numbers x y z, found " + std::to_string(t.size()) + " value" +
                   (t.size() == 1 ? "" : "s"));
    double xyz[3];
    for (int c = 0; c < 3; ++c)
      if (!parseNumber(t[static_cast<std::size_t>(c)], xyz[c]))
        src.failLine("'" + t[static_cast<std::size_t>(c)] + "' is not a number");
    addPoint(out, xyz[0], xyz[1], xyz[2], [&] { src.failLine("infinite coordinate"); });
  }
  return out;
}

}  // namespace nspg::io::cloud
