#include "partsynth/io/ply_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "partsynth/core/byte_order.h"
#include "partsynth/core/error.h"
#include "partsynth/io/face_components.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {
namespace {

using text::quoted;

enum class PlyType : uint8_t { none, i8, u8, i16, u16, i32, u32, f32, f64 };

PlyType parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return PlyType::i8;
  if (s == "uchar" || s == "uint8") return PlyType::u8;
  if (s == "short" || s == "int16") return PlyType::i16;
  if (s == "ushort" || s == "uint16") return PlyType::u16;
  if (s == "int" || s == "int32") return PlyType::i32;
  if (s == "uint" || s == "uint32") return PlyType::u32;
  if (s == "float" || s == "float32") return PlyType::f32;
  if (s == "double" || s == "float64") return PlyType::f64;
  return PlyType::none;
}

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::i8:
    case PlyType::u8:
      return 1;
    case PlyType::i16:
    case PlyType::u16:
      return 2;
    case PlyType::i32:
    case PlyType::u32:
    case PlyType::f32:
      return 4;
    case PlyType::f64:
      return 8;
    case PlyType::none:
      break;
  }
  return 0;
}

bool is_integer_type(PlyType t) {
  return t != PlyType::f32 && t != PlyType::f64 && t != PlyType::none;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::none;
  PlyType count_type = PlyType::none;  ///< != none for list properties
  bool is_list() const { return count_type != PlyType::none; }
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> props;
};

enum class PlyFormat { ascii, binary_le, binary_be };

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::vector<std::string> label_names, component_names;
  long body_first_line = 0;  ///< line number of the first body line (ascii)
  size_t body_offset = 0;
};

/// names[i] = name; indices at or beyond `limit` (the file's size) are ignored so that a header
/// comment cannot make the reader allocate more than the file is long.
void set_indexed_name(std::vector<std::string>& names, long long i, std::string_view name,
                      size_t limit) {
  if (i < 0 || i > 1'000'000 || static_cast<size_t>(i) >= limit) return;
  if (names.size() <= static_cast<size_t>(i)) names.resize(static_cast<size_t>(i) + 1);
  names[static_cast<size_t>(i)] = std::string(name);
}

PlyHeader parse_header(const std::string& fname, std::string_view data) {
  PlyHeader h;
  text::LineReader lines(data);
  std::string_view line;
  auto fail = [&](const std::string& problem) -> void {
    throw InputError(fname, "line " + std::to_string(lines.line_no()), problem);
  };
  if (!lines.next(line) || text::trim(line) != "ply")
    throw InputError(fname, "header", "not a PLY file (the first line must be 'ply')");
  bool have_format = false, ended = false;
  while (lines.next(line)) {
    text::Tokens t(line);
    std::string_view kw;
    if (!t.next(kw)) continue;
    if (kw == "end_header") {
      ended = true;
      break;
    }
    if (kw == "comment" || kw == "obj_info") {
      if (kw == "comment") {
        std::string_view tag, num;
        if (t.next(tag) && (tag == "partsynth-label" || tag == "partsynth-component") &&
            t.next(num)) {
          long long i;
          if (text::parse_int(num, i))
            set_indexed_name(tag == "partsynth-label" ? h.label_names : h.component_names, i,
                             t.rest(), data.size());
        }
      }
      continue;
    }
    if (kw == "format") {
      std::string_view f;
      t.next(f);
      if (f == "ascii")
        h.format = PlyFormat::ascii;
      else if (f == "binary_little_endian")
        h.format = PlyFormat::binary_le;
      else if (f == "binary_big_endian")
        h.format = PlyFormat::binary_be;
      else
        fail("unknown PLY format " + quoted(f));
      have_format = true;
      continue;
    }
    if (kw == "element") {
      PlyElement e;
      std::string_view name, count;
      if (!t.next(name) || !t.next(count)) fail("expected 'element <name> <count>'");
      if (!text::parse_int(count, e.count) || e.count < 0)
        fail("element count " + quoted(count) + " is not a non-negative integer");
      e.name = std::string(name);
      // A second element of one name would be read into the same arrays with its own property
      // layout (a face element with labels and one without: fewer labels than faces).
      for (const PlyElement& other : h.elements)
        if (other.name == e.name) fail("element " + text::quoted(e.name) + " is declared twice");
      h.elements.push_back(std::move(e));
      continue;
    }
    if (kw == "property") {
      if (h.elements.empty()) fail("property before any element");
      PlyProperty p;
      std::string_view a, b, c, d;
      if (!t.next(a)) fail("expected 'property <type> <name>'");
      if (a == "list") {
        if (!t.next(b) || !t.next(c) || !t.next(d))
          fail("expected 'property list <count type> <value type> <name>'");
        p.count_type = parse_type(b);
        p.type = parse_type(c);
        if (p.count_type == PlyType::none) fail("unknown property type " + quoted(b));
        if (p.type == PlyType::none) fail("unknown property type " + quoted(c));
        if (!is_integer_type(p.count_type))
          fail("list count type " + quoted(b) + " must be an integer type");
        p.name = std::string(d);
      } else {
        if (!t.next(b)) fail("expected 'property <type> <name>'");
        p.type = parse_type(a);
        if (p.type == PlyType::none) fail("unknown property type " + quoted(a));
        p.name = std::string(b);
      }
      h.elements.back().props.push_back(std::move(p));
      continue;
    }
    fail("unknown header keyword " + quoted(kw));
  }
  if (!ended) throw InputError(fname, "header", "unexpected end of file: no 'end_header' line");
  if (!have_format) throw InputError(fname, "header", "missing 'format' line");
  h.body_first_line = lines.line_no() + 1;
  h.body_offset = static_cast<size_t>(lines.position() - data.data());
  return h;
}

