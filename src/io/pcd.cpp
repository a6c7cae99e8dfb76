// The PCD format (pcd.hpp): parsing any PCD v0.7 cloud, and writing one scan as PCD.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <ostream>

#include "point_fields.hpp"
#include "text_file.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/pcd.hpp"

namespace uavtrack {
namespace fs = std::filesystem;
namespace {

using detail::Scalar;

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::optional<Scalar> pcd_scalar(std::string_view type, std::string_view size) {
  const char t = type.size() == 1 ? type[0] : '?';
  const int s = size.size() == 1 ? size[0] - '0' : 0;
  if (t == 'F')
    return s == 4 ? std::optional(Scalar::f32) : s == 8 ? std::optional(Scalar::f64) : std::nullopt;
  static constexpr Scalar kSigned[] = {Scalar::i8, Scalar::i16, Scalar::i32, Scalar::i64};
  static constexpr Scalar kUnsigned[] = {Scalar::u8, Scalar::u16, Scalar::u32, Scalar::u64};
  const int k = s == 1 ? 0 : s == 2 ? 1 : s == 4 ? 2 : s == 8 ? 3 : -1;
  if (k < 0) return std::nullopt;
  if (t == 'I') return kSigned[k];
  if (t == 'U') return kUnsigned[k];
  return std::nullopt;
}

template <class T>
bool parse_number(std::string_view token, T& value) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc{} && end == token.data() + token.size();
}

/// One ASCII value into its binary slot (so both encodings decode through the same code).
bool store_ascii(std::string_view token, Scalar type, std::uint8_t* out) {
  auto put = [&]<class T>(T v) {
    if (!parse_number(token, v)) return false;
    std::memcpy(out, &v, sizeof v);
    return true;
  };
  // from_chars for floats rejects "nan"/"inf" spellings PCL writes in lower case: accept them.
  if ((type == Scalar::f32 || type == Scalar::f64) &&
      (token == "nan" || token == "-nan" || token == "NaN" || token == "inf" || token == "-inf")) {
    const double v = token.find("nan") != std::string_view::npos || token == "NaN"
                         ? std::nan("")
                         : (token[0] == '-' ? -HUGE_VAL : HUGE_VAL);
    return type == Scalar::f32 ? put(static_cast<float>(v)), true : (std::memcpy(out, &v, 8), true);
  }
  switch (type) {
    case Scalar::i8:
      return put(std::int8_t{});
    case Scalar::u8:
      return put(std::uint8_t{});
    case Scalar::i16:
      return put(std::int16_t{});
    case Scalar::u16:
      return put(std::uint16_t{});
    case Scalar::i32:
      return put(std::int32_t{});
    case Scalar::u32:
      return put(std::uint32_t{});
    case Scalar::i64:
      return put(std::int64_t{});
    case Scalar::u64:
      return put(std::uint64_t{});
    case Scalar::f32:
      return put(float{});
    case Scalar::f64:
      return put(double{});
  }
  return false;
}

struct PcdField {
  std::string name;
  Scalar type;
  std::uint32_t count;
  std::uint32_t offset;
};

}  // namespace

