// The file dialog's model without ImGui or a window: listing, filtering, navigation and name rules.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/temp_folder.hpp"
#include "viewer/folder_listing.hpp"

namespace fs = std::filesystem;
using relief::app::chosen_path;
using relief::app::FolderEntry;
using relief::app::FolderListing;

namespace {

void write_file(const fs::path& path, std::size_t bytes = 0) {
  std::ofstream out(path, std::ios::binary);
  out << std::string(bytes, 'x');
}

// Names as the dialog shows them: folders with a trailing '/'.
std::vector<std::string> shown(const FolderListing& listing) {
  std::vector<std::string> names;
  for (const FolderEntry& entry : listing.entries())
    names.push_back(entry.name + (entry.is_folder ? "/" : ""));
  return names;
}

// A folder with mixed-case folders and files, hidden entries and a file of another kind.
void fill(const fs::path& folder) {
  fs::create_directories(folder / "beta");
  fs::create_directories(folder / "Alpha");
  fs::create_directories(folder / ".git");
  write_file(folder / "b.png", 1000);
  write_file(folder / "A.PNG");
  write_file(folder / "c.exr");
  write_file(folder / "notes.txt");
  write_file(folder / ".hidden.png");
}

const std::vector<std::string> images = {".png", ".exr", ".tif", ".tiff", ".pfm", ".r16", ".raw"};

}  // namespace

TEST(FolderListing, ListsFoldersFirstThenAllowedFilesEachSortedIgnoringCase) {
  const TempFolder temp("relief-dialog");
  fill(temp.path);
  FolderListing listing(images);
  ASSERT_TRUE(listing.go(temp.path)) << listing.error();
  EXPECT_EQ(listing.folder(), temp.path);
  EXPECT_EQ(shown(listing), (std::vector<std::string>{"Alpha/", "beta/", "A.PNG", "b.png", "c.exr"}));
  EXPECT_TRUE(listing.error().empty());
}

TEST(FolderListing, ReadsFileSizes) {
  const TempFolder temp("relief-dialog");
  fill(temp.path);
  FolderListing listing(images);
  ASSERT_TRUE(listing.go(temp.path));
  const std::vector<FolderEntry>& entries = listing.entries();
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(entries[2].name, "A.PNG");
  EXPECT_EQ(entries[2].size, 0u);
  EXPECT_EQ(entries[3].name, "b.png");
  EXPECT_EQ(entries[3].size, 1000u);
  EXPECT_FALSE(entries[3].is_folder);
  EXPECT_TRUE(entries[0].is_folder);
}

TEST(FolderListing, ShowsHiddenEntriesOnlyWhenAsked) {
  const TempFolder temp("relief-dialog");
  fill(temp.path);
  FolderListing listing(images);
  ASSERT_TRUE(listing.go(temp.path));
  listing.set_show_hidden(true);
  EXPECT_EQ(shown(listing),
            (std::vector<std::string>{".git/", "Alpha/", "beta/", ".hidden.png", "A.PNG", "b.png", "c.exr"}));
  listing.set_show_hidden(false);
  EXPECT_EQ(shown(listing).size(), 5u);
}

TEST(FolderListing, NoExtensionsListsEveryFileAndExtensionsMatchInAnyForm) {
  const TempFolder temp("relief-dialog");
  fill(temp.path);
  FolderListing listing;
  ASSERT_TRUE(listing.go(temp.path));
  EXPECT_EQ(shown(listing),
            (std::vector<std::string>{"Alpha/", "beta/", "A.PNG", "b.png", "c.exr", "notes.txt"}));
  listing.set_extensions({"TXT"});  // no dot, upper case
  EXPECT_EQ(shown(listing), (std::vector<std::string>{"Alpha/", "beta/", "notes.txt"}));
  EXPECT_TRUE(listing.allows("README.Txt"));
  EXPECT_FALSE(listing.allows("b.png"));
}

