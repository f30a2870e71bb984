#include "viewer/preset_library.hpp"

#include <algorithm>
#include <cstdlib>
#include <system_error>
#include <utility>

namespace relief::app {

namespace {
std::filesystem::path resolved(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
  return error ? std::filesystem::absolute(path, error).lexically_normal() : canonical;
}

std::vector<PresetEntry> presets_in(const std::filesystem::path& folder, bool shipped) {
  std::vector<PresetEntry> entries;
  std::error_code error;
  for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::filesystem::path& path = it->path();
    if (path.extension() == ".json" && it->is_regular_file(error))
      entries.push_back({path.stem().string(), path, shipped});
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return entries;
}
}  // namespace

PresetLibrary::PresetLibrary(std::filesystem::path shipped_folder, std::filesystem::path user_folder)
    : shipped_(std::move(shipped_folder)), user_(std::move(user_folder)) {}

std::vector<PresetEntry> PresetLibrary::list() const {
  std::vector<PresetEntry> entries = presets_in(shipped_, true);
  std::vector<PresetEntry> own = presets_in(user_, false);
  entries.insert(entries.end(), own.begin(), own.end());
  return entries;
}

bool PresetLibrary::is_shipped(const std::filesystem::path& path) const {
  if (shipped_.empty()) return false;
  const std::filesystem::path folder = resolved(shipped_), file = resolved(path);
  const std::filesystem::path relative = file.lexically_relative(folder);
  return !relative.empty() && *relative.begin() != "..";
}

std::filesystem::path PresetLibrary::save_target(const std::filesystem::path& wanted) const {
  return is_shipped(wanted) ? user_ / wanted.filename() : wanted;
}

std::filesystem::path default_user_preset_folder() {
  if (const char* data = std::getenv("XDG_DATA_HOME"); data && *data)
    return std::filesystem::path(data) / "relief" / "presets";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".local" / "share" / "relief" / "presets";
  return "relief-presets";
}

}  // namespace relief::app
