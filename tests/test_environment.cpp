// Point-cloud files (PLY ascii / binary little and big endian, PCD ascii / binary, XYZ), their
// error messages, and the obstacles of an Environment.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

#include "collision/environment_impl.hpp"
#include "nspg/collision/environment.hpp"
#include "nspg/io/point_cloud.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

const std::vector<Eigen::Vector3d> kPoints = {
    {0.5, -1.25, 2.0}, {-3.0, 0.125, 1e-3}, {1e3, -2e-4, -7.5}, {0.0, 0.0, 0.0}};

void expectPoints(const std::vector<Eigen::Vector3d>& got, const std::vector<Eigen::Vector3d>& want,
                  double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_LE((got[i] - want[i]).cwiseAbs().maxCoeff(), tol * (1 + want[i].norm()))
        << "point " << i << ": " << got[i].transpose() << " vs " << want[i].transpose();
}

/// Bytes of binary files, in a chosen byte order.
class Bytes {
 public:
  explicit Bytes(bool little) : little_(little) {}
  template <class T>
  Bytes& put(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    const std::uint16_t one = 1;
    unsigned char host_little;
    std::memcpy(&host_little, &one, 1);
    if (static_cast<bool>(host_little) != little_) std::reverse(b, b + sizeof(T));
    data_.append(reinterpret_cast<const char*>(b), sizeof(T));
    return *this;
  }
  const std::string& str() const { return data_; }

 private:
  bool little_;
  std::string data_;
};

TEST(PointCloudFiles, PlyAscii) {
  test::TempDir dir;
  std::string text =
      "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "property list uchar int extra\nproperty double confidence\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : kPoints)
    text += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) +
            " 255 2 7 8 0.5\n";
  text += "3 0 1 2\n";
  expectPoints(readPointCloud(dir.write("c.ply", text)), kPoints, 1e-6);
}

/// A binary PLY: an element before the vertices (to skip), vertices with x y z of `type`
/// between other properties and a list, then faces.
std::string binaryPly(bool little, bool dbl) {
  const char* t = dbl ? "double" : "float";
  std::string header = std::string("ply\nformat ") +
                       (little ? "binary_little_endian" : "binary_big_endian") +
                       " 1.0\nelement camera 2\nproperty short id\nproperty list uchar float k\n"
                       "element vertex 4\nproperty uchar flag\nproperty " +
                       t + " x\nproperty " + t + " y\nproperty int16 label\nproperty " + t +
                       " z\nproperty list uint16 uint8 tags\nelement face 1\n"
                       "property list uchar int vertex_indices\nend_header\n";
  Bytes b(little);
  b.put<std::int16_t>(1).put<std::uint8_t>(2).put<float>(0.5f).put<float>(1.5f);
  b.put<std::int16_t>(2).put<std::uint8_t>(0);
  for (const auto& p : kPoints) {
    b.put<std::uint8_t>(9);
    if (dbl)
      b.put<double>(p.x()).put<double>(p.y());
    else
      b.put<float>(static_cast<float>(p.x())).put<float>(static_cast<float>(p.y()));
    b.put<std::int16_t>(-3);
    if (dbl)
      b.put<double>(p.z());
    else
      b.put<float>(static_cast<float>(p.z()));
    b.put<std::uint16_t>(3).put<std::uint8_t>(1).put<std::uint8_t>(2).put<std::uint8_t>(3);
  }
  b.put<std::uint8_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(2);
  return header + b.str();
}

TEST(PointCloudFiles, PlyBinaryLittleEndianFloat) {
  test::TempDir dir;
  expectPoints(readPointCloud(dir.write("c.ply", binaryPly(true, false))), kPoints, 1e-6);
}

TEST(PointCloudFiles, PlyBinaryBigEndianDouble) {
  test::TempDir dir;
  expectPoints(readPointCloud(dir.write("c.ply", binaryPly(false, true))), kPoints, 1e-15);
}

TEST(PointCloudFiles, PlyBinaryBigEndianFloat) {
  test::TempDir dir;
  expectPoints(readPointCloud(dir.write("c.PLY", binaryPly(false, false))), kPoints, 1e-6);
}

