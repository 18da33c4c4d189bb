#pragma once
// Private to io/: what the point-cloud readers share: the file in memory (read by lines or by
// bytes), numbers and counts parsed strictly, binary scalars in either byte order, and the
// readers of each format (ply.cpp, pcd.cpp, xyz.cpp). Header counts are checked against the
// file's size before anything is reserved: a binary body must hold exactly the bytes they
// need, an ascii one at least a byte a value.

#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "nspg/core/error.hpp"

namespace nspg::io::cloud {

inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

/// A parsed decimal number (strtod syntax, "nan" and "inf" included), or false.
inline bool parseNumber(const std::string& token, double& value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && errno != ERANGE;
}

inline bool parseCount(const std::string& token, std::size_t& value) {
  if (token.empty() ||
      !std::all_of(token.begin(), token.end(), [](unsigned char c) { return std::isdigit(c); }))
    return false;
  errno = 0;
  const unsigned long long v = std::strtoull(token.c_str(), nullptr, 10);
  if (errno == ERANGE) return false;
  value = static_cast<std::size_t>(v);
  return true;
}

/// Whether `count` items of at least `per_item` bytes each fit in `bytes` (no overflow).
inline bool fits(std::size_t count, std::size_t per_item, std::size_t bytes) {
  return per_item == 0 || count <= bytes / per_item;
}

/// The whole file in memory, read by lines (header, text formats) or by bytes (binary body).
class Source {
 public:
  explicit Source(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open the point-cloud file");
    std::ostringstream ss;
    ss << in.rdbuf();
    data_ = ss.str();
  }

  /// Next line without its end-of-line characters; false at the end of the file.
  bool line(std::string& out) {
    if (pos_ >= data_.size()) return false;
    const std::size_t end = data_.find('\n', pos_);
    const std::size_t stop = end == std::string::npos ? data_.size() : end;
    out.assign(data_, pos_, stop - pos_);
    if (!out.empty() && out.back() == '\r') out.pop_back();
    pos_ = end == std::string::npos ? data_.size() : end + 1;
    ++line_;
    return true;
  }

  int lineNumber() const { return line_; }
  std::size_t offset() const { return pos_; }
  std::size_t size() const { return data_.size(); }
  const char* bytes(std::size_t at) const { return data_.data() + at; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& what) const { throw Error(path_ + ": " + what); }
  [[noreturn]] void failLine(const std::string& what) const {
    throw Error(path_ + ":" + std::to_string(line_) + ": " + what);
  }

 private:
  std::string path_;
  std::string data_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

/// Appends p unless a coordinate is NaN; an infinite coordinate is an error (`fail`).
template <class Fail>
void addPoint(std::vector<Eigen::Vector3d>& out, double x, double y, double z, Fail&& fail) {
  if (std::isnan(x) || std::isnan(y) || std::isnan(z)) return;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) fail();
  out.emplace_back(x, y, z);
}

// ---------------------------------------------------------------------------------------
// Binary scalars

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

inline std::size_t scalarSize(Scalar s) {
  switch (s) {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 0;
}

inline bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

/// The scalar at `p` (file byte order `little`) as a double.
inline double readScalar(const char* p, Scalar s, bool little) {
  unsigned char b[8];
  const std::size_t n = scalarSize(s);
  std::memcpy(b, p, n);
  if (little != hostIsLittleEndian()) std::reverse(b, b + n);
  switch (s) {
    case Scalar::Int8: {
      std::int8_t v;
      std::memcpy(&v, b, 1);
      return v;
    }
    case Scalar::UInt8:
      return b[0];
    case Scalar::Int16: {
      std::int16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case Scalar::UInt16: {
      std::uint16_t v;
      std::memcpy(&v, b, 2);
      return v;
    }
    case Scalar::Int32: {
      std::int32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Scalar::UInt32: {
      std::uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Scalar::Float32: {
      float v;
      std::memcpy(&v, b, 4);
      return v;
    }
    case Scalar::Float64: {
      double v;
      std::memcpy(&v, b, 8);
      return v;
    }
  }
  return 0;
}

/// Each format's points (NaN points skipped); throw nspg::Error naming the file (and line).
std::vector<Eigen::Vector3d> readPly(Source& src);
std::vector<Eigen::Vector3d> readPcd(Source& src);
std::vector<Eigen::Vector3d> readXyz(Source& src);

}  // namespace nspg::io::cloud
