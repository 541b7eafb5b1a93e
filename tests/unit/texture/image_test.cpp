// Texture bitmaps read through stb_image: pixels of small images written here in
// formats stb reads (binary PPM and PGM), and the errors for what is not an image.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/image.h"

using namespace slv;

namespace {

std::string temp_file(const std::string& name, const std::string& bytes) {
  const std::string path = (std::filesystem::temp_directory_path() / ("slv_image_" + name)).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace

TEST(Image, ReadsPpmAsRgbaTopRowFirst) {
  // 2x2: red, green / blue, white.
  std::string ppm = "P6\n2 2\n255\n";
  const unsigned char px[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  ppm.append(reinterpret_cast<const char*>(px), sizeof px);
  io::Image img;
  std::string err;
  ASSERT_TRUE(io::read_image(temp_file("rgb.ppm", ppm), &img, &err)) << err;
  ASSERT_EQ(img.width, 2);
  ASSERT_EQ(img.height, 2);
  ASSERT_EQ(img.rgba.size(), 16u);
  const unsigned char want[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  for (size_t i = 0; i < 16; ++i) EXPECT_EQ(img.rgba[i], want[i]) << "byte " << i;
}

TEST(Image, GreyBecomesRgbaWithOpaqueAlpha) {
  std::string pgm = "P5\n3 1\n255\n";
  pgm += std::string("\x00\x80\xff", 3);
  io::Image img;
  std::string err;
  ASSERT_TRUE(io::read_image(temp_file("grey.pgm", pgm), &img, &err)) << err;
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 1);
  EXPECT_EQ(img.rgba[4], 0x80);
  EXPECT_EQ(img.rgba[5], 0x80);
  EXPECT_EQ(img.rgba[6], 0x80);
  EXPECT_EQ(img.rgba[7], 0xff);
}

TEST(Image, MissingFileSaysSo) {
  io::Image img;
  std::string err;
  EXPECT_FALSE(io::read_image("/nonexistent/slv_no_such.gif", &img, &err));
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
  EXPECT_TRUE(img.empty());
}

TEST(Image, GarbageIsNotAnImage) {
  io::Image img;
  std::string err;
  EXPECT_FALSE(io::read_image(temp_file("junk.gif", "this is a text file, not an image"), &img, &err));
  EXPECT_NE(err.find("not a readable image"), std::string::npos) << err;
}

TEST(Image, HugeHeaderIsRefusedBeforeDecoding) {
  // A PPM header claiming 100000 x 100000 pixels (30 GB) with no data.
  io::Image img;
  std::string err;
  EXPECT_FALSE(io::read_image(temp_file("huge.ppm", "P6\n100000 100000\n255\n"), &img, &err));
  EXPECT_FALSE(err.empty());
}
