#include "viewer/panel_widgets.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // ImGui::GetActiveID: the seed field keeps its typed text while active

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <system_error>

#include "relief/core/hash.hpp"

namespace relief::app {

std::string& widget_message() {
  static std::string message;
  return message;
}

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

namespace {

void edit_noise(noise::FbmParams& n) {
  const char* bases[] = {"perlin", "value", "simplex", "worley"};  // noise::Basis order
  int basis = static_cast<int>(n.basis);
  if (ImGui::Combo("noise", &basis, bases, IM_ARRAYSIZE(bases))) n.basis = static_cast<noise::Basis>(basis);
  tooltip("The basis noise: Perlin and simplex gradient noise, value noise, or Worley's cellular noise");
  const char* fractals[] = {"fbm",    "turbulence", "ridged",     "hybrid",
                            "hetero", "warp",       "derivative", "none"};  // noise::Fractal order
  int fractal = static_cast<int>(n.fractal);
  if (ImGui::Combo("fractal", &fractal, fractals, IM_ARRAYSIZE(fractals)))
    n.fractal = static_cast<noise::Fractal>(fractal);
  tooltip(
      "How octaves combine: fbm sums them; turbulence sums their absolute values; ridged, hybrid and hetero "
      "are Musgrave's multifractals (rough peaks, smooth valleys); warp displaces the coordinates by "
      "noise; derivative damps octaves on slopes; none is one octave");
  if (n.fractal == noise::Fractal::ridged || n.fractal == noise::Fractal::hybrid ||
      n.fractal == noise::Fractal::hetero) {
    ImGui::SliderFloat("ridge offset", &n.ridge_offset, 0.0f, 4.0f);
    tooltip(
        "Multifractal offset [0, 4]: raises the signal before the octaves multiply; larger gives more rugged "
        "ground");
  }
  if (n.fractal == noise::Fractal::ridged) {
    ImGui::SliderFloat("ridge gain", &n.ridge_gain, 0.0f, 8.0f);
    tooltip("Ridged gain [0, 8]: how strongly a ridge of one octave sharpens the next");
  }
  if (n.fractal == noise::Fractal::warp) {
    ImGui::SliderFloat("warp strength", &n.warp_strength, 0.0f, 16.0f);
    tooltip("Domain warp [0, 16] noise cells: how far the coordinates are pushed before the noise is read");
    ImGui::SliderInt("warp levels", &n.warp_levels, 1, 2);
    tooltip("Warp of the warp: 1 or 2 levels (Quilez's f(p + f(p + f(p))))");
    ImGui::SliderInt("warp octaves", &n.warp_octaves, 1, noise::FbmLimits::max_octaves);
    tooltip("Octaves of the noise that warps [1, 16]");
  }
  if (n.basis == noise::Basis::worley) {
    const char* results[] = {"f1", "f2", "f2-f1"};  // noise::CellularReturn order
    const char* distances[] = {"euclidean", "manhattan", "chebyshev"};
    int result = static_cast<int>(n.cellular.result), distance = static_cast<int>(n.cellular.distance);
    if (ImGui::Combo("worley return", &result, results, 3))
      n.cellular.result = static_cast<noise::CellularReturn>(result);
    tooltip(
        "Distance to the nearest feature point (f1), the second nearest (f2), or their difference (cell "
        "walls)");
    if (ImGui::Combo("worley distance", &distance, distances, 3))
      n.cellular.distance = static_cast<noise::CellularDistance>(distance);
    tooltip("How distance is measured: euclidean (round cells), manhattan (diamonds), chebyshev (squares)");
    ImGui::SliderFloat("jitter", &n.cellular.jitter, 0.0f, 1.0f);
    tooltip("Jitter [0, 1]: how far feature points stray from their cell's centre (0: a regular grid)");
  }
  if (n.fractal != noise::Fractal::none) {
    ImGui::SliderFloat("octaves", &n.octaves, noise::FbmLimits::min_octaves,
                       static_cast<float>(noise::FbmLimits::max_octaves), "%.2f");
    tooltip(
        "Octaves [1, 16], fractional: the last one fades in. Each adds detail at lacunarity times the "
        "frequency");
    ImGui::SliderFloat("lacunarity", &n.lacunarity, 1.0f, 4.0f);
    tooltip(
        "Lacunarity [1, 4]: frequency ratio of one octave to the next (2 halves the feature size each "
        "octave)");
    ImGui::SliderFloat("gain", &n.gain, 0.0f, 1.0f);
    tooltip("Gain [0, 1]: amplitude ratio of one octave to the next; higher is rougher");
  }
  ImGui::SliderFloat("frequency", &n.frequency, noise::FbmLimits::min_frequency, 1e-1f, "%.3g",
                     ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "Frequency in cycles per metre [1e-7, 10]: one noise cell is %.0f m across at the first octave, "
        "the finest octave's %.1f m",
        1.0 / static_cast<double>(n.frequency),
        1.0 / (static_cast<double>(n.frequency) *
               std::pow(static_cast<double>(n.lacunarity),
                        std::max(0.0, std::ceil(static_cast<double>(n.octaves)) - 1.0))));
  }
  ImGui::SliderFloat("amplitude (m)", &n.amplitude, 0.0f, 3000.0f);
  tooltip("Amplitude in metres: the first octave's height range (the sum of octaves reaches about this)");
  ImGui::SliderFloat("offset (m)", &n.offset, -1000.0f, 1000.0f);
  tooltip("Offset in metres added to the layer's noise");
  ImGui::SliderInt("period (cells)", &n.period, 0, 64);
  tooltip(
      "Period in noise cells [0, 64]: the noise repeats after this many cells (tiling maps); 0 never "
      "repeats");
  // Typed as text and read by us: ImGui's own parsing wraps 99999999999 to another seed silently.
  // One buffer serves the one seed field being typed into; the others show their value.
  static std::array<char, 32> typed{};
  const ImGuiID id = ImGui::GetID("##seed");
  if (ImGui::GetActiveID() != id) std::snprintf(typed.data(), typed.size(), "%u", n.seed);
  ImGui::SetNextItemWidth(ImGui::CalcItemWidth() -
                          2.0f * (ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x));
  ImGui::InputText("##seed", typed.data(), typed.size(), ImGuiInputTextFlags_CharsDecimal);
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    std::uint64_t value = 0;
    const char* end = typed.data() + std::strlen(typed.data());
    const auto [at, error] = std::from_chars(typed.data(), end, value);
    if (error != std::errc() || at != end || value > 4294967295u) {
      widget_message() = "seed '" + std::string(typed.data()) + "' is not a whole number in [0, 4294967295]";
    } else {
      n.seed = static_cast<std::uint32_t>(value);
    }
  }
  tooltip("Seed [0, 4294967295]: the same seed gives the same terrain, on CPU and GPU");
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::Button("-", ImVec2(ImGui::GetFrameHeight(), 0.0f))) --n.seed;
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::Button("+", ImVec2(ImGui::GetFrameHeight(), 0.0f))) ++n.seed;
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::TextUnformatted("seed");
  ImGui::SameLine();
  if (ImGui::Button("randomize")) {
    const auto ticks =
        static_cast<std::uint32_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    n.seed = hash_combine(n.seed, ticks);
  }
  tooltip("A new seed from the clock, through our hash (undo with Ctrl+Z)");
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
  tooltip("Fold the layer's heights to their absolute value (creases where they cross zero)");
  ImGui::SameLine();
  ImGui::Checkbox("invert", &shape.invert);
  tooltip("Turn the layer upside down: ridges become valleys");
  ImGui::SliderFloat("power", &shape.power, noise::LayerShapeLimits::min_power, 4.0f, "%.2f");
  tooltip("Power [0.05, 16] of the normalised heights: above 1 flattens valleys and sharpens peaks");
  ImGui::SliderFloat("terrace step (m)", &shape.terrace_step, 0.0f, 200.0f);
  tooltip("Terrace height in metres; 0 draws no terraces");
  if (shape.terrace_step > 0.0f)
    ImGui::SliderFloat("terrace sharpness", &shape.terrace_sharpness, 0.0f,
                       noise::LayerShapeLimits::max_terrace_sharpness);
  if (shape.terrace_step > 0.0f) tooltip("Terrace sharpness [0, 0.99]: 0 smooth steps, near 1 cliffs");
  ImGui::SliderFloat("scale", &shape.scale, -4.0f, 4.0f);
  tooltip("Factor on the shaped heights [-1000, 1000]");
  ImGui::SliderFloat("shift (m)", &shape.offset, -1000.0f, 1000.0f);
  tooltip("Metres added after shaping");
  edit_optional("clamp low", shape.clamp_low, 0.0f);
  tooltip("Floor in metres: heights below become this (a sea bed, a plateau)");
  edit_optional("clamp high", shape.clamp_high, 500.0f);
  tooltip("Ceiling in metres: heights above become this (mesas)");
}

