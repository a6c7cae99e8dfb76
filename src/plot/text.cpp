#include "uavtrack/plot/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <filesystem>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace uavtrack::plot {
namespace {

constexpr const char* kFontDirs[] = {"/usr/share/fonts/truetype/dejavu/"};

std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) {
      out.push_back(U'?');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

// One FreeType face per weight, loaded on first use. FreeType faces are not thread-safe, so
// every use holds the mutex (the report renders from one thread; this only keeps it correct).
class Faces {
 public:
  static Faces& instance() {
    static Faces faces;
    return faces;
  }
  FT_Face face(bool bold) const { return bold && bold_ ? bold_ : regular_; }
  bool available() const { return regular_ != nullptr; }
  std::mutex& mutex() { return mutex_; }

 private:
  Faces() {
    if (FT_Init_FreeType(&library_) != 0) return;
    regular_ = load("DejaVuSans.ttf");
    bold_ = load("DejaVuSans-Bold.ttf");
  }
  ~Faces() {
    if (bold_) FT_Done_Face(bold_);
    if (regular_) FT_Done_Face(regular_);
    if (library_) FT_Done_FreeType(library_);
  }
  FT_Face load(const char* file) {
    for (const char* dir : kFontDirs) {
      const std::string path = std::string(dir) + file;
      FT_Face face = nullptr;
      if (std::filesystem::exists(path) && FT_New_Face(library_, path.c_str(), 0, &face) == 0)
        return face;
    }
    return nullptr;
  }

  FT_Library library_ = nullptr;
  FT_Face regular_ = nullptr;
  FT_Face bold_ = nullptr;
  std::mutex mutex_;
};

// Coverage mask of the text: one line, baseline at `ascent` from the top.
cv::Mat1b render_truetype(FT_Face face, std::string_view utf8, int px, bool measure_only,
                          cv::Size* size) {
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px));
  const int ascent = static_cast<int>(face->size->metrics.ascender >> 6);
  const int descent = static_cast<int>(-(face->size->metrics.descender >> 6));
  const auto codepoints = decode_utf8(utf8);
  int width = 0;
  FT_UInt previous = 0;
  struct Placed {
    int x;
    FT_UInt glyph;
  };
  std::vector<Placed> placed;
  for (char32_t cp : codepoints) {
    const FT_UInt glyph = FT_Get_Char_Index(face, cp);
    if (previous && glyph && FT_HAS_KERNING(face)) {
      FT_Vector kern;
      FT_Get_Kerning(face, previous, glyph, FT_KERNING_DEFAULT, &kern);
      width += static_cast<int>(kern.x >> 6);
    }
    if (FT_Load_Glyph(face, glyph, FT_LOAD_DEFAULT) != 0) continue;
    placed.push_back({width, glyph});
    width += static_cast<int>(face->glyph->advance.x >> 6);
    previous = glyph;
  }
  *size = cv::Size(std::max(width, 1), ascent + descent);
  if (measure_only) return {};
  cv::Mat1b mask(*size, 0);
  for (const Placed& p : placed) {
    if (FT_Load_Glyph(face, p.glyph, FT_LOAD_RENDER) != 0) continue;
    const FT_Bitmap& bitmap = face->glyph->bitmap;
    const int left = p.x + face->glyph->bitmap_left;
    const int top = ascent - face->glyph->bitmap_top;
    for (unsigned r = 0; r < bitmap.rows; ++r) {
      const int y = top + static_cast<int>(r);
      if (y < 0 || y >= mask.rows) continue;
      for (unsigned c = 0; c < bitmap.width; ++c) {
        const int x = left + static_cast<int>(c);
        if (x < 0 || x >= mask.cols) continue;
        const std::uint8_t v = bitmap.buffer[r * static_cast<unsigned>(bitmap.pitch) + c];
        mask(y, x) = std::max(mask(y, x), v);
      }
    }
  }
  return mask;
}

cv::Mat1b render_hershey(std::string_view utf8, int px, bool bold, bool measure_only,
                         cv::Size* size) {
  std::string ascii;
  for (char32_t cp : decode_utf8(utf8)) ascii += cp < 0x80 ? static_cast<char>(cp) : '?';
  const double scale = px / 24.0;
  const int thickness = bold ? 2 : 1;
  int baseline = 0;
  const cv::Size s = cv::getTextSize(ascii, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
  *size = cv::Size(s.width + 2, s.height + baseline + 2);
  if (measure_only) return {};
  cv::Mat1b mask(*size, 0);
  cv::putText(mask, ascii, {1, s.height + 1}, cv::FONT_HERSHEY_SIMPLEX, scale, 255, thickness,
              cv::LINE_AA);
  return mask;
}

cv::Mat1b render(std::string_view utf8, const TextStyle& style, bool measure_only, cv::Size* size) {
  Faces& faces = Faces::instance();
  if (!faces.available()) return render_hershey(utf8, style.px, style.bold, measure_only, size);
  std::lock_guard lock(faces.mutex());
  return render_truetype(faces.face(style.bold), utf8, style.px, measure_only, size);
}

int aligned(int anchor, int extent, Align align) {
  switch (align) {
    case Align::start:
      return anchor;
    case Align::centre:
      return anchor - extent / 2;
    case Align::end:
      return anchor - extent;
  }
  return anchor;
}

}  // namespace

bool truetype_available() {
  return Faces::instance().available();
}

cv::Size text_size(std::string_view utf8, const TextStyle& style) {
  cv::Size size;
  render(utf8, style, true, &size);
  return size;
}

void draw_text(cv::Mat& image, std::string_view utf8, cv::Point anchor, const TextStyle& style,
               Align horizontal, Align vertical_align, bool vertical) {
  CV_Assert(image.type() == CV_8UC3);
  cv::Size size;
  cv::Mat1b mask = render(utf8, style, false, &size);
  if (vertical) cv::rotate(mask, mask, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = aligned(anchor.x, mask.cols, horizontal);
  const int y0 = aligned(anchor.y, mask.rows, vertical_align);
  const cv::Vec3d colour(style.colour[0], style.colour[1], style.colour[2]);
  for (int r = 0; r < mask.rows; ++r) {
    const int y = y0 + r;
    if (y < 0 || y >= image.rows) continue;
    for (int c = 0; c < mask.cols; ++c) {
      const int x = x0 + c;
      if (x < 0 || x >= image.cols || mask(r, c) == 0) continue;
      const double a = mask(r, c) / 255.0;
      auto& px = image.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k)
        px[k] = cv::saturate_cast<std::uint8_t>(px[k] * (1 - a) + colour[k] * a);
    }
  }
}

}  // namespace uavtrack::plot
