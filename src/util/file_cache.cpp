#include "util/file_cache.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

#include "util/hash.hpp"

namespace fs = std::filesystem;

namespace nspg {
namespace {

constexpr const char* kMagic = "nspg-cache 1";

const char* byteOrder() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first ? "le" : "be";
}

std::string headerLine(const std::string& payload) {
  Fnv1a h;
  h.add(payload);
  return std::string(kMagic) + " " + byteOrder() + " " + std::to_string(payload.size()) + " " +
         h.hex() + "\n";
}

/// One warning per folder and process: a cache that can't be written only costs time.
void warnOnce(const std::string& dir, const std::string& why) {
  static std::mutex mutex;
  static std::set<std::string> warned;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!warned.insert(dir).second) return;
  std::cerr << "nspg: warning: cache folder " << dir << ": " << why
            << "; going on without caching (set NSPG_CACHE_DIR to a writable folder)\n";
}

bool writeAll(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

std::string defaultCacheDir() {
  if (const char* d = std::getenv("NSPG_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/nspg";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/nspg";
  return {};
}

std::optional<std::string> FileCache::read(const std::string& name) const {
  if (!enabled()) return std::nullopt;
  std::ifstream in(path(name), std::ios::binary);
  if (!in) return std::nullopt;
  std::string header;
  if (!std::getline(in, header) || header.size() > 200) return std::nullopt;
  std::istringstream fields(header);
  std::string magic, version, order, checksum;
  std::size_t size = 0;
  if (!(fields >> magic >> version >> order >> size >> checksum) ||
      magic + " " + version != kMagic || order != byteOrder())
    return std::nullopt;
  std::error_code ec;
  const auto file_size = fs::file_size(path(name), ec);
  if (ec || file_size != header.size() + 1 + size) return std::nullopt;  // truncated, or longer
  std::string payload(size, '\0');
  if (!in.read(payload.data(), static_cast<std::streamsize>(size))) return std::nullopt;
  if (headerLine(payload) != header + "\n") return std::nullopt;  // checksum
  return payload;
}

bool FileCache::write(const std::string& name, const std::string& payload) const {
  if (!enabled()) return false;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    warnOnce(dir_, "cannot be created (" + ec.message() + ")");
    return false;
  }
  std::string tmp = path(name) + ".tmp.XXXXXX";
  std::vector<char> templ(tmp.begin(), tmp.end());
  templ.push_back('\0');
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) {
    warnOnce(dir_, std::string("cannot be written (") + std::strerror(errno) + ")");
    return false;
  }
  tmp = templ.data();
  ::fchmod(fd, 0644);
  const bool written = writeAll(fd, headerLine(payload)) && writeAll(fd, payload);
  const bool closed = ::close(fd) == 0;
  if (!written || !closed || std::rename(tmp.c_str(), path(name).c_str()) != 0) {
    warnOnce(dir_, std::string("cannot be written (") + std::strerror(errno) + ")");
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace nspg
