// The report document: Markdown with linked images, HTML with inlined ones.
#include <gtest/gtest.h>

#include "document.hpp"

namespace uavtrack::report {
namespace {

TEST(Document, Base64AndBothRenderings) {
  EXPECT_EQ(base64({'M', 'a', 'n'}), "TWFu");
  EXPECT_EQ(base64({'M', 'a'}), "TWE=");
  EXPECT_EQ(base64({'M'}), "TQ==");
  Png png{"figures/a.png", "A", "caption <b>", {1, 2, 3}};
  Document doc;
  doc.heading(2, "Results");
  doc.table({"a", "b"}, {{"1", "x|y"}});
  doc.image(png);
  const std::string md = doc.markdown(), html = doc.html("t");
  EXPECT_NE(md.find("## Results"), std::string::npos);
  EXPECT_NE(md.find("x\\|y"), std::string::npos);
  EXPECT_NE(md.find("](figures/a.png)"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,AQID"), std::string::npos);
  EXPECT_NE(html.find("caption &lt;b&gt;"), std::string::npos);
}

}  // namespace
}  // namespace uavtrack::report