PcdCloud parse_pcd(std::string_view bytes, const fs::path& source, std::int64_t stamp_ns) {
  std::vector<std::string_view> names, sizes, types, counts;
  std::uint64_t width = 0, height = 1, points = 0;
  bool have_points = false;
  std::size_t points_line = 0;
  std::string data_kind;
  std::size_t pos = 0, line_no = 0;
  auto fail_line = [&](const std::string& what) -> void {
    throw InputError(source, at_line(line_no), what);
  };
  while (data_kind.empty()) {
    if (pos >= bytes.size()) throw InputError(source, at_line(line_no + 1), "header without DATA");
    const std::size_t end = std::min(bytes.find('\n', pos), bytes.size());
    std::string_view line = bytes.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string_view> t = split(line);
    if (t.empty()) continue;
    const std::string_view key = t[0];
    t.erase(t.begin());
    auto number = [&](std::uint64_t& v) {
      if (t.size() != 1 || !parse_number(t[0], v))
        fail_line("expected one integer after " + std::string(key));
    };
    if (key == "VERSION" || key == "VIEWPOINT")
      continue;
    else if (key == "FIELDS")
      names = t;
    else if (key == "SIZE")
      sizes = t;
    else if (key == "TYPE")
      types = t;
    else if (key == "COUNT")
      counts = t;
    else if (key == "WIDTH")
      number(width);
    else if (key == "HEIGHT")
      number(height);
    else if (key == "POINTS")
      number(points), have_points = true, points_line = line_no;
    else if (key == "DATA") {
      if (t.size() != 1) fail_line("expected DATA ascii|binary");
      data_kind = std::string(t[0]);
    } else
      fail_line("unknown header line '" + std::string(key) + "'");
  }
  if (names.empty() || sizes.size() != names.size() || types.size() != names.size() ||
      (!counts.empty() && counts.size() != names.size()))
    fail_line("FIELDS, SIZE, TYPE and COUNT must list the same number of fields");
  // PCL's rule: POINTS is WIDTH x HEIGHT. The product is checked for overflow first (2^64-1
  // squared wraps to 1), then a POINTS line must agree with it.
  std::uint64_t area = 0;
  if (__builtin_mul_overflow(width, height, &area))
    fail_line("WIDTH " + std::to_string(width) + " x HEIGHT " + std::to_string(height) +
              " overflows 64 bits");
  if (have_points && points != area)
    throw InputError(source, at_line(points_line),
                     "POINTS " + std::to_string(points) + " disagrees with WIDTH x HEIGHT = " +
                         std::to_string(width) + " x " + std::to_string(height) + " = " +
                         std::to_string(area));
  points = area;
  std::vector<PcdField> fields;
  std::uint64_t stride = 0;
  std::size_t values_per_point = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto type = pcd_scalar(types[i], sizes[i]);
    if (!type)
      fail_line("field '" + std::string(names[i]) + "' has unsupported TYPE " +
                std::string(types[i]) + " SIZE " + std::string(sizes[i]));
    std::uint32_t count = 1;
    if (!counts.empty() && (!parse_number(counts[i], count) || count == 0 || count > 4096))
      fail_line("bad COUNT '" + std::string(counts[i]) + "'");
    fields.push_back({std::string(names[i]), *type, count, static_cast<std::uint32_t>(stride)});
    stride += detail::scalar_size(*type) * count;
    values_per_point += count;
    if (stride > (1u << 20)) fail_line("points of more than 1 MiB");
  }
  std::vector<detail::NamedField> named;
  for (const PcdField& f : fields)
    if (f.count == 1) named.push_back({f.name, f.type, f.offset});
  const auto layout =
      detail::map_point_fields(named, static_cast<std::uint32_t>(stride), source, "header");

  std::vector<std::uint8_t> packed;
  const std::uint8_t* records = nullptr;
  if (data_kind == "binary") {
    const std::size_t available = pos <= bytes.size() ? bytes.size() - pos : 0;
    if (points > available / stride)
      throw InputError(source, at_byte(pos),
                       std::to_string(points) + " points of " + std::to_string(stride) +
                           " bytes do not fit in the " + std::to_string(available) + " bytes left");
    records = reinterpret_cast<const std::uint8_t*>(bytes.data() + pos);
  } else if (data_kind == "ascii") {
    // Memory grows with the lines present, never with the header's claim.
    std::uint64_t read = 0;
    std::vector<std::uint8_t> record(stride);
    while (pos < bytes.size() && read < points) {
      const std::size_t end = std::min(bytes.find('\n', pos), bytes.size());
      std::string_view line = bytes.substr(pos, end - pos);
      pos = end + 1;
      ++line_no;
      const auto tokens = split(line.ends_with('\r') ? line.substr(0, line.size() - 1) : line);
      if (tokens.empty()) continue;
      if (tokens.size() != values_per_point)
        fail_line("expected " + std::to_string(values_per_point) + " values, found " +
                  std::to_string(tokens.size()));
      std::size_t k = 0;
      for (const PcdField& f : fields)
        for (std::uint32_t c = 0; c < f.count; ++c, ++k)
          if (!store_ascii(tokens[k], f.type,
                           record.data() + f.offset + c * detail::scalar_size(f.type)))
            fail_line("bad value '" + std::string(tokens[k]) + "' for field " + f.name);
      packed.insert(packed.end(), record.begin(), record.end());
      ++read;
    }
    if (read < points)
      throw InputError(source, at_line(line_no),
                       "header says " + std::to_string(points) + " points, the file has " +
                           std::to_string(read));
    records = packed.data();
  } else {
    throw InputError(source, "header", "DATA " + data_kind + " is not supported (ascii, binary)");
  }
  detail::DecodedFrame frame =
      detail::decode_records(layout, records, points, stamp_ns, source, "data");
  return {std::move(frame.scan), frame.dropped_non_finite};
}

