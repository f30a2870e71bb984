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
#include <glm/trigonometric.hpp>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/core/hash.hpp"
#include "relief/core/log.hpp"
#include "relief/gl/context.hpp"
#include "relief/gl/debug.hpp"
#include "relief/io/png.hpp"
#include "relief/noise/terrain_batch.hpp"
#include "relief/render/endless_terrain.hpp"
#include "relief/render/forest.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/planet_terrain.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/terrain/stage.hpp"
#include "relief/vegetation/lsystem.hpp"
#include "relief/vegetation/placement.hpp"
#include "viewer/camera_controller.hpp"
#include "viewer/planet_controller.hpp"

namespace relief::app {

namespace {

struct ViewerState {
  TerrainPreset edited;  // what the panel shows; handed to the scene when it validates
  CameraController camera;
  PlanetController* planet_camera = nullptr;  // set in planet mode, which drives it instead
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
  bool screenshot_requested = false;
  bool frame_requested = false;
  std::array<char, 512> preset_path{};
  std::size_t selected_layer = 0;  // in the layer list of the panel
  // The Erosion section edits a copy of the stages; it reaches `edited` (and the scene, which then erodes
  // again) when a widget is let go, not at every step of a drag.
  std::vector<terrain::Stage> stages_draft;
  bool stages_draft_valid = false;
  bool infinite = false;  // the endless terrain: no window; tile figures instead
  std::string tile_info;
  std::string status;  // last message for the panel (saved file, load error, ...)
  double frame_ms = 0.0;
  double gpu_ms = 0.0;
};

ViewerState* state_of(GLFWwindow* window) {
  return static_cast<ViewerState*>(glfwGetWindowUserPointer(window));
}

std::string timestamped_name() {
  const std::time_t now = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "relief-%Y%m%d-%H%M%S.png", std::localtime(&now));
  return buffer;
}

void edit_noise(noise::FbmParams& n) {
  const char* bases[] = {"perlin", "value", "simplex", "worley"};  // noise::Basis order
  int basis = static_cast<int>(n.basis);
  if (ImGui::Combo("noise", &basis, bases, IM_ARRAYSIZE(bases))) n.basis = static_cast<noise::Basis>(basis);
  const char* fractals[] = {"fbm",    "turbulence", "ridged",     "hybrid",
                            "hetero", "warp",       "derivative", "none"};  // noise::Fractal order
  int fractal = static_cast<int>(n.fractal);
  if (ImGui::Combo("fractal", &fractal, fractals, IM_ARRAYSIZE(fractals)))
    n.fractal = static_cast<noise::Fractal>(fractal);
  if (n.fractal == noise::Fractal::ridged || n.fractal == noise::Fractal::hybrid ||
      n.fractal == noise::Fractal::hetero) {
    ImGui::SliderFloat("ridge offset", &n.ridge_offset, 0.0f, 4.0f);
  }
  if (n.fractal == noise::Fractal::ridged) ImGui::SliderFloat("ridge gain", &n.ridge_gain, 0.0f, 8.0f);
  if (n.fractal == noise::Fractal::warp) {
    ImGui::SliderFloat("warp strength", &n.warp_strength, 0.0f, 16.0f);
    ImGui::SliderInt("warp levels", &n.warp_levels, 1, 2);
    ImGui::SliderInt("warp octaves", &n.warp_octaves, 1, noise::FbmLimits::max_octaves);
  }
  if (n.basis == noise::Basis::worley) {
    const char* results[] = {"f1", "f2", "f2-f1"};  // noise::CellularReturn order
    const char* distances[] = {"euclidean", "manhattan", "chebyshev"};
    int result = static_cast<int>(n.cellular.result), distance = static_cast<int>(n.cellular.distance);
    if (ImGui::Combo("worley return", &result, results, 3))
      n.cellular.result = static_cast<noise::CellularReturn>(result);
    if (ImGui::Combo("worley distance", &distance, distances, 3))
      n.cellular.distance = static_cast<noise::CellularDistance>(distance);
    ImGui::SliderFloat("jitter", &n.cellular.jitter, 0.0f, 1.0f);
  }
  if (n.fractal != noise::Fractal::none) {
    ImGui::SliderFloat("octaves", &n.octaves, noise::FbmLimits::min_octaves,
                       static_cast<float>(noise::FbmLimits::max_octaves), "%.2f");
    ImGui::SliderFloat("lacunarity", &n.lacunarity, 1.0f, 4.0f);
    ImGui::SliderFloat("gain", &n.gain, 0.0f, 1.0f);
  }
  ImGui::SliderFloat("frequency", &n.frequency, noise::FbmLimits::min_frequency, 1e-1f, "%.3g",
                     ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("amplitude (m)", &n.amplitude, 0.0f, 3000.0f);
  ImGui::SliderFloat("offset (m)", &n.offset, -1000.0f, 1000.0f);
  ImGui::SliderInt("period (cells)", &n.period, 0, 64);
  int seed = static_cast<int>(n.seed);
  if (ImGui::InputInt("seed", &seed)) n.seed = static_cast<std::uint32_t>(seed);
  ImGui::SameLine();
  if (ImGui::Button("randomize")) {
    const auto ticks =
        static_cast<std::uint32_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    n.seed = hash_combine(n.seed, ticks);
  }
}

void edit_optional(const char* label, std::optional<float>& value, float fallback) {
  bool on = value.has_value();
  if (ImGui::Checkbox(label, &on)) value = on ? std::optional<float>(value.value_or(fallback)) : std::nullopt;
  if (value) {
    ImGui::SameLine();
    ImGui::PushID(label);
    ImGui::DragFloat("##value", &*value, 1.0f);
    ImGui::PopID();
  }
}

void edit_shape(noise::LayerShape& shape) {
  ImGui::Checkbox("absolute", &shape.absolute);
  ImGui::SameLine();
  ImGui::Checkbox("invert", &shape.invert);
  ImGui::SliderFloat("power", &shape.power, noise::LayerShapeLimits::min_power, 4.0f, "%.2f");
  ImGui::SliderFloat("terrace step (m)", &shape.terrace_step, 0.0f, 200.0f);
  if (shape.terrace_step > 0.0f)
    ImGui::SliderFloat("terrace sharpness", &shape.terrace_sharpness, 0.0f,
                       noise::LayerShapeLimits::max_terrace_sharpness);
  ImGui::SliderFloat("scale", &shape.scale, -4.0f, 4.0f);
  ImGui::SliderFloat("shift (m)", &shape.offset, -1000.0f, 1000.0f);
  edit_optional("clamp low", shape.clamp_low, 0.0f);
  edit_optional("clamp high", shape.clamp_high, 500.0f);
}

std::string layer_title(const noise::TerrainLayer& layer, std::size_t index) {
  std::string title = std::to_string(index + 1) + ": " + std::string(noise::to_string(layer.noise.basis)) +
                      " " + std::string(noise::to_string(layer.noise.fractal));
  if (index > 0) title += " (" + std::string(noise::to_string(layer.blend)) + ")";
  return title;
}

// The layer list: select, add, remove, reorder; then the selected layer's blend, noise, shape and mask.
void edit_layers(ViewerState& state, noise::LayeredTerrain& terrain) {
  auto& layers = terrain.layers;
  state.selected_layer = std::min(state.selected_layer, layers.size() - 1);
  for (std::size_t i = 0; i < layers.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::Selectable(layer_title(layers[i], i).c_str(), state.selected_layer == i))
      state.selected_layer = i;
    ImGui::PopID();
  }
  std::size_t& selected = state.selected_layer;
  if (layers.size() < noise::LayeredTerrain::max_layers && ImGui::Button("add")) {
    noise::TerrainLayer added;
    added.noise.amplitude = 100.0f;
    added.noise.seed = static_cast<std::uint32_t>(layers.size());
    layers.insert(layers.begin() + static_cast<std::ptrdiff_t>(selected) + 1, added);
    ++selected;
  }
  ImGui::SameLine();
  if (layers.size() > 1 && ImGui::Button("remove")) {
    layers.erase(layers.begin() + static_cast<std::ptrdiff_t>(selected));
    selected = std::min(selected, layers.size() - 1);
  }
  ImGui::SameLine();
  if (selected > 0 && ImGui::Button("up")) {
    std::swap(layers[selected], layers[selected - 1]);
    --selected;
  }
  ImGui::SameLine();
  if (selected + 1 < layers.size() && ImGui::Button("down")) {
    std::swap(layers[selected], layers[selected + 1]);
    ++selected;
  }
  noise::TerrainLayer& layer = layers[selected];
  ImGui::PushID(static_cast<int>(selected));
  ImGui::Separator();
  if (selected > 0) {
    const char* blends[] = {"add", "multiply", "max", "min", "mask"};  // noise::LayerBlend order
    int blend = static_cast<int>(layer.blend);
    if (ImGui::Combo("blend", &blend, blends, IM_ARRAYSIZE(blends))) {
      layer.blend = static_cast<noise::LayerBlend>(blend);
      if (layer.blend == noise::LayerBlend::mask && layer.mask_noise == noise::FbmParams{}) {
        layer.mask_noise.amplitude = 0.5f;  // a mask in about [0, 1] to start from
        layer.mask_noise.offset = 0.5f;
        layer.mask_noise.octaves = 3.0f;
      }
    }
  } else {
    ImGui::TextDisabled("the first layer sets the height");
  }
  edit_noise(layer.noise);
  if (ImGui::TreeNode("shape")) {
    edit_shape(layer.shape);
    ImGui::TreePop();
  }
  if (selected > 0 && layer.blend == noise::LayerBlend::mask && ImGui::TreeNode("mask (factor in [0, 1])")) {
    ImGui::PushID("mask");
    edit_noise(layer.mask_noise);
    edit_shape(layer.mask_shape);
    ImGui::PopID();
    ImGui::TreePop();
  }
  ImGui::PopID();
}

// One widget per parameter, from its description (core/parameter.hpp): the same ranges, units and help
// texts the preset reader checks against. Returns true when the user let go of an edited widget.
bool edit_parameters(ParameterValues& values) {
  bool committed = false;
  for (std::size_t i = 0; i < values.specs().size(); ++i) {
    const ParameterSpec& spec = values.specs()[i];
    const std::string label(spec.label);
    // The unit goes into the value's text, so labels stay short enough for the panel.
    const std::string unit = spec.unit.empty() ? "" : " " + std::string(spec.unit);
    double value = values.value(i);
    bool changed = false;
    if (spec.type == ParameterType::boolean) {
      bool flag = value != 0.0;
      changed = ImGui::Checkbox(label.c_str(), &flag);
      value = flag ? 1.0 : 0.0;
      committed |= changed;
    } else {
      const double low = spec.min, high = spec.max;
      const std::string format = std::string(spec.type == ParameterType::integer ? "%.0f" : "%.4g") + unit;
      changed = ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &value, &low, &high, format.c_str(),
                                    spec.logarithmic && low > 0.0 ? ImGuiSliderFlags_Logarithmic : 0);
      if (spec.type == ParameterType::integer) value = std::round(value);
      committed |= ImGui::IsItemDeactivatedAfterEdit();
    }
    if (ImGui::IsItemHovered() && !spec.help.empty()) ImGui::SetTooltip("%s", std::string(spec.help).c_str());
    if (changed) values.set(i, std::clamp(value, spec.min, spec.max), spec.key);
  }
  return committed;
}