TEST(FolderListing, EntersASubFolderAndGoesBackUp) {
  const TempFolder temp("relief-dialog");
  fill(temp.path);
  write_file(temp.path / "Alpha" / "inside.tif");
  FolderListing listing(images);
  ASSERT_TRUE(listing.go(temp.path));
  ASSERT_TRUE(listing.enter("Alpha")) << listing.error();
  EXPECT_EQ(listing.folder(), temp.path / "Alpha");
  EXPECT_EQ(shown(listing), (std::vector<std::string>{"inside.tif"}));
  ASSERT_TRUE(listing.up());
  EXPECT_EQ(listing.folder(), temp.path);
  EXPECT_EQ(shown(listing).size(), 5u);
}

TEST(FolderListing, UpStaysAtTheRoot) {
  FolderListing listing;
  ASSERT_TRUE(listing.go("/")) << listing.error();
  EXPECT_FALSE(listing.up());
  EXPECT_EQ(listing.folder(), fs::path("/"));
  EXPECT_TRUE(listing.error().empty());
  EXPECT_FALSE(listing.entries().empty());
}

TEST(FolderListing, RelativeAndUntidyPathsAreTakenFromTheCurrentFolder) {
  const TempFolder temp("relief-dialog");
  fill(temp.path);
  FolderListing listing;
  ASSERT_TRUE(listing.go(temp.path));
  ASSERT_TRUE(listing.go("Alpha"));
  EXPECT_EQ(listing.folder(), temp.path / "Alpha");
  ASSERT_TRUE(listing.go(temp.path.string() + "/Alpha/../beta/"));
  EXPECT_EQ(listing.folder(), temp.path / "beta");
}

TEST(FolderListing, AMissingFolderOrAFileGivesAnErrorAndTheListingStays) {
  const TempFolder temp("relief-dialog");
  fill(temp.path);
  FolderListing listing(images);
  ASSERT_TRUE(listing.go(temp.path));
  const std::vector<std::string> before = shown(listing);

  EXPECT_FALSE(listing.enter("no-such-folder"));
  EXPECT_NE(listing.error().find("no-such-folder"), std::string::npos) << listing.error();
  EXPECT_EQ(listing.folder(), temp.path);
  EXPECT_EQ(shown(listing), before);

  EXPECT_FALSE(listing.go(temp.path / "b.png"));
  EXPECT_NE(listing.error().find("b.png"), std::string::npos) << listing.error();
  EXPECT_EQ(listing.folder(), temp.path);

  EXPECT_FALSE(listing.enter("Alpha/beta"));
  EXPECT_NE(listing.error().find("Alpha/beta"), std::string::npos) << listing.error();

  ASSERT_TRUE(listing.refresh());
  EXPECT_TRUE(listing.error().empty());
}

TEST(FolderListing, AFolderDeletedAfterListingGivesAnErrorNotAThrow) {
  const TempFolder temp("relief-dialog");
  fill(temp.path);
  write_file(temp.path / "beta" / "doomed.png");
  FolderListing listing(images);
  ASSERT_TRUE(listing.go(temp.path / "beta"));
  fs::remove_all(temp.path / "beta");

  bool listed = true;
  EXPECT_NO_THROW(listed = listing.refresh());
  EXPECT_FALSE(listed);
  EXPECT_NE(listing.error().find((temp.path / "beta").string()), std::string::npos) << listing.error();
  EXPECT_EQ(listing.folder(), temp.path / "beta");
  EXPECT_EQ(shown(listing), (std::vector<std::string>{"doomed.png"}));  // the last good listing

  ASSERT_TRUE(listing.up());  // the way out still works
  EXPECT_EQ(listing.folder(), temp.path);
  EXPECT_EQ(shown(listing), (std::vector<std::string>{"Alpha/", "A.PNG", "b.png", "c.exr"}));
}

