#include "viewer/file_dialog.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string_view>
#include <system_error>
#include <utility>

namespace relief::app {
namespace fs = std::filesystem;

namespace {

// What the user asked for in one frame. It is carried out after the list is drawn, so the entries
// never change under the loop that draws them.
struct Request {
  std::optional<fs::path> go_to;     // a place or a part of the path bar
  std::optional<std::string> enter;  // a folder double-clicked
  std::optional<bool> show_hidden;
  bool go_up = false;
  bool refresh = false;
  bool confirm = false;  // the Open/Save button, Enter, or a file double-clicked
  bool cancel = false;
  bool replace = false;
  bool keep = false;
};

// Width of everything in the dialog: fixed, so the auto-sized window does not grow or shrink with
// the names on show, and the list stays where the mouse is.
float dialog_width() {
  return 38.0f * ImGui::GetFontSize();
}
constexpr int list_rows = 16;

std::string_view typed_name(const FileDialog& dialog) {
  return dialog.name.data();
}

void set_typed_name(FileDialog& dialog, std::string_view text) {
  const std::size_t length = std::min(text.size(), dialog.name.size() - 1);
  std::memcpy(dialog.name.data(), text.data(), length);
  dialog.name[length] = '\0';
}

bool saving(const FileDialog& dialog) {
  return dialog.desc.mode == FileDialogMode::save;
}

std::string default_extension(const FileDialog& dialog) {
  const std::vector<std::string>& extensions = dialog.desc.extensions;
  if (extensions.empty()) return {};
  const auto format =
      static_cast<std::size_t>(std::clamp(dialog.format, 0, static_cast<int>(extensions.size()) - 1));
  return extensions[saving(dialog) ? format : 0];
}

// The format combo shows the extension the typed name has, when it has an offered one.
void follow_typed_format(FileDialog& dialog) {
  const std::string extension = normalized_extension(fs::path(typed_name(dialog)).extension().string());
  const std::vector<std::string>& extensions = dialog.desc.extensions;
  for (std::size_t i = 0; i < extensions.size(); ++i) {
    if (normalized_extension(extensions[i]) == extension) dialog.format = static_cast<int>(i);
  }
}

// A button that shows `text` exactly: ImGui labels hide everything after "##", which a file or folder
// name may contain.
bool verbatim_button(std::string_view text) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  const ImVec2 padding = ImGui::GetStyle().FramePadding;
  const ImVec2 text_size = ImGui::CalcTextSize(begin, end, false);
  const ImVec2 position = ImGui::GetCursorScreenPos();
  const bool pressed =
      ImGui::Button("##verbatim", ImVec2(text_size.x + 2 * padding.x, text_size.y + 2 * padding.y));
  ImGui::GetWindowDrawList()->AddText(ImVec2(position.x + padding.x, position.y + padding.y),
                                      ImGui::GetColorU32(ImGuiCol_Text), begin, end);
  return pressed;
}

// Lays out buttons left to right, starting a new line where the next one would pass the dialog's width.
class ButtonRow {
 public:
  ButtonRow() : right_(ImGui::GetCursorScreenPos().x + dialog_width()) {}
  void before(std::string_view text) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width =
        ImGui::CalcTextSize(text.data(), text.data() + text.size(), false).x + 2 * style.FramePadding.x;
    if (!first_ && ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right_) ImGui::SameLine();
    first_ = false;
  }
  // After an item not drawn through before(), such as the up arrow.
  void continue_after_item() { first_ = false; }

 private:
  float right_;
  bool first_ = true;
};

void draw_places(FileDialog& dialog, Request& request) {
  ButtonRow row;
  for (std::size_t i = 0; i < dialog.places.size(); ++i) {
    const FilePlace& place = dialog.places[i];
    ImGui::PushID(static_cast<int>(i));
    row.before(place.label);
    if (verbatim_button(place.label)) request.go_to = place.folder;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", place.folder.string().c_str());
    ImGui::PopID();
  }
}

