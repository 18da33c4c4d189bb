#pragma once
// Private: the cache folder of what depends only on a robot's files (self-collision matrix,
// convex hulls, simplified visual meshes). Entries are named by a content hash; each file is
// a header line ("nspg-cache 1 <byte order> <payload size> <FNV-1a of the payload>") and the
// payload, written to a unique temporary file in the folder and renamed into place, so that
// a reader sees either no entry or a whole one, even with several processes filling the
// cache at once. An entry that fails the header's checks is ignored (and rewritten).

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>

namespace nspg {

/// $NSPG_CACHE_DIR, else $XDG_CACHE_HOME/nspg, else $HOME/.cache/nspg; "" when none is set.
std::string defaultCacheDir();

class FileCache {
 public:
  /// A cache in `dir` (created on the first write); "" is no cache at all.
  explicit FileCache(std::string dir) : dir_(std::move(dir)) {}

  const std::string& dir() const { return dir_; }
  bool enabled() const { return !dir_.empty(); }
  /// The file of entry `name` (a file name, e.g. "hull-0123456789abcdef.bin").
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  /// The payload of entry `name`, or nothing when it is absent or not a whole, valid entry.
  std::optional<std::string> read(const std::string& name) const;

  /// Stores entry `name` (replacing it). False when the folder can't be created or written:
  /// then the first such failure for this folder in the process prints one warning on stderr.
  bool write(const std::string& name, const std::string& payload) const;

 private:
  std::string dir_;
};

/// Fixed-size values appended in the machine's byte order (the header records it).
class PayloadWriter {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <typename T>
  void putArray(const T* v, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (n > 0) out_.append(reinterpret_cast<const char*>(v), n * sizeof(T));
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

/// Reads what PayloadWriter wrote; every read past the end fails (and so do all after it).
class PayloadReader {
 public:
  /// `bytes` is referenced, not copied: it must outlive the reader (a temporary is refused).
  explicit PayloadReader(const std::string& bytes) : data_(bytes) {}
  explicit PayloadReader(std::string&&) = delete;
  template <typename T>
  bool get(T& v) {
    return getArray(&v, 1);
  }
  template <typename T>
  bool getArray(T* v, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (!ok_ || n > (data_.size() - pos_) / sizeof(T)) return ok_ = false;
    if (n == 0) return true;  // v may be null (an empty vector's data())
    std::memcpy(static_cast<void*>(v), data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return true;
  }
  /// Bytes left unread.
  std::size_t remaining() const { return data_.size() - pos_; }
  /// All reads succeeded and the payload was read to its end.
  bool done() const { return ok_ && pos_ == data_.size(); }

 private:
  const std::string& data_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace nspg
