#include "viewer/input.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <cmath>

namespace relief::app {

bool InputFrame::key(int glfw_key) const {
  if (ui_wants_keyboard || glfw_key < 0 || glfw_key >= key_count) return false;
  const auto index = static_cast<std::size_t>(glfw_key);
  return keys_held[index] || keys_pressed[index];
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
    queue.imgui_buttons_.push_back({button, action == GLFW_PRESS, at});
    const auto b = static_cast<std::size_t>(button);
    if (action != GLFW_PRESS) return;
    // A press over the panel belongs to ImGui; WantCaptureMouse is the last frame's, which is the
    // hover state the user saw when they clicked.
    if (ImGui::GetIO().WantCaptureMouse) return;
    queue.pressed_[b] = true;
    queue.dragging_[b] = true;
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
      const double now = glfwGetTime();
      const glm::dvec2 moved = at - queue.last_click_at_;
      if (now - queue.last_click_time_ < 0.35 && std::abs(moved.x) < 5.0 && std::abs(moved.y) < 5.0) {
        queue.double_clicked_ = true;
        queue.last_click_time_ = -1.0;  // a third click starts a new pair
      } else {
        queue.last_click_time_ = now;
      }
      queue.last_click_at_ = at;
    }
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double x, double y) {
    ImGui_ImplGlfw_ScrollCallback(w, x, y);
    if (!ImGui::GetIO().WantCaptureMouse) of(w).scroll_ += y;
  });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
    if (action == GLFW_PRESS && key >= 0 && key < InputFrame::key_count)
      of(w).keys_pressed_.set(static_cast<std::size_t>(key));
  });
}

void InputQueue::feed_imgui() {
  ImGuiIO& io = ImGui::GetIO();
  for (int b = 0; b < 3; ++b) {
    // One change per frame: the rest wait, in order, for the frames after.
    for (auto event = imgui_buttons_.begin(); event != imgui_buttons_.end(); ++event) {
      if (event->button != b) continue;
      imgui_down_[static_cast<std::size_t>(b)] = event->down;
      io.MousePos = ImVec2(static_cast<float>(event->at.x), static_cast<float>(event->at.y));
      imgui_buttons_.erase(event);
      break;
    }
    io.MouseDown[b] = imgui_down_[static_cast<std::size_t>(b)];
  }
}

InputFrame InputQueue::take(float seconds) {
  InputFrame frame;
  const ImGuiIO& io = ImGui::GetIO();
  frame.seconds = seconds;
  frame.ui_wants_mouse = io.WantCaptureMouse;
  frame.ui_wants_keyboard = io.WantCaptureKeyboard || io.WantTextInput;
  glfwGetCursorPos(window_, &frame.cursor.x, &frame.cursor.y);
  glfwGetWindowSize(window_, &frame.window_size.x, &frame.window_size.y);
  bool any_drag = false;
  for (int b = 0; b < 3; ++b) {
    const auto i = static_cast<std::size_t>(b);
    const bool down = glfwGetMouseButton(window_, b) == GLFW_PRESS;
    // A drag lives from a press in the 3D view to the release, wherever the cursor goes meanwhile.
    dragging_[i] = dragging_[i] && (down || pressed_[i]);
    frame.held[i] = dragging_[i];
    frame.pressed[i] = pressed_[i];
    any_drag |= dragging_[i];
  }
  if (any_drag) frame.cursor_delta = frame.cursor - last_cursor_;
  last_cursor_ = frame.cursor;
  frame.double_clicked = double_clicked_;
  frame.scroll = scroll_;
  for (int key = GLFW_KEY_SPACE; key < InputFrame::key_count; ++key)
    if (glfwGetKey(window_, key) == GLFW_PRESS) frame.keys_held.set(static_cast<std::size_t>(key));
  frame.keys_pressed = keys_pressed_;
  keys_pressed_.reset();
  pressed_ = {};
  double_clicked_ = false;
  scroll_ = 0.0;
  return frame;
}

}  // namespace relief::app