TEST(PointCloudFiles, PcdAsciiSkipsNaNPoints) {
  test::TempDir dir;
  std::string text =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\n"
      "SIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 5\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\nDATA ascii\n";
  for (std::size_t i = 0; i < kPoints.size(); ++i) {
    const auto& p = kPoints[i];
    text += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) +
            " 4808000\n";
    if (i == 1) text += "nan nan nan 0\n";  // an invalid return
  }
  expectPoints(readPointCloud(dir.write("c.pcd", text)), kPoints, 1e-6);
}

TEST(PointCloudFiles, PcdBinaryMixedFieldSizes) {
  test::TempDir dir;
  // x y z as float64, between a float32 intensity (COUNT 2) and a uint16 ring.
  const std::string header =
      "VERSION .7\nFIELDS intensity x y z ring\nSIZE 4 8 8 8 2\nTYPE F F F F U\n"
      "COUNT 2 1 1 1 1\nWIDTH 2\nHEIGHT 3\nPOINTS 6\nDATA binary\n";
  Bytes b(true);
  std::vector<Eigen::Vector3d> want;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d p =
        i < 4 ? kPoints[static_cast<std::size_t>(i)] : Eigen::Vector3d(0.25 * i, -0.5 * i, 0.125);
    const bool invalid = i == 2;
    b.put<float>(1.f).put<float>(2.f);
    b.put<double>(invalid ? std::numeric_limits<double>::quiet_NaN() : p.x());
    b.put<double>(p.y()).put<double>(p.z()).put<std::uint16_t>(7);
    if (!invalid) want.push_back(p);
  }
  expectPoints(readPointCloud(dir.write("c.pcd", header + b.str())), want, 1e-15);
}

TEST(PointCloudFiles, PcdBinaryFloat32) {
  test::TempDir dir;
  const std::string header =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4\nHEIGHT 1\nPOINTS 4\nDATA binary\n";
  Bytes b(true);
  for (const auto& p : kPoints)
    b.put<float>(static_cast<float>(p.x()))
        .put<float>(static_cast<float>(p.y()))
        .put<float>(static_cast<float>(p.z()));
  expectPoints(readPointCloud(dir.write("c.pcd", header + b.str())), kPoints, 1e-6);
}

TEST(PointCloudFiles, XyzWithCommentsBlankLinesAndExtraColumns) {
  test::TempDir dir;
  std::string text = "# x y z r g b\n\n";
  for (const auto& p : kPoints)
    text += "  " + std::to_string(p.x()) + "\t" + std::to_string(p.y()) + " " +
            std::to_string(p.z()) + " 10 20 30  # a point\n\n";
  text += "1.5,2.5,3.5\n";  // comma separated
  auto want = kPoints;
  want.emplace_back(1.5, 2.5, 3.5);
  expectPoints(readPointCloud(dir.write("c.xyz", text)), want, 1e-6);
}

