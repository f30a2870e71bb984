#pragma once

// The file dialog's model, free of ImGui so tests drive it without a window: one folder's entries,
// navigation between folders, and the rules a typed file name must follow.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace relief::app {

struct FolderEntry {
  std::string name;
  bool is_folder = false;
  std::uintmax_t size = 0;  // bytes; 0 for folders
};

// One folder's sub-folders and files, read once per change of folder (or refresh) so a folder of many
// thousands of entries costs nothing per frame. Nothing here throws for a filesystem failure: a folder
// that cannot be read leaves the listing where it was and says why in error().
class FolderListing {
 public:
  // `extensions` such as {".png", ".exr"} (any case) keep only files that end so; empty keeps all.
  explicit FolderListing(std::vector<std::string> extensions = {});

  // Each returns true when the listing now shows the asked folder; false leaves folder() and entries()
  // as they were and error() naming the folder. A relative `folder` is taken from the current folder.
  bool go(const std::filesystem::path& folder);
  bool enter(std::string_view name);  // a sub-folder of the current one, by name
  bool up();                          // to the parent; false, and no error, at the root
  bool refresh();                     // reads the current folder again

  void set_extensions(std::vector<std::string> extensions);  // takes effect at once
  void set_show_hidden(bool show);                           // dot entries; takes effect at once

  const std::filesystem::path& folder() const { return folder_; }  // absolute; empty before go()
  // Sub-folders first, then files; each group sorted by name ignoring case.
  const std::vector<FolderEntry>& entries() const { return entries_; }
  const std::string& error() const { return error_; }  // empty after the last call succeeded
  const std::vector<std::string>& extensions() const { return extensions_; }  // lower case
  bool shows_hidden() const { return show_hidden_; }
  bool allows(std::string_view file_name) const;  // passes the extension filter

 private:
  bool list(const std::filesystem::path& folder);

  std::filesystem::path folder_;
  std::vector<FolderEntry> entries_;
  std::string error_;
  std::vector<std::string> extensions_;
  bool show_hidden_ = false;
};

// A typed file name checked and placed in `folder`, or why it was refused.
struct ChosenPath {
  std::filesystem::path path;  // empty when refused
  std::string error;           // names the refused value; empty when accepted
  bool ok() const { return error.empty(); }
};

// `typed_name` (surrounding blanks dropped) as a file in `folder`. A name without an extension gets
// `default_extension` (".png" or "png"). Refused: empty names, "." and "..", names with '/' or NUL,
// and, when `allowed_extensions` is not empty, names whose extension is not one of them.
ChosenPath chosen_path(const std::filesystem::path& folder, std::string_view typed_name,
                       std::string_view default_extension,
                       std::span<const std::string> allowed_extensions = {});

// `name` with its extension replaced by `extension` (added when it has none): "terrain.png" + ".exr"
// gives "terrain.exr". An empty name stays empty so a format choice does not invent a file name.
std::string with_extension(std::string_view name, std::string_view extension);

// "0 B", "812 B", "4.2 KiB", "16 MiB": sizes as the dialog's list shows them.
std::string format_file_size(std::uintmax_t bytes);

// ".PNG" -> ".png", "tif" -> ".tif": the form extensions are compared in.
std::string normalized_extension(std::string_view extension);

}  // namespace relief::app