TEST(FolderListing, ListsAFolderOfManyThousandFilesInOrder) {
  const TempFolder temp("relief-dialog");
  constexpr int count = 5000;
  for (int i = count - 1; i >= 0; --i) {
    std::array<char, 32> name{};
    std::snprintf(name.data(), name.size(), "tile_%05d.r16", i);
    write_file(temp.path / name.data());
  }
  FolderListing listing(images);
  ASSERT_TRUE(listing.go(temp.path));
  ASSERT_EQ(listing.entries().size(), static_cast<std::size_t>(count));
  EXPECT_EQ(listing.entries().front().name, "tile_00000.r16");
  EXPECT_EQ(listing.entries().back().name, "tile_04999.r16");
}

TEST(ChosenPath, AppendsTheDefaultExtensionOnlyWhenTheNameHasNone) {
  const fs::path folder = "/data/out";
  EXPECT_EQ(chosen_path(folder, "terrain", ".png").path, folder / "terrain.png");
  EXPECT_EQ(chosen_path(folder, "terrain", "png").path, folder / "terrain.png");
  EXPECT_EQ(chosen_path(folder, "terrain.", ".png").path, folder / "terrain.png");
  EXPECT_EQ(chosen_path(folder, "terrain.exr", ".png").path, folder / "terrain.exr");
  EXPECT_EQ(chosen_path(folder, "  terrain  ", ".png").path, folder / "terrain.png");
  EXPECT_EQ(chosen_path(folder, "notes", "").path, folder / "notes");
  EXPECT_TRUE(chosen_path(folder, "terrain", ".png").ok());
}

TEST(ChosenPath, RefusesBadNamesAndNamesThemInTheMessage) {
  const fs::path folder = "/data/out";
  const auto refused = [&](std::string_view name) {
    const relief::app::ChosenPath chosen = chosen_path(folder, name, ".png");
    EXPECT_FALSE(chosen.ok()) << "accepted '" << name << "'";
    EXPECT_TRUE(chosen.path.empty());
    return chosen.error;
  };
  EXPECT_NE(refused("").find("empty"), std::string::npos);
  EXPECT_NE(refused("   ").find("empty"), std::string::npos);
  EXPECT_NE(refused(".").find("'.'"), std::string::npos);
  EXPECT_NE(refused("..").find("'..'"), std::string::npos);
  EXPECT_NE(refused("maps/terrain.png").find("'maps/terrain.png'"), std::string::npos);
  EXPECT_NE(refused(std::string_view("bad\0name", 8)).find("'bad\\0name'"), std::string::npos);
}

TEST(ChosenPath, RefusesExtensionsOutsideTheAllowedOnes) {
  const fs::path folder = "/data/out";
  const std::vector<std::string> allowed = {".png", ".exr"};
  const relief::app::ChosenPath jpeg = chosen_path(folder, "view.jpg", ".png", allowed);
  EXPECT_FALSE(jpeg.ok());
  EXPECT_NE(jpeg.error.find("'view.jpg'"), std::string::npos) << jpeg.error;
  EXPECT_NE(jpeg.error.find(".png, .exr"), std::string::npos) << jpeg.error;
  EXPECT_EQ(chosen_path(folder, "view.EXR", ".png", allowed).path, folder / "view.EXR");
  EXPECT_EQ(chosen_path(folder, "view", ".png", allowed).path, folder / "view.png");
}

TEST(FileDialogText, WithExtensionReplacesOrAddsTheExtension) {
  EXPECT_EQ(relief::app::with_extension("terrain.png", ".exr"), "terrain.exr");
  EXPECT_EQ(relief::app::with_extension("terrain", "EXR"), "terrain.exr");
  EXPECT_EQ(relief::app::with_extension("", ".exr"), "");
}

TEST(FileDialogText, FormatsFileSizes) {
  EXPECT_EQ(relief::app::format_file_size(0), "0 B");
  EXPECT_EQ(relief::app::format_file_size(812), "812 B");
  EXPECT_EQ(relief::app::format_file_size(4300), "4.2 KiB");
  EXPECT_EQ(relief::app::format_file_size(316 * 1024), "316 KiB");
  EXPECT_EQ(relief::app::format_file_size(16u << 20), "16 MiB");
}