TEST(PointCloudFiles, ErrorsNameTheFileAndTheProblem) {
  test::TempDir dir;
  auto fails = [&](const std::string& name, const std::string& content,
                   std::initializer_list<std::string> parts) {
    const std::string path = dir.write(name, content);
    std::vector<std::string> all(parts);
    all.push_back(path);
    try {
      readPointCloud(path);
      ADD_FAILURE() << name << ": nothing thrown";
    } catch (const Error& e) {
      const std::string msg = e.what();
      for (const auto& p : all)
        EXPECT_NE(msg.find(p), std::string::npos) << name << ": message lacks '" << p << "':\n"
                                                  << msg;
    }
  };
  const std::string ply_head = "ply\nformat ascii 1.0\nelement vertex 2\n";
  const std::string xyz_props = "property float x\nproperty float y\nproperty float z\n";
  fails("a.ply", "plyx\n", {"not a PLY file"});
  fails("b.ply", ply_head + xyz_props, {"end_header"});
  fails("c.ply", "ply\nelement vertex 1\n" + xyz_props + "end_header\n1 2 3\n", {"format"});
  fails("d.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", {"binary_middle_endian"});
  fails("e.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n", {"no 'vertex' element"});
  fails("f.ply", ply_head + "property int x\nproperty float y\nproperty float z\nend_header\n",
        {"'x'", "float or double"});
  fails("g.ply", ply_head + "property float x\nproperty float y\nend_header\n", {"x, y or z"});
  fails("h.ply", ply_head + xyz_props + "end_header\n1 2 3\n1 two 3\n", {":9:", "'two'"});
  fails("i.ply", ply_head + xyz_props + "end_header\n1 2 3\n", {"truncated", "2 vertices"});
  fails("j.ply", ply_head + "property float128 x\n", {":4:", "unknown property type 'float128'"});
  fails("k.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\n" + xyz_props + "end_header\n" +
            std::string(12, '\0'),
        {"truncated binary data", "'element vertex 2'", "24 bytes", "has 12"});
  fails("l.ply", ply_head + xyz_props + "end_header\n1 2 3\ninf 2 3\n", {":9:", "infinite"});

  const std::string pcd_head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\n";
  fails("a.pcd", pcd_head, {"no DATA line"});
  fails("b.pcd", pcd_head + "DATA binary_compressed\n", {"truncated binary_compressed data"});
  fails("c.pcd", pcd_head + "POINTS 3\nDATA ascii\n", {"POINTS 3", "WIDTH x HEIGHT = 2"});
  fails("d.pcd", pcd_head + "DATA ascii\n1 2 3\n", {"truncated", "POINTS 2"});
  fails("e.pcd", pcd_head + "DATA ascii\n1 2 3\n1 2\n", {":8:", "expected 3 values, found 2"});
  fails("f.pcd", pcd_head + "DATA ascii\n1 2 3\n1 2 zz\n", {":8:", "'zz'"});
  fails("g.pcd", pcd_head + "DATA binary\n" + std::string(20, '\0'),
        {"truncated binary data", "24 bytes", "has 20"});
  fails("h.pcd", "FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n", {"x, y or z"});
  fails("i.pcd", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
        {"same number of entries"});
  fails("j.pcd", "FIELDS x y z\nSIZE 2 4 4\nTYPE I F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
        {"'x'", "float32 or float64"});
  fails("k.pcd", "FIELDS x y z\nBOGUS 1\n", {":2:", "unknown PCD header keyword 'BOGUS'"});
  fails("l.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH -1\n", {":4:", "WIDTH"});

  fails("a.xyz", "# header\n1 2 3\n4 5\n", {":3:", "expected three numbers", "found 2"});
  fails("b.xyz", "1 2 3\n\n1 2 x3\n", {":3:", "'x3' is not a number"});
  fails("c.xyz", "1 inf 3\n", {":1:", "infinite"});
  fails("a.obj", "v 1 2 3\n", {"unknown point-cloud extension '.obj'"});
  test::expectError([&] { readPointCloud(dir.path() + "/missing.xyz"); },
                    {dir.path() + "/missing.xyz", "cannot open"});
}

TEST(PointCloudFiles, XyzNaNPointsAreSkipped) {
  test::TempDir dir;
  const auto pts = readPointCloud(dir.write("c.xyz", "1 2 3\nnan 0 0\n4 5 6\n"));
  expectPoints(pts, {{1, 2, 3}, {4, 5, 6}}, 0);
}

// ---------------------------------------------------------------------------------------
// Header counts against the file's size (nothing reserved before), and PCD binary_compressed

/// A tiny LZF compressor (greedy, the format of liblzf: literal runs of up to 32 bytes,
/// back references of 3 to 264 bytes at a distance of up to 8192), for the reader's tests.
std::string lzfCompress(const std::string& in) {
  std::string out, literal;
  auto flush = [&] {
    for (std::size_t at = 0; at < literal.size(); at += 32) {
      const std::size_t n = std::min<std::size_t>(32, literal.size() - at);
      out += static_cast<char>(n - 1);
      out.append(literal, at, n);
    }
    literal.clear();
  };
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t best = 0, distance = 0;
    for (std::size_t d = 1; d <= std::min<std::size_t>(i, 8192); ++d) {
      std::size_t l = 0;
      while (l < 264 && i + l < in.size() && in[i + l] == in[i + l - d]) ++l;
      if (l > best) best = l, distance = d;
    }
    if (best < 3) {
      literal += in[i++];
      continue;
    }
    flush();
    const std::size_t len = best - 2, off = distance - 1;
    out += static_cast<char>((std::min<std::size_t>(len, 7) << 5) | (off >> 8));
    if (len >= 7) out += static_cast<char>(len - 7);
    out += static_cast<char>(off & 0xff);
    i += best;
  }
  flush();
  return out;
}

