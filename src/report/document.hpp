#pragma once
// The report as a list of blocks, rendered twice: Markdown (images linked) and a self-contained
// HTML page (images inlined as base64 data URIs).
#include <string>
#include <vector>

#include "figures.hpp"

namespace uavtrack::report {

std::string base64(const std::vector<unsigned char>& bytes);

class Document {
 public:
  void heading(int level, std::string text);
  void paragraph(std::string text);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  void image(const Png& png);  // the Png must outlive the Document
  void code(std::string text);

  std::string markdown() const;
  std::string html(const std::string& title) const;

 private:
  struct Block {
    enum class Kind { heading, paragraph, table, image, code } kind;
    int level = 0;
    std::string text;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    const Png* png = nullptr;
  };
  std::vector<Block> blocks_;
};

}  // namespace uavtrack::report