/// Value source for ascii bodies: whitespace-separated tokens, line numbers for messages.
class AsciiBody {
 public:
  AsciiBody(const std::string& fname, std::string_view body, long first_line)
      : fname_(fname), p_(body.data()), e_(body.data() + body.size()), line_(first_line) {}

  void set_context(const std::string* elem, long long index) {
    elem_ = elem;
    index_ = index;
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(fname_, "line " + std::to_string(line_),
                     *elem_ + " " + std::to_string(index_) + ": " + problem);
  }
  [[noreturn]] void fail_eof(long long announced) const {
    throw InputError(fname_, *elem_ + " " + std::to_string(index_),
                     "unexpected end of file: the header says " + std::to_string(announced) + " '" +
                         *elem_ + "' elements but the data ends at element " +
                         std::to_string(index_));
  }
  bool at_end() {
    skip_space();
    return p_ >= e_;
  }
  std::string_view token() {
    const long before = line_;
    skip_space();
    if (p_ >= e_) {
      line_ = before;  // report the line the data stopped on
      fail("unexpected end of file");
    }
    const char* s = p_;
    while (p_ < e_ && !text::is_blank(*p_) && *p_ != '\n') ++p_;
    return std::string_view(s, static_cast<size_t>(p_ - s));
  }
  long long read_int(PlyType) {
    std::string_view tok = token();
    long long v;
    if (!text::parse_int(tok, v)) fail(quoted(tok) + " is not an integer");
    return v;
  }
  double read_real(PlyType t) {
    std::string_view tok = token();
    if (is_integer_type(t)) {
      long long v;
      if (!text::parse_int(tok, v)) fail(quoted(tok) + " is not an integer");
      return static_cast<double>(v);
    }
    double v;
    if (!text::parse_double(tok, v)) fail(quoted(tok) + " is not a number");
    return v;
  }
  void skip(PlyType) { token(); }
  void skip_n(PlyType, long long n) {
    for (long long i = 0; i < n; ++i) token();
  }
  void skip_fixed(const PlyElement& e, long long) {  // no fast path for ascii
    for (const PlyProperty& p : e.props) skip(p.type);
  }

 private:
  void skip_space() {
    while (p_ < e_ && (text::is_blank(*p_) || *p_ == '\n')) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
  }
  const std::string& fname_;
  const char* p_;
  const char* e_;
  long line_;
  const std::string* elem_ = nullptr;
  long long index_ = 0;
};

/// Value source for binary bodies of either byte order.
template <bool BigEndian>
class BinaryBody {
 public:
  BinaryBody(const std::string& fname, std::string_view body)
      : fname_(fname),
        p_(reinterpret_cast<const unsigned char*>(body.data())),
        e_(p_ + body.size()) {}

