#include "common/datasharing_segments.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

std::string make_dir() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("datasharing_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void touch(const std::string& path) {
  std::ofstream(path) << std::string(4096, 'x');
}

bool exists(const std::string& path) {
  return std::filesystem::exists(path);
}

// Only unmapped data-sharing files go; a mapped one (here by this test) and other files stay.
TEST(DataSharingSegmentsTest, RemovesOnlyUnmappedDataSharingFiles) {
  const std::string dir = make_dir();
  const std::string dead = dir + "/fast_datasharing_01.0f.00.00_0.0.1.3";
  const std::string live = dir + "/fast_datasharing_01.0f.00.01_0.0.1.3";
  const std::string other = dir + "/fastrtps_port7411";
  touch(dead);
  touch(live);
  touch(other);
  const int fd = ::open(live.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  void* map = ::mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ASSERT_NE(map, MAP_FAILED);
  const auto mapped = mapped_files_under(dir);
  EXPECT_NE(std::find(mapped.begin(), mapped.end(), live), mapped.end());

  const auto removed = remove_stale_datasharing_files(0.0, 0.0, dir);
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed[0], "fast_datasharing_01.0f.00.00_0.0.1.3");
  EXPECT_FALSE(exists(dead));
  EXPECT_TRUE(exists(live));
  EXPECT_TRUE(exists(other));

  ::munmap(map, 4096);
  ::close(fd);
  EXPECT_EQ(remove_stale_datasharing_files(0.0, 0.0, dir).size(), 1u);
  EXPECT_FALSE(exists(live));
  std::filesystem::remove_all(dir);
}

// A file younger than min_age_s may be about to be mapped by its creator, and one created
// before created_after_s belongs to someone else's run: both stay.
TEST(DataSharingSegmentsTest, KeepsYoungFilesAndFilesOlderThanTheWindow) {
  const std::string dir = make_dir();
  const std::string before = dir + "/fast_datasharing_before";
  touch(before);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const double window_start =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string after = dir + "/fast_datasharing_after";
  touch(after);

  EXPECT_TRUE(remove_stale_datasharing_files(60.0, 0.0, dir).empty());
  const auto removed = remove_stale_datasharing_files(0.0, window_start, dir);
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed[0], "fast_datasharing_after");
  EXPECT_TRUE(exists(before));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rovsim
