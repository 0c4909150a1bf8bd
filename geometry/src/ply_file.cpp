// PLY meshes, read here rather than by assimp: assimp 5.2.5 (Debian 12) crashes on truncated
// binary PLY data (segmentation fault), aborts on ASCII files with missing faces and loops
// forever on a header without end_header (measured, docs/map_files.md). This reader checks
// every count against the bytes there before it reads or allocates.
//
// Supported: `format ascii 1.0`, `binary_little_endian 1.0`, `binary_big_endian 1.0`; any
// elements and scalar or list properties (skipped unless used); the vertex element's x, y, z
// (any scalar type) and the face element's `vertex_indices` / `vertex_index` list (polygons
// are fanned into triangles).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "map_file_internal.h"

namespace uavnav::geometry::internal {
namespace {

using core::FormatNumber;

enum class Format { kAscii, kLittle, kBig };

struct Property {
  std::string name;
  int type_bytes = 0;     // scalar, or a list's items
  bool floating = false;  // float / double
  bool is_signed = true;
  bool list = false;
  int count_bytes = 0;  // a list's count type
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

// Bytes of a PLY scalar type name, 0 if it is none; sets floating and signedness.
int TypeBytes(const std::string& t, bool* floating, bool* is_signed) {
  *floating = t == "float" || t == "float32" || t == "double" || t == "float64";
  *is_signed = !(t == "uchar" || t == "uint8" || t == "ushort" || t == "uint16" || t == "uint" ||
                 t == "uint32");
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
  if (t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

class Reader {
 public:
  Reader(const std::string& bytes, size_t at, Format format, const MapFileSpec& spec)
      : bytes_(bytes), at_(at), format_(format), spec_(spec) {}

  // One scalar of the given type as a double.
  double Scalar(int size, bool floating, bool is_signed) {
    if (format_ == Format::kAscii) return AsciiNumber();
    if (at_ + static_cast<size_t>(size) > bytes_.size()) {
      FailMap(spec_, "truncated ply: the data ends at byte " + std::to_string(bytes_.size()) +
                         " inside an element");
    }
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + at_, static_cast<size_t>(size));
    at_ += static_cast<size_t>(size);
    if (format_ == Format::kBig) std::reverse(raw, raw + size);
    if (floating) {
      if (size == 4) {
        float f;
        std::memcpy(&f, raw, 4);
        return f;
      }
      double d;
      std::memcpy(&d, raw, 8);
      return d;
    }
    uint64_t u = 0;
    for (int k = size - 1; k >= 0; --k) u = (u << 8) | raw[k];
    if (is_signed && size < 8 && (u >> (8 * size - 1)) != 0) {
      return static_cast<double>(static_cast<int64_t>(u) - (int64_t{1} << (8 * size)));
    }
    return static_cast<double>(u);
  }
  size_t remaining() const { return bytes_.size() - at_; }

 private:
  double AsciiNumber() {
    while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) ++at_;
    if (at_ >= bytes_.size()) {
      FailMap(spec_, "truncated ply: the data ends at byte " + std::to_string(bytes_.size()) +
                         " before the last element");
    }
    size_t end = at_;
    while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) ++end;
    const std::string token = bytes_.substr(at_, std::min<size_t>(end - at_, 64));
    char* stop = nullptr;
    const double value = std::strtod(token.c_str(), &stop);
    if (token.empty() || stop != token.c_str() + token.size()) {
      FailMap(spec_, "malformed ply: '" + token.substr(0, 20) + "' at byte " + std::to_string(at_) +
                         " is not a number");
    }
    at_ = end;
    return value;
  }