  void set_context(const std::string* elem, long long index) {
    elem_ = elem;
    index_ = index;
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(fname_, *elem_ + " " + std::to_string(index_), problem);
  }
  [[noreturn]] void fail_eof(long long announced) const {
    throw InputError(fname_, *elem_ + " " + std::to_string(index_),
                     "unexpected end of file (binary data truncated): the header says " +
                         std::to_string(announced) + " '" + *elem_ + "' elements");
  }
  bool at_end() const { return p_ >= e_; }
  long long read_int(PlyType t) {
    switch (t) {
      case PlyType::i8:
        return get<int8_t>();
      case PlyType::u8:
        return get<uint8_t>();
      case PlyType::i16:
        return get<int16_t>();
      case PlyType::u16:
        return get<uint16_t>();
      case PlyType::i32:
        return get<int32_t>();
      case PlyType::u32:
        return get<uint32_t>();
      case PlyType::f32:
      case PlyType::f64: {
        double d = read_real(t);
        if (!(d == std::floor(d)) || std::fabs(d) > 9e15)
          fail("value " + std::to_string(d) + " is not an integer");
        return static_cast<long long>(d);
      }
      case PlyType::none:
        break;
    }
    fail("bad property type");
  }
  double read_real(PlyType t) {
    switch (t) {
      case PlyType::f32:
        return static_cast<double>(get<float>());
      case PlyType::f64:
        return get<double>();
      default:
        return static_cast<double>(read_int(t));
    }
  }
  void skip(PlyType t) { skip_bytes(type_size(t)); }
  void skip_n(PlyType t, long long n) {
    const size_t sz = type_size(t);
    if (n < 0 || static_cast<unsigned long long>(n) > static_cast<size_t>(e_ - p_) / sz)
      fail("unexpected end of file (binary data truncated)");
    p_ += static_cast<size_t>(n) * sz;
  }
  /// Skip `count` instances of an element; one jump when it has no list properties.
  void skip_fixed(const PlyElement& e, long long instance) {
    size_t stride = 0;
    for (const PlyProperty& p : e.props) {
      if (p.is_list()) {
        stride = 0;
        break;
      }
      stride += type_size(p.type);
    }
    if (stride > 0) {
      skip_bytes(stride);
      return;
    }
    (void)instance;
    for (const PlyProperty& p : e.props) {
      if (p.is_list())
        skip_n(p.type, read_int(p.count_type));
      else
        skip(p.type);
    }
  }

 private:
  void skip_bytes(size_t n) {
    if (static_cast<size_t>(e_ - p_) < n) fail("unexpected end of file (binary data truncated)");
    p_ += n;
  }
  template <class T>
  T get() {
    if (static_cast<size_t>(e_ - p_) < sizeof(T))
      fail("unexpected end of file (binary data truncated)");
    const T v = load_bytes<T>(p_, BigEndian ? std::endian::big : std::endian::little);
    p_ += sizeof(T);
    return v;
  }
  const std::string& fname_;
  const unsigned char* p_;
  const unsigned char* e_;
  const std::string* elem_ = nullptr;
  long long index_ = 0;
};

struct PlyData {
  std::vector<double> V;
  std::vector<int> F, labels, components;
  std::vector<int> vertex_colors, face_colors;  ///< 0xRRGGBB, when the element has red/green/blue
  bool has_vertex = false, has_face = false, has_labels = false, has_components = false;
};

int find_prop(const PlyElement& e, std::string_view name) {
  for (size_t i = 0; i < e.props.size(); ++i)
    if (e.props[i].name == name) return static_cast<int>(i);
  return -1;
}

/// Indices of the scalar properties red, green and blue of `e`, or false when one is missing.
bool find_color(const PlyElement& e, int rgb[3]) {
  const char* names[3] = {"red", "green", "blue"};
  for (int k = 0; k < 3; ++k) {
    rgb[k] = find_prop(e, names[k]);
    if (rgb[k] < 0 || e.props[static_cast<size_t>(rgb[k])].is_list()) return false;
  }
  return true;
}

/// One colour channel as 0..255: integer types as they are (clamped), float types scaled from
/// [0, 1].
int channel_byte(double v, PlyType t) {
  if (!is_integer_type(t)) v = std::round(v * 255.0);
  if (!(v >= 0)) return 0;  // also NaN
  return v > 255 ? 255 : static_cast<int>(v);
}

/// Fewest bytes one instance of `e` can take in the body, to cap reservations so that a lying
/// header cannot exhaust memory (the data then ends early and fails with a clear error).
size_t min_instance_bytes(const PlyElement& e, PlyFormat format) {
  size_t n = 0;
  for (const PlyProperty& p : e.props)
    n += format == PlyFormat::ascii ? 2 : type_size(p.is_list() ? p.count_type : p.type);
  return std::max<size_t>(n, 1);
}