/// A PCD binary_compressed body: sizes, then `data` compressed (or `lzf` as given).
std::string compressedBody(const std::string& data, const std::string* lzf = nullptr) {
  const std::string c = lzf ? *lzf : lzfCompress(data);
  Bytes b(true);
  b.put<std::uint32_t>(static_cast<std::uint32_t>(c.size()))
      .put<std::uint32_t>(static_cast<std::uint32_t>(data.size()));
  return b.str() + c;
}

TEST(PointCloudFiles, PcdBinaryCompressed) {
  test::TempDir dir;
  // PCL's layout: the fields one after the other (all x, all y, ...), each for every point;
  // an intensity of COUNT 2 and a uint16 ring between them, one NaN point.
  const int n = 60;
  std::vector<Eigen::Vector3d> points, want;
  for (int i = 0; i < n; ++i)
    points.emplace_back(0.01 * (i % 7), -0.5 + 0.02 * i, i % 3 == 0 ? 0.0 : 1.25);
  points[5].x() = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < n; ++i)
    if (i != 5) want.push_back(points[static_cast<std::size_t>(i)]);
  Bytes columns(true);
  for (int c = 0; c < 3; ++c)
    for (const auto& p : points) columns.put<float>(static_cast<float>(p[c]));
  for (int i = 0; i < n; ++i) columns.put<float>(7.f).put<float>(static_cast<float>(i));
  for (int i = 0; i < n; ++i) columns.put<std::uint16_t>(static_cast<std::uint16_t>(i % 16));
  const std::string header =
      "VERSION .7\nFIELDS x y z intensity ring\nSIZE 4 4 4 4 2\nTYPE F F F F U\n"
      "COUNT 1 1 1 2 1\nWIDTH 60\nHEIGHT 1\nPOINTS 60\nDATA binary_compressed\n";
  const std::string lzf = lzfCompress(columns.str());
  ASSERT_LT(lzf.size(), columns.str().size()) << "the test's compressor made no references";
  expectPoints(readPointCloud(dir.write("c.pcd", header + compressedBody(columns.str()))), want,
               1e-6);

  // a hand-made literal-only stream: 2 points, 24 bytes in one run of 24
  Bytes raw(true);
  for (float v : {1.f, 4.f, 2.f, 5.f, 3.f, 6.f}) raw.put<float>(v);
  const std::string literal = std::string(1, static_cast<char>(23)) + raw.str();
  const std::string head2 =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nDATA binary_compressed\n";
  expectPoints(readPointCloud(dir.write("lit.pcd", head2 + compressedBody(raw.str(), &literal))),
               {{1, 2, 3}, {4, 5, 6}}, 0);
}