// The live run of the stages: progress, speed, and its controls.
void stage_controls(terrain::StageWorker& worker, render::TerrainScene& scene) {
  const terrain::StageWorker::Status status = worker.status();
  if (!status.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", status.error.c_str());
  char text[128];
  std::snprintf(text, sizeof text, "%s %.0f %%, %ld steps, %.1f ms a step",
                status.running ? (status.paused ? "paused" : "eroding") : "done", status.fraction * 100.0,
                status.steps, status.ms_per_step);
  ImGui::ProgressBar(static_cast<float>(status.fraction), ImVec2(-1.0f, 0.0f), text);
  // The same buttons in the same places whatever the state, so none moves under the mouse.
  ImGui::BeginDisabled(!status.running);
  if (ImGui::Button(status.paused ? "resume" : "pause")) worker.pause(!status.paused);
  ImGui::SameLine();
  if (ImGui::Button("stop")) worker.cancel();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("run again")) scene.rerun_stages();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Erode the layer stack's map again from the start");
}

void edit_stages(ViewerState& state, TerrainPreset& preset) {
  if (!state.stages_draft_valid || (!ImGui::IsAnyItemActive() && state.stages_draft != preset.stages)) {
    state.stages_draft = preset.stages;
    state.stages_draft_valid = true;
  }
  std::vector<terrain::Stage>& draft = state.stages_draft;
  bool commit = false;
  std::optional<std::size_t> removed;
  for (std::size_t s = 0; s < draft.size(); ++s) {
    ImGui::PushID(static_cast<int>(s));
    const std::string title = std::to_string(s + 1) + ". " + std::string(draft[s].kind->name);
    if (ImGui::TreeNodeEx(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::TextWrapped("%s", std::string(draft[s].kind->help).c_str());
      commit |= edit_parameters(draft[s].values);
      if (ImGui::SmallButton("remove")) removed = s;
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (removed) {
    draft.erase(draft.begin() + static_cast<std::ptrdiff_t>(*removed));
    commit = true;
  }
  if (draft.size() < max_stages && ImGui::BeginCombo("add stage", "choose...")) {
    for (const terrain::StageKind* kind : terrain::stage_kinds()) {
      if (ImGui::Selectable(std::string(kind->name).c_str())) {
        draft.emplace_back(*kind);
        commit = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(kind->help).c_str());
    }
    ImGui::EndCombo();
  }
  if (draft.empty()) ImGui::TextDisabled("no stages: the layer stack alone");
  if (commit) preset.stages = draft;  // the scene erodes again when it next takes the preset
}

void draw_panel(ViewerState& state, render::TerrainScene& scene, const gl::ContextInfo& info,
                const std::string& shader_error) {
  TerrainPreset& p = state.edited;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(400, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Relief");
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.5f);  // room for the longest label
  ImGui::Text("%.2f ms frame, %.2f ms GPU", state.frame_ms, state.gpu_ms);
  if (scene.cpu_generation()) {
    static const std::string target = noise::simd_target_name(noise::simd_target());
    ImGui::Text("height map: %.2f ms CPU %s, %d generated", scene.last_generation_ms(), target.c_str(),
                scene.generation_count());
  } else {
    ImGui::Text("height map: %.2f ms GPU, %d generated", scene.last_generation_ms(),
                scene.generation_count());
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "--path: the SIMD CPU path where the GL renderer is software (the default, auto), else the GPU");
  ImGui::TextWrapped("%s", info.renderer.c_str());
  // At the top, where it is seen: the last good program is still drawing, so nothing else shows it.
  if (!shader_error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", shader_error.c_str());

  if (ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen)) edit_layers(state, p.terrain);
  if (!state.infinite && !state.planet_camera && ImGui::CollapsingHeader("Erosion")) {
    if (terrain::StageWorker* worker = scene.stage_worker(); worker && !scene.preset().stages.empty())
      stage_controls(*worker, scene);
    // The masks the stages made, over the ground: what erosion did where.
    const std::string shown = scene.shown_mask().empty() ? "none" : scene.shown_mask();
    if (ImGui::BeginCombo("show mask", shown.c_str())) {
      if (ImGui::Selectable("none", scene.shown_mask().empty())) scene.show_mask("");
      for (const auto& [name, mask] : scene.masks())
        if (ImGui::Selectable(name.c_str(), name == scene.shown_mask())) scene.show_mask(name);
      ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Colour the ground by a mask of the last finished run: blue least, red most");
    edit_stages(state, p);
  }
  if (state.infinite) ImGui::TextWrapped("%s", state.tile_info.c_str());
  if (!state.infinite && ImGui::CollapsingHeader("Window", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::DragScalar("origin x (m)", ImGuiDataType_Double, &p.window.origin_x, 10.0f);
    ImGui::DragScalar("origin z (m)", ImGuiDataType_Double, &p.window.origin_z, 10.0f);
    ImGui::DragFloat("extent (m)", &p.window.extent, 10.0f, 10.0f, 1e6f);
    const int sizes[] = {256, 512, 1024, 2048, 4096};
    const char* size_names[] = {"256", "512", "1024", "2048", "4096"};
    int size_index = 2;
    for (int i = 0; i < 5; ++i)
      if (sizes[i] == p.heightmap_size) size_index = i;
    if (ImGui::Combo("height map", &size_index, size_names, 5)) p.heightmap_size = sizes[size_index];
    int grid_index = 2;
    for (int i = 0; i < 5; ++i)
      if (sizes[i] == p.grid_size) grid_index = i;
    if (ImGui::Combo("grid", &grid_index, size_names, 5)) p.grid_size = sizes[grid_index];
  }
  if (!state.planet_camera && ImGui::CollapsingHeader("Trees")) {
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
    if (ImGui::SliderFloat("boulders / ha", &boulders, 0.0f, 100.0f, "%.1f")) {
      t.boulder_density = boulders;
      t.changed = true;
    }
    if (!t.info.empty()) ImGui::TextWrapped("%s", t.info.c_str());
  }
  if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SliderFloat("sun azimuth", &p.shading.sun_azimuth_deg, 0.0f, 360.0f);
    ImGui::SliderFloat("sun elevation", &p.shading.sun_elevation_deg, -10.0f, 90.0f);
    ImGui::SliderFloat("ambient", &p.shading.ambient, 0.0f, 1.0f);
    ImGui::SliderFloat("height scale", &p.shading.height_scale, 0.0f, 5.0f);
    ImGui::SliderFloat("sea level (m)", &p.shading.sea_level, -500.0f, 500.0f);
    ImGui::Checkbox("water", &p.shading.water);
    ImGui::SliderFloat("beach (m)", &p.shading.beach_height, 0.0f, 100.0f);
    ImGui::SliderFloat("rock line (m)", &p.shading.rock_height, 0.0f, 2000.0f);
    ImGui::SliderFloat("snow line (m)", &p.shading.snow_height, 0.0f, 3000.0f);
    ImGui::SliderFloat("rock slope", &p.shading.rock_slope_deg, 0.0f, 90.0f, "%.0f deg");
    ImGui::SliderFloat("fog", &p.shading.fog_density, 0.0f, 10.0f);
    ImGui::SliderFloat("field of view", &state.camera.fov_deg, 10.0f, 120.0f, "%.0f deg");
    ImGui::Checkbox("wireframe", &state.wireframe);
    const char* lod_modes[] = {"grid", "tess"};  // LodMode order
    int lod = static_cast<int>(p.lod.mode);
    if (ImGui::Combo("level of detail", &lod, lod_modes, 2)) p.lod.mode = static_cast<LodMode>(lod);
    if (p.lod.mode == LodMode::tess) {
      ImGui::SliderFloat("target edge (px)", &p.lod.target_edge_px, 1.0f, 32.0f);
      ImGui::SliderInt("patches", &p.lod.patches, 4, 128);
      ImGui::Checkbox("show tessellation levels", &state.show_levels);
    }
  }
  if (ImGui::CollapsingHeader("Preset", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputText("file", state.preset_path.data(), state.preset_path.size());
    if (ImGui::Button("save")) {
      try {
        save_preset(state.preset_path.data(), p);
        state.status = std::string("saved ") + state.preset_path.data();
      } catch (const Error& error) {
        state.status = error.what();
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("load")) {
      try {
        p = load_preset(state.preset_path.data());
        state.camera.frame(p.camera, p.window);
        state.status = std::string("loaded ") + state.preset_path.data();
      } catch (const Error& error) {
        state.status = error.what();
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("defaults")) p = TerrainPreset{};
  }
  ImGui::TextDisabled("drag: orbit  right drag: look  WASD/QE: fly  wheel: zoom  F: frame  F12: screenshot");
  if (!state.status.empty()) ImGui::TextWrapped("%s", state.status.c_str());
  ImGui::PopItemWidth();
  ImGui::End();
}

void save_screenshot(ViewerState& state, const std::string& path, int width, int height) {
  try {
    io::write_png_rgba8(path, render::read_framebuffer(width, height));
    state.status = "saved " + path;
    log::info("screenshot saved to " + path);
  } catch (const Error& error) {
    state.status = error.what();
    log::error(error.what());
  }
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  // A missing shader folder is refused before a window flashes open.
  const gl::ShaderLibrary shaders =
      options.shader_dir.empty() ? gl::ShaderLibrary() : gl::ShaderLibrary(options.shader_dir);
  gl::WindowContext context({options.width, options.height, "Relief", true, options.samples});
  GLFWwindow* window = context.window();
  // The window's stages erode live, on a worker thread, so the window never waits for them.
  const PathOptions::Choice path = options.path.resolve(context.info().renderer);
  render::TerrainScene scene(shaders, options.preset, {}, !options.infinite && !options.planet,
                             path.path == GenerationPath::cpu);
  std::unique_ptr<render::EndlessTerrain> endless;
  // The planet: its tiles made a few per frame (coarse first, so the whole planet shows at once and
  // detail arrives), and a camera in double that is an orbit camera far out and a fly camera near the
  // ground.
  std::unique_ptr<render::PlanetTerrain> planet;
  std::unique_ptr<PlanetController> planet_camera;
  if (options.planet) {
    noise::PlanetParams planet_params;
    planet_params.radius = options.radius;
    planet_params.terrain = options.planet_terrain;
    noise::validate(planet_params);
    planet =
        std::make_unique<render::PlanetTerrain>(shaders, planet_params, render::PlanetTerrain::Settings{});
  }
  glm::dvec3 origin(0.0);  // endless mode: where the controller's (float) origin is in the world
  if (options.infinite) {
    render::EndlessSettings settings;
    settings.target_edge_px = options.preset.lod.target_edge_px;
    settings.cpu_generation = path.path == GenerationPath::cpu;
    endless = std::make_unique<render::EndlessTerrain>(shaders, settings);
  }

  ViewerState state;
  state.edited = options.preset;
  // Trees: the species are grown once (when first asked for); their placement follows the panel.
  std::unique_ptr<render::Forest> forest;
  std::vector<vegetation::LSystem> species;
  int placed_generation = -1;
  state.trees.enabled = options.trees;
  // The species grown once, when trees are first asked for; the rules start from the preset's.
  auto ensure_forest = [&] {
    if (!state.trees.enabled || planet) return false;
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
  // Over the preset's window: placed again when the rules or the terrain change.
  auto grow_forest = [&] {
    if (state.infinite || !ensure_forest()) return;
    if (!state.trees.changed && placed_generation == scene.generation_count()) return;
    const TerrainPreset& preset = scene.preset();
    const HeightField heights = scene.generator().read_back();
    const vegetation::Ground ground(heights, preset.window);
    const auto& w = preset.window;
    forest->set_trees(vegetation::place_trees(ground, state.trees.rules, w.origin_x, w.origin_z, w.extent));
    forest->set_boulders(vegetation::place_trees(ground, boulder_rules(), w.origin_x, w.origin_z, w.extent));
    placed_generation = scene.generation_count();
    state.trees.changed = false;
  };
  // Over the endless terrain: per tile, a few tiles a frame.
  render::EndlessForest endless_forest;
  if (planet) {
    planet_camera = std::make_unique<PlanetController>(options.radius, [&](const glm::dvec3& direction) {
      return planet->surface_height(direction, state.edited.shading);
    });
  }
  state.infinite = options.infinite || options.planet;  // no window to edit in either
  // The orbit controller works in a window's units: for the planet, a window two radii wide around the
  // centre, so the camera starts 2.4 radii out and zooms out to 40.
  auto frame_camera = [&](const TerrainPreset& preset) {
    if (planet_camera) return planet_camera->home(render::sun_direction(preset.shading));
    state.camera.frame(preset.camera, preset.window);
  };
  frame_camera(options.preset);
  if (planet) state.edited.terrain = planet->planet().terrain;
  const std::string initial_path = options.preset_path.empty() ? "preset.json" : options.preset_path;
  std::snprintf(state.preset_path.data(), state.preset_path.size(), "%s", initial_path.c_str());
  glfwSetWindowUserPointer(window, &state);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written into the user's folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
  // Installed after ImGui so its callbacks chain to ours through the ones it saved.
  state.planet_camera = planet_camera.get();
  glfwSetScrollCallback(window, [](GLFWwindow* w, double x, double y) {
    ImGui_ImplGlfw_ScrollCallback(w, x, y);
    if (ImGui::GetIO().WantCaptureMouse) return;
    ViewerState* s = state_of(w);
    if (s->planet_camera) {
      s->planet_camera->scroll(y);
    } else {
      s->camera.scroll(y);
    }
  });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
    if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
    if (key == GLFW_KEY_F12) state_of(w)->screenshot_requested = true;
    if (key == GLFW_KEY_F) state_of(w)->frame_requested = true;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
  });

  gl::GpuTimer frame_timer;
  auto last = std::chrono::steady_clock::now();
  std::string shader_error;
  double shader_check_seconds = 0.0;
  int erosion_tenth_drawn = -1;
  // --frames counts the frames drawn once live erosion has finished, so a scripted screenshot shows the
  // eroded terrain.
  int counted_frames = 0;
  for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const float seconds = std::chrono::duration<float>(now - last).count();
    last = now;
    state.frame_ms = 0.9 * state.frame_ms + 0.1 * static_cast<double>(seconds) * 1000.0;

    shader_check_seconds += static_cast<double>(seconds);
    if (shaders.on_disk() && shader_check_seconds > 0.25) {
      shader_check_seconds = 0.0;
      scene.reload_shaders();
      shader_error = scene.shader_error();
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    draw_panel(state, scene, context.info(), shader_error);
    if (planet_camera) {
      planet_camera->update(window, seconds, ImGui::GetIO().WantCaptureMouse,
                            ImGui::GetIO().WantCaptureKeyboard);
    } else {
      state.camera.update(window, seconds, ImGui::GetIO().WantCaptureMouse,
                          ImGui::GetIO().WantCaptureKeyboard);
    }
    if (state.frame_requested) {
      frame_camera(state.edited);
      state.frame_requested = false;
    }
    try {
      scene.set_preset(state.edited);  // regenerates only when a generation parameter changed
    } catch (const Error& error) {
      state.status = error.what();
      state.edited = scene.preset();
    }
    if (scene.update()) {
      // Erosion reached the drawn map: said at each tenth, and the trees stand on the final ground.
      const terrain::StageWorker::Status status = scene.stage_worker()->status();
      const int tenth = status.running ? static_cast<int>(status.fraction * 10.0) : 10;
      if (tenth != erosion_tenth_drawn) {
        std::printf("erosion: drew the heights at %.0f %% (%ld steps, %.1f ms a step)\n",
                    status.fraction * 100.0, status.steps, status.ms_per_step);
        std::fflush(stdout);
        erosion_tenth_drawn = tenth;
      }
      if (!status.running) state.trees.changed = true;
    }
    const bool eroding = scene.stage_worker() && scene.stage_worker()->status().running;

    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (width > 0 && height > 0) {
      gl::bind_window_framebuffer(width, height);
      frame_timer.begin();
      if (planet) {
        if (!(state.edited.terrain == planet->planet().terrain)) {
          try {
            noise::PlanetParams changed = planet->planet();
            changed.terrain = state.edited.terrain;
            planet->set_planet(changed);
          } catch (const Error& error) {
            state.status = error.what();
          }
        }
        const render::PlanetCamera& view = planet_camera->camera();
        render::PlanetTerrain::Frame view_frame = render::planet_frame(view, state.edited.camera.fov_deg);
        view_frame.aspect = static_cast<float>(width) / static_cast<float>(height);
        view_frame.shading = state.edited.shading;
        view_frame.wireframe = state.wireframe;
        planet->update(view_frame.eye);
        planet->draw(view_frame);
        char info[256];
        std::snprintf(info, sizeof info,
                      "planet: %.3f, %.3f degrees, %.1f m above the ground; %zu tiles drawn, %zu in memory "
                      "(%.1f MiB), %zu generated",
                      glm::degrees(view.latitude()), glm::degrees(view.longitude()), view.altitude(),
                      planet->drawn_tiles(), planet->resident_tiles(),
                      static_cast<double>(planet->memory_bytes()) / 1048576.0,
                      planet->generated_last_update());
        state.tile_info = info;
      } else if (endless) {
        // Keep the controller's floats within a few km of its origin; the world position is double.
        const glm::vec3 local = state.camera.camera().position;
        if (std::abs(local.x) > 2048.0f || std::abs(local.z) > 2048.0f) {
          const glm::vec3 shift(local.x, 0.0f, local.z);
          state.camera.shift(shift);
          origin += glm::dvec3(shift);
        }
        render::EndlessTerrain::Frame view_frame;
        view_frame.camera = state.camera.camera();
        view_frame.eye = origin + glm::dvec3(view_frame.camera.position);
        view_frame.aspect = static_cast<float>(width) / static_cast<float>(height);
        view_frame.shading = state.edited.shading;
        view_frame.fog_distance = state.edited.window.extent;
        view_frame.view.wireframe = state.wireframe;
        view_frame.view.show_levels = state.show_levels;
        endless->update(state.edited.terrain, view_frame.eye.x, view_frame.eye.z, frame == 0);
        endless->draw(view_frame);
        if (ensure_forest()) {
          if (state.trees.changed) {
            endless_forest = render::EndlessForest();
            state.trees.changed = false;
          }
          endless_forest.update(*endless, *forest, {state.trees.rules, boulder_rules()});
          render::draw_forest(*forest, view_frame);
        }
        char info[256];
        std::snprintf(
            info, sizeof info,
            "endless: at %.0f, %.0f m; %zu tiles drawn, %zu of %zu in memory (%.1f MiB), %zu generated",
            view_frame.eye.x, view_frame.eye.z, endless->drawn_tiles(), endless->resident_tiles(),
            endless->settings().capacity, static_cast<double>(endless->memory_bytes()) / 1048576.0,
            endless->generated_last_update());
        state.tile_info = info;
      } else {
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        scene.draw(state.camera.camera(), aspect, {state.wireframe, state.show_levels});
        grow_forest();
        if (forest && state.trees.enabled) {
          render::draw_forest(*forest, scene, state.camera.camera(), aspect);
          char info[160];
          std::snprintf(info, sizeof info,
                        "%zu trees, %zu boulders; drawn %zu full, %zu simplified, %zu billboards",
                        forest->trees().size(), forest->boulders().size(), forest->drawn(0), forest->drawn(1),
                        forest->drawn(2));
          state.trees.info = info;
        }
      }
      frame_timer.end();
      const double gpu = frame_timer.last_ms();
      if (gpu >= 0.0) state.gpu_ms = gpu;
      if (state.screenshot_requested) {  // F12: the terrain alone, without the panel
        save_screenshot(state, timestamped_name(), width, height);
        state.screenshot_requested = false;
      }
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!eroding) ++counted_frames;
    const bool last_frame = options.frames > 0 && counted_frames >= options.frames;
    if (last_frame && !options.screenshot.empty() && width > 0 && height > 0) {
      save_screenshot(state, options.screenshot, width, height);  // the whole window, panel included
    }
    glfwSwapBuffers(window);
    if (last_frame) break;
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace relief::app