template <class Body>
void read_body(Body& b, const std::string& fname, const PlyHeader& h, size_t body_bytes,
               PlyData& out) {
  long long nv = 0;
  for (const PlyElement& e : h.elements)
    if (e.name == "vertex") nv = e.count;
  const PlyElement* current = nullptr;
  const auto cap = [&](long long n) {
    const auto fit =
        static_cast<long long>(body_bytes / min_instance_bytes(*current, h.format)) + 1;
    return static_cast<size_t>(std::min(n, fit));
  };
  std::vector<int> poly;
  for (const PlyElement& e : h.elements) {
    const long long n = e.count;
    current = &e;
    if (e.name == "vertex") {
      const int xi = find_prop(e, "x"), yi = find_prop(e, "y"), zi = find_prop(e, "z");
      int rgb[3];
      const bool colored = find_color(e, rgb);
      out.V.reserve(cap(n) * 3);
      if (colored) out.vertex_colors.reserve(cap(n));
      for (long long i = 0; i < n; ++i) {
        b.set_context(&e.name, i);
        if (b.at_end()) b.fail_eof(n);
        double xyz[3] = {0, 0, 0};
        int color = 0;
        for (int j = 0; j < static_cast<int>(e.props.size()); ++j) {
          const PlyProperty& p = e.props[static_cast<size_t>(j)];
          if (p.is_list()) {
            long long c = b.read_int(p.count_type);
            if (c < 0) b.fail("negative list count " + std::to_string(c));
            b.skip_n(p.type, c);
          } else if (colored && (j == rgb[0] || j == rgb[1] || j == rgb[2])) {
            const int shift = j == rgb[0] ? 16 : j == rgb[1] ? 8 : 0;
            color |= channel_byte(b.read_real(p.type), p.type) << shift;
          } else if (j == xi || j == yi || j == zi) {
            double v = b.read_real(p.type);
            if (!std::isfinite(v))
              b.fail("non-finite coordinate " + p.name + " = " + std::to_string(v));
            xyz[j == xi ? 0 : j == yi ? 1 : 2] = v;
          } else {
            b.skip(p.type);
          }
        }
        out.V.insert(out.V.end(), xyz, xyz + 3);
        if (colored) out.vertex_colors.push_back(color);
      }
    } else if (e.name == "face") {
      int vi = find_prop(e, "vertex_indices");
      if (vi < 0) vi = find_prop(e, "vertex_index");
      const int li = find_prop(e, "label"), ci = find_prop(e, "component");
      int rgb[3];
      const bool colored = find_color(e, rgb);
      out.F.reserve(cap(n) * 3);
      if (colored) out.face_colors.reserve(cap(n));
      if (li >= 0) out.labels.reserve(cap(n));
      if (ci >= 0) out.components.reserve(cap(n));
      for (long long i = 0; i < n; ++i) {
        b.set_context(&e.name, i);
        if (b.at_end()) b.fail_eof(n);
        int label = -1, comp = 0, color = 0;
        poly.clear();
        for (int j = 0; j < static_cast<int>(e.props.size()); ++j) {
          const PlyProperty& p = e.props[static_cast<size_t>(j)];
          if (j == vi) {
            long long c = b.read_int(p.count_type);
            if (c < 3) b.fail("face has " + std::to_string(c) + " vertices (need at least 3)");
            for (long long k = 0; k < c; ++k) {
              long long idx = b.read_int(p.type);
              if (idx < 0 || idx >= nv)
                b.fail("vertex index " + std::to_string(idx) + " out of range [0, " +
                       std::to_string(nv) + ")");
              poly.push_back(static_cast<int>(idx));
            }
          } else if (p.is_list()) {
            long long c = b.read_int(p.count_type);
            if (c < 0) b.fail("negative list count " + std::to_string(c));
            b.skip_n(p.type, c);
          } else if (j == li) {
            long long v = b.read_int(p.type);
            if (v < -1 || v > INT_MAX)
              b.fail("label " + std::to_string(v) +
                     " is invalid (labels are >= 0, or -1 for unlabeled)");
            label = static_cast<int>(v);
          } else if (j == ci) {
            long long v = b.read_int(p.type);
            if (v < 0 || v > INT_MAX)
              b.fail("component " + std::to_string(v) + " is invalid (must be >= 0)");
            comp = static_cast<int>(v);
          } else if (colored && (j == rgb[0] || j == rgb[1] || j == rgb[2])) {
            const int shift = j == rgb[0] ? 16 : j == rgb[1] ? 8 : 0;
            color |= channel_byte(b.read_real(p.type), p.type) << shift;
          } else {
            b.skip(p.type);
          }
        }
        for (size_t k = 1; k + 1 < poly.size(); ++k) {
          out.F.push_back(poly[0]);
          out.F.push_back(poly[k]);
          out.F.push_back(poly[k + 1]);
          if (li >= 0) out.labels.push_back(label);
          if (ci >= 0) out.components.push_back(comp);
          if (colored) out.face_colors.push_back(color);
        }
      }
    } else {
      for (long long i = 0; i < n; ++i) {
        b.set_context(&e.name, i);
        if (b.at_end()) b.fail_eof(n);
        b.skip_fixed(e, i);
      }
    }
  }
  (void)fname;
}

}  // namespace