void draw_path_bar(const FileDialog& dialog, Request& request) {
  ButtonRow row;
  if (ImGui::ArrowButton("##up", ImGuiDir_Up)) request.go_up = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("parent folder");
  row.continue_after_item();
  fs::path prefix;
  int part_index = 0;
  for (const fs::path& part : dialog.listing.folder()) {
    // A path ends in an empty part when it ends in '/', which lexically_normal leaves; nothing to show.
    if (part.empty()) continue;
    prefix /= part;
    const std::string label = part.string();
    ImGui::PushID(part_index++);
    row.before(label);
    if (verbatim_button(label)) request.go_to = prefix;
    ImGui::PopID();
  }
}

void draw_entries(FileDialog& dialog, Request& request) {
  const float height = static_cast<float>(list_rows) * ImGui::GetTextLineHeightWithSpacing();
  if (ImGui::BeginChild("##entries", ImVec2(dialog_width(), height), true)) {
    if (dialog.scroll_to_top) ImGui::SetScrollY(0.0f);
    dialog.scroll_to_top = false;
    const std::vector<FolderEntry>& entries = dialog.listing.entries();
    if (ImGui::BeginTable("##columns", 2)) {
      ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch);
      ImGui::TableSetupColumn("size", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("1023 KiB").x);
      // Only the rows in view are drawn, so a folder of many thousands of files costs a screenful.
      ImGuiListClipper clipper;
      clipper.Begin(static_cast<int>(entries.size()));
      while (clipper.Step()) {
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
          const FolderEntry& entry = entries[static_cast<std::size_t>(i)];
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::PushID(i);
          const ImVec2 text_position = ImGui::GetCursorScreenPos();
          constexpr ImGuiSelectableFlags row_flags = ImGuiSelectableFlags_DontClosePopups |
                                                     ImGuiSelectableFlags_AllowDoubleClick |
                                                     ImGuiSelectableFlags_SpanAllColumns;
          if (ImGui::Selectable("##entry", dialog.selected == i, row_flags)) {
            const bool twice = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
            dialog.selected = i;
            if (entry.is_folder) {
              if (twice) request.enter = entry.name;
            } else {
              set_typed_name(dialog, entry.name);
              follow_typed_format(dialog);
              dialog.replacing.reset();
              dialog.error.clear();
              if (twice) request.confirm = true;
            }
          }
          // Drawn apart from the Selectable, whose label would hide what follows a "##" in the name.
          const std::string shown = entry.is_folder ? entry.name + "/" : entry.name;
          ImGui::GetWindowDrawList()->AddText(text_position, ImGui::GetColorU32(ImGuiCol_Text), shown.data(),
                                              shown.data() + shown.size());
          if (!entry.is_folder) {
            ImGui::TableNextColumn();
            const std::string size = format_file_size(entry.size);
            const float free = ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(size.c_str()).x;
            if (free > 0.0f) ImGui::SetCursorPosX(ImGui::GetCursorPosX() + free);
            ImGui::TextDisabled("%s", size.c_str());
          }
          ImGui::PopID();
        }
      }
      ImGui::EndTable();
    }
    if (entries.empty() && dialog.listing.error().empty()) {
      ImGui::TextDisabled(dialog.listing.extensions().empty() ? "empty folder"
                                                              : "no folders or matching files");
    }
  }
  ImGui::EndChild();
}

void draw_error(const std::string& text) {
  if (text.empty()) return;
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + dialog_width());
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopStyleColor();
  ImGui::PopTextWrapPos();
}

void draw_name_and_format(FileDialog& dialog) {
  const std::vector<std::string>& extensions = dialog.desc.extensions;
  const bool offer_formats = saving(dialog) && extensions.size() > 1;
  const float format_width = offer_formats ? 6.0f * ImGui::GetFontSize() : 0.0f;
  const float spacing = offer_formats ? ImGui::GetStyle().ItemSpacing.x : 0.0f;
  if (dialog.just_opened) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(dialog_width() - format_width - spacing);
  if (ImGui::InputTextWithHint("##name", "file name", dialog.name.data(), dialog.name.size())) {
    follow_typed_format(dialog);
    dialog.replacing.reset();
    dialog.error.clear();
  }
  if (!offer_formats) return;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(format_width);
  const int current = std::clamp(dialog.format, 0, static_cast<int>(extensions.size()) - 1);
  if (ImGui::BeginCombo("##format", extensions[static_cast<std::size_t>(current)].c_str())) {
    for (std::size_t i = 0; i < extensions.size(); ++i) {
      if (ImGui::Selectable(extensions[i].c_str(), static_cast<int>(i) == current)) {
        dialog.format = static_cast<int>(i);
        set_typed_name(dialog, with_extension(typed_name(dialog), extensions[i]));
        dialog.replacing.reset();
        dialog.error.clear();
      }
    }
    ImGui::EndCombo();
  }
}