namespace {
// Built with += only: GCC 12 warns falsely (-Wrestrict) on '+' chains of short strings.
std::string quoted(std::string_view text, std::string_view after = "") {
  std::string out = "'";
  out += text;
  out += '\'';
  out += after;
  return out;
}
}  // namespace

ParsedStamp parse_seconds_ns(std::string_view text) {
  const std::size_t dot = text.find('.');
  const std::string_view whole = text.substr(0, dot);
  const std::string_view fraction = dot == std::string_view::npos ? "" : text.substr(dot + 1);
  if (whole.empty() || whole.find_first_not_of("0123456789") != std::string_view::npos ||
      fraction.find_first_not_of("0123456789") != std::string_view::npos)
    return {std::nullopt, "expected seconds, found " + quoted(text)};
  if (fraction.size() > 9 && fraction.substr(9).find_first_not_of('0') != std::string_view::npos)
    return {std::nullopt, quoted(text, " s is finer than a nanosecond")};
  std::int64_t ns = 0, scale = 100'000'000;
  for (std::size_t i = 0; i < fraction.size() && i < 9; ++i, scale /= 10)
    ns += (fraction[i] - '0') * scale;
  // Checked before multiplying: 9999999999 s is past what int64 nanoseconds hold.
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  std::int64_t seconds = 0;
  if (!parse_number(whole, seconds) || seconds > (kMax - ns) / 1'000'000'000)
    return {std::nullopt, quoted(text, " s is out of range (int64 nanoseconds end at ") +
                              std::to_string(kMax / 1'000'000'000) + " s)"};
  return {seconds * 1'000'000'000 + ns, ""};
}

ParsedStamp stamp_from_name(std::string_view stem) {
  std::size_t start = stem.size();
  while (start > 0 &&
         (std::isdigit(static_cast<unsigned char>(stem[start - 1])) || stem[start - 1] == '.'))
    --start;
  std::string_view number = stem.substr(start);
  while (!number.empty() && number.front() == '.') number.remove_prefix(1);
  if (number.empty()) return {std::nullopt, "no stamp in the name"};
  if (number.find('.') != std::string_view::npos || number.size() <= 15)
    return parse_seconds_ns(number);
  if (number.size() < 19)  // 16 digits is how microsecond stamps since the epoch look
    return {std::nullopt, quoted(number, ": ") + std::to_string(number.size()) +
                              " digits, neither seconds nor nanoseconds since the epoch (19 "
                              "digits); microseconds?"};
  std::int64_t ns = 0;
  if (!parse_number(number, ns))
    return {std::nullopt, quoted(number, " ns is out of range (int64 nanoseconds)")};
  return {ns, ""};
}

namespace {
template <class T>
void put_number(std::ostream& out, T v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round trip
  out.write(buffer, end - buffer);
}

template <class T>
void put_binary(std::ostream& out, T v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
}  // namespace

void write_pcd(std::ostream& out, const ScanView& scan, PcdEncoding encoding) {
  const std::size_t n = scan.size();
  out << "# .PCD v0.7 - Point Cloud Data file format\n"
         "VERSION 0.7\n"
         "FIELDS x y z intensity t tag line\n"
         "SIZE 4 4 4 4 4 1 1\n"
         "TYPE F F F F U U U\n"
         "COUNT 1 1 1 1 1 1 1\n"
      << "WIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA "
      << (encoding == PcdEncoding::ascii ? "ascii" : "binary") << "\n";
  for (std::size_t i = 0; i < n; ++i) {
    const float intensity = scan.reflectivity[i];
    if (encoding == PcdEncoding::binary) {
      put_binary(out, scan.x[i]);
      put_binary(out, scan.y[i]);
      put_binary(out, scan.z[i]);
      put_binary(out, intensity);
      put_binary(out, scan.offset_ns[i]);
      put_binary(out, scan.tag[i]);
      put_binary(out, scan.line[i]);
      continue;
    }
    put_number(out, scan.x[i]);
    out << ' ';
    put_number(out, scan.y[i]);
    out << ' ';
    put_number(out, scan.z[i]);
    out << ' ';
    put_number(out, intensity);
    out << ' ' << scan.offset_ns[i] << ' ' << unsigned{scan.tag[i]} << ' ' << unsigned{scan.line[i]}
        << '\n';
  }
}

}  // namespace uavtrack