MeshFile read_ply(const std::filesystem::path& path) {
  const FileView file(path);
  return parse_ply(file.bytes(), path);
}

MeshFile parse_ply(std::string_view data, const std::filesystem::path& path) {
  const std::string fname = path.string();
  const PlyHeader h = parse_header(fname, data);

  // Header-level checks: the elements and properties we need.
  const PlyElement* ve = nullptr;
  const PlyElement* fe = nullptr;
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex" && !ve) ve = &e;
    if (e.name == "face" && !fe) fe = &e;
  }
  if (!ve) throw InputError(fname, "header", "no 'vertex' element");
  if (!fe) throw InputError(fname, "header", "no 'face' element");
  if (ve->count > INT_MAX || fe->count > INT_MAX)
    throw InputError(fname, "header", "element count too large");
  for (const char* c : {"x", "y", "z"}) {
    int i = find_prop(*ve, c);
    if (i < 0)
      throw InputError(fname, "header",
                       std::string("element 'vertex' has no property '") + c + "'");
    if (ve->props[static_cast<size_t>(i)].is_list())
      throw InputError(fname, "header",
                       std::string("vertex property '") + c + "' must not be a list");
  }
  int vi = find_prop(*fe, "vertex_indices");
  if (vi < 0) vi = find_prop(*fe, "vertex_index");
  if (vi < 0)
    throw InputError(fname, "header",
                     "element 'face' has no list property 'vertex_indices' or 'vertex_index'");
  const PlyProperty& vp = fe->props[static_cast<size_t>(vi)];
  if (!vp.is_list() || !is_integer_type(vp.type))
    throw InputError(fname, "header", "face property '" + vp.name + "' must be a list of integers");
  for (const char* c : {"label", "component"}) {
    int i = find_prop(*fe, c);
    if (i >= 0 && (fe->props[static_cast<size_t>(i)].is_list() ||
                   !is_integer_type(fe->props[static_cast<size_t>(i)].type)))
      throw InputError(fname, "header",
                       std::string("face property '") + c + "' must be a scalar integer");
  }
  if (fe->count == 0) throw InputError(fname, "header", "the mesh has no faces (element face 0)");

  PlyData d;
  std::string_view body(data.data() + h.body_offset, data.size() - h.body_offset);
  if (h.format == PlyFormat::ascii) {
    AsciiBody b(fname, body, h.body_first_line);
    read_body(b, fname, h, body.size(), d);
  } else if (h.format == PlyFormat::binary_le) {
    BinaryBody<false> b(fname, body);
    read_body(b, fname, h, body.size(), d);
  } else {
    BinaryBody<true> b(fname, body);
    read_body(b, fname, h, body.size(), d);
  }

  MeshFile out;
  Shape& s = out.shape;
  const auto nverts = static_cast<Eigen::Index>(d.V.size() / 3);
  const auto ntris = static_cast<Eigen::Index>(d.F.size() / 3);
  s.mesh.V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(d.V.data(),
                                                                                         nverts, 3);
  s.mesh.F = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(d.F.data(),
                                                                                      ntris, 3);
  if (find_prop(*fe, "label") >= 0) {
    out.has_labels = true;
    s.labels = Eigen::Map<const Eigen::VectorXi>(d.labels.data(), ntris);
  } else {
    s.labels = Eigen::VectorXi::Constant(ntris, -1);
  }
  if (find_prop(*fe, "component") >= 0) {
    s.components = Eigen::Map<const Eigen::VectorXi>(d.components.data(), ntris);
    s.component_names = h.component_names;
  } else {
    s.components = face_components(s.mesh.F, static_cast<int>(nverts));
  }
  out.raw_label_names = h.label_names;
  if (!d.face_colors.empty()) {
    out.face_colors = std::move(d.face_colors);
  } else if (!d.vertex_colors.empty()) {
    // A face takes the colour two or three of its corners share, else its first corner's.
    out.face_colors.resize(static_cast<size_t>(ntris));
    for (Eigen::Index f = 0; f < ntris; ++f) {
      const int a = d.vertex_colors[static_cast<size_t>(s.mesh.F(f, 0))],
                b = d.vertex_colors[static_cast<size_t>(s.mesh.F(f, 1))],
                c = d.vertex_colors[static_cast<size_t>(s.mesh.F(f, 2))];
      out.face_colors[static_cast<size_t>(f)] = (b == c && a != b) ? b : a;
    }
  }
  finish_mesh_file(out, path);
  return out;
}

}  // namespace partsynth
