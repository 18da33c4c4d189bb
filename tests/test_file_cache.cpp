// The cache folder's mechanics (src/util/file_cache.*): entries read back whole, damaged ones
// refused, a folder that can't be written costs one warning and nothing else, several
// processes filling the same entries at once (fork, and two `nspg robot info` runs).

#include "util/file_cache.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace nspg {
namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void setFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// Files in `dir` that are not whole entries (temporary files left behind, or damaged).
std::vector<std::string> invalidFiles(const std::string& dir) {
  std::vector<std::string> bad;
  const FileCache cache(dir);
  for (const auto& f : fs::directory_iterator(dir))
    if (!cache.read(f.path().filename().string())) bad.push_back(f.path().string());
  return bad;
}

std::string payloadOf(int seed, std::size_t size) {
  std::string s(size, '\0');
  for (std::size_t i = 0; i < size; ++i) s[i] = static_cast<char>((i * 131 + seed * 7) % 251);
  return s;
}

TEST(FileCache, ReadsBackWhatItWrote) {
  test::TempDir tmp;
  const FileCache cache(tmp.path() + "/new/folder");
  EXPECT_FALSE(cache.read("a.bin"));  // no folder yet: a miss, no error
  const std::string payload = payloadOf(1, 10000) + std::string("\0\n\r", 3);
  ASSERT_TRUE(cache.write("a.bin", payload));
  const auto back = cache.read("a.bin");
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, payload);
  EXPECT_EQ(fileBytes(cache.path("a.bin")).rfind("nspg-cache 1 ", 0), 0u);
  ASSERT_TRUE(cache.write("a.bin", "other"));  // replaced
  EXPECT_EQ(cache.read("a.bin").value_or(""), "other");
  ASSERT_TRUE(cache.write("empty.bin", ""));
  EXPECT_EQ(cache.read("empty.bin").value_or("x"), "");
  EXPECT_TRUE(invalidFiles(cache.dir()).empty());  // no temporary file left
  EXPECT_FALSE(FileCache("").read("a.bin"));
  EXPECT_FALSE(FileCache("").write("a.bin", "x"));
}

TEST(FileCache, DamagedEntriesAreNeverTrusted) {
  test::TempDir tmp;
  const FileCache cache(tmp.path());
  const std::string payload = payloadOf(2, 5000);
  ASSERT_TRUE(cache.write("e.bin", payload));
  const std::string good = fileBytes(cache.path("e.bin"));
  const std::size_t header = good.find('\n') + 1;
  std::string flipped = good;
  flipped[header + 1234] ^= 0x10;
  std::string bad_size = good;
  bad_size.replace(good.find(" 5000 "), 6, " 4999 ");
  const std::vector<std::pair<const char*, std::string>> damaged = {
      {"truncated", good.substr(0, good.size() - 1)},
      {"cut in the header", good.substr(0, header / 2)},
      {"empty", ""},
      {"a byte changed", flipped},
      {"a byte more", good + "x"},
      {"wrong size", bad_size},
      {"other format", "nspg-self-collision-matrix 2 (exact hulls)\na\tb\tdefault\n"},
      {"other version", "nspg-cache 9" + good.substr(std::string("nspg-cache 1").size())},
  };
  for (const auto& [what, bytes] : damaged) {
    setFileBytes(cache.path("e.bin"), bytes);
    EXPECT_FALSE(cache.read("e.bin")) << what;
  }
  setFileBytes(cache.path("e.bin"), good);
  EXPECT_EQ(cache.read("e.bin").value_or(""), payload);
}

TEST(FileCache, PayloadReaderStopsAtTheEnd) {
  PayloadWriter w;
  w.put(std::uint32_t{7});
  const double d[2] = {0.1, -3e300};
  w.putArray(d, 2);
  PayloadReader r(w.bytes());
  std::uint32_t n = 0;
  double back[2] = {0, 0};
  ASSERT_TRUE(r.get(n));
  ASSERT_TRUE(r.getArray(back, 2));
  EXPECT_EQ(n, 7u);
  EXPECT_EQ(std::memcmp(back, d, sizeof d), 0);
  EXPECT_TRUE(r.done());
  double extra = 0;
  EXPECT_FALSE(r.get(extra));
  EXPECT_FALSE(r.done());
  const std::string truncated = w.bytes().substr(0, 10);
  PayloadReader short_read(truncated);
  EXPECT_TRUE(short_read.get(n));
  EXPECT_FALSE(short_read.getArray(back, 1));
  EXPECT_FALSE(short_read.get(n));  // stays failed
}