void draw_buttons(const FileDialog& dialog, Request& request) {
  const float button_width = 6.0f * ImGui::GetFontSize();
  if (dialog.replacing) {
    const std::string question = "Replace " + dialog.replacing->filename().string() + "?";
    ImGui::TextUnformatted(question.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Replace", ImVec2(button_width, 0.0f))) request.replace = true;
    ImGui::SameLine();
    if (ImGui::Button("Keep", ImVec2(button_width, 0.0f))) request.keep = true;
    return;
  }
  if (ImGui::Button(saving(dialog) ? "Save" : "Open", ImVec2(button_width, 0.0f))) request.confirm = true;
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(button_width, 0.0f))) request.cancel = true;
}

void read_keys(const FileDialog& dialog, Request& request) {
  // The frame that opened the dialog may carry the key press that asked for it.
  if (dialog.just_opened || !ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    if (dialog.replacing)
      request.keep = true;
    else
      request.cancel = true;
  }
  // Enter does not answer "Replace?": a held or repeated Enter must not overwrite a file.
  const bool enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
                     ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false);
  if (enter && !dialog.replacing) request.confirm = true;
}

Request draw_contents(FileDialog& dialog) {
  Request request;
  draw_places(dialog, request);
  draw_path_bar(dialog, request);
  draw_entries(dialog, request);
  bool show_hidden = dialog.listing.shows_hidden();
  if (ImGui::Checkbox("hidden files", &show_hidden)) request.show_hidden = show_hidden;
  ImGui::SameLine();
  if (ImGui::Button("refresh")) request.refresh = true;
  draw_error(dialog.listing.error());
  draw_error(dialog.error);
  if (dialog.desc.options) {
    ImGui::Separator();
    dialog.desc.options();
    ImGui::Separator();
  }
  draw_name_and_format(dialog);
  draw_buttons(dialog, request);
  read_keys(dialog, request);
  return request;
}

void close_dialog(FileDialog& dialog) {
  dialog.is_open = false;
  dialog.replacing.reset();
}

// The typed name as the answer: a folder name enters it, a refused name or a missing file (open mode)
// shows why, an existing file (save mode) asks first.
std::optional<fs::path> confirm(FileDialog& dialog) {
  dialog.error.clear();
  dialog.replacing.reset();
  const std::string typed(typed_name(dialog));
  const fs::path& folder = dialog.listing.folder();
  std::error_code failure;
  if (!typed.empty() && typed.find('/') == std::string::npos && fs::is_directory(folder / typed, failure)) {
    if (dialog.listing.enter(typed)) set_typed_name(dialog, "");
    return std::nullopt;
  }
  const ChosenPath chosen = chosen_path(folder, typed, default_extension(dialog), dialog.desc.extensions);
  if (!chosen.ok()) {
    dialog.error = chosen.error;
    return std::nullopt;
  }
  const std::string name = chosen.path.filename().string();
  const fs::file_status status = fs::status(chosen.path, failure);
  switch (status.type()) {
    case fs::file_type::not_found:
      if (saving(dialog)) return chosen.path;
      dialog.error = "there is no file '" + name + "' in '" + folder.string() + "'";
      return std::nullopt;
    case fs::file_type::directory:
      dialog.error = "'" + name + "' is a folder, not a file";
      return std::nullopt;
    case fs::file_type::none:
    case fs::file_type::unknown:
      dialog.error = "cannot check '" + chosen.path.string() + "': " + failure.message();
      return std::nullopt;
    case fs::file_type::regular:
      break;
    default:
      dialog.error = "'" + name + "' is not a regular file";
      return std::nullopt;
  }
  if (!saving(dialog)) return chosen.path;
  dialog.replacing = chosen.path;
  return std::nullopt;
}