std::string layer_title(const noise::TerrainLayer& layer, std::size_t index) {
  std::string title = std::to_string(index + 1) + ": " + std::string(noise::to_string(layer.noise.basis)) +
                      " " + std::string(noise::to_string(layer.noise.fractal));
  if (index > 0) title += " (" + std::string(noise::to_string(layer.blend)) + ")";
  return title;
}

// The layer list: select, add, remove, reorder; then the selected layer's blend, noise, shape and mask.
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
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s %s", std::string(spec.help).c_str(), describe_range(spec).c_str());
    if (changed) values.set(i, std::clamp(value, spec.min, spec.max), spec.key);
  }
  return committed;
}

}  // namespace

void edit_layers(std::size_t& selected, noise::LayeredTerrain& terrain) {
  auto& layers = terrain.layers;
  selected = std::min(selected, layers.size() - 1);
  for (std::size_t i = 0; i < layers.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::Selectable(layer_title(layers[i], i).c_str(), selected == i)) selected = i;
    ImGui::PopID();
  }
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

// The live run of the stages: progress, speed, and its controls.
void stage_controls(terrain::StageWorker& worker, render::TerrainScene& scene) {
  const terrain::StageWorker::Status status = worker.status();
  if (!status.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", status.error.c_str());
    ImGui::PopStyleColor();
  }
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

void edit_stages(StagesDraft& stages_draft, TerrainPreset& preset) {
  if (!stages_draft.valid || (!ImGui::IsAnyItemActive() && stages_draft.stages != preset.stages)) {
    stages_draft.stages = preset.stages;
    stages_draft.valid = true;
  }
  std::vector<terrain::Stage>& draft = stages_draft.stages;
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

void edit_shading(ShadingSettings& s) {
  ImGui::SliderFloat("sun azimuth", &s.sun_azimuth_deg, 0.0f, 360.0f, "%.0f deg");
  tooltip("Compass direction the sun shines from [0, 360] degrees: 0 north (-z), 90 east (+x)");
  ImGui::SliderFloat("sun elevation", &s.sun_elevation_deg, -10.0f, 90.0f, "%.0f deg");
  tooltip("Sun above the horizon [-10, 90] degrees");
  ImGui::SliderFloat("ambient", &s.ambient, 0.0f, 1.0f);
  tooltip("Share of light that reaches every surface [0, 1]");
  ImGui::SliderFloat("height scale", &s.height_scale, 0.0f, 5.0f);
  tooltip("Vertical exaggeration of the drawn terrain [0, 5]; exports keep true metres");
  ImGui::SliderFloat("sea level", &s.sea_level, -500.0f, 500.0f, "%.0f m");
  tooltip("Height of the water plane in metres");
  ImGui::Checkbox("water", &s.water);
  tooltip("Draw the water plane at sea level");
  ImGui::SliderFloat("beach", &s.beach_height, 0.0f, 100.0f, "%.0f m");
  tooltip("Sand up to this many metres above sea level");
  ImGui::SliderFloat("rock line", &s.rock_height, 0.0f, 2000.0f, "%.0f m");
  tooltip("Height in metres where grass gives way to rock");
  ImGui::SliderFloat("snow line", &s.snow_height, 0.0f, 3000.0f, "%.0f m");
  tooltip("Height in metres where rock gives way to snow");
  ImGui::SliderFloat("rock slope", &s.rock_slope_deg, 0.0f, 90.0f, "%.0f deg");
  tooltip("Slopes steeper than this [0, 90] degrees are rock at any height");
  ImGui::SliderFloat("fog", &s.fog_density, 0.0f, 10.0f);
  tooltip("Aerial perspective [0, 10], relative to the window's extent; 0 is none");
  ImGui::Checkbox("shadows", &s.shadows);
  tooltip("The sun's shadows from the terrain's horizons (computed with the map, not per frame)");
  ImGui::SameLine();
  ImGui::Checkbox("ambient occlusion", &s.ambient_occlusion);
  tooltip("Sky light taken by the surrounding relief: valleys and gullies darker than ridges");
  ImGui::Checkbox("atmosphere", &s.atmosphere);
  tooltip(
      "Physically based sky, sunlight through the air and aerial perspective, tone mapped; off: the "
      "classic gradient sky and haze");
  ImGui::SameLine();
  ImGui::Checkbox("materials", &s.materials);
  tooltip(
      "Ground materials by altitude, slope, convexity and the erosion masks, with detail at every "
      "distance and snow that settles on flat high ground; off: the colour bands");
  ImGui::SliderFloat("exposure", &s.exposure_ev, -4.0f, 4.0f, "%.1f EV");
  tooltip("Atmosphere: brightness before tone mapping [-10, 10] stops");
}

}  // namespace relief::app