TEST(PointCloudFiles, CorruptCompressedDataIsAnError) {
  test::TempDir dir;
  const std::string head =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nDATA binary_compressed\n";
  const std::string data(24, '\0');
  auto fails = [&](const std::string& name, const std::string& body,
                   std::initializer_list<std::string> parts) {
    const std::string path = dir.write(name, head + body);
    std::vector<std::string> all(parts);
    all.push_back(path);
    try {
      readPointCloud(path);
      ADD_FAILURE() << name << ": nothing thrown";
    } catch (const Error& e) {
      for (const auto& p : all)
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << name << ": " << e.what();
    }
  };
  // a reference 2 bytes back at the start of the output
  const std::string before_start = std::string("\x20\x01", 2);
  fails("a.pcd", compressedBody(data, &before_start), {"corrupt LZF", "before the start"});
  const std::string short_literal = std::string("\x1f", 1) + std::string(10, 'x');
  fails("b.pcd", compressedBody(data, &short_literal), {"corrupt LZF", "literal run"});
  const std::string too_long = std::string(1, '\x1f') + std::string(32, 'x');  // 32 > 24
  fails("c.pcd", compressedBody(data, &too_long), {"corrupt LZF", "more bytes"});
  const std::string too_short = std::string(1, '\x03') + std::string(4, 'x');
  fails("d.pcd", compressedBody(data, &too_short), {"corrupt LZF", "4 bytes"});
  const std::string cut = std::string(1, '\xe0');  // a long reference without its bytes
  fails("e.pcd", compressedBody(data, &cut), {"corrupt LZF", "past the end"});
  // sizes that do not fit the header or the file, found before anything is allocated
  Bytes huge(true);
  huge.put<std::uint32_t>(4).put<std::uint32_t>(4000000000u);
  fails("f.pcd", huge.str() + "abcd", {"POINTS 2", "uncompressed size 4000000000"});
  Bytes claim(true);
  claim.put<std::uint32_t>(1000).put<std::uint32_t>(24);
  fails("g.pcd", claim.str() + "abcd", {"compressed size of 1000 bytes", "has 4"});
  fails("h.pcd", "\x01\x00", {"truncated binary_compressed"});
  const std::string big_head =
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 100000000\nHEIGHT 1\n"
      "DATA binary_compressed\n";
  Bytes ratio(true);
  ratio.put<std::uint32_t>(4).put<std::uint32_t>(1200000000u);
  const std::string path = dir.write("i.pcd", big_head + ratio.str() + "abcd");
  test::expectError([&] { readPointCloud(path); }, {path, "cannot come from 4 bytes of LZF data"});
}

TEST(PointCloudFiles, HeaderCountsBeyondTheFileAreErrors) {
  test::TempDir dir;
  auto fails = [&](const std::string& name, const std::string& content,
                   std::initializer_list<std::string> parts) {
    const std::string path = dir.write(name, content);
    std::vector<std::string> all(parts);
    all.push_back(path);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      readPointCloud(path);
      ADD_FAILURE() << name << ": nothing thrown";
    } catch (const Error& e) {
      for (const auto& p : all)
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << name << ": " << e.what();
    }
    // Refused from the header, before reading or allocating the count (the whole test of 11
    // files takes ~40 ms); the bound is a safety net at > 500x one file, which load can't break.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0)
        << name;
  };
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string max = "18446744073709551615";  // 2^64 - 1
  fails("a.ply",
        "ply\nformat ascii 1.0\nelement vertex " + max + "\n" + xyz + "end_header\n1 2 3\n",
        {"PLY header", "'element vertex " + max + "'"});
  fails("b.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex " + max + "\n" + xyz +
            "end_header\n" + std::string(12, '\0'),
        {"truncated binary data", "PLY header 'element vertex " + max + "'", "more than 2^64",
         "12 a vertex"});
  fails("c.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\n" + xyz +
            "end_header\n" + std::string(24, '\0'),
        {"'element vertex 1000000000000'", "12000000000000 bytes", "has 24 after the header"});
  fails("d.ply",
        "ply\nformat ascii 1.0\nelement face " + max + "\nproperty list uchar int idx\n" +
            "element vertex 1\n" + xyz + "end_header\n3 0 1 2\n1 2 3\n",
        {"'element face " + max + "'"});
  // an ascii list count beyond the line, and a binary float list count
  fails("e.ply",
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float extra\n" + xyz +
            "end_header\n" + max + " 1 2 3\n",
        {":9:", "expected a value for 'extra'"});
  Bytes b(true);
  b.put<float>(1e30f).put<float>(1.f).put<float>(2.f).put<float>(3.f);
  fails("f.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 1\n"
        "property list float float extra\n" +
            xyz + "end_header\n" + b.str(),
        {"truncated binary data", "vertex 0"});
  // an element of no properties takes no bytes: a huge count is read at once
  Bytes one(true);
  one.put<float>(1.f).put<float>(2.f).put<float>(3.f);
  const std::string empty_elements =
      dir.write("g.ply", "ply\nformat binary_little_endian 1.0\nelement nothing " + max +
                             "\nelement vertex 1\n" + xyz + "end_header\n" + one.str());
  expectPoints(readPointCloud(empty_elements), {{1, 2, 3}}, 0);

  const std::string pcd_fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  fails("a.pcd", pcd_fields + "POINTS 1000000000000\nDATA ascii\n1 2 3\n",
        {"truncated", "POINTS 1000000000000", "the data has 6 bytes"});
  fails("b.pcd", pcd_fields + "WIDTH 1000000000000\nHEIGHT 1\nDATA binary\n" + one.str(),
        {"truncated binary data", "POINTS 1000000000000", "the file has 12"});
  fails("c.pcd", pcd_fields + "POINTS " + max + "\nDATA binary\n" + one.str(),
        {"POINTS " + max, "more than 2^64"});
  fails("d.pcd", pcd_fields + "WIDTH 9223372036854775808\nHEIGHT 4\nDATA ascii\n1 2 3\n",
        {"WIDTH 9223372036854775808 x HEIGHT 4"});
  fails("e.pcd",
        "FIELDS x y z w\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 " + max +
            "\nWIDTH 1\nDATA ascii\n1 2 3 4\n",
        {"COUNT " + max, "field 'w'"});
}

