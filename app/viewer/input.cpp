#include "viewer/input.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace relief::app {

bool InputFrame::key(int glfw_key) const {
  if (ui_wants_keyboard || glfw_key < 0 || glfw_key >= key_count) return false;
  const auto index = static_cast<std::size_t>(glfw_key);
  return keys_held[index] || keys_pressed[index];
}

bool InputFrame::shortcut(int glfw_key, int mods) const {
  if (ui_wants_keyboard) return false;
  constexpr int modifiers = GLFW_MOD_CONTROL | GLFW_MOD_SHIFT | GLFW_MOD_ALT;
  for (const KeyPress& press : key_presses)
    if (press.key == glfw_key && (press.mods & modifiers) == mods) return true;
  return false;
}

InputQueue& InputQueue::of(GLFWwindow* window) {
  return *static_cast<InputQueue*>(glfwGetWindowUserPointer(window));
}

InputQueue::InputQueue(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwGetCursorPos(window, &last_cursor_.x, &last_cursor_.y);
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
    if (button < 0 || button > 2 || action == GLFW_REPEAT) return;
    InputQueue& queue = of(w);
    glm::dvec2 at;
    glfwGetCursorPos(w, &at.x, &at.y);
    const ButtonEvent event{button, action == GLFW_PRESS, at, glfwGetTime()};
    queue.imgui_changes_.push_back({button, event.down, at});
    if (event.down) queue.presses_.push_back(event);
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double x, double y) {
    ImGui_ImplGlfw_ScrollCallback(w, x, y);
    glm::dvec2 at;
    glfwGetCursorPos(w, &at.x, &at.y);
    of(w).scrolls_.push_back({y, at});
  });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
    if (key < 0 || key >= InputFrame::key_count || action == GLFW_REPEAT) return;
    InputQueue& queue = of(w);
    // Printable keys typed without Ctrl, Alt or Super reach ImGui as characters, so their key state
    // matters to nothing there and goes straight through: queued, a word typed in a slow frame would
    // hold up the Enter after it for a frame per letter. Their release is queued behind a queued press.
    const int what = key + key_offset;
    const bool printable = key >= GLFW_KEY_SPACE && key <= GLFW_KEY_GRAVE_ACCENT;
    const bool with_modifier = (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)) != 0;
    const bool pending = std::any_of(queue.imgui_changes_.begin(), queue.imgui_changes_.end(),
                                     [&](const Change& change) { return change.what == what; });
    if (printable && !with_modifier && !pending) {
      queue.imgui_down_[static_cast<std::size_t>(what)] = action == GLFW_PRESS;
    } else {
      queue.imgui_changes_.push_back({what, action == GLFW_PRESS, {}});
    }
    if (action != GLFW_PRESS) return;
    queue.keys_pressed_.set(static_cast<std::size_t>(key));
    queue.key_presses_.push_back({key, mods});
  });
}

void InputQueue::feed_imgui() {
  ImGuiIO& io = ImGui::GetIO();
  std::bitset<InputFrame::key_count + key_offset> changed;
  while (!imgui_changes_.empty()) {
    const Change change = imgui_changes_.front();
    const auto index = static_cast<std::size_t>(change.what);
    if (changed[index]) break;
    changed.set(index);
    imgui_down_[index] = change.down;
    if (change.what < key_offset)
      io.MousePos = ImVec2(static_cast<float>(change.at.x), static_cast<float>(change.at.y));
    imgui_changes_.pop_front();
  }
  for (int b = 0; b < key_offset; ++b) io.MouseDown[b] = imgui_down_[static_cast<std::size_t>(b)];
  constexpr int imgui_keys = IM_ARRAYSIZE(io.KeysDown);
  for (int key = 0; key < InputFrame::key_count && key < imgui_keys; ++key)
    io.KeysDown[key] = imgui_down_[static_cast<std::size_t>(key + key_offset)];
  auto down = [&](int key) { return imgui_down_[static_cast<std::size_t>(key + key_offset)]; };
  io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL) || down(GLFW_KEY_RIGHT_CONTROL);
  io.KeyShift = down(GLFW_KEY_LEFT_SHIFT) || down(GLFW_KEY_RIGHT_SHIFT);
  io.KeyAlt = down(GLFW_KEY_LEFT_ALT) || down(GLFW_KEY_RIGHT_ALT);
  io.KeySuper = down(GLFW_KEY_LEFT_SUPER) || down(GLFW_KEY_RIGHT_SUPER);
}

InputFrame InputQueue::take(float seconds, const glm::dvec4& view) {
  InputFrame frame;
  const ImGuiIO& io = ImGui::GetIO();
  frame.seconds = seconds;
  frame.ui_wants_mouse = io.WantCaptureMouse;
  frame.ui_wants_keyboard = io.WantCaptureKeyboard || io.WantTextInput;
  glfwGetCursorPos(window_, &frame.cursor.x, &frame.cursor.y);
  glfwGetWindowSize(window_, &frame.window_size.x, &frame.window_size.y);
  // ImGui windows over the view (a menu, a dialog) take what happens over them.
  const bool over_imgui = ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow) || ImGui::IsAnyItemActive();
  auto in_view = [&](const glm::dvec2& at) {
    return at.x >= view.x && at.y >= view.y && at.x < view.z && at.y < view.w && !over_imgui;
  };
  for (const ButtonEvent& press : presses_) {
    if (!in_view(press.at)) continue;
    const auto b = static_cast<std::size_t>(press.button);
    frame.pressed[b] = true;
    dragging_[b] = true;
    if (press.button != GLFW_MOUSE_BUTTON_LEFT) continue;
    const glm::dvec2 moved = press.at - last_click_at_;
    // Events carry the time they were polled, not made: in frames slower than the double-click interval
    // two quick clicks arrive a frame apart, which counts too.
    const bool quick = press.time - last_click_time_ < 0.35 ||
                       (takes_ - last_click_take_ <= 1 && static_cast<double>(seconds) > 0.35);
    if (quick && std::abs(moved.x) < 5.0 && std::abs(moved.y) < 5.0) {
      frame.double_clicked = true;
      last_click_time_ = -1.0;  // a third click starts a new pair
      last_click_take_ = -10;
    } else {
      last_click_time_ = press.time;
      last_click_take_ = takes_;
    }
    last_click_at_ = press.at;
  }
  presses_.clear();
  ++takes_;
  for (const ScrollEvent& scroll : scrolls_)
    if (in_view(scroll.at)) frame.scroll += scroll.clicks;
  scrolls_.clear();
  bool any_drag = false;
  for (int b = 0; b < 3; ++b) {
    const auto i = static_cast<std::size_t>(b);
    const bool down = glfwGetMouseButton(window_, b) == GLFW_PRESS;
    // A drag lives from a press in the 3D view to the release, wherever the cursor goes meanwhile.
    dragging_[i] = dragging_[i] && (down || frame.pressed[i]);
    frame.held[i] = dragging_[i];
    any_drag |= dragging_[i];
  }
  if (any_drag) frame.cursor_delta = frame.cursor - last_cursor_;
  last_cursor_ = frame.cursor;
  for (int key = GLFW_KEY_SPACE; key < InputFrame::key_count; ++key)
    if (glfwGetKey(window_, key) == GLFW_PRESS) frame.keys_held.set(static_cast<std::size_t>(key));
  frame.keys_pressed = keys_pressed_;
  keys_pressed_.reset();
  frame.key_presses = std::move(key_presses_);
  key_presses_.clear();
  return frame;
}

}  // namespace relief::app
