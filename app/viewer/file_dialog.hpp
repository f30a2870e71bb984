#pragma once

// A Dear ImGui file dialog, so exports and presets need no typed paths: open_file_dialog() once, then
// draw_file_dialog() every frame, which hands back the chosen path on the frame the user confirms.
//
//   FileDialog export_dialog;  // one per purpose: each remembers the folder it was last in
//   if (ImGui::Button("export height map..."))
//     open_file_dialog(export_dialog, {.mode = FileDialogMode::save, .title = "Export height map",
//                                      .extensions = {".png", ".exr", ".r16"}, .default_name =
//                                      "height.png"});
//   if (const auto path = draw_file_dialog(export_dialog)) export_height_map(*path);

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "viewer/folder_listing.hpp"

namespace relief::app {

enum class FileDialogMode { open, save };

// A button that jumps to a folder, such as the shipped presets.
struct FilePlace {
  std::string label;
  std::filesystem::path folder;
};

struct FileDialogDesc {
  FileDialogMode mode = FileDialogMode::open;
  std::string title = "Open file";
  // Empty: the folder this dialog was in last time, or else the working folder.
  std::filesystem::path start_folder;
  // Files shown and accepted, such as {".png", ".exr"}; empty: every file. In save mode the first is
  // the format a name without an extension gets, and several offer a format choice.
  std::vector<std::string> extensions;
  std::string default_name;  // the name field's text at first, such as "height.png"
  // Shown after the working folder and $HOME.
  std::vector<FilePlace> places;
  // Widgets of the caller's drawn inside the dialog above the name field (an export's options): a
  // modal dialog blocks every other window, so options must live in it.
  std::function<void()> options;
};

// One dialog's state between frames; only open_file_dialog and draw_file_dialog change it.
struct FileDialog {
  FileDialogDesc desc;
  FolderListing listing;
  std::vector<FilePlace> places;  // the working folder and $HOME, then desc.places
  bool is_open = false;
  bool just_opened = false;  // asks the next draw for ImGui::OpenPopup and focus on the name field
  // NAME_MAX is 255 bytes on Linux; a longer name could not be created anyway.
  std::array<char, 256> name{};
  int format = 0;                                  // index into desc.extensions, save mode
  std::optional<std::filesystem::path> replacing;  // an existing file waiting for "Replace" or "Keep"
  std::string error;                               // why the last choice failed, shown until the next
  int selected = -1;                               // entry highlighted in the list
  bool scroll_to_top = false;                      // after a change of folder
};

void open_file_dialog(FileDialog& dialog, FileDialogDesc desc);

// Draws the dialog's modal popup while it is open. Returns the chosen path once, on the frame the
// user confirms it (in open mode an existing file; in save mode a new file or one they agreed to
// replace), and std::nullopt on every other frame. Filesystem failures show in the dialog; nothing
// is thrown.
std::optional<std::filesystem::path> draw_file_dialog(FileDialog& dialog);

}  // namespace relief::app