  const std::string& bytes_;
  size_t at_;
  Format format_;
  const MapFileSpec& spec_;
};

}  // namespace

void ReadPly(const std::string& bytes, const MapFileSpec& spec,
             std::vector<Eigen::Vector3d>* vertices, std::vector<std::vector<int64_t>>* faces) {
  // The header: text lines up to end_header, at most 64 KB.
  size_t at = 0;
  Format format = Format::kAscii;
  bool seen_format = false;
  std::vector<Element> elements;
  for (int line_number = 1;; ++line_number) {
    const size_t end = bytes.find('\n', at);
    if (end == std::string::npos || end > 65536) {
      FailMap(spec, "malformed ply: the header has no end_header line");
    }
    std::string line = bytes.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at = end + 1;
    std::istringstream words(line);
    std::string key;
    words >> key;
    const auto bad = [&](const std::string& what) {
      FailMap(spec, "malformed ply: header line " + std::to_string(line_number) + ": " + what);
    };
    if (line_number == 1) {
      if (key != "ply") FailMap(spec, "not a ply file: the first line is not 'ply'");
      continue;
    }
    if (key == "end_header") break;
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      std::string name, version;
      words >> name >> version;
      if (name == "ascii")
        format = Format::kAscii;
      else if (name == "binary_little_endian")
        format = Format::kLittle;
      else if (name == "binary_big_endian")
        format = Format::kBig;
      else
        bad("unknown format '" + name + "'");
      seen_format = true;
    } else if (key == "element") {
      Element e;
      long double count = -1;
      words >> e.name >> count;
      if (!words || !(count >= 0) || count > 4e9) bad("element needs a name and a count");
      e.count = static_cast<uint64_t>(count);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) bad("a property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        bool f, s;
        p.list = true;
        p.count_bytes = TypeBytes(count_type, &f, &s);
        if (p.count_bytes == 0 || f) bad("a list needs an integer count type");
        p.type_bytes = TypeBytes(item_type, &p.floating, &p.is_signed);
      } else {
        words >> p.name;
        p.type_bytes = TypeBytes(type, &p.floating, &p.is_signed);
      }
      if (p.type_bytes == 0 || p.name.empty()) bad("unknown property type or no name");
      elements.back().properties.push_back(p);
    } else {
      bad("unknown keyword '" + key.substr(0, 20) + "'");
    }
  }
  if (!seen_format) FailMap(spec, "malformed ply: no format line");

  Reader in(bytes, at, format, spec);
  for (const Element& e : elements) {
    // Every instance takes at least one byte (binary: its fixed part): a count the data cannot
    // hold is refused before anything is allocated.
    size_t least = 0;
    for (const Property& p : e.properties) {
      least += static_cast<size_t>(p.list ? p.count_bytes : p.type_bytes);
    }
    if (format == Format::kAscii) least = std::min<size_t>(least, 2);
    if (least > 0 && e.count > in.remaining() / least) {
      FailMap(spec, "truncated ply: " + std::to_string(e.count) + " " + e.name +
                        " elements do not fit in the file");
    }
    if (e.properties.empty()) continue;  // nothing to read
    const bool vertex = e.name == "vertex";
    const bool face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, indices = -1;
    for (size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if (vertex && !p.list && p.name == "x") ix = static_cast<int>(k);
      if (vertex && !p.list && p.name == "y") iy = static_cast<int>(k);
      if (vertex && !p.list && p.name == "z") iz = static_cast<int>(k);
      if (face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        indices = static_cast<int>(k);
      }
    }
    if (vertex && (ix < 0 || iy < 0 || iz < 0))
      FailMap(spec, "malformed ply: vertices without x, y, z");
    if (vertex) vertices->reserve(e.count);
    for (uint64_t n = 0; n < e.count; ++n) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      std::vector<int64_t> polygon;
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (!p.list) {
          const double value = in.Scalar(p.type_bytes, p.floating, p.is_signed);
          if (static_cast<int>(k) == ix) v.x() = value;
          if (static_cast<int>(k) == iy) v.y() = value;
          if (static_cast<int>(k) == iz) v.z() = value;
          continue;
        }
        const double count = in.Scalar(p.count_bytes, false, false);
        if (!(count >= 0) || count > 1e6 || count != std::floor(count)) {
          FailMap(spec, "malformed ply: a list of " + FormatNumber(count) + " entries");
        }
        for (int j = 0; j < static_cast<int>(count); ++j) {
          const double value = in.Scalar(p.type_bytes, p.floating, p.is_signed);
          if (static_cast<int>(k) == indices) {
            if (!(value >= 0) || value != std::floor(value) || value > 4e9) {
              FailMap(spec, "malformed ply: face " + std::to_string(n) + " has index " +
                                FormatNumber(value));
            }
            polygon.push_back(static_cast<int64_t>(value));
          }
        }
      }
      if (vertex) vertices->push_back(v);
      if (face && polygon.size() >= 3) faces->push_back(std::move(polygon));
    }
  }
}

}  // namespace uavnav::geometry::internal
