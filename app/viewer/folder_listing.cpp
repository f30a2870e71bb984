#include "viewer/folder_listing.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <system_error>
#include <utility>

namespace relief::app {
namespace fs = std::filesystem;

namespace {

char ascii_lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

// Case-insensitive order, with the exact bytes breaking ties so "a.png" and "A.png" keep a fixed order.
bool name_before(const std::string& a, const std::string& b) {
  const auto [a_end, b_end] = std::mismatch(a.begin(), a.end(), b.begin(), b.end(),
                                            [](char x, char y) { return ascii_lower(x) == ascii_lower(y); });
  if (a_end != a.end() && b_end != b.end()) return ascii_lower(*a_end) < ascii_lower(*b_end);
  if (a.size() != b.size()) return a.size() < b.size();
  return a < b;
}

// A message must show a NUL the user cannot see or type rather than cut the text short there.
std::string printable(std::string_view text) {
  std::string shown;
  for (const char c : text) {
    if (c == '\0')
      shown += "\\0";
    else
      shown += c;
  }
  return shown;
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

}  // namespace

std::string normalized_extension(std::string_view extension) {
  if (extension.empty()) return {};
  std::string result = extension.front() == '.' ? "" : ".";
  for (const char c : extension) result += ascii_lower(c);
  return result;
}

FolderListing::FolderListing(std::vector<std::string> extensions) {
  set_extensions(std::move(extensions));
}

bool FolderListing::allows(std::string_view file_name) const {
  if (extensions_.empty()) return true;
  const std::string extension = normalized_extension(fs::path(file_name).extension().string());
  return std::find(extensions_.begin(), extensions_.end(), extension) != extensions_.end();
}

void FolderListing::set_extensions(std::vector<std::string> extensions) {
  extensions_.clear();
  for (const std::string& extension : extensions) {
    if (!extension.empty()) extensions_.push_back(normalized_extension(extension));
  }
  if (!folder_.empty()) refresh();
}

void FolderListing::set_show_hidden(bool show) {
  if (show == show_hidden_) return;
  show_hidden_ = show;
  if (!folder_.empty()) refresh();
}

bool FolderListing::go(const fs::path& folder) {
  if (folder.empty()) {
    error_ = "no folder given";
    return false;
  }
  std::error_code failure;
  fs::path target =
      fs::absolute(folder.is_relative() && !folder_.empty() ? folder_ / folder : folder, failure);
  if (failure) {
    error_ = "cannot find folder '" + folder.string() + "': " + failure.message();
    return false;
  }
  // Lexical, not canonical: a folder reached through a link keeps the path the user walked, so up()
  // goes back where they came from.
  target = target.lexically_normal();
  if (!target.has_filename() && target != target.root_path()) target = target.parent_path();
  return list(target);
}

bool FolderListing::enter(std::string_view name) {
  if (name.empty() || name.find('/') != std::string_view::npos || name.find('\0') != std::string_view::npos) {
    error_ = "'" + printable(name) + "' is not a folder name in '" + folder_.string() + "'";
    return false;
  }
  return go(folder_ / fs::path(name));
}

bool FolderListing::up() {
  if (folder_.empty()) return false;
  const fs::path parent = folder_.parent_path();
  if (parent.empty() || parent == folder_) {
    error_.clear();
    return false;
  }
  return list(parent);
}

bool FolderListing::refresh() {
  return folder_.empty() ? go(fs::path(".")) : list(folder_);
}

bool FolderListing::list(const fs::path& folder) {
  std::error_code failure;
  fs::directory_iterator entry(folder, failure);
  std::vector<FolderEntry> folders, files;
  for (const fs::directory_iterator end; !failure && entry != end; entry.increment(failure)) {
    std::string name = entry->path().filename().string();
    if (!show_hidden_ && name.starts_with('.')) continue;
    // Per-entry failures (a link to nowhere, a file removed meanwhile) drop that entry, not the folder.
    std::error_code entry_failure;
    if (entry->is_directory(entry_failure)) {
      folders.push_back({std::move(name), true, 0});
    } else if (entry->is_regular_file(entry_failure) && allows(name)) {
      const std::uintmax_t size = entry->file_size(entry_failure);
      files.push_back({std::move(name), false, entry_failure ? 0 : size});
    }
  }
  if (failure) {
    error_ = "cannot read folder '" + folder.string() + "': " + failure.message();
    return false;
  }
  const auto by_name = [](const FolderEntry& a, const FolderEntry& b) { return name_before(a.name, b.name); };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  folders.insert(folders.end(), std::make_move_iterator(files.begin()), std::make_move_iterator(files.end()));
  entries_ = std::move(folders);
  folder_ = folder;
  error_.clear();
  return true;
}

ChosenPath chosen_path(const fs::path& folder, std::string_view typed_name,
                       std::string_view default_extension, std::span<const std::string> allowed_extensions) {
  // Blanks at either end are nearly always a slip of the keyboard, and invisible in the name field.
  while (!typed_name.empty() && is_blank(typed_name.front())) typed_name.remove_prefix(1);
  while (!typed_name.empty() && is_blank(typed_name.back())) typed_name.remove_suffix(1);
  const std::string quoted = "'" + printable(typed_name) + "'";
  if (typed_name.empty()) return {{}, "the file name is empty: type one or pick a file in the list"};
  if (typed_name == "." || typed_name == "..") return {{}, quoted + " is not a file name"};
  if (typed_name.find('/') != std::string_view::npos)
    return {{}, quoted + " contains '/': type a name only and pick its folder in the list"};
  if (typed_name.find('\0') != std::string_view::npos) return {{}, quoted + " contains a NUL character"};

  std::string name(typed_name);
  const std::string extension = fs::path(name).extension().string();
  if (extension.empty() || extension == ".") {
    if (name.ends_with('.')) name.pop_back();  // "terrain." means "terrain" with the default extension
    name += normalized_extension(default_extension);
  } else if (!allowed_extensions.empty()) {
    const std::string normalized = normalized_extension(extension);
    const bool allowed =
        std::any_of(allowed_extensions.begin(), allowed_extensions.end(),
                    [&](const std::string& e) { return normalized_extension(e) == normalized; });
    if (!allowed) {
      std::string choices;
      for (const std::string& e : allowed_extensions)
        choices += (choices.empty() ? "" : ", ") + normalized_extension(e);
      return {{}, quoted + " ends in '" + extension + "', which is not one of: " + choices};
    }
  }
  return {folder / name, {}};
}

std::string with_extension(std::string_view name, std::string_view extension) {
  if (name.empty()) return {};
  return fs::path(name).replace_extension(normalized_extension(extension)).string();
}

std::string format_file_size(std::uintmax_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  constexpr std::array<const char*, 5> units = {"KiB", "MiB", "GiB", "TiB", "PiB"};
  double value = static_cast<double>(bytes) / 1024.0;
  std::size_t unit = 0;
  while (value >= 1024.0 && unit + 1 < units.size()) {
    value /= 1024.0;
    ++unit;
  }
  std::array<char, 32> text{};
  // One decimal only where it tells something: "4.2 KiB" but "316 KiB".
  std::snprintf(text.data(), text.size(), value < 10.0 ? "%.1f %s" : "%.0f %s", value, units[unit]);
  return text.data();
}

}  // namespace relief::app
