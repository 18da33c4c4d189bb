#pragma once
// 64-bit FNV-1a, for cache keys.

#include <cstdint>
#include <string>

namespace nspg {

class Fnv1a {
 public:
  void add(const void* data, std::size_t size);
  void add(const std::string& s) { add(s.data(), s.size()); }
  /// Adds a file's bytes; returns false when it can't be read.
  bool addFile(const std::string& path);
  std::uint64_t value() const { return h_; }
  std::string hex() const;

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace nspg
