#include "document.hpp"

#include <sstream>

namespace uavtrack::report {
namespace {

std::string escape_html(const std::string& s) {
  std::string out;
  for (char c : s) switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string escape_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string base64(const std::vector<unsigned char>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned v = bytes[i] << 16 | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                       (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += i + 1 < bytes.size() ? kAlphabet[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

void Document::heading(int level, std::string text) {
  blocks_.push_back({Block::Kind::heading, level, std::move(text), {}, {}, nullptr});
}
void Document::paragraph(std::string text) {
  blocks_.push_back({Block::Kind::paragraph, 0, std::move(text), {}, {}, nullptr});
}
void Document::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  blocks_.push_back({Block::Kind::table, 0, {}, std::move(header), std::move(rows), nullptr});
}
void Document::image(const Png& png) {
  blocks_.push_back({Block::Kind::image, 0, {}, {}, {}, &png});
}
void Document::code(std::string text) {
  blocks_.push_back({Block::Kind::code, 0, std::move(text), {}, {}, nullptr});
}

std::string Document::markdown() const {
  std::ostringstream out;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::heading:
        out << std::string(b.level, '#') << " " << b.text << "\n\n";
        break;
      case Block::Kind::paragraph:
        out << b.text << "\n\n";
        break;
      case Block::Kind::code:
        out << "```\n" << b.text << "\n```\n\n";
        break;
      case Block::Kind::image:
        out << "![" << b.png->title << "](" << b.png->file << ")\n\n*" << b.png->caption << "*\n\n";
        break;
      case Block::Kind::table: {
        out << "|";
        for (const auto& h : b.header) out << " " << escape_cell(h) << " |";
        out << "\n|";
        for (std::size_t i = 0; i < b.header.size(); ++i) out << (i < 2 ? " --- |" : " ---: |");
        out << "\n";
        for (const auto& row : b.rows) {
          out << "|";
          for (const auto& cell : row) out << " " << escape_cell(cell) << " |";
          out << "\n";
        }
        out << "\n";
        break;
      }
    }
  }
  return out.str();
}

std::string Document::html(const std::string& title) const {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
      << escape_html(title) << "</title>\n<style>\n"
      << "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1500px;margin:2em "
         "auto;padding:0 1em;color:#222;line-height:1.45}\n"
      << "table{border-collapse:collapse;margin:0.8em 0;font-size:0.92em}\n"
      << "th,td{border:1px solid #ccc;padding:3px 9px;text-align:right}\n"
      << "th{background:#f0f0f0}td:first-child,td:nth-child(2){text-align:left}\n"
      << "tr:nth-child(even){background:#fafafa}\n"
      << "img{max-width:100%;border:1px solid #ddd}figure{margin:1em 0}\n"
      << "figcaption{color:#555;font-size:0.9em}pre{background:#f6f6f6;padding:0.8em;"
         "overflow:auto}\n</style></head><body>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::heading:
        out << "<h" << b.level << ">" << escape_html(b.text) << "</h" << b.level << ">\n";
        break;
      case Block::Kind::paragraph:
        out << "<p>" << escape_html(b.text) << "</p>\n";
        break;
      case Block::Kind::code:
        out << "<pre>" << escape_html(b.text) << "</pre>\n";
        break;
      case Block::Kind::image:
        out << "<figure><img alt=\"" << escape_html(b.png->title)
            << "\" src=\"data:image/png;base64," << base64(b.png->bytes) << "\"><figcaption>"
            << escape_html(b.png->caption) << "</figcaption></figure>\n";
        break;
      case Block::Kind::table:
        out << "<table><tr>";
        for (const auto& h : b.header) out << "<th>" << escape_html(h) << "</th>";
        out << "</tr>\n";
        for (const auto& row : b.rows) {
          out << "<tr>";
          for (const auto& cell : row) out << "<td>" << escape_html(cell) << "</td>";
          out << "</tr>\n";
        }
        out << "</table>\n";
        break;
    }
  }
  out << "</body></html>\n";
  return out.str();
}

}  // namespace uavtrack::report
