// PCD v0.7 point clouds (PCL's format): DATA ascii, binary and binary_compressed (LZF).

#include "io/point_cloud_source.hpp"

namespace nspg::io::cloud {

namespace {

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

}  // namespace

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

}  // namespace nspg::io::cloud
