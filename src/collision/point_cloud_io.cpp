// Point-cloud files: PLY (ascii, binary little / big endian), PCD v0.7 (ascii, binary,
// binary_compressed) and XYZ text. Points with a NaN coordinate are skipped (PCD marks invalid
// returns that way); an infinite coordinate is an error. Header counts are checked against
// the file's size before anything is reserved: a binary body must hold exactly the bytes
// they need, an ascii one at least a byte a value.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/error.hpp"

namespace nspg {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

/// A parsed decimal number (strtod syntax, "nan" and "inf" included), or false.
bool parseNumber(const std::string& token, double& value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && errno != ERANGE;
}

bool parseCount(const std::string& token, std::size_t& value) {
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
bool fits(std::size_t count, std::size_t per_item, std::size_t bytes) {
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

std::size_t scalarSize(Scalar s) {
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

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

/// The scalar at `p` (file byte order `little`) as a double.
double readScalar(const char* p, Scalar s, bool little) {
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

// ---------------------------------------------------------------------------------------
// PLY

bool plyScalar(const std::string& name, Scalar& s) {
  static const std::pair<const char*, Scalar> kTypes[] = {
      {"char", Scalar::Int8},      {"int8", Scalar::Int8},       {"uchar", Scalar::UInt8},
      {"uint8", Scalar::UInt8},    {"short", Scalar::Int16},     {"int16", Scalar::Int16},
      {"ushort", Scalar::UInt16},  {"uint16", Scalar::UInt16},   {"int", Scalar::Int32},
      {"int32", Scalar::Int32},    {"uint", Scalar::UInt32},     {"uint32", Scalar::UInt32},
      {"float", Scalar::Float32},  {"float32", Scalar::Float32}, {"double", Scalar::Float64},
      {"float64", Scalar::Float64}};
  for (const auto& [n, t] : kTypes)
    if (name == n) {
      s = t;
      return true;
    }
  return false;
}

struct PlyProperty {
  std::string name;
  Scalar type = Scalar::Float32;
  bool list = false;
  Scalar count_type = Scalar::UInt8;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLittle, BinaryBig };

std::vector<Eigen::Vector3d> readPly(Source& src) {
  std::string line;
  if (!src.line(line) || line != "ply") src.failLine("not a PLY file (first line is not 'ply')");
  PlyFormat format = PlyFormat::Ascii;
  bool have_format = false, have_end = false;
  std::vector<PlyElement> elements;
  while (src.line(line)) {
    const auto t = split(line);
    if (t.empty()) continue;
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      have_end = true;
      break;
    }
    if (t[0] == "format") {
      if (t.size() != 3) src.failLine("malformed 'format' line (expected 'format TYPE 1.0')");
      if (t[1] == "ascii")
        format = PlyFormat::Ascii;
      else if (t[1] == "binary_little_endian")
        format = PlyFormat::BinaryLittle;
      else if (t[1] == "binary_big_endian")
        format = PlyFormat::BinaryBig;
      else
        src.failLine("unknown PLY format '" + t[1] +
                     "' (ascii, binary_little_endian or binary_big_endian)");
      have_format = true;
    } else if (t[0] == "element") {
      PlyElement e;
      if (t.size() != 3 || !parseCount(t[2], e.count))
        src.failLine("malformed 'element' line (expected 'element NAME COUNT')");
      e.name = t[1];
      elements.push_back(e);
    } else if (t[0] == "property") {
      if (elements.empty()) src.failLine("'property' before any 'element'");
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        p.list = true;
        if (!plyScalar(t[2], p.count_type) || !plyScalar(t[3], p.type))
          src.failLine("unknown type in list property '" + t[4] + "'");
        p.name = t[4];
      } else if (t.size() == 3) {
        if (!plyScalar(t[1], p.type)) src.failLine("unknown property type '" + t[1] + "'");
        p.name = t[2];
      } else {
        src.failLine("malformed 'property' line");
      }
      elements.back().properties.push_back(p);
    } else {
      src.failLine("unknown PLY header keyword '" + t[0] + "'");
    }
  }
  if (!have_end) src.fail("PLY header has no 'end_header' line");
  if (!have_format) src.fail("PLY header has no 'format' line");
  const auto vit = std::find_if(elements.begin(), elements.end(),
                                [](const PlyElement& e) { return e.name == "vertex"; });
  if (vit == elements.end()) src.fail("PLY file has no 'vertex' element");
  int ix = -1, iy = -1, iz = -1;
  for (int i = 0; i < static_cast<int>(vit->properties.size()); ++i) {
    const auto& p = vit->properties[static_cast<std::size_t>(i)];
    int* slot = p.name == "x" ? &ix : p.name == "y" ? &iy : p.name == "z" ? &iz : nullptr;
    if (!slot) continue;
    if (p.list || (p.type != Scalar::Float32 && p.type != Scalar::Float64))
      src.fail("PLY vertex property '" + p.name + "' must be float or double");
    *slot = i;
  }
  if (ix < 0 || iy < 0 || iz < 0) src.fail("PLY vertex element lacks an x, y or z property");
  const std::size_t before = static_cast<std::size_t>(vit - elements.begin());

  // The header's counts against the bytes after it, before any reserve: each item of a
  // binary element takes at least its scalars (a list at least its count), each ascii line
  // at least a byte a value (a line at least one byte).
  {
    const std::size_t body = src.size() - src.offset();
    std::size_t left = body + 1;  // + 1: the last line's end may be missing
    for (std::size_t e = 0; e <= before; ++e) {
      const PlyElement& el = elements[e];
      std::size_t per_item = 0;
      for (const auto& p : el.properties)
        per_item += format == PlyFormat::Ascii ? 1 : scalarSize(p.list ? p.count_type : p.type);
      if (format == PlyFormat::Ascii) per_item = std::max<std::size_t>(per_item, 1);
      if (fits(el.count, per_item, left)) {
        left -= el.count * per_item;
        continue;
      }
      const std::string field =
          "PLY header 'element " + el.name + " " + std::to_string(el.count) + "'";
      const std::string need = fits(el.count, per_item, std::numeric_limits<std::size_t>::max())
                                   ? std::to_string(el.count * per_item)
                                   : std::string("more than 2^64");
      if (format == PlyFormat::Ascii)
        src.fail("truncated: " + field + " needs " + std::to_string(el.count) +
                 " lines of at least " + std::to_string(per_item) + " bytes, the file has " +
                 std::to_string(body) + " bytes after the header");
      src.fail("truncated binary data: " + field + " needs at least " + need + " bytes (" +
               std::to_string(per_item) + " a " + el.name + "), the file has " +
               std::to_string(body) + " after the header");
    }
  }

  std::vector<Eigen::Vector3d> out;
  out.reserve(vit->count);
  if (format == PlyFormat::Ascii) {
    std::size_t skip = 0;
    for (std::size_t e = 0; e < before; ++e) skip += elements[e].count;
    for (std::size_t k = 0; k < skip; ++k)
      if (!src.line(line)) src.fail("truncated: the file ends before the vertex element");
    for (std::size_t k = 0; k < vit->count; ++k) {
      if (!src.line(line))
        src.fail("truncated: expected " + std::to_string(vit->count) + " vertices, found " +
                 std::to_string(k));
      const auto t = split(line);
      double xyz[3] = {0, 0, 0};
      std::size_t at = 0;
      for (int i = 0; i < static_cast<int>(vit->properties.size()); ++i) {
        const auto& p = vit->properties[static_cast<std::size_t>(i)];
        std::size_t n = 1;
        if (p.list) {
          if (at >= t.size() || !parseCount(t[at], n))
            src.failLine("vertex " + std::to_string(k) + ": bad list count for '" + p.name + "'");
          ++at;
        }
        if (at >= t.size() || n > t.size() - at)
          src.failLine("vertex " + std::to_string(k) + ": expected a value for '" + p.name + "'");
        const int slot = i == ix ? 0 : i == iy ? 1 : i == iz ? 2 : -1;
        if (slot >= 0 && !parseNumber(t[at], xyz[slot]))
          src.failLine("vertex " + std::to_string(k) + ": '" + t[at] + "' is not a number");
        at += n;
      }
      addPoint(out, xyz[0], xyz[1], xyz[2], [&] {
        src.failLine("vertex " + std::to_string(k) + " has an infinite coordinate");
      });
    }
    return out;
  }

  const bool little = format == PlyFormat::BinaryLittle;
  std::size_t pos = src.offset();
  auto need = [&](std::size_t n, const std::string& what) {
    if (n > src.size() - pos) src.fail("truncated binary data (" + what + ")");
  };
  // A list's count, checked against the bytes left (a float count, too).
  auto listCount = [&](const PlyProperty& p, const std::string& what) {
    need(scalarSize(p.count_type), what);
    const double c = readScalar(src.bytes(pos), p.count_type, little);
    pos += scalarSize(p.count_type);
    if (!(c >= 0) || c != std::floor(c)) src.fail("bad list count in " + what);
    if (c > static_cast<double>(src.size() - pos))
      src.fail("truncated binary data (" + what + ": a list of " + std::to_string(c) + ")");
    return static_cast<std::size_t>(c);
  };
  auto skipItem = [&](const PlyElement& e, std::size_t k) {
    for (const auto& p : e.properties) {
      const std::string what = "element '" + e.name + "' " + std::to_string(k);
      const std::size_t n = p.list ? listCount(p, what) : 1;
      need(n * scalarSize(p.type), what);
      pos += n * scalarSize(p.type);
    }
  };
  for (std::size_t e = 0; e < before; ++e)
    if (!elements[e].properties.empty())  // an element without properties takes no bytes
      for (std::size_t k = 0; k < elements[e].count; ++k) skipItem(elements[e], k);
  for (std::size_t k = 0; k < vit->count; ++k) {
    double xyz[3] = {0, 0, 0};
    for (int i = 0; i < static_cast<int>(vit->properties.size()); ++i) {
      const auto& p = vit->properties[static_cast<std::size_t>(i)];
      const std::string what = "vertex " + std::to_string(k) + " of " + std::to_string(vit->count);
      const std::size_t n = p.list ? listCount(p, what) : 1;
      need(n * scalarSize(p.type), what);
      const int slot = i == ix ? 0 : i == iy ? 1 : i == iz ? 2 : -1;
      if (slot >= 0) xyz[slot] = readScalar(src.bytes(pos), p.type, little);
      pos += n * scalarSize(p.type);
    }
    addPoint(out, xyz[0], xyz[1], xyz[2],
             [&] { src.fail("vertex " + std::to_string(k) + " has an infinite coordinate"); });
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// LZF (the format of liblzf, which PCL's binary_compressed uses), written from the format:
// a control byte c < 32 is followed by c + 1 literal bytes; otherwise it is a back reference
// of length (c >> 5) + 2 (length bits 7: plus the next byte) at distance ((c & 31) << 8) +
// next byte + 1 back in the output, copied byte by byte (it may overlap itself).

/// The most bytes one byte of LZF data can make: a 3-byte reference makes up to 264.
constexpr std::size_t kLzfMaxRatio = 88;

/// Decompresses `in` into `out`, which it must fill exactly; "" or what is wrong.
std::string lzfDecompress(const unsigned char* in, std::size_t in_size,
                          std::vector<unsigned char>& out) {
  std::size_t ip = 0, op = 0;
  const std::size_t out_size = out.size();
  while (ip < in_size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (len > in_size - ip) return "a literal run past the end of the data";
      if (len > out_size - op) return "more bytes than the uncompressed size";
      std::memcpy(out.data() + op, in + ip, len);
      ip += len;
      op += len;
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= in_size) return "a back reference past the end of the data";
      len += in[ip++];
    }
    if (ip >= in_size) return "a back reference past the end of the data";
    const std::size_t distance = ((ctrl & 31u) << 8) + in[ip++] + 1;
    len += 2;
    if (distance > op) return "a back reference before the start of the output";
    if (len > out_size - op) return "more bytes than the uncompressed size";
    for (std::size_t i = 0; i < len; ++i, ++op) out[op] = out[op - distance];
  }
  if (op != out_size)
    return std::to_string(op) + " bytes, not the uncompressed size " + std::to_string(out_size);
  return "";
}

// ---------------------------------------------------------------------------------------
// PCD v0.7

std::vector<Eigen::Vector3d> readPcd(Source& src) {
  std::string line;
  std::vector<std::string> fields, types;
  std::vector<std::size_t> sizes, counts;
  std::size_t width = 0, height = 1, points = 0;
  bool have_width = false, have_points = false;
  std::string data;
  while (src.line(line)) {
    const auto hash = line.find('#');
    const auto t = split(hash == std::string::npos ? line : line.substr(0, hash));
    if (t.empty()) continue;
    const std::string key = t[0];
    const std::vector<std::string> v(t.begin() + 1, t.end());
    auto counts_of = [&](std::vector<std::size_t>& out) {
      out.clear();
      for (const auto& s : v) {
        std::size_t n;
        if (!parseCount(s, n) || n == 0)
          src.failLine(key + ": '" + s + "' is not a positive integer");
        out.push_back(n);
      }
    };
    auto single = [&](std::size_t& out) {
      if (v.size() != 1 || !parseCount(v[0], out))
        src.failLine(key + ": expected one non-negative integer");
    };
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") {
      fields = v;
    } else if (key == "SIZE") {
      counts_of(sizes);
    } else if (key == "TYPE") {
      types = v;
      for (const auto& s : types)
        if (s != "F" && s != "I" && s != "U") src.failLine("TYPE: '" + s + "' is not F, I or U");
    } else if (key == "COUNT") {
      counts_of(counts);
    } else if (key == "WIDTH") {
      single(width);
      have_width = true;
    } else if (key == "HEIGHT") {
      single(height);
    } else if (key == "POINTS") {
      single(points);
      have_points = true;
    } else if (key == "DATA") {
      if (v.size() != 1) src.failLine("DATA: expected ascii or binary");
      data = v[0];
      break;
    } else {
      src.failLine("unknown PCD header keyword '" + key + "'");
    }
  }
  if (data.empty()) src.fail("PCD header has no DATA line");
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    src.fail("PCD DATA '" + data + "' is not ascii, binary or binary_compressed");
  if (fields.empty()) src.fail("PCD header has no FIELDS line");
  if (sizes.size() != fields.size() || types.size() != fields.size())
    src.fail("PCD header: FIELDS, SIZE and TYPE must have the same number of entries");
  if (counts.empty()) counts.assign(fields.size(), 1);
  if (counts.size() != fields.size()) src.fail("PCD header: COUNT must have one entry per field");
  if (!have_width && !have_points) src.fail("PCD header has neither WIDTH nor POINTS");
  const std::size_t body = src.size() - src.offset();  // bytes after the header
  if (!fits(width, height, std::numeric_limits<std::size_t>::max()))
    src.fail("PCD header: WIDTH " + std::to_string(width) + " x HEIGHT " + std::to_string(height) +
             " is beyond any file");
  if (!have_points) points = width * height;
  if (have_width && points != width * height)
    src.fail("PCD header: POINTS " + std::to_string(points) +
             " is not WIDTH x HEIGHT = " + std::to_string(width * height));
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (counts[i] > body + 1)  // a point holds COUNT values of the field
      src.fail("PCD header: COUNT " + std::to_string(counts[i]) + " of field '" + fields[i] +
               "' is more than the file's " + std::to_string(body) + " bytes of data");

  int slot_field[3] = {-1, -1, -1};
  std::vector<Scalar> scalar(fields.size(), Scalar::Float32);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    const char tc = types[i][0];
    const std::size_t sz = sizes[i];
    bool ok = true;
    if (tc == 'F')
      ok = sz == 4 || sz == 8, scalar[i] = sz == 8 ? Scalar::Float64 : Scalar::Float32;
    else if (tc == 'I')
      ok = sz == 1 || sz == 2 || sz == 4, scalar[i] = sz == 1   ? Scalar::Int8
                                                      : sz == 2 ? Scalar::Int16
                                                                : Scalar::Int32;
    else
      ok = sz == 1 || sz == 2 || sz == 4, scalar[i] = sz == 1   ? Scalar::UInt8
                                                      : sz == 2 ? Scalar::UInt16
                                                                : Scalar::UInt32;
    const int slot = f == "x" ? 0 : f == "y" ? 1 : f == "z" ? 2 : -1;
    if (slot >= 0) {
      if (tc != 'F' || (sz != 4 && sz != 8) || counts[i] != 1)
        src.fail("PCD field '" + f + "' must be one float32 or float64 (TYPE F, SIZE 4 or 8)");
      slot_field[slot] = static_cast<int>(i);
    } else if (!ok && data != "ascii") {
      src.fail("PCD field '" + f + "': unsupported SIZE " + std::to_string(sz) + " for TYPE " +
               types[i]);
    }
  }
  if (slot_field[0] < 0 || slot_field[1] < 0 || slot_field[2] < 0)
    src.fail("PCD file lacks an x, y or z field");

  std::vector<Eigen::Vector3d> out;
  if (data == "ascii") {
    std::vector<std::size_t> first(fields.size());
    std::size_t total = 0;
    for (std::size_t i = 0; i < fields.size(); ++i) first[i] = total, total += counts[i];
    // a point is a line of `total` values of at least a byte each
    if (!fits(points, total, body + 1))
      src.fail("truncated: PCD header POINTS " + std::to_string(points) + " of " +
               std::to_string(total) + " values need at least " + std::to_string(total) +
               " bytes each, the data has " + std::to_string(body) + " bytes");
    out.reserve(points);
    std::size_t k = 0;
    while (k < points && src.line(line)) {
      const auto t = split(line);
      if (t.empty()) continue;
      if (t.size() != total)
        src.failLine("point " + std::to_string(k) + ": expected " + std::to_string(total) +
                     " values, found " + std::to_string(t.size()));
      double xyz[3];
      for (int c = 0; c < 3; ++c) {
        const std::string& tok = t[first[static_cast<std::size_t>(slot_field[c])]];
        if (!parseNumber(tok, xyz[c]))
          src.failLine("point " + std::to_string(k) + ": '" + tok + "' is not a number");
      }
      addPoint(out, xyz[0], xyz[1], xyz[2],
               [&] { src.failLine("point " + std::to_string(k) + " has an infinite coordinate"); });
      ++k;
    }
    if (k < points)
      src.fail("truncated: POINTS " + std::to_string(points) + " but the data has " +
               std::to_string(k));
    return out;
  }

  std::vector<std::size_t> offset(fields.size());
  std::size_t stride = 0;
  for (std::size_t i = 0; i < fields.size(); ++i)
    offset[i] = stride, stride += sizes[i] * counts[i];
  const std::size_t start = src.offset();
  if (data == "binary") {
    if (!fits(points, stride, body))
      src.fail("truncated binary data: POINTS " + std::to_string(points) + " need " +
               (fits(points, stride, std::numeric_limits<std::size_t>::max())
                    ? std::to_string(points * stride)
                    : std::string("more than 2^64")) +
               " bytes, the file has " + std::to_string(body));
    out.reserve(points);
    for (std::size_t k = 0; k < points; ++k) {
      const std::size_t base = start + k * stride;
      double xyz[3];
      for (int c = 0; c < 3; ++c) {
        const std::size_t f = static_cast<std::size_t>(slot_field[c]);
        xyz[c] = readScalar(src.bytes(base + offset[f]), scalar[f], true);
      }
      addPoint(out, xyz[0], xyz[1], xyz[2],
               [&] { src.fail("point " + std::to_string(k) + " has an infinite coordinate"); });
    }
    return out;
  }

  // binary_compressed (PCL): uint32 compressed size, uint32 uncompressed size, LZF data;
  // the uncompressed data holds the fields one after the other, each for every point.
  if (body < 8) src.fail("truncated binary_compressed data: no compressed and uncompressed sizes");
  const std::size_t compressed =
      static_cast<std::size_t>(readScalar(src.bytes(start), Scalar::UInt32, true));
  const std::size_t uncompressed =
      static_cast<std::size_t>(readScalar(src.bytes(start + 4), Scalar::UInt32, true));
  if (compressed > body - 8)
    src.fail("truncated binary_compressed data: a compressed size of " +
             std::to_string(compressed) + " bytes, the file has " + std::to_string(body - 8));
  if (!fits(points, stride, uncompressed) || points * stride != uncompressed)
    src.fail("PCD binary_compressed: POINTS " + std::to_string(points) + " of " +
             std::to_string(stride) + " bytes do not make the uncompressed size " +
             std::to_string(uncompressed));
  if (!fits(uncompressed / kLzfMaxRatio, 1, compressed))
    src.fail("PCD binary_compressed: an uncompressed size of " + std::to_string(uncompressed) +
             " bytes cannot come from " + std::to_string(compressed) + " bytes of LZF data");
  std::vector<unsigned char> raw(uncompressed);
  const std::string problem =
      lzfDecompress(reinterpret_cast<const unsigned char*>(src.bytes(start + 8)), compressed, raw);
  if (!problem.empty()) src.fail("PCD binary_compressed: corrupt LZF data: " + problem);
  out.reserve(points);
  for (std::size_t k = 0; k < points; ++k) {
    double xyz[3];
    for (int c = 0; c < 3; ++c) {
      const std::size_t f = static_cast<std::size_t>(slot_field[c]);
      const std::size_t at = points * offset[f] + k * sizes[f] * counts[f];
      xyz[c] = readScalar(reinterpret_cast<const char*>(raw.data() + at), scalar[f], true);
    }
    addPoint(out, xyz[0], xyz[1], xyz[2],
             [&] { src.fail("point " + std::to_string(k) + " has an infinite coordinate"); });
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// XYZ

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

}  // namespace

std::vector<Eigen::Vector3d> readPointCloud(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext != ".ply" && ext != ".pcd" && ext != ".xyz" && ext != ".txt" && ext != ".pts")
    throw Error(path + ": unknown point-cloud extension '" + ext +
                "' (.ply, .pcd, or .xyz/.txt/.pts for x y z text)");
  Source src(path);
  if (ext == ".ply") return readPly(src);
  if (ext == ".pcd") return readPcd(src);
  return readXyz(src);
}

}  // namespace nspg
