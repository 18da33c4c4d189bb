#include "nspg/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "nspg/core/error.hpp"

namespace fs = std::filesystem;

namespace nspg {
namespace {

/// A temporary file of a unique name in `dir` (mkstemp): its descriptor and its path.
int makeTemporary(const fs::path& dir, const std::string& stem, std::string& tmp_path) {
  std::string pattern = (dir / ("." + stem + ".XXXXXX")).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0) throw Error(dir.string() + ": cannot create a file: " + std::strerror(errno));
  tmp_path = buf.data();
  return fd;
}

}  // namespace

void writeFileAtomically(const std::string& path_text, const std::string& content, bool durable) {
  const fs::path path(path_text);
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::string tmp;
  const int fd = makeTemporary(dir, path.filename().string(), tmp);
  // mkstemp makes the file 0600; outputs are meant to be read by others as any file is.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      std::remove(tmp.c_str());
      throw Error(path_text + ": write failed: " + why);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if ((durable && ::fsync(fd) != 0) || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(path_text + ": write failed: " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(path_text + ": cannot replace the file: " + why);
  }
}

void checkWritableFolder(const std::string& dir_text) {
  const fs::path dir(dir_text);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir))
    throw Error(dir_text + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));
  std::string tmp;
  const int fd = makeTemporary(dir, "nspg-write-test", tmp);
  ::close(fd);
  std::remove(tmp.c_str());
}

}  // namespace nspg
