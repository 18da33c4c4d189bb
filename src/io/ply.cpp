// PLY point clouds: ascii, binary little and big endian; x y z float or double vertex
// properties, other properties and elements skipped by their types.

#include "io/point_cloud_source.hpp"

namespace nspg::io::cloud {

namespace {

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

}  // namespace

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

}  // namespace nspg::io::cloud
