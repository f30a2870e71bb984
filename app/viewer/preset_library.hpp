#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace relief::app {

// The presets a user picks from without typing paths: the ones shipped with Relief (read-only: a save
// never overwrites them) and the user's own, in a folder of their own.
struct PresetEntry {
  std::string name;  // the file's stem
  std::filesystem::path path;
  bool shipped = false;
};

class PresetLibrary {
 public:
  PresetLibrary(std::filesystem::path shipped_folder, std::filesystem::path user_folder);

  // Shipped presets, then the user's, each sorted by name; missing folders list nothing.
  std::vector<PresetEntry> list() const;
  // True when `path` lies in the shipped folder (compared after resolving '..' and links).
  bool is_shipped(const std::filesystem::path& path) const;
  // Where a save meant for `wanted` goes: the same name in the user's folder when `wanted` is a shipped
  // preset, else `wanted` itself.
  std::filesystem::path save_target(const std::filesystem::path& wanted) const;
  const std::filesystem::path& shipped_folder() const { return shipped_; }
  const std::filesystem::path& user_folder() const { return user_; }

 private:
  std::filesystem::path shipped_;
  std::filesystem::path user_;
};

// $XDG_DATA_HOME/relief/presets, else $HOME/.local/share/relief/presets, else ./relief-presets.
std::filesystem::path default_user_preset_folder();

}  // namespace relief::app
