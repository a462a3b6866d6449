// NPY files round-trip and atomic writes leave no temporary behind.
#include "io/npy.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  // One folder per test and process: CTest runs these tests in parallel.
  fs::path d = fs::temp_directory_path() /
               ("crawlerlab_files_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(Npy, DoubleMatrixRoundTrips) {
  const fs::path d = temp_dir();
  std::vector<double> v = {1.5, -2.25, 3e-300, 4, 5, 6};
  write_npy<double>(d / "m.npy", v, {2, 3});
  const NpyArray a = read_npy(d / "m.npy");
  ASSERT_EQ(a.shape, (std::vector<size_t>{2, 3}));
  EXPECT_EQ(a.data, v);
  const std::string bytes = read_file(d / "m.npy");
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ((bytes.size() - 6 * 8) % 64, 0u);  // header padded to 64 bytes
  fs::remove_all(d);
}

TEST(Npy, ByteVectorRoundTripsWithOneDimension) {
  const fs::path d = temp_dir();
  std::vector<std::uint8_t> v = {0, 1, 1, 0, 255};
  write_npy<std::uint8_t>(d / "b.npy", v, {5});
  const NpyArray a = read_npy(d / "b.npy");
  ASSERT_EQ(a.shape, (std::vector<size_t>{5}));
  EXPECT_EQ(a.data[4], 255.0);
  EXPECT_NE(read_file(d / "b.npy").find("(5,)"), std::string::npos);
  fs::remove_all(d);
}

// An empty matrix hands a null data pointer to the writer: under UBSan (the sanitizer build) a
// null pointer reaching fwrite or memcpy fails this test.
TEST(Npy, EmptyMatrixRoundTrips) {
  const fs::path d = temp_dir();
  write_npy<double>(d / "e.npy", std::span<const double>(), {0, 3});
  const NpyArray a = read_npy(d / "e.npy");
  EXPECT_EQ(a.shape, (std::vector<size_t>{0, 3}));
  EXPECT_TRUE(a.data.empty());
  fs::remove_all(d);
}

TEST(AtomicWrite, LeavesOnlyTheFinalFile) {
  const fs::path d = temp_dir();
  write_file_atomic(d / "a.txt", "hello");
  write_file_atomic(d / "a.txt", "world");
  EXPECT_EQ(read_file(d / "a.txt"), "world");
  int files = 0;
  for (auto& e : fs::directory_iterator(d)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  EXPECT_THROW(write_file_atomic(d / "no_such_dir" / "x.txt", "x"), FileError);
  fs::remove_all(d);
}

TEST(Npy, RejectsGarbage) {
  const fs::path d = temp_dir();
  write_file_atomic(d / "bad.npy", "not an npy file");
  EXPECT_THROW(read_npy(d / "bad.npy"), FileError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace crawlerlab