// ---------------------------------------------------------------------------------------

Obstacle box(const std::string& name, const Eigen::Vector3d& size) {
  Obstacle o;
  o.name = name;
  o.type = ObstacleType::Box;
  o.size = size;
  return o;
}

TEST(Environment, ObstacleErrors) {
  test::TempDir dir;
  Environment env;
  env.add(box("wall", {1, 2, 3}));
  test::expectError([&] { env.add(box("wall", {1, 1, 1})); }, {"'wall'", "already exists"});
  test::expectError([&] { env.add(box("", {1, 1, 1})); }, {"name is empty"});
  test::expectError([&] { env.add(box("flat", {1, 0, 1})); }, {"'flat'", "size", "positive"});
  test::expectError([&] { env.add(box("neg", {1, 1, -2})); }, {"'neg'", "size", "positive"});
  Obstacle skew = box("skew", {1, 1, 1});
  skew.pose.linear() << 1, 0.5, 0, 0, 1, 0, 0, 0, 1;
  test::expectError([&] { env.add(skew); }, {"'skew'", "not a rotation"});

  Obstacle cloud;
  cloud.name = "cloud";
  cloud.type = ObstacleType::PointCloud;
  cloud.file = dir.path() + "/none.xyz";
  cloud.resolution = 0.02;
  test::expectError([&] { env.add(withPointCloud(cloud)); },
                    {"'cloud'", dir.path() + "/none.xyz", "not found"});
  cloud.file = dir.write("c.xyz", "0 0 0\n");
  cloud.resolution = 0;
  test::expectError([&] { env.add(withPointCloud(cloud)); }, {"'cloud'", "resolution", "positive"});
  cloud.resolution = 0.02;
  cloud.file = dir.write("bad.xyz", "0 0\n");
  test::expectError([&] { env.add(withPointCloud(cloud)); }, {dir.path() + "/bad.xyz:1:"});
  cloud.file = dir.write("empty.xyz", "# nothing\n");
  test::expectError([&] { env.add(withPointCloud(cloud)); },
                    {dir.path() + "/empty.xyz", "no points"});
  cloud.file = dir.write("far.xyz", "0 0 0\n1e6 0 0\n");
  test::expectError([&] { env.add(withPointCloud(cloud)); },
                    {dir.path() + "/far.xyz", "point 1", "outside"});
  // The environment takes a cloud's points from the obstacle, never from its file.
  cloud.file = dir.write("ok.xyz", "0 0 0\n");
  test::expectError([&] { env.add(cloud); }, {"'cloud'", "no points", "withPointCloud"});
  cloud.points = {Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity())};
  test::expectError([&] { env.add(cloud); }, {"'cloud'", "not finite"});

  Obstacle mesh;
  mesh.name = "mesh";
  mesh.type = ObstacleType::Mesh;
  mesh.file = dir.path() + "/none.stl";
  test::expectError([&] { env.add(mesh); }, {"'mesh'", dir.path() + "/none.stl", "not found"});
  mesh.file = dir.write("garbage.stl", "this is not a mesh at all\n");
  test::expectError([&] { env.add(mesh); }, {dir.path() + "/garbage.stl", "'mesh'"});
  mesh.file = dir.write("empty.stl", "solid empty\nendsolid empty\n");
  test::expectError([&] { env.add(mesh); }, {dir.path() + "/empty.stl", "'mesh'"});
  mesh.file = test::dataDir() + "/nspg_test/meshes/cube.stl";
  mesh.scale = {1, 0, 1};
  test::expectError([&] { env.add(mesh); }, {"'mesh'", "scale", "positive"});
  EXPECT_EQ(env.size(), 1);  // only the first wall was added
}

