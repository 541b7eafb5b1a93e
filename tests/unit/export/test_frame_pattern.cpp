// The frame-number patterns of -o and --export-scene (util/frame_pattern.h).
#include <gtest/gtest.h>

#include "util/frame_pattern.h"

namespace slv {
namespace {

std::string name_of(const std::string& pattern, long n) {
  FramePattern p;
  std::string error;
  EXPECT_TRUE(parse_frame_pattern(pattern, &p, &error)) << error;
  return frame_file_name(p, pattern, n);
}

TEST(FramePattern, NumbersFrames) {
  EXPECT_EQ(name_of("shot-%04d.png", 7), "shot-0007.png");
  EXPECT_EQ(name_of("shot-%04d.png", 12345), "shot-12345.png");
  EXPECT_EQ(name_of("f%d.pov", 0), "f0.pov");
  EXPECT_EQ(name_of("f%3d.pov", 5), "f  5.pov");
  EXPECT_EQ(name_of("100%%-%02d.glb", 3), "100%-03.glb");
}

TEST(FramePattern, PlainNamesStayAsTheyAre) {
  FramePattern p;
  std::string error;
  ASSERT_TRUE(parse_frame_pattern("shot.png", &p, &error));
  EXPECT_FALSE(p.is_pattern);
  EXPECT_EQ(frame_file_name(p, "shot.png", 4), "shot.png");
  // No conversion: a % is just a character of the name.
  ASSERT_TRUE(parse_frame_pattern("50%.png", &p, &error));
  EXPECT_FALSE(p.is_pattern);
  EXPECT_EQ(frame_file_name(p, "50%.png", 4), "50%.png");
}

TEST(FramePattern, RefusesTwoConversionsOrStrayPercents) {
  FramePattern p;
  std::string error;
  EXPECT_FALSE(parse_frame_pattern("a%d-%d.png", &p, &error));
  EXPECT_NE(error.find("two"), std::string::npos) << error;
  EXPECT_FALSE(parse_frame_pattern("a%s-%d.png", &p, &error));
  EXPECT_NE(error.find("a%s-%d.png"), std::string::npos) << error;
}

}  // namespace
}  // namespace slv
