#include "viewer/viewer.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <glm/trigonometric.hpp>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/core/log.hpp"
#include "relief/gl/context.hpp"
#include "relief/gl/debug.hpp"
#include "relief/io/heightmap_file.hpp"
#include "relief/io/png.hpp"
#include "relief/noise/terrain_batch.hpp"
#include "relief/render/forest.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/render/world.hpp"
#include "relief/terrain/stage.hpp"
#include "relief/vegetation/lsystem.hpp"
#include "relief/vegetation/placement.hpp"
#include "terrain_pipeline.hpp"
#include "viewer/camera_controller.hpp"
#include "viewer/edit_history.hpp"
#include "viewer/file_dialog.hpp"
#include "viewer/input.hpp"
#include "viewer/panel_widgets.hpp"
#include "viewer/planet_controller.hpp"
#include "viewer/preset_library.hpp"

namespace relief::app {

namespace {

constexpr float status_bar_height = 26.0f;
constexpr float min_panel_width = 300.0f;
// An edit held still this long while its widget is still held is generated (a slider paused on).
constexpr double pause_before_preview_seconds = 0.3;

// What a file dialog was opened for; one dialog serves them all, one at a time.
enum class DialogPurpose { none, open_preset, save_preset, export_heightmap, export_render };

struct ViewerState {
  TerrainPreset edited;  // what the panel shows; handed to the scene when it validates
  std::optional<EditHistory> history;
  CameraController camera;
  // The Trees section: rules edited here, the forest placed again when they or the terrain change.
  struct Trees {
    bool enabled = false;
    bool changed = true;
    vegetation::PlacementSettings rules;
    double boulder_density = 6.0;
    std::string info;
  } trees;
  bool wireframe = false;
  bool show_levels = false;  // tess: colour by tessellation level
  bool panel_visible = true;
  float panel_width = 410.0f;
  bool preview_while_dragging = true;
  std::size_t selected_layer = 0;  // in the layer list of the panel
  StagesDraft stages_draft;
  std::string mode_info;                 // endless and planet: where the camera is, tiles
  std::string status;                    // the last message (saved file, load error, ...), in the status bar
  std::filesystem::path preset_file;     // where Save writes; empty: not saved yet
  std::filesystem::path confirmed_file;  // overwriting it was agreed to (or it was written) this session
  // Edits still being dragged: the preset last handed to the scene, and when `edited` last changed.
  TerrainPreset last_edited;
  double last_change_time = 0.0;
  FileDialog dialog;
  DialogPurpose dialog_purpose = DialogPurpose::none;
  int render_width = 1920, render_height = 1080;
  // The export's options, those of `relief heightmap`: --masks, --encoding, --height-range.
  bool export_masks = true;
  bool export_unreal = false;
  bool export_fixed_range = false;
  double export_range_min = -500.0, export_range_max = 3000.0;
  bool confirm_defaults = false, confirm_replace = false, confirm_quit = false;
  std::deque<double> frame_ms;  // the last frames, for the median
  double last_frame_ms = 0.0;
  double gpu_ms = -1.0;
  std::size_t triangles = 0;
};

double median_of(const std::deque<double>& values) {
  if (values.empty()) return 0.0;
  std::vector<double> sorted(values.begin(), values.end());
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  return sorted[sorted.size() / 2];
}

// relief-20261221-175600-1.png: the clock to the second and a count, so two screenshots within one
// second do not overwrite each other.
std::string timestamped_name() {
  static int count = 0;
  const std::time_t now = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "relief-%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string(buffer) + "-" + std::to_string(++count) + ".png";
}

// "1.23 km" from 1230 m, "340 m" below a kilometre.
std::string distance_text(double metres) {
  char text[48];
  if (std::abs(metres) >= 1000.0) {
    std::snprintf(text, sizeof text, "%.2f km", metres / 1000.0);
  } else {
    std::snprintf(text, sizeof text, "%.0f m", metres);
  }
  return text;
}

// "45.123 N, 7.456 E".
std::string latitude_longitude_text(double latitude_rad, double longitude_rad) {
  double latitude = glm::degrees(latitude_rad), longitude = glm::degrees(longitude_rad);
  longitude = std::remainder(longitude, 360.0);
  char text[64];
  std::snprintf(text, sizeof text, "%.3f %c, %.3f %c", std::abs(latitude), latitude >= 0.0 ? 'N' : 'S',
                std::abs(longitude), longitude >= 0.0 ? 'E' : 'W');
  return text;
}

std::filesystem::path shipped_preset_folder() {
  if (std::filesystem::is_directory("presets")) return "presets";
  return std::filesystem::path(RELIEF_SOURCE_DIR) / "presets";
}

// The heights the scene draws, with the same sidecar the CLI writes (the view's settings left out).
void export_heightmap(ViewerState& state, render::TerrainScene& scene, const std::filesystem::path& out,
                      const PathOptions::Choice& path, const std::string& renderer) {
  const TerrainPreset& preset = scene.preset();
  io::HeightmapExportOptions options;
  options.sample_spacing_m = static_cast<double>(preset.window.extent) / (preset.heightmap_size - 1);
  const bool sixteen_bit = io::is_16_bit(io::heightmap_format_for(out));
  if (sixteen_bit && state.export_unreal) options.encoding = io::Uint16Encoding::unreal;
  if (sixteen_bit && state.export_fixed_range) {
    if (!(state.export_range_min < state.export_range_max))
      throw Error("height range " + std::to_string(state.export_range_min) + ".." +
                  std::to_string(state.export_range_max) + ": the low end must be below the high end");
    options.fixed_range = io::HeightRange{state.export_range_min, state.export_range_max};
  }
  nlohmann::json parameters = to_json(preset);
  for (const char* key : {"camera", "shading", "grid_size"}) parameters.erase(key);
  parameters["generator"] = describe(path, path.path == GenerationPath::gpu ? renderer : std::string());
  parameters["generator"]["exported_from"] = "viewer";
  nlohmann::json stages = describe_pipeline(preset, {}, nullptr);
  const terrain::StageWorker* worker = scene.stage_worker();
  const bool eroding = worker && worker->status().running;
  if (eroding) parameters["stages_finished_fraction"] = worker->status().fraction;
  parameters["stages_ran"] = stages;
  const bool with_masks = state.export_masks && !scene.masks().empty();
  std::vector<std::filesystem::path> files = io::heightmap_files(out);
  if (with_masks) {
    nlohmann::json mask_files = nlohmann::json::object();
    for (const auto& [name, mask] : scene.masks()) {
      mask_files[name] = io::mask_file_path(out, name).filename().string();
      for (const auto& file : io::heightmap_files(io::mask_file_path(out, name))) files.push_back(file);
    }
    parameters["masks"] = mask_files;
  }
  io::export_heightmap(out, scene.drawn_heights(), parameters, options);
  if (with_masks) {
    for (const auto& [name, mask] : scene.masks())
      io::export_heightmap(io::mask_file_path(out, name), mask,
                           {{"mask", name}, {"of", out.filename().string()}});
  }
  state.status = "exported " + out.string() + " and its sidecar" +
                 (with_masks ? " with " + std::to_string(scene.masks().size()) + " masks" : std::string()) +
                 (eroding ? " (erosion still running: the heights reached so far)" : "");
}

void save_screenshot(ViewerState& state, const std::string& path, int x, int y, int width, int height) {
  try {
    io::write_png_rgba8(path, render::read_framebuffer(x, y, width, height));
    state.status = "saved " + path;
  } catch (const Error& error) {
    state.status = error.what();
    log::error(error.what());
  }
}

// A yes/no question in a modal popup; returns true on the frame the user says yes.
bool confirm(const char* id, bool& asked, const std::string& question, const char* yes, const char* no) {
  if (asked) {
    ImGui::OpenPopup(id);
    asked = false;
  }
  bool answer = false;
  if (ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(question.c_str());
    if (ImGui::Button(yes) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
      answer = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button(no) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return answer;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  // A missing shader folder is refused before a window flashes open.
  const gl::ShaderLibrary shaders =
      options.shader_dir.empty() ? gl::ShaderLibrary() : gl::ShaderLibrary(options.shader_dir);
  gl::WindowContext context({options.width, options.height, "Relief", true, options.samples});
  GLFWwindow* window = context.window();
  const bool software = gl::is_software_renderer(context.info().renderer);
  // The window's stages erode live, on a worker thread, and its maps are made in the background, so the
  // window never waits for them.
  const PathOptions::Choice path = options.path.resolve(context.info().renderer);
  render::WorldDesc desc;
  desc.kind = options.planet     ? render::WorldKind::planet
              : options.infinite ? render::WorldKind::endless
                                 : render::WorldKind::window;
  desc.preset = options.preset;
  desc.live = true;
  desc.cpu_generation = path.path == GenerationPath::cpu;
  desc.planet_radius = options.radius;
  if (options.planet) desc.planet_terrain = options.planet_terrain;
  const std::unique_ptr<render::World> world = render::make_world(shaders, desc);
  // The window's generation pipeline (live maps, erosion, masks, export); null over the tiled worlds.
  render::TerrainScene* const scene = world->window_scene();
  // The planet: a camera in double that is an orbit camera far out and a fly camera near the ground.
  // The flat worlds: CameraController, whose float position the endless terrain keeps near `origin`.
  std::unique_ptr<PlanetController> planet_camera;
  glm::dvec3 origin(0.0);

  ViewerState state;
  state.edited = options.preset;
  state.last_edited = options.preset;
  state.preset_file = options.preset_path;
  const PresetLibrary library(shipped_preset_folder(), default_user_preset_folder());
  // Trees: the species are grown once (when first asked for); their placement follows the panel.
  std::unique_ptr<render::Forest> forest;
  std::vector<vegetation::LSystem> species;
  state.trees.enabled = options.trees;
  auto ensure_forest = [&] {
    if (!state.trees.enabled || !world->grows_trees()) return false;
    if (forest) return true;
    try {
      species = vegetation::load_species(options.species_dir);
      forest = std::make_unique<render::Forest>(shaders, species, state.edited.materials);
      state.trees.rules = render::forest_rules(*forest, state.edited).trees;
      state.trees.boulder_density = static_cast<double>(state.edited.trees.boulders);
      return true;
    } catch (const Error& error) {
      state.trees.enabled = false;
      state.status = error.what();
      return false;
    }
  };
  auto boulder_rules = [&] {
    return render::default_boulder_rules(state.edited.shading, state.trees.boulder_density);
  };
  if (world->kind() == render::WorldKind::planet) {
    planet_camera = std::make_unique<PlanetController>(options.radius, [&](const glm::dvec3& direction) {
      return world->ground_below(direction).value_or(0.0);
    });
  }
  auto frame_camera = [&](const TerrainPreset& preset) {
    if (planet_camera) return planet_camera->home(render::sun_direction(preset.shading));
    state.camera.frame(preset.camera, preset.window);
  };
  frame_camera(options.preset);
  state.edited.terrain = world->preset().terrain;  // the planet's own
  state.last_edited = state.edited;
  state.history.emplace(state.edited);
  // Opening a preset, from the menu or the dialog: framed, one step of the history, and clean.
  auto open_preset_file = [&](const std::filesystem::path& file) {
    state.edited = load_preset(file);
    state.preset_file = file;
    state.confirmed_file.clear();
    frame_camera(state.edited);
    state.history->record(state.edited, "open " + file.filename().string());
    state.history->mark_saved();
    state.status = "opened " + file.string();
  };
  auto open_save_dialog = [&](const std::string& name) {
    state.dialog_purpose = DialogPurpose::save_preset;
    open_file_dialog(state.dialog, {FileDialogMode::save,
                                    "Save preset",
                                    library.user_folder(),
                                    {".json"},
                                    name,
                                    {{"my presets", library.user_folder()}},
                                    {}});
  };

  // What the flat camera stands on (beyond the window's edge the edge's height: flying out and down
  // must not pass under the terrain).
  const GroundQuery ground = [&](float x, float z) -> std::optional<float> {
    const std::optional<double> height =
        world->ground_below(origin + glm::dvec3(static_cast<double>(x), 0.0, static_cast<double>(z)));
    if (!height) return std::nullopt;
    return static_cast<float>(*height);
  };

  // What the camera sees, in the world's terms; the aspect is set where the view is drawn.
  auto current_view = [&] {
    render::WorldView view;
    if (planet_camera) {
      view = render::planet_view(planet_camera->camera(), static_cast<float>(PlanetController::view_fov_deg));
    } else {
      view.camera = state.camera.camera();
      view.eye = origin + glm::dvec3(view.camera.position);
    }
    view.wireframe = state.wireframe;
    view.show_levels = state.show_levels;
    view.forest = forest && state.trees.enabled && world->grows_trees() ? forest.get() : nullptr;
    return view;
  };

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written into the user's folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
  InputQueue input(window);  // after ImGui: its callbacks chain to ImGui's

  gl::GpuTimer frame_timer;
  auto last = std::chrono::steady_clock::now();
  const auto started = last;
  std::string shader_error;
  double shader_check_seconds = 0.0;
  int erosion_tenth_drawn = -1;
  bool generation_said = false;
  // RELIEF_VIEWER_TRACE=1: a line per frame with the camera and the editing state, for scripted tests.
  const bool trace = std::getenv("RELIEF_VIEWER_TRACE") != nullptr;
  std::string logged_status;
  // --frames counts the frames drawn once live erosion and generation have finished, so a scripted
  // screenshot shows the finished terrain.
  int counted_frames = 0;
  for (int frame = 0;; ++frame) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const float seconds = std::chrono::duration<float>(now - last).count();
    const double clock = std::chrono::duration<double>(now - started).count();
    last = now;
    state.last_frame_ms = static_cast<double>(seconds) * 1000.0;
    state.frame_ms.push_back(state.last_frame_ms);
    if (state.frame_ms.size() > 120) state.frame_ms.pop_front();

    shader_check_seconds += static_cast<double>(seconds);
    if (shaders.on_disk() && shader_check_seconds > 0.25) {
      shader_check_seconds = 0.0;
      world->reload_shaders();
      shader_error = world->shader_error();
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    input.feed_imgui();
    ImGui::NewFrame();
    int window_width = 1, window_height = 1, width = 0, height = 0;
    glfwGetWindowSize(window, &window_width, &window_height);
    glfwGetFramebufferSize(window, &width, &height);

    // The 3D view: the window right of the panel and above the status bar (pixels, y down).
    // The panel keeps at most 60 % of the window, so a small window still shows the terrain.
    const float widest_panel = static_cast<float>(window_width) * 0.6f;
    const float panel =
        state.panel_visible
            ? std::clamp(state.panel_width, std::min(min_panel_width, widest_panel), widest_panel)
            : 0.0f;
    const float view_left = std::min(panel, static_cast<float>(window_width - 1));
    const glm::ivec2 view_size(std::max(1, window_width - static_cast<int>(view_left)),
                               std::max(1, window_height - static_cast<int>(status_bar_height)));

    InputFrame in =
        input.take(seconds, glm::dvec4(static_cast<double>(view_left), 0.0, window_width, view_size.y));

    // Keys: shortcuts, never while a text field has the keyboard.
    const bool dialog_open = state.dialog.is_open || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    bool undo = false, redo = false, save = false, open = false, screenshot = false, export_map = false,
         export_picture = false;
    if (!dialog_open) {
      constexpr int ctrl = GLFW_MOD_CONTROL, shift = GLFW_MOD_SHIFT;
      if (in.shortcut(GLFW_KEY_TAB)) state.panel_visible = !state.panel_visible;
      if (in.shortcut(GLFW_KEY_F) && !in.held[InputFrame::right]) frame_camera(state.edited);
      screenshot = in.shortcut(GLFW_KEY_F12);
      undo = in.shortcut(GLFW_KEY_Z, ctrl);
      redo = in.shortcut(GLFW_KEY_Z, ctrl | shift) || in.shortcut(GLFW_KEY_Y, ctrl);
      save = in.shortcut(GLFW_KEY_S, ctrl);
      open = in.shortcut(GLFW_KEY_O, ctrl);
      export_map = in.shortcut(GLFW_KEY_E, ctrl) && scene;
      export_picture = in.shortcut(GLFW_KEY_E, ctrl | shift);
      if (in.shortcut(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
    if (glfwWindowShouldClose(window) && options.frames == 0) {
      // Unsaved changes are asked about; a scripted run (--frames) just ends.
      if (state.history->dirty()) {
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        state.confirm_quit = true;
      } else {
        break;
      }
    }

    // The panel: a sidebar on the left, the full height above the status bar; it cannot leave the window.
    TerrainPreset& p = state.edited;
    if (state.panel_visible) {
      // Its right edge can be dragged; its height and place follow the window, so it never leaves it.
      const float panel_height = std::max(1.0f, static_cast<float>(window_height) - status_bar_height);
      ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
      ImGui::SetNextWindowSize(ImVec2(panel, panel_height), ImGuiCond_Always);
      ImGui::Begin("Relief", nullptr,
                   ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove |
                       ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus);
      // A drag of the right edge this frame: taken as the width from the next frame on.
      if (ImGui::GetWindowWidth() != panel) state.panel_width = ImGui::GetWindowWidth();
      if (ImGui::BeginMenuBar()) {
        if (ImGui::BeginMenu("File")) {
          if (ImGui::BeginMenu("Open preset")) {
            bool shipped_header = false, own_header = false;
            for (const PresetEntry& entry : library.list()) {
              if (entry.shipped && !shipped_header) {
                ImGui::TextDisabled("shipped with Relief");
                shipped_header = true;
              }
              if (!entry.shipped && !own_header) {
                ImGui::Separator();
                ImGui::TextDisabled("yours (%s)", library.user_folder().string().c_str());
                own_header = true;
              }
              if (ImGui::MenuItem(entry.name.c_str())) {
                try {
                  open_preset_file(entry.path);
                } catch (const Error& error) {
                  state.status = error.what();
                }
              }
            }
            ImGui::EndMenu();
          }
          open |= ImGui::MenuItem("Open file...", "Ctrl+O");
          save |= ImGui::MenuItem("Save", "Ctrl+S");
          if (ImGui::MenuItem("Save as..."))
            open_save_dialog(state.preset_file.empty() ? "preset.json"
                                                       : state.preset_file.filename().string());
          ImGui::Separator();
          export_map |= ImGui::MenuItem("Export height map...", "Ctrl+E", false, scene != nullptr);
          export_picture |= ImGui::MenuItem("Export render...", "Ctrl+Shift+E");
          ImGui::Separator();
          if (ImGui::MenuItem("Reset to defaults...")) state.confirm_defaults = true;
          if (ImGui::MenuItem("Quit", "Esc")) glfwSetWindowShouldClose(window, GLFW_TRUE);
          ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("Edit")) {
          const std::string undo_text = "Undo " + state.history->undo_label();
          const std::string redo_text = "Redo " + state.history->redo_label();
          undo |= ImGui::MenuItem(undo_text.c_str(), "Ctrl+Z", false, state.history->can_undo());
          redo |= ImGui::MenuItem(redo_text.c_str(), "Ctrl+Shift+Z", false, state.history->can_redo());
          ImGui::Separator();
          ImGui::MenuItem("Preview resolution while dragging", nullptr, &state.preview_while_dragging);
          tooltip("While a slider is held, make a 257 x 257 map to show; the full size once it is let go");
          ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("View")) {
          if (ImGui::MenuItem("Hide panel", "Tab")) state.panel_visible = false;
          if (ImGui::MenuItem("Frame terrain", "F")) frame_camera(p);
          screenshot |= ImGui::MenuItem("Screenshot", "F12");
          ImGui::MenuItem("Wireframe", nullptr, &state.wireframe);
          ImGui::EndMenu();
        }
        ImGui::EndMenuBar();
      }
      ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.5f);  // room for the longest label
      // The preset's name, with * while it differs from its file.
      const std::string file =
          state.preset_file.empty() ? std::string("untitled") : state.preset_file.filename().string();
      ImGui::Text("%s%s", file.c_str(), state.history->dirty() ? " *" : "");
      if (library.is_shipped(state.preset_file))
        tooltip("A preset shipped with Relief: Save writes a copy into your preset folder");
      // One line of fixed height for the map's state, whatever it is, so nothing below moves.
      const render::TerrainScene::GenerationStatus generation =
          scene ? scene->generation_status() : render::TerrainScene::GenerationStatus{};
      if (generation.running) {
        char text[96];
        std::snprintf(text, sizeof text, "generating %d x %d: %.0f %%", generation.size, generation.size,
                      generation.fraction * 100.0);
        ImGui::ProgressBar(static_cast<float>(generation.fraction),
                           ImVec2(-ImGui::GetFontSize() * 5.0f, 0.0f), text);
        ImGui::SameLine();
        if (ImGui::Button("cancel")) {
          scene->cancel_generation();
          p = scene->preset();
          state.last_edited = p;
          state.history->record(p, "cancel generation");
        }
      } else if (scene && !(p == scene->preset())) {
        ImGui::ProgressBar(0.0f, ImVec2(-1.0f, 0.0f), "change pending: let go to generate");
      } else if (scene) {
        char text[96];
        std::snprintf(text, sizeof text, "map %d x %d made in %.0f ms on the %s",
                      scene->preset().heightmap_size, scene->preset().heightmap_size,
                      scene->last_generation_ms(), scene->cpu_generation() ? "CPU" : "GPU");
        ImGui::ProgressBar(1.0f, ImVec2(-1.0f, 0.0f), text);
        tooltip(
            "--path: the SIMD CPU path where the GL renderer is software (the default, auto), else the GPU");
      } else {
        ImGui::TextWrapped("%s", state.mode_info.c_str());
      }
      // At the top, where it is seen: the last good program is still drawing, so nothing else shows it.
      if (!shader_error.empty()) {
        // Wrapped: a compiler's message is longer than the panel is wide.
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", shader_error.c_str());
        ImGui::PopStyleColor();
      }

      if (ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen))
        edit_layers(state.selected_layer, p.terrain);
      if (scene && ImGui::CollapsingHeader("Erosion")) {
        if (terrain::StageWorker* worker = scene->stage_worker(); worker && !scene->preset().stages.empty())
          stage_controls(*worker, *scene);
        // The masks the stages made, over the ground: what erosion did where.
        const std::string shown = scene->shown_mask().empty() ? "none" : scene->shown_mask();
        if (ImGui::BeginCombo("show mask", shown.c_str())) {
          if (ImGui::Selectable("none", scene->shown_mask().empty())) scene->show_mask("");
          for (const auto& [name, mask] : scene->masks())
            if (ImGui::Selectable(name.c_str(), name == scene->shown_mask())) scene->show_mask(name);
          ImGui::EndCombo();
        }
        tooltip("Colour the ground by a mask of the last finished run: blue least, red most");
        edit_stages(state.stages_draft, p);
      }
      if (scene && ImGui::CollapsingHeader("Window", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::DragScalar("origin x (m)", ImGuiDataType_Double, &p.window.origin_x, 10.0f);
        tooltip("World x of the window's first sample, metres");
        ImGui::DragScalar("origin z (m)", ImGuiDataType_Double, &p.window.origin_z, 10.0f);
        tooltip("World z of the window's first sample, metres");
        ImGui::DragFloat("extent (m)", &p.window.extent, 10.0f, 10.0f, 1e6f);
        tooltip("Metres from the first sample to the last [10, 1e6]");
        const int sizes[] = {257, 513, 1025, 2049, 4097, 256, 512, 1024, 2048, 4096};
        const char* size_names[] = {"257", "513", "1025", "2049", "4097",
                                    "256", "512", "1024", "2048", "4096"};
        auto size_combo = [&](const char* label, int& value, const char* help) {
          int index = -1;
          for (int i = 0; i < 10; ++i)
            if (sizes[i] == value) index = i;
          const std::string current = std::to_string(value);
          if (ImGui::BeginCombo(label, current.c_str())) {
            for (int i = 0; i < 10; ++i)
              if (ImGui::Selectable(size_names[i], i == index)) value = sizes[i];
            ImGui::EndCombo();
          }
          tooltip(help);
        };
        size_combo("height map", p.heightmap_size,
                   "Samples per side of the generated map (2^k + 1 keeps the spacing exact)");
        size_combo("grid", p.grid_size, "Vertices per side of the drawn grid (grid mode)");
      }
      if (world->grows_trees() && ImGui::CollapsingHeader("Trees")) {
        ViewerState::Trees& t = state.trees;
        t.changed |= ImGui::Checkbox("grow trees and boulders", &t.enabled);
        for (std::size_t k = 0; k < t.rules.species.size(); ++k) {
          vegetation::SpeciesRule& rule = t.rules.species[k];
          ImGui::PushID(static_cast<int>(k));
          if (ImGui::TreeNode(rule.species.c_str())) {
            float values[4] = {static_cast<float>(rule.min_altitude), static_cast<float>(rule.max_altitude),
                               static_cast<float>(rule.max_slope_deg), static_cast<float>(rule.density)};
            bool edited = ImGui::DragFloat("lowest (m)", &values[0], 1.0f, -1000.0f, values[1]);
            edited |= ImGui::DragFloat("highest (m)", &values[1], 1.0f, values[0], 9000.0f);
            edited |= ImGui::SliderFloat("max slope", &values[2], 0.0f, 90.0f, "%.0f deg");
            edited |= ImGui::SliderFloat("per hectare", &values[3], 0.0f, 400.0f, "%.1f");
            if (edited) {
              rule.min_altitude = values[0];
              rule.max_altitude = values[1];
              rule.max_slope_deg = values[2];
              rule.density = values[3];
              t.changed = true;
            }
            ImGui::TreePop();
          }
          ImGui::PopID();
        }
        float spacing = static_cast<float>(t.rules.spacing), boulders = static_cast<float>(t.boulder_density);
        if (ImGui::SliderFloat("spacing (m)", &spacing, 0.5f, 30.0f, "%.1f")) {
          t.rules.spacing = spacing;
          t.changed = true;
        }
        tooltip("Least distance between two trees, metres");
        if (ImGui::SliderFloat("boulders / ha", &boulders, 0.0f, 100.0f, "%.1f")) {
          t.boulder_density = boulders;
          t.changed = true;
        }
        if (!t.info.empty()) ImGui::TextWrapped("%s", t.info.c_str());
      }
      if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) {
        edit_shading(p.shading);
        ImGui::SliderFloat("field of view", &state.camera.fov_deg, 10.0f, 120.0f, "%.0f deg");
        tooltip("Vertical field of view of the camera, degrees");
        ImGui::Checkbox("wireframe", &state.wireframe);
        const char* lod_modes[] = {"grid", "tess"};  // LodMode order
        int lod = static_cast<int>(p.lod.mode);
        if (ImGui::Combo("level of detail", &lod, lod_modes, 2)) p.lod.mode = static_cast<LodMode>(lod);
        tooltip(
            "grid: the regular grid of grid x grid vertices (the reference); tess: patches tessellated by "
            "their size on screen");
        if (p.lod.mode == LodMode::tess) {
          ImGui::SliderFloat("target edge (px)", &p.lod.target_edge_px, 1.0f, 32.0f);
          tooltip("Tess: the length in pixels a triangle edge aims at; smaller is finer and slower");
          ImGui::SliderInt("patches", &p.lod.patches, 4, 128);
          tooltip("Tess: patches per side of the window");
          ImGui::Checkbox("show tessellation levels", &state.show_levels);
        }
      }
      ImGui::Separator();
      ImGui::TextWrapped(
          "Left drag: orbit. Middle drag: pan. Wheel: zoom. Right button held: fly (mouse looks, WASD/QE "
          "move, "
          "Shift faster, wheel sets the speed). Double click: orbit there. F: frame. Tab: panel. F12: "
          "screenshot. Ctrl+Z / Ctrl+Shift+Z: undo / redo.");
      ImGui::PopItemWidth();
      ImGui::End();
    }

    if (!widget_message().empty()) {
      state.status = widget_message();
      widget_message().clear();
    }
    // Dialogs and questions. Exports are named after the preset's file.
    const std::string file_stem =
        state.preset_file.empty() ? std::string("relief") : state.preset_file.stem().string();
    if (export_map) {
      state.dialog_purpose = DialogPurpose::export_heightmap;
      // The options of `relief heightmap`: --masks, --encoding, --height-range.
      auto export_options = [&state] {
        ImGui::Checkbox("masks of the stages beside the map", &state.export_masks);
        tooltip("As heightmap --masks: map.drainage_area.png, ... each with its sidecar");
        ImGui::Checkbox("16-bit: Unreal encoding", &state.export_unreal);
        tooltip(
            "As heightmap --encoding unreal: 32768 is 0 m, the Z scale in the sidecar (.png, .r16, .raw)");
        ImGui::Checkbox("16-bit: fixed height range", &state.export_fixed_range);
        tooltip("As heightmap --height-range MIN,MAX: codes 0..65535 span this range, so tiles agree");
        if (state.export_fixed_range) {
          ImGui::InputDouble("lowest (m)", &state.export_range_min, 10.0, 100.0, "%.1f");
          ImGui::InputDouble("highest (m)", &state.export_range_max, 10.0, 100.0, "%.1f");
        }
      };
      open_file_dialog(state.dialog, {FileDialogMode::save,
                                      "Export height map",
                                      {},
                                      {".png", ".exr", ".tif", ".pfm", ".r16", ".raw"},
                                      file_stem + ".png",
                                      {},
                                      export_options});
    }
    if (export_picture) {
      state.dialog_purpose = DialogPurpose::export_render;
      auto render_options = [&state] {
        ImGui::InputInt("width (px)", &state.render_width);
        ImGui::InputInt("height (px)", &state.render_height);
        if (state.render_width < 16 || state.render_width > 8192 || state.render_height < 16 ||
            state.render_height > 8192)
          ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "sizes from 16 to 8192 pixels");
      };
      open_file_dialog(state.dialog, {FileDialogMode::save,
                                      "Export render",
                                      {},
                                      {".png"},
                                      file_stem + "-render.png",
                                      {},
                                      render_options});
    }
    if (open) {
      state.dialog_purpose = DialogPurpose::open_preset;
      open_file_dialog(state.dialog, {FileDialogMode::open,
                                      "Open preset",
                                      library.shipped_folder(),
                                      {".json"},
                                      "",
                                      {{"shipped presets", library.shipped_folder()},
                                       {"my presets", library.user_folder()}},
                                      {}});
    }
    auto write_preset = [&](const std::filesystem::path& file) {
      try {
        std::error_code ignored;
        if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ignored);
        save_preset(file, p);
        state.preset_file = file;
        state.confirmed_file = file;
        state.history->mark_saved();
        state.status = "saved " + file.string();
      } catch (const Error& error) {
        state.status = error.what();
      }
    };
    if (save) {
      if (state.preset_file.empty()) {
        open_save_dialog("preset.json");
      } else {
        // A shipped preset is never overwritten: its copy goes to the user's folder.
        const std::filesystem::path target = library.save_target(state.preset_file);
        std::error_code error;
        if (target != state.confirmed_file && std::filesystem::exists(target, error)) {
          state.confirm_replace = true;
          state.preset_file = target;
        } else {
          write_preset(target);
        }
      }
    }
    if (confirm("Replace?", state.confirm_replace,
                "Replace " + state.preset_file.string() + "?\nIts settings will be lost.", "Replace", "Keep"))
      write_preset(state.preset_file);
    if (confirm("Reset?", state.confirm_defaults,
                "Reset every setting to the defaults?\n(Ctrl+Z takes it back.)", "Reset", "Keep")) {
      p = TerrainPreset{};
      state.history->record(p, "defaults");
    }
    if (confirm("Quit?", state.confirm_quit,
                "Quit without saving the changes to " +
                    (state.preset_file.empty() ? std::string("this preset") : state.preset_file.string()) +
                    "?",
                "Quit", "Stay"))
      break;
    if (const std::optional<std::filesystem::path> chosen = draw_file_dialog(state.dialog)) {
      try {
        switch (state.dialog_purpose) {
          case DialogPurpose::open_preset:
            open_preset_file(*chosen);
            break;
          case DialogPurpose::save_preset:
            // The dialog asked about replacing; a shipped preset still goes to the user's folder.
            write_preset(library.save_target(*chosen));
            break;
          case DialogPurpose::export_heightmap:
            if (scene) export_heightmap(state, *scene, *chosen, path, context.info().renderer);
            break;
          case DialogPurpose::export_render: {
            for (const auto& [name, value] :
                 {std::pair{"width", state.render_width}, std::pair{"height", state.render_height}})
              if (value < 16 || value > 8192)
                throw Error(std::string("render ") + name + " " + std::to_string(value) +
                            " is outside [16, 8192]");
            io::write_png_rgba8(*chosen,
                                render::render_world_image(*world, current_view(), state.render_width,
                                                           state.render_height, 4));
            state.status = "rendered " + chosen->string();
            break;
          }
          case DialogPurpose::none:
            break;
        }
      } catch (const Error& error) {
        state.status = error.what();
        log::error(error.what());
      }
    }

    // Undo and redo: the panel shows the step, the scene follows it as for any edit.
    if (undo && state.history->can_undo()) {
      const std::string what = state.history->undo_label();
      p = state.history->undo();
      state.status = "undid " + what;
    }
    if (redo && state.history->can_redo()) {
      p = state.history->redo();
      state.status = "redid " + state.history->undo_label();
    }

    // The camera, over the 3D view only; dialogs keep the mouse and keys.
    InputFrame view_input = in;
    view_input.cursor -= glm::dvec2(view_left, 0.0);
    view_input.window_size = view_size;
    if (dialog_open) {
      view_input = InputFrame{};
      view_input.seconds = in.seconds;
    }
    if (planet_camera) {
      planet_camera->update(view_input);
    } else {
      state.camera.update(view_input, ground);
      if (view_input.double_clicked && !view_input.ui_wants_mouse) {
        const render::Camera view = state.camera.camera();
        const glm::vec3 ray = ray_through_pixel(view, view_input.cursor, view_size);
        if (const auto hit = ray_ground_hit(view.position, ray, view.far_plane, ground)) {
          state.camera.orbit_around(*hit);
          state.status = "orbiting around " + distance_text(static_cast<double>(hit->x) + origin.x) + ", " +
                         distance_text(static_cast<double>(hit->z) + origin.z);
        }
      }
    }

    // Edits reach the scene when let go, or after a pause while still held; a held slider shows a preview
    // map at 257 x 257 when the option is on, then the full size once let go.
    const bool editing = ImGui::IsAnyItemActive();
    if (!(p == state.last_edited)) {
      state.last_edited = p;
      state.last_change_time = clock;
    }
    if (!editing && !dialog_open) {
      const std::string what = describe_change(state.history->current(), p);
      state.history->record(p, what);
    }
    TerrainPreset handed = p;
    if (editing && scene) {
      const bool paused = clock - state.last_change_time > pause_before_preview_seconds;
      if (!paused) {
        handed = scene->preset();
        // Settings that need no new map (shading) follow the slider at once.
        handed.shading = p.shading;
        handed.lod = p.lod;
        handed.grid_size = p.grid_size;
        handed.camera = p.camera;
      } else if (state.preview_while_dragging && !(p.terrain == state.history->current().terrain &&
                                                   p.window == state.history->current().window)) {
        // The history's current step is the state before this drag: the drag changed the map.
        handed.heightmap_size = std::min(p.heightmap_size, 257);
      }
    }
    // A band of a GPU generation may take half a usual frame: frames stay under 1.5 x the median.
    if (scene) scene->band_budget_ms = std::max(8.0, 0.5 * median_of(state.frame_ms));
    try {
      world->set_preset(handed);  // the window regenerates only when a generation parameter changed
    } catch (const Error& error) {
      state.status = error.what();
      p = world->preset();
      state.last_edited = p;
    }
    // Keep the flat controller's floats within a few km of its origin; the world position is double.
    if (world->kind() == render::WorldKind::endless) {
      const glm::vec3 local = state.camera.camera().position;
      if (std::abs(local.x) > 2048.0f || std::abs(local.z) > 2048.0f) {
        const glm::vec3 moved(local.x, 0.0f, local.z);
        state.camera.shift(moved);
        origin += glm::dvec3(moved);
      }
    }
    // The world's work before the frame (tiles, the live map and erosion); tile generation draws into
    // framebuffers of its own, restored after.
    if (world->update(current_view(), frame == 0) && scene && scene->stage_worker()) {
      // Erosion reached the drawn map: said at each tenth, and the trees stand on the final ground.
      const terrain::StageWorker::Status status = scene->stage_worker()->status();
      if (!scene->preset().stages.empty()) {
        const int tenth = status.running ? static_cast<int>(status.fraction * 10.0) : 10;
        if (tenth != erosion_tenth_drawn) {
          std::printf("erosion: drew the heights at %.0f %% (%ld steps, %.1f ms a step)\n",
                      status.fraction * 100.0, status.steps, status.ms_per_step);
          std::fflush(stdout);
          erosion_tenth_drawn = tenth;
        }
      }
      if (!status.running) state.trees.changed = true;
    }
    if (ensure_forest()) {
      world->plant(*forest, {state.trees.rules, boulder_rules()}, state.trees.changed);
      state.trees.changed = false;
    }
    const bool generating = scene && scene->generation_status().running;
    if (generating) {
      generation_said = false;
    } else if (scene && !generation_said && scene->generation_count() > 1) {
      std::printf("generation: %d x %d map drawn (%.1f ms)\n", scene->preset().heightmap_size,
                  scene->preset().heightmap_size, scene->last_generation_ms());
      std::fflush(stdout);
      generation_said = true;
    }
    const bool eroding = scene && scene->stage_worker() && scene->stage_worker()->status().running;
    const render::WorldStats stats = world->stats();

    // The status bar: one line at the bottom, outside the panel, so messages move nothing.
    {
      ImGui::SetNextWindowPos(ImVec2(0.0f, static_cast<float>(window_height) - status_bar_height),
                              ImGuiCond_Always);
      ImGui::SetNextWindowSize(ImVec2(static_cast<float>(window_width), status_bar_height), ImGuiCond_Always);
      ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8.0f, 4.0f));
      ImGui::Begin("status", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                       ImGuiWindowFlags_NoBringToFrontOnFocus);
      std::string line;
      char text[160];
      std::snprintf(text, sizeof text, "%.1f ms (median %.1f)", state.last_frame_ms,
                    median_of(state.frame_ms));
      line += text;
      // A GPU timer on a software renderer measures the CPU's rasteriser through a driver's queries; it
      // is shown only on hardware.
      if (!software && state.gpu_ms >= 0.0) {
        std::snprintf(text, sizeof text, ", GPU %.1f ms", state.gpu_ms);
        line += text;
      }
      std::snprintf(text, sizeof text, " | %.2f M triangles", static_cast<double>(state.triangles) / 1e6);
      line += text;
      if (planet_camera) {
        const render::PlanetCamera& view = planet_camera->camera();
        line += " | " + latitude_longitude_text(view.latitude(), view.longitude()) + ", " +
                distance_text(view.altitude()) + " above the ground";
        if (planet_camera->flying()) line += " | flying " + distance_text(planet_camera->fly_speed()) + "/s";
      } else {
        const glm::vec3 eye = state.camera.camera().position;
        const float scale = std::max(p.shading.height_scale, 1e-6f);
        line += " | eye " + distance_text((eye.y) / scale) + " above sea level";
        if (const auto above = state.camera.height_above_ground())
          line += ", " + distance_text(*above / scale) + " above the ground";
        if (state.camera.flying()) line += " | flying " + distance_text(state.camera.fly_speed()) + "/s";
      }
      if (stats.tiled) {
        std::snprintf(text, sizeof text, " | tiles %zu drawn, %zu pending", stats.drawn_tiles,
                      stats.pending_tiles);
        line += text;
      }
      if (!state.status.empty()) line += " | " + state.status;
      ImGui::TextUnformatted(line.c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", line.c_str());
      ImGui::End();
      ImGui::PopStyleVar();
    }

    // The 3D view.
    const int framebuffer_scale = std::max(1, width / std::max(window_width, 1));
    const int view_x = static_cast<int>(view_left) * framebuffer_scale;
    const int view_y = static_cast<int>(status_bar_height) * framebuffer_scale;
    const int view_w = view_size.x * framebuffer_scale, view_h = view_size.y * framebuffer_scale;
    if (width > 0 && height > 0) {
      gl::bind_window_framebuffer(width, height);
      glDisable(GL_SCISSOR_TEST);
      glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      const float aspect = static_cast<float>(view_w) / static_cast<float>(view_h);
      glViewport(view_x, view_y, view_w, view_h);
      glEnable(GL_SCISSOR_TEST);
      glScissor(view_x, view_y, view_w, view_h);
      frame_timer.begin();
      render::WorldView view = current_view();
      view.aspect = aspect;
      // Counting what a tessellated draw made is a query that waits for the GPU: every 30th frame only.
      view.count_triangles = frame % 30 == 0;
      world->draw(view);
      state.triangles = world->stats().triangles;
      if (stats.tiled) {
        char info[160];
        std::snprintf(info, sizeof info, "%s: %zu of %zu tiles in memory (%zu MiB)", stats.name,
                      stats.resident_tiles, stats.tile_capacity, stats.memory_bytes >> 20);
        state.mode_info = info;
      }
      if (view.forest) {
        char info[160];
        std::snprintf(info, sizeof info,
                      "%zu trees, %zu boulders; drawn %zu full, %zu simplified, %zu billboards",
                      forest->trees().size(), forest->boulders().size(), forest->drawn(0), forest->drawn(1),
                      forest->drawn(2));
        state.trees.info = info;
      }
      frame_timer.end();
      glDisable(GL_SCISSOR_TEST);
      gl::bind_window_framebuffer(width, height);
      const double gpu = frame_timer.last_ms();
      if (gpu >= 0.0) state.gpu_ms = gpu;
      if (screenshot)
        save_screenshot(state, timestamped_name(), view_x, view_y, view_w, view_h);  // the view alone
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    // Every message of the status bar also goes to the log, where scripts and bug reports find it.
    if (state.status != logged_status) {
      std::printf("status: %s\n", state.status.c_str());
      std::fflush(stdout);
      logged_status = state.status;
    }
    if (trace) {
      const render::Camera view = state.camera.camera();
      std::printf(
          "trace: frame %d ms %.2f eye %.2f %.2f %.2f yaw %.2f pitch %.2f above %.2f flying %d speed %.3f "
          "panel %d view %d %d dirty %d undo %zu generating %d seed %u map %d editing %d\n",
          frame, state.last_frame_ms, static_cast<double>(view.position.x) + origin.x,
          static_cast<double>(view.position.y), static_cast<double>(view.position.z) + origin.z,
          static_cast<double>(view.yaw_deg), static_cast<double>(view.pitch_deg),
          static_cast<double>(state.camera.height_above_ground().value_or(-1.0f)),
          planet_camera ? planet_camera->flying() : state.camera.flying(),
          planet_camera ? planet_camera->fly_speed() : static_cast<double>(state.camera.fly_speed()),
          state.panel_visible, view_size.x, view_size.y, state.history->dirty(), state.history->size(),
          generating, p.terrain.layers[0].noise.seed, world->preset().heightmap_size, editing);
      if (planet_camera)
        std::printf("trace: planet latitude %.6f longitude %.6f altitude %.2f\n",
                    glm::degrees(planet_camera->camera().latitude()),
                    glm::degrees(planet_camera->camera().longitude()), planet_camera->camera().altitude());
      std::fflush(stdout);
    }
    if (!eroding && !generating) ++counted_frames;
    const bool last_frame = options.frames > 0 && counted_frames >= options.frames;
    if (last_frame && !options.screenshot.empty() && width > 0 && height > 0)
      save_screenshot(state, options.screenshot, 0, 0, width, height);  // the whole window, panel included
    glfwSwapBuffers(window);
    if (last_frame || (options.frames > 0 && glfwWindowShouldClose(window))) break;
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace relief::app