TEST(Environment, GeometryOfEachObstacleType) {
  test::TempDir dir;
  Environment env;
  Obstacle b = box("box", {0.2, 0.4, 1.0});
  b.pose.translation() << 1, 2, 3;
  b.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  env.add(b);
  Obstacle floor;
  floor.name = "floor";
  floor.type = ObstacleType::HalfSpace;
  floor.pose.translation() << 0, 0, 0.5;
  env.add(floor);
  Obstacle mesh;
  mesh.name = "cube";
  mesh.type = ObstacleType::Mesh;
  mesh.file = test::dataDir() + "/nspg_test/meshes/cube.stl";
  mesh.scale = {2, 1, 0.5};
  mesh.pose.translation() << -1, 0, 0;
  env.add(mesh);
  Obstacle cloud;
  cloud.name = "cloud";
  cloud.type = ObstacleType::PointCloud;
  cloud.resolution = 0.1;
  cloud.pose.translation() << 0, 0, 1;
  cloud.file = dir.write("c.xyz", "0.01 0.01 0.01\n0.02 0.03 0.04\nnan 1 1\n0.55 0.01 0.01\n");
  env.add(withPointCloud(cloud));

  ASSERT_EQ(env.size(), 4);
  EXPECT_EQ(env.obstacles()[2].name, "cube");
  const auto& g = EnvironmentAccess::impl(env).geometry;
  // The box rotated by 90° about z: x and y extents swap.
  EXPECT_TRUE(g[0].aabb_min.isApprox(Eigen::Vector3d(0.8, 1.9, 2.5), 1e-12));
  EXPECT_TRUE(g[0].aabb_max.isApprox(Eigen::Vector3d(1.2, 2.1, 3.5), 1e-12));
  EXPECT_TRUE(g[1].normal.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_DOUBLE_EQ(g[1].offset, 0.5);
  // The unit cube scaled (2, 1, 0.5) and moved to x = -1.
  EXPECT_TRUE(g[2].aabb_min.isApprox(Eigen::Vector3d(-2, -0.5, -0.25), 1e-12));
  EXPECT_TRUE(g[2].aabb_max.isApprox(Eigen::Vector3d(0, 0.5, 0.25), 1e-12));
  // Three valid points (the NaN one skipped) in two cells of 0.1 m, moved up by 1.
  EXPECT_EQ(env.numPoints(3), 3u);
  EXPECT_EQ(env.numPoints(0), 0u);
  ASSERT_EQ(g[3].cells.size(), 2u);
  EXPECT_EQ(g[3].cells[0].end - g[3].cells[0].begin + g[3].cells[1].end - g[3].cells[1].begin, 3u);
  EXPECT_TRUE(g[3].aabb_min.isApprox(Eigen::Vector3d(0, 0, 1), 1e-9));
  EXPECT_TRUE(g[3].aabb_max.isApprox(Eigen::Vector3d(0.6, 0.1, 1.1), 1e-9));
  ASSERT_NE(g[3].cellAt({0.05, 0.05, 1.05}), nullptr);
  EXPECT_EQ(g[3].cellAt({0.05, 0.05, 1.05})->end - g[3].cellAt({0.05, 0.05, 1.05})->begin, 2u);
  EXPECT_EQ(g[3].cellAt({0.25, 0.05, 1.05}), nullptr);
  EXPECT_EQ(g[3].tree->getNumLeafNodes(), 2u);
  test::expectError([&] { env.numPoints(4); }, {"index 4", "out of range"});
  // The environment keeps no copy of the points in its obstacles (its geometry holds them).
  EXPECT_TRUE(env.obstacles()[3].points.empty());

  // The same cloud given in memory (a live scan) builds the same geometry.
  Obstacle live = cloud;
  live.name = "live";
  live.file.clear();
  live.points = {{0.01, 0.01, 0.01}, {0.02, 0.03, 0.04}, {0.55, 0.01, 0.01}};
  env.add(live);
  ASSERT_EQ(env.size(), 5);
  EXPECT_EQ(env.numPoints(4), 3u);
  ASSERT_EQ(g[4].points.size(), g[3].points.size());
  for (std::size_t i = 0; i < g[3].points.size(); ++i) EXPECT_EQ(g[4].points[i], g[3].points[i]);
  EXPECT_EQ(g[4].cells.size(), g[3].cells.size());
}

/// One spelling per obstacle type, the scenario files', read back by obstacleTypeFromString.
TEST(Environment, ObstacleTypeSpellingsRoundTrip) {
  EXPECT_STREQ(toString(ObstacleType::HalfSpace), "halfspace");
  EXPECT_STREQ(toString(ObstacleType::PointCloud), "point_cloud");
  for (ObstacleType t :
       {ObstacleType::Box, ObstacleType::HalfSpace, ObstacleType::Mesh, ObstacleType::PointCloud})
    EXPECT_EQ(obstacleTypeFromString(toString(t)), t);
  test::expectError([] { obstacleTypeFromString("half-space"); },
                    {"'half-space'", "box, halfspace, mesh, point_cloud"});
}

/// The flat octree holds exactly the occupied cells, each reachable from the root.
TEST(Environment, FlatOctreeMatchesTheCells) {
  test::TempDir dir;
  std::string text;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i)
    text += std::to_string(u(rng)) + " " + std::to_string(0.3 * u(rng)) + " " +
            std::to_string(0.5 + 0.5 * u(rng)) + "\n";
  Obstacle cloud;
  cloud.name = "cloud";
  cloud.type = ObstacleType::PointCloud;
  cloud.resolution = 0.05;
  cloud.file = dir.write("c.xyz", text);
  Environment env;
  env.add(withPointCloud(cloud));
  const auto& g = EnvironmentAccess::impl(env).geometry[0];
  EXPECT_EQ(g.tree->getNumLeafNodes(), g.cells.size());
  // Walk the flat tree: every leaf's box holds its cell's points; leaves counted once.
  std::size_t leaves = 0;
  std::function<void(std::uint32_t, int, Eigen::Vector3d, Eigen::Vector3d)> walk =
      [&](std::uint32_t n, int depth, Eigen::Vector3d lo, Eigen::Vector3d hi) {
        const auto& node = g.flat.nodes[n];
        if (depth == FlatOctree::kDepth) {
          ++leaves;
          EXPECT_NEAR((hi - lo).maxCoeff(), 0.05, 1e-9);
          const auto& c = g.cells[node.first];
          for (auto k = c.begin; k < c.end; ++k)
            EXPECT_TRUE(((g.points[k] - lo).array() >= -1e-9).all() &&
                        ((hi - g.points[k]).array() >= -1e-9).all());
          return;
        }
        for (unsigned i = 0; i < 8; ++i)
          if (node.mask >> i & 1u) {
            Eigen::Vector3d clo, chi;
            octreeChildBox(lo, hi, i, clo, chi);
            walk(g.flat.child(node, i), depth + 1, clo, chi);
          }
      };
  walk(0, g.flat.root_depth, g.flat.root_min, g.flat.root_max);
  EXPECT_EQ(leaves, g.cells.size());
  std::size_t points = 0;
  for (const auto& c : g.cells) points += c.end - c.begin;
  EXPECT_EQ(points, 2000u);
}

}  // namespace
}  // namespace nspg
