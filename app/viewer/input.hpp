#pragma once

#include <array>
#include <bitset>
#include <deque>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <vector>

struct GLFWwindow;

namespace relief::app {

// What the user did during one frame, as the camera controllers read it. It is plain data so that the
// controllers are tested without a window: a test fills one in and calls update().
struct InputFrame {
  static constexpr int key_count = 349;  // GLFW_KEY_LAST + 1
  enum Button { left = 0, right = 1, middle = 2 };

  float seconds = 0.0f;  // since the previous frame, as measured (the controllers cap it)
  // Dear ImGui uses the mouse (the cursor is over the panel, or a widget is held) or the keyboard (a
  // text field has focus): the 3D view then ignores them.
  bool ui_wants_mouse = false;
  bool ui_wants_keyboard = false;
  glm::dvec2 cursor{0.0};        // window pixels, y down
  glm::dvec2 cursor_delta{0.0};  // since the previous frame, while a button drags in the 3D view
  glm::ivec2 window_size{1, 1};
  std::array<bool, 3> held{};     // buttons down at the end of the frame, pressed in the 3D view
  std::array<bool, 3> pressed{};  // went down during the frame in the 3D view
  bool double_clicked = false;    // a left double click in the 3D view, at `cursor`
  double scroll = 0.0;            // wheel clicks towards the scene, in the 3D view
  std::bitset<key_count> keys_held;
  // Pressed at some time during the frame, released or not: a tap shorter than a frame still moves.
  std::bitset<key_count> keys_pressed;

  // Each key press of the frame with the modifiers held at that moment (GLFW_MOD_* bits): a shortcut
  // typed quickly can straddle two frames, and its Ctrl may be up before the frame that sees its key.
  struct KeyPress {
    int key, mods;
  };
  std::vector<KeyPress> key_presses;

  bool key(int glfw_key) const;  // held or tapped during the frame; false while a text field has focus
  // `glfw_key` was pressed with exactly the modifiers `mods` (of Ctrl, Shift, Alt); false while a text
  // field has focus.
  bool shortcut(int glfw_key, int mods = 0) const;
};

// Collects GLFW's input callbacks between frames into an InputFrame, and feeds Dear ImGui's mouse
// buttons and keys in order, at most one change of each per frame: ImGui 1.86 reads their state once a
// frame, so two clicks within one slow frame would count as one (the seed's "+" dropped clicks) and a
// key pressed and released within a frame (Enter in a dialog) would not count at all.
class InputQueue {
 public:
  // Installs the callbacks (after ImGui's back end, whose callbacks these chain to).
  explicit InputQueue(GLFWwindow* window);
  InputQueue(const InputQueue&) = delete;
  InputQueue& operator=(const InputQueue&) = delete;

  // Call after ImGui_ImplGlfw_NewFrame and before ImGui::NewFrame: replaces the mouse buttons and keys
  // ImGui's back end read with the queued changes, oldest first, up to the first that would change a
  // button or key a second time this frame (the rest wait for the next frames, in order).
  void feed_imgui();
  // Call after ImGui::NewFrame (so ImGui's wants are this frame's): what happened since the last call.
  // Presses and wheel turns count for the 3D view where they happened inside `view` (window pixels,
  // y down: left, top, right, bottom) and not over an ImGui window: where the cursor was at the event,
  // not where it is now, since several events can arrive within one slow frame.
  InputFrame take(float seconds, const glm::dvec4& view);

 private:
  static InputQueue& of(GLFWwindow* window);
  struct ButtonEvent {
    int button;
    bool down;
    glm::dvec2 at;
    double time;
  };
  struct ScrollEvent {
    double clicks;
    glm::dvec2 at;
  };
  GLFWwindow* window_;
  // A change not yet shown to ImGui: a mouse button (0-2) or a key (GLFW code + 3).
  struct Change {
    int what;
    bool down;
    glm::dvec2 at;
  };
  static constexpr int key_offset = 3;
  std::deque<Change> imgui_changes_;
  std::bitset<InputFrame::key_count + key_offset> imgui_down_;
  std::deque<ButtonEvent> presses_;  // since the last take(), for the 3D view
  std::deque<ScrollEvent> scrolls_;
  std::bitset<InputFrame::key_count> keys_pressed_;
  std::vector<InputFrame::KeyPress> key_presses_;
  double last_click_time_ = -1.0;
  long last_click_take_ = -10;  // the take() that saw the last click
  long takes_ = 0;
  glm::dvec2 last_click_at_{0.0};
  glm::dvec2 last_cursor_{0.0};
  std::array<bool, 3> dragging_{};  // a drag that began in the 3D view, not on the panel
};

}  // namespace relief::app
