#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "../support/temp_folder.hpp"
#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/core/grid.hpp"
#include "relief/core/hash.hpp"

namespace fs = std::filesystem;

TEST(Hash, IsBijectiveOnASample) {
  std::set<std::uint32_t> seen;
  for (std::uint32_t i = 0; i < 100000; ++i) seen.insert(relief::hash_u32(i));
  EXPECT_EQ(seen.size(), 100000u);
}

TEST(Hash, UnitFloatStaysBelowOne) {
  EXPECT_EQ(relief::hash_to_unit_float(0u), 0.0f);
  EXPECT_LT(relief::hash_to_unit_float(0xffffffffu), 1.0f);
}

TEST(Grid, RefusesNonPositiveSize) {
  EXPECT_THROW(relief::Grid<float>(0, 4), relief::Error);
  EXPECT_THROW(relief::Grid<float>(4, -1), relief::Error);
}

TEST(Grid, IsRowMajor) {
  relief::Grid<int> grid(3, 2);
  grid.at(2, 1) = 7;
  EXPECT_EQ(grid.values()[5], 7);
}

class AtomicFileTest : public ::testing::Test {
 protected:
  TempFolder temp{"relief-atomic"};
  const fs::path& folder = temp.path;
};

TEST_F(AtomicFileTest, WritesAndRenames) {
  relief::write_file_atomically(folder / "a.txt", [](std::ostream& out) { out << "hello"; });
  std::ifstream in(folder / "a.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, FailedWriterLeavesNothing) {
  EXPECT_THROW(relief::write_file_atomically(folder / "b.bin",
                                             [](std::ostream& out) {
                                               out << "partial";
                                               throw relief::Error("disk on fire");
                                             }),
               relief::Error);
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST_F(AtomicFileTest, SecondFileFailureLeavesNeitherFile) {
  {
    relief::AtomicFileSet files;
    files.add(folder / "one.bin", [](std::ostream& out) { out << "1"; });
    EXPECT_THROW(files.add(folder / "missing" / "two.bin", [](std::ostream& out) { out << "2"; }),
                 relief::Error);
  }
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST_F(AtomicFileTest, MissingFolderIsNamed) {
  try {
    relief::write_file_atomically(folder / "nope" / "c.png", [](std::ostream&) {});
    FAIL() << "expected an error";
  } catch (const relief::Error& error) {
    EXPECT_NE(std::string(error.what()).find("nope"), std::string::npos) << error.what();
  }
}