std::optional<fs::path> carry_out(FileDialog& dialog, const Request& request) {
  if (request.cancel) {
    close_dialog(dialog);
    return std::nullopt;
  }
  if (request.replace && dialog.replacing) {
    const fs::path replaced = *dialog.replacing;
    close_dialog(dialog);
    return replaced;
  }
  if (request.keep) dialog.replacing.reset();
  FolderListing& listing = dialog.listing;
  const fs::path before = listing.folder();
  if (request.show_hidden) listing.set_show_hidden(*request.show_hidden);
  if (request.refresh) listing.refresh();
  if (request.go_up) listing.up();
  if (request.go_to) listing.go(*request.go_to);
  if (request.enter) listing.enter(*request.enter);
  std::optional<fs::path> chosen;
  if (request.confirm) chosen = confirm(dialog);
  if (listing.folder() != before || request.show_hidden || request.refresh) {
    dialog.selected = -1;
    dialog.scroll_to_top = listing.folder() != before;
    dialog.replacing.reset();
  }
  if (chosen) close_dialog(dialog);
  return chosen;
}

}  // namespace

void open_file_dialog(FileDialog& dialog, FileDialogDesc desc) {
  const fs::path last_folder = dialog.listing.folder();
  const bool showed_hidden = dialog.listing.shows_hidden();
  dialog.desc = std::move(desc);
  dialog.listing = FolderListing(dialog.desc.extensions);
  dialog.listing.set_show_hidden(showed_hidden);
  dialog.error.clear();

  std::error_code failure;
  const fs::path working_folder = fs::current_path(failure);
  dialog.places.clear();
  if (!failure) dialog.places.push_back({"working folder", working_folder});
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    dialog.places.push_back({"home", home});
  dialog.places.insert(dialog.places.end(), dialog.desc.places.begin(), dialog.desc.places.end());

  // A start folder that is missing (a preset folder not made yet) still opens the dialog, elsewhere,
  // with the reason on show.
  for (const fs::path& folder : {dialog.desc.start_folder, last_folder, working_folder, fs::path("/")}) {
    if (folder.empty()) continue;
    const bool listed = dialog.listing.go(folder);
    if (dialog.error.empty()) dialog.error = dialog.listing.error();
    if (listed) break;
  }

  set_typed_name(dialog, dialog.desc.default_name);
  dialog.format = 0;
  follow_typed_format(dialog);
  dialog.replacing.reset();
  dialog.selected = -1;
  dialog.scroll_to_top = true;
  dialog.is_open = true;
  dialog.just_opened = true;
}

std::optional<fs::path> draw_file_dialog(FileDialog& dialog) {
  if (!dialog.is_open) return std::nullopt;
  ImGui::PushID(&dialog);
  // "###" keeps one popup id whatever the title, so a new title does not orphan an open popup.
  const std::string popup = dialog.desc.title + "###file dialog";
  if (dialog.just_opened) ImGui::OpenPopup(popup.c_str());
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  bool keep_open = true;
  std::optional<fs::path> chosen;
  if (ImGui::BeginPopupModal(popup.c_str(), &keep_open, ImGuiWindowFlags_AlwaysAutoResize)) {
    const Request request = draw_contents(dialog);
    try {
      chosen = carry_out(dialog, request);
    } catch (const std::exception& failure) {
      // The filesystem calls report through error codes; this is for what remains, such as bad_alloc
      // on a huge folder, which must not take the viewer down with it.
      dialog.error = failure.what();
    }
    dialog.just_opened = false;
    if (!dialog.is_open) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  } else if (!dialog.just_opened) {
    // The title bar's close button, or something else that closed the popup.
    close_dialog(dialog);
  }
  ImGui::PopID();
  return chosen;
}

}  // namespace relief::app
