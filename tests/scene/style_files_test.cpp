// The files a <style> names: wiggle patterns and texture profiles (docs/styles.md, "File formats").
#include "scene/style_files.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/limits.h"

using namespace inkline;

namespace {

std::string write_tmp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("inkline-style-files-test-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

}  // namespace

TEST(read_wiggle_pattern, pairs_and_single_offsets) {
  const auto p = read_wiggle_pattern(write_tmp("w.txt", "# d w\n0 0\n0.5 -0.25\n\n-1  # only d\n"));
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1], glm::dvec2(0.5, -0.25));
  EXPECT_EQ(p[2], glm::dvec2(-1.0, 0.0));
  EXPECT_THROW(read_wiggle_pattern(write_tmp("w2.txt", "0 0\n2 0\n")), InputError);
  EXPECT_THROW(read_wiggle_pattern(write_tmp("w3.txt", "0 0\nx\n")), InputError);
  EXPECT_THROW(read_wiggle_pattern(write_tmp("w4.txt", "0.1\n")), InputError);
}

TEST(read_texture_profile, text_and_pgm) {
  EXPECT_EQ(read_texture_profile(write_tmp("t.txt", "1 0.5\n# c\n0\n")), (std::vector<double>{1, 0.5, 0}));
  EXPECT_THROW(read_texture_profile(write_tmp("t2.txt", "1.5\n")), InputError);
  // P2: 3 x 2, columns (255, 0), (255, 255), (0, 0) -> 0.5, 1, 0.
  const auto a = read_texture_profile(write_tmp("t.pgm", "P2\n# c\n3 2\n255\n255 255 0\n0 255 0\n"));
  EXPECT_EQ(a, (std::vector<double>{0.5, 1.0, 0.0}));
  const std::string bin = std::string("P5\n2 1\n255\n") + char(255) + char(51);
  const auto b = read_texture_profile(write_tmp("t5.pgm", bin));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b[0], 1.0);
  EXPECT_DOUBLE_EQ(b[1], 0.2);
  EXPECT_THROW(read_texture_profile(write_tmp("t6.pgm", "P5\n4 1\n255\n")), InputError);
}

// Only regular files within the size limit are read: a device or FIFO would never end, a
// sparse file would fill memory. The file's own text is never echoed in a message.
TEST(style_files, only_bounded_regular_files_are_read) {
  for (const char* device : {"/dev/zero", "/dev/null", "/tmp"}) {
    try {
      read_texture_profile(device);
      ADD_FAILURE() << device << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
    EXPECT_THROW(read_wiggle_pattern(device), InputError) << device;
  }
  const std::string big = write_tmp("big.txt", "");
  std::filesystem::resize_file(big, limits::kMaxStyleFileBytes + 1);  // sparse: no disk used
  try {
    read_texture_profile(big);
    ADD_FAILURE() << "a file over the limit was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the limit of 64 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove(big);
  try {
    read_texture_profile(write_tmp("secret.txt", "root:x:0:0:root:/root:/bin/bash\n"));
    ADD_FAILURE() << "text read as numbers";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("root"), std::string::npos) << "echoes the file: " << e.what();
  }
}
