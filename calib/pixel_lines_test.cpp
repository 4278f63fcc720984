#include "calib/pixel_lines.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump {
namespace {

TEST(PixelLines, GroupsRowsByLabelInOrder) {
  const auto lines = ParsePixelLines("# picked\nlabel,u,v\nedge,10,20\nrail,5,400\nedge,100,25\nrail,300,410\nedge,200,31\nrail,600,401\n",
                                     "l.csv", 640, 480);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].label, "edge");
  EXPECT_EQ(lines[0].source, "l.csv:3");
  ASSERT_EQ(lines[0].pixels.size(), 3u);
  EXPECT_DOUBLE_EQ(lines[0].pixels[2].x(), 200);
  EXPECT_EQ(lines[1].pixels.size(), 3u);
  // Round trip through the writer.
  const auto again = ParsePixelLines(PixelLinesCsv(lines), "again.csv", 640, 480);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[1].pixels[1], lines[1].pixels[1]);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParsePixelLines(text, "l.csv", 640, 480);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PixelLines, RefusesBadFilesNamingTheLine) {
  EXPECT_NE(ErrorOf("label,u,v\nedge,1,2\nedge,x,3\nedge,5,6\n").find("line 3"), std::string::npos);
  EXPECT_NE(ErrorOf("label,u,v\nedge,1,2\nedge,100,3\n").find("has 2 pixel(s)"), std::string::npos);
  EXPECT_NE(ErrorOf("label,u,v\nedge,1,2\nedge,5,3\nedge,9,4\n").find("spans only"), std::string::npos);
  EXPECT_NE(ErrorOf("label,u,v\nedge,1,2\nedge,700,3\nedge,9,4\n").find("outside the 640x480 image"), std::string::npos);
  EXPECT_NE(ErrorOf("u,v\n1,2\n").find("no column 'label'"), std::string::npos);
  EXPECT_NE(ErrorOf("label,u,v\n,1,2\n").find("is empty"), std::string::npos);
  EXPECT_NE(ErrorOf("label,u,v\n").find("has no lines"), std::string::npos);
}

}  // namespace
}  // namespace skjump