TEST(FileCache, UnwritableFolderWarnsOnceAndMisses) {
  test::TempDir tmp;
  const std::string file = tmp.write("a-file", "x");
  // Neither can be created or written, even by root: under a regular file, and in /proc.
  for (const std::string& dir : {file + "/cache", std::string("/proc/self/nspg-cache")}) {
    const FileCache cache(dir);
    testing::internal::CaptureStderr();
    EXPECT_FALSE(cache.write("a.bin", "payload")) << dir;
    EXPECT_FALSE(cache.write("b.bin", "payload")) << dir;
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("warning: cache folder " + dir), std::string::npos) << err;
    EXPECT_EQ(err.find("warning"), err.rfind("warning")) << "more than one warning:\n" << err;
    EXPECT_FALSE(cache.read("a.bin"));
  }
  if (::geteuid() != 0) {  // permissions bind everyone but root
    const std::string ro = tmp.path() + "/read-only";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    testing::internal::CaptureStderr();
    EXPECT_FALSE(FileCache(ro).write("a.bin", "payload"));
    EXPECT_NE(testing::internal::GetCapturedStderr().find("warning"), std::string::npos);
    fs::permissions(ro, fs::perms::owner_all);
  }
}

TEST(FileCache, ProcessesFillingTheSameEntriesAtOnce) {
  test::TempDir tmp;
  const std::string dir = tmp.path() + "/cache";  // created by the racing writers
  constexpr int kWriters = 4, kRounds = 30;
  std::set<std::string> payloads;
  for (int w = 0; w < kWriters; ++w) payloads.insert(payloadOf(w, 200000 + 1000 * w));
  std::vector<pid_t> children;
  for (int w = 0; w < kWriters; ++w) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const FileCache cache(dir);
      const std::string mine = payloadOf(w, 200000 + 1000 * w);
      bool ok = true;
      for (int i = 0; i < kRounds; ++i) ok = cache.write("shared.bin", mine) && ok;
      ::_exit(ok ? 0 : 1);
    }
    children.push_back(pid);
  }
  // Meanwhile every read is a miss or one writer's whole payload, never a mix.
  const FileCache cache(dir);
  int hits = 0;
  for (int i = 0; i < 300; ++i)
    if (const auto p = cache.read("shared.bin")) {
      ++hits;
      EXPECT_TRUE(payloads.count(*p)) << "a partial or mixed entry was read";
    }
  for (const pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const auto last = cache.read("shared.bin");
  ASSERT_TRUE(last);
  EXPECT_TRUE(payloads.count(*last));
  EXPECT_TRUE(invalidFiles(dir).empty());
  std::cout << hits << " of 300 reads hit during the writes\n";
}

TEST(FileCache, TwoRobotInfoRunsFillingTheCacheAtOnce) {
  test::TempDir tmp;
  const std::string dir = tmp.path() + "/cache";
  const RobotSource walker = test::walkerSource(false);  // no SRDF pairs: a matrix entry
  const std::string cmd = "NSPG_CACHE_DIR=" + dir + " " + NSPG_CLI + " robot info --urdf " +
                          walker.urdf + " --package-dir " + walker.package_dirs[0] + " --json";
  const std::string out = tmp.path() + "/out";
  const std::string both =
      cmd + " > " + out + "1 & p1=$!; " + cmd + " > " + out + "2 & p2=$!; wait $p1 && wait $p2";
  ASSERT_EQ(std::system(("bash -c '" + both + "'").c_str()), 0);
  for (const char* run : {"1", "2"})
    EXPECT_NE(test::readFile(out + run).find("\"disabled_pairs_source\""), std::string::npos);
  std::size_t hulls = 0, matrices = 0;
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    hulls += name.rfind("hull-", 0) == 0;
    matrices += name.rfind("self-collision-", 0) == 0;
  }
  EXPECT_EQ(hulls, 1u);  // the body's mesh
  EXPECT_EQ(matrices, 1u);
  EXPECT_TRUE(invalidFiles(dir).empty());
  // A third run takes the matrix from the cache.
  ASSERT_EQ(std::system((cmd + " > " + out + "3").c_str()), 0);
  EXPECT_NE(test::readFile(out + "3").find("\"disabled_pairs_source\": \"cache\""),
            std::string::npos);
}

}  // namespace
}  // namespace nspg
