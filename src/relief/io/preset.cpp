#include "relief/io/preset.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <system_error>
#include <utility>
#include <vector>

#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"
#include "relief/core/input_file.hpp"

namespace relief {

using nlohmann::json;

namespace {

// Writes `value` as JSON into `text`, descending at most `levels` containers and stopping once `text` is
// longer than `budget`: the recursion is bounded whatever the value's depth.
void write_brief(const json& value, int levels, std::size_t budget, std::string& text) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    text += format_shortest(value.get<double>());
    return;
  }
  if (!value.is_structured()) {
    // Replacing bad UTF-8 keeps an error message from throwing while it reports another error.
    text += value.dump(-1, ' ', false, json::error_handler_t::replace);
    return;
  }
  const bool object = value.is_object();
  text += object ? '{' : '[';
  if (!value.empty() && levels == 0) text += "...";
  for (auto it = value.begin(); levels > 0 && it != value.end(); ++it) {
    if (it != value.begin()) text += ',';
    if (text.size() > budget) {
      text += "...";
      break;
    }
    if (object) text += json(it.key()).dump(-1, ' ', false, json::error_handler_t::replace) + ':';
    write_brief(*it, levels - 1, budget, text);
  }
  text += object ? '}' : ']';
}

// A value as an error message quotes it: at most 60 characters and a few levels of nesting.
std::string describe(const json& value) {
  constexpr std::size_t shown = 60;
  std::string text;
  write_brief(value, 3, shown, text);
  return text.size() > shown ? text.substr(0, shown - 3) + "..." : text;
}

// A float saved as a double shows its binary noise (0.22f is 0.2199999988079071); the double nearest to
// the float's shortest decimal reads back as the same float and is written as that decimal.
json float_value(float value) {
  if (!std::isfinite(value)) return static_cast<double>(value);
  char buffer[64];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, value);
  double number = 0.0;
  (void)std::from_chars(buffer, written.ptr, number);
  return number;
}

// Walks one JSON object, taking the keys it knows and refusing everything else with its path.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
    if (object_.is_object()) return;
    if (path_.empty()) throw Error("a preset must be a JSON object, not " + describe(object_));
    throw Error(where() + " must be an object, not " + describe(object_));
  }

  // Window origins are double (precision far from the origin), read at full precision.
  void number(const char* key, double& value, double low, double high) {
    const json* item = take(key);
    if (!item) return;
    if (!item->is_number()) throw Error(where(key) + " must be a number, not " + describe(*item));
    const double number = item->get<double>();
    if (!std::isfinite(number) || number < low || number > high) {
      throw Error(where(key) + " = " + format_number(number) + " is outside [" + format_number(low) + ", " +
                  format_number(high) + "]");
    }
    value = number;
  }

  void number(const char* key, float& value, float low, float high) {
    const json* item = take(key);
    if (!item) return;
    if (!item->is_number()) throw Error(where(key) + " must be a number, not " + describe(*item));
    const double number = item->get<double>();
    // Compared as the float it becomes, so that a limit written out in full (1e-7 for 1e-7f) is accepted.
    const bool fits = std::isfinite(number) && std::fabs(number) <= double{std::numeric_limits<float>::max()};
    const float converted = fits ? static_cast<float>(number) : 0.0f;
    if (!fits || converted < low || converted > high) {
      throw Error(where(key) + " = " + format_shortest(number) + " is outside [" + format_shortest(low) +
                  ", " + format_shortest(high) + "]");
    }
    value = converted;
  }

  // A number that may be absent, meaning "no bound".
  void optional_number(const char* key, std::optional<float>& value, float low, float high) {
    if (object_.find(key) == object_.end()) {
      (void)take(key);
      return;
    }
    float number_value = 0.0f;
    number(key, number_value, low, high);
    value = number_value;
  }

  // The elements of an array, each with its path ("layers[2]"); nothing when the key is absent.
  std::vector<std::pair<const json*, std::string>> array(const char* key) {
    const json* item = take(key);
    std::vector<std::pair<const json*, std::string>> elements;
    if (!item) return elements;
    if (!item->is_array()) throw Error(where(key) + " must be an array, not " + describe(*item));
    for (std::size_t i = 0; i < item->size(); ++i) {
      elements.emplace_back(&(*item)[i], child_path(key) + "[" + std::to_string(i) + "]");
    }
    return elements;
  }

  bool has(const char* key) const { return object_.find(key) != object_.end(); }
  // Marks a key as known here without reading it (for the message about unknown keys).
  void known(const char* key) { (void)take(key); }

  // A double whose limits and value the message shows exactly, with its unit.
  void exact_number(const char* key, double& value, double low, double high, std::string_view unit) {
    const json* item = take(key);
    if (!item) return;
    if (!item->is_number()) throw Error(where(key) + " must be a number, not " + describe(*item));
    const double number = item->get<double>();
    if (!std::isfinite(number) || number < low || number > high) {
      throw Error(where(key) + " = " + format_shortest(number) + " is outside [" + format_shortest(low) +
                  ", " + format_shortest(high) + "]" + (unit.empty() ? "" : " " + std::string(unit)));
    }
    value = number;
  }

  void integer(const char* key, int& value, int low, int high) {
    if (const auto taken = whole_number(key, low, high)) value = static_cast<int>(*taken);
  }

  void seed(const char* key, std::uint32_t& value) {
    if (const auto taken = whole_number(key, 0, std::numeric_limits<std::uint32_t>::max())) {
      value = static_cast<std::uint32_t>(*taken);
    }
  }

  // The format version is checked before anything else, so that a file from a newer Relief is reported as
  // such rather than by the first key this one does not know.
  void version(const char* key, int newest) {
    const json* item = take(key);
    if (!item) return;
    if (!item->is_number_integer()) throw Error(where(key) + " must be an integer, not " + describe(*item));
    bool supported = false;
    bool newer = false;
    if (item->is_number_unsigned()) {
      const std::uint64_t number = item->get<std::uint64_t>();
      supported = number >= 1 && number <= static_cast<std::uint64_t>(newest);
      newer = number > static_cast<std::uint64_t>(newest);
    } else {
      const std::int64_t number = item->get<std::int64_t>();
      supported = number >= 1 && number <= newest;
      newer = number > newest;
    }
    if (supported) return;
    throw Error(where(key) + " = " + describe(*item) + " is outside the supported format versions [1, " +
                std::to_string(newest) + "]" + (newer ? " (the file may come from a newer Relief)" : ""));
  }

  void boolean(const char* key, bool& value) {
    const json* item = take(key);
    if (!item) return;
    if (!item->is_boolean()) throw Error(where(key) + " must be true or false, not " + describe(*item));
    value = item->get<bool>();
  }

  void string(const char* key, std::string& value) {
    const json* item = take(key);
    if (!item) return;
    if (!item->is_string()) throw Error(where(key) + " must be a string, not " + describe(*item));
    try {
      (void)item->dump();  // a preset that could not be saved is refused here, not when it is saved
    } catch (const json::type_error&) {
      throw Error(where(key) + " is not valid UTF-8");
    }
    value = item->get<std::string>();
  }

  const json* object(const char* key) { return take(key); }
  std::string child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  void finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (!seen_.count(it.key())) {
        throw Error("unknown preset key '" + child_path(it.key()) + "'" +
                    (known_.empty() ? "" : " (known here: " + known_ + ")"));
      }
    }
  }

 private:
  const json* take(const char* key) {
    seen_.insert(key);
    known_ += (known_.empty() ? "" : ", ") + std::string(key);
    auto found = object_.find(key);
    return found == object_.end() ? nullptr : &*found;
  }

  // An integer in [low, high], or nothing when the key is absent. 8.0 is refused: the file means a count.
  std::optional<std::int64_t> whole_number(const char* key, std::int64_t low, std::int64_t high) {
    const json* item = take(key);
    if (!item) return std::nullopt;
    if (!item->is_number_integer()) throw Error(where(key) + " must be an integer, not " + describe(*item));
    bool inside = false;
    std::int64_t number = 0;
    if (item->is_number_unsigned()) {
      const std::uint64_t unsigned_number = item->get<std::uint64_t>();
      inside = unsigned_number <= static_cast<std::uint64_t>(high);
      number = inside ? static_cast<std::int64_t>(unsigned_number) : 0;
      inside = inside && number >= low;
    } else {
      number = item->get<std::int64_t>();
      inside = number >= low && number <= high;
    }
    if (!inside) {
      throw Error(where(key) + " = " + describe(*item) + " is outside [" + std::to_string(low) + ", " +
                  std::to_string(high) + "]");
    }
    return number;
  }

  std::string where(const char* key = nullptr) const {
    return "preset key '" + (key ? child_path(key) : path_) + "'";
  }

  const json& object_;
  std::string path_;
  std::set<std::string, std::less<>> seen_;
  std::string known_;
};

template <class Fill>
void read_section(ObjectReader& parent, const char* key, Fill fill) {
  if (const json* child = parent.object(key)) {
    ObjectReader reader(*child, parent.child_path(key));
    fill(reader);
    reader.finish();
  }
}

void read_fbm(ObjectReader& r, noise::FbmParams& fbm) {
  using L = noise::FbmLimits;
  std::string basis(noise::to_string(fbm.basis));
  r.string("noise", basis);
  try {
    fbm.basis = noise::parse_basis(basis);
  } catch (const Error& error) {
    throw Error("preset key '" + r.child_path("noise") + "': " + error.what());
  }
  std::string fractal(noise::to_string(fbm.fractal));
  r.string("fractal", fractal);
  try {
    fbm.fractal = noise::parse_fractal(fractal);
  } catch (const Error& error) {
    throw Error("preset key '" + r.child_path("fractal") + "': " + error.what());
  }
  r.number("octaves", fbm.octaves, L::min_octaves, static_cast<float>(L::max_octaves));
  r.number("lacunarity", fbm.lacunarity, L::min_lacunarity, L::max_lacunarity);
  r.number("gain", fbm.gain, L::min_gain, L::max_gain);
  r.number("frequency", fbm.frequency, L::min_frequency, L::max_frequency);
  r.number("amplitude", fbm.amplitude, -L::max_abs_amplitude, L::max_abs_amplitude);
  r.number("offset", fbm.offset, -L::max_abs_offset, L::max_abs_offset);
  r.seed("seed", fbm.seed);
  r.number("ridge_offset", fbm.ridge_offset, 0.0, 4.0);
  r.number("ridge_gain", fbm.ridge_gain, 0.0, 8.0);
  r.number("warp_strength", fbm.warp_strength, 0.0, 16.0);
  r.integer("warp_levels", fbm.warp_levels, 1, 2);
  r.integer("warp_octaves", fbm.warp_octaves, 1, L::max_octaves);
  r.integer("period", fbm.period, 0, L::max_period);
  read_section(r, "cellular", [&](ObjectReader& c) {
    std::string result(noise::to_string(fbm.cellular.result));
    std::string distance(noise::to_string(fbm.cellular.distance));
    c.string("return", result);
    c.string("distance", distance);
    try {
      fbm.cellular.result = noise::parse_cellular_return(result);
    } catch (const Error& error) {
      throw Error("preset key '" + c.child_path("return") + "': " + error.what());
    }
    try {
      fbm.cellular.distance = noise::parse_cellular_distance(distance);
    } catch (const Error& error) {
      throw Error("preset key '" + c.child_path("distance") + "': " + error.what());
    }
    c.number("jitter", fbm.cellular.jitter, 0.0, 1.0);
  });
}

void read_shape(ObjectReader& r, noise::LayerShape& shape) {
  using L = noise::LayerShapeLimits;
  r.boolean("absolute", shape.absolute);
  r.boolean("invert", shape.invert);
  r.number("power", shape.power, L::min_power, L::max_power);
  r.number("terrace_step", shape.terrace_step, 0.0f, L::max_terrace_step);
  r.number("terrace_sharpness", shape.terrace_sharpness, 0.0f, L::max_terrace_sharpness);
  r.number("scale", shape.scale, -L::max_abs_scale, L::max_abs_scale);
  r.number("offset", shape.offset, -L::max_abs_offset, L::max_abs_offset);
  r.optional_number("clamp_low", shape.clamp_low, -L::max_abs_offset, L::max_abs_offset);
  r.optional_number("clamp_high", shape.clamp_high, -L::max_abs_offset, L::max_abs_offset);
  if (shape.clamp_low && shape.clamp_high && *shape.clamp_low > *shape.clamp_high) {
    throw Error("preset key '" + r.child_path("clamp_low") + "' = " + format_shortest(*shape.clamp_low) +
                " is above clamp_high = " + format_shortest(*shape.clamp_high));
  }
}

void read_layer(ObjectReader& r, noise::TerrainLayer& layer) {
  read_section(r, "noise", [&](ObjectReader& n) { read_fbm(n, layer.noise); });
  read_section(r, "shape", [&](ObjectReader& n) { read_shape(n, layer.shape); });
  std::string blend(noise::to_string(layer.blend));
  r.string("blend", blend);
  try {
    layer.blend = noise::parse_layer_blend(blend);
  } catch (const Error& error) {
    throw Error("preset key '" + r.child_path("blend") + "': " + error.what());
  }
  const bool has_mask = r.has("mask");
  read_section(r, "mask", [&](ObjectReader& m) {
    read_section(m, "noise", [&](ObjectReader& n) { read_fbm(n, layer.mask_noise); });
    read_section(m, "shape", [&](ObjectReader& n) { read_shape(n, layer.mask_shape); });
  });
  if (layer.blend == noise::LayerBlend::mask && !has_mask) {
    throw Error("preset key '" + r.child_path("mask") + "' is missing: blend 'mask' needs it");
  }
  if (layer.blend != noise::LayerBlend::mask && has_mask) {
    throw Error("preset key '" + r.child_path("mask") +
                "' is only used by blend 'mask' (this layer's blend is '" + blend + "')");
  }
}

json fbm_json(const noise::FbmParams& fbm) {
  return {{"noise", std::string(noise::to_string(fbm.basis))},
          {"fractal", std::string(noise::to_string(fbm.fractal))},
          {"octaves", float_value(fbm.octaves)},
          {"lacunarity", float_value(fbm.lacunarity)},
          {"gain", float_value(fbm.gain)},
          {"frequency", float_value(fbm.frequency)},
          {"amplitude", float_value(fbm.amplitude)},
          {"offset", float_value(fbm.offset)},
          {"seed", fbm.seed},
          {"ridge_offset", float_value(fbm.ridge_offset)},
          {"ridge_gain", float_value(fbm.ridge_gain)},
          {"warp_strength", float_value(fbm.warp_strength)},
          {"warp_levels", fbm.warp_levels},
          {"warp_octaves", fbm.warp_octaves},
          {"period", fbm.period},
          {"cellular",
           {{"return", std::string(noise::to_string(fbm.cellular.result))},
            {"distance", std::string(noise::to_string(fbm.cellular.distance))},
            {"jitter", float_value(fbm.cellular.jitter)}}}};
}

// Only what differs from the identity shape, so that a plain layer reads as plain.
json shape_json(const noise::LayerShape& shape) {
  const noise::LayerShape identity;
  json out = json::object();
  if (shape.absolute != identity.absolute) out["absolute"] = shape.absolute;
  if (shape.invert != identity.invert) out["invert"] = shape.invert;
  if (shape.power != identity.power) out["power"] = float_value(shape.power);
  if (shape.terrace_step != identity.terrace_step) out["terrace_step"] = float_value(shape.terrace_step);
  if (shape.terrace_sharpness != identity.terrace_sharpness)
    out["terrace_sharpness"] = float_value(shape.terrace_sharpness);
  if (shape.scale != identity.scale) out["scale"] = float_value(shape.scale);
  if (shape.offset != identity.offset) out["offset"] = float_value(shape.offset);
  if (shape.clamp_low) out["clamp_low"] = float_value(*shape.clamp_low);
  if (shape.clamp_high) out["clamp_high"] = float_value(*shape.clamp_high);
  return out;
}

json layer_json(const noise::TerrainLayer& layer) {
  json out = {{"noise", fbm_json(layer.noise)}, {"blend", std::string(noise::to_string(layer.blend))}};
  if (layer.shape != noise::LayerShape{}) out["shape"] = shape_json(layer.shape);
  if (layer.blend == noise::LayerBlend::mask) {
    json mask = {{"noise", fbm_json(layer.mask_noise)}};
    if (layer.mask_shape != noise::LayerShape{}) mask["shape"] = shape_json(layer.mask_shape);
    out["mask"] = std::move(mask);
  }
  return out;
}

// A stage: its "kind" and the parameters that kind describes (terrain/stage.hpp); every key, type and
// range comes from the description, and so does the writer below.
terrain::Stage read_stage(ObjectReader& r, const std::string& path) {
  std::string kind_name;
  r.string("kind", kind_name);
  if (kind_name.empty()) throw Error("preset key '" + path + ".kind' is missing: every stage names its kind");
  const terrain::StageKind* kind = nullptr;
  try {
    kind = &terrain::find_stage_kind(kind_name);
  } catch (const Error& error) {
    throw Error("preset key '" + path + ".kind': " + error.what());
  }
  terrain::Stage stage(*kind);
  for (std::size_t i = 0; i < kind->parameters.size(); ++i) {
    const ParameterSpec& spec = kind->parameters[i];
    const std::string key(spec.key);
    if (!r.has(key.c_str())) {
      r.known(key.c_str());
      continue;
    }
    double value = spec.default_value;
    if (spec.type == ParameterType::boolean) {
      bool flag = false;
      r.boolean(key.c_str(), flag);
      value = flag ? 1.0 : 0.0;
    } else if (spec.type == ParameterType::integer) {
      int whole = 0;
      r.integer(key.c_str(), whole, static_cast<int>(spec.min), static_cast<int>(spec.max));
      value = whole;
    } else {
      r.exact_number(key.c_str(), value, spec.min, spec.max, spec.unit);
    }
    stage.values.set(i, value, path + "." + key);
  }
  return stage;
}

json stage_json(const terrain::Stage& stage) {
  json object = {{"kind", std::string(stage.kind->name)}};
  for (std::size_t i = 0; i < stage.kind->parameters.size(); ++i) {
    const ParameterSpec& spec = stage.kind->parameters[i];
    const double value = stage.values.value(i);
    if (spec.type == ParameterType::boolean)
      object[std::string(spec.key)] = value != 0.0;
    else if (spec.type == ParameterType::integer)
      object[std::string(spec.key)] = static_cast<std::int64_t>(value);
    else
      object[std::string(spec.key)] = value;
  }
  return object;
}

void read_window(ObjectReader& r, noise::WorldWindow& window) {
  r.number("origin_x", window.origin_x, -1e7, 1e7);
  r.number("origin_z", window.origin_z, -1e7, 1e7);
  r.number("extent", window.extent, 1e-3f, 1e7f);
}

void read_shading(ObjectReader& r, ShadingSettings& s) {
  r.number("sun_azimuth_deg", s.sun_azimuth_deg, -360.0f, 360.0f);
  r.number("sun_elevation_deg", s.sun_elevation_deg, -90.0f, 90.0f);
  r.number("ambient", s.ambient, 0.0f, 1.0f);
  r.number("height_scale", s.height_scale, 0.0f, 100.0f);
  r.number("sea_level", s.sea_level, -1e5f, 1e5f);
  r.boolean("water", s.water);
  r.number("beach_height", s.beach_height, 0.0f, 1e5f);
  r.number("rock_height", s.rock_height, 0.0f, 1e5f);
  r.number("snow_height", s.snow_height, 0.0f, 1e5f);
  r.number("rock_slope_deg", s.rock_slope_deg, 0.0f, 90.0f);
  r.number("fog_density", s.fog_density, 0.0f, 100.0f);
  r.boolean("shadows", s.shadows);
  r.boolean("ambient_occlusion", s.ambient_occlusion);
  r.boolean("atmosphere", s.atmosphere);
  r.boolean("materials", s.materials);
  r.number("exposure_ev", s.exposure_ev, -10.0f, 10.0f);
}

void read_lod(ObjectReader& r, LodSettings& lod) {
  std::string mode(to_string(lod.mode));
  r.string("mode", mode);
  try {
    lod.mode = parse_lod_mode(mode);
  } catch (const Error& error) {
    throw Error("preset key '" + r.child_path("mode") + "': " + error.what());
  }
  r.number("target_edge_px", lod.target_edge_px, 0.5f, 256.0f);
  r.integer("patches", lod.patches, 1, 256);
}

void read_colour(ObjectReader& r, const char* key, noise::Colour& colour) {
  if (!r.has(key)) {
    (void)r.array(key);  // known here
    return;
  }
  const auto elements = r.array(key);
  // A number beyond a double's range (1e309) ends the parse and is reported from the array read so far;
  // naming the element is then what matters, not how many elements were read.
  for (const auto& [value, path] : elements) {
    if (value->is_number_float() && !std::isfinite(value->get<double>()))
      throw Error("preset key '" + path + "' = " + describe(*value) + " is not a finite number");
  }
  if (elements.size() != 3) {
    throw Error("preset key '" + r.child_path(key) + "' must be three numbers [red, green, blue], not " +
                std::to_string(elements.size()));
  }
  for (std::size_t c = 0; c < 3; ++c) {
    const json& value = *elements[c].first;
    if (!value.is_number())
      throw Error("preset key '" + elements[c].second + "' must be a number in [0, 1], not " +
                  describe(value));
    const double number = value.get<double>();
    if (!(number >= 0.0 && number <= 1.0))
      throw Error("preset key '" + elements[c].second + "' = " + describe(value) + " is outside [0, 1]");
    colour[c] = static_cast<float>(number);
  }
}

void read_material(ObjectReader& r, noise::SolidTextureParams& m) {
  read_colour(r, "light", m.light);
  read_colour(r, "dark", m.dark);
  r.number("scale", m.scale, 1e-4f, 1e4f);
  r.number("ring_spacing", m.ring_spacing, 1e-4f, 10.0f);
  r.number("ring_wobble", m.ring_wobble, 0.0f, 20.0f);
  r.number("grain", m.grain, 0.0f, 1.0f);
  r.number("vein_frequency", m.vein_frequency, 1e-3f, 1e3f);
  r.number("turbulence", m.turbulence, 0.0f, 20.0f);
  r.number("crystal_size", m.crystal_size, 1e-4f, 10.0f);
  r.seed("seed", m.seed);
}

json material_json(const noise::SolidTextureParams& m) {
  return {{"light", {float_value(m.light[0]), float_value(m.light[1]), float_value(m.light[2])}},
          {"dark", {float_value(m.dark[0]), float_value(m.dark[1]), float_value(m.dark[2])}},
          {"scale", float_value(m.scale)},
          {"ring_spacing", float_value(m.ring_spacing)},
          {"ring_wobble", float_value(m.ring_wobble)},
          {"grain", float_value(m.grain)},
          {"vein_frequency", float_value(m.vein_frequency)},
          {"turbulence", float_value(m.turbulence)},
          {"crystal_size", float_value(m.crystal_size)},
          {"seed", m.seed}};
}

void read_trees(ObjectReader& r, TreeSettings& t) {
  r.number("density", t.density, 0.0f, 20.0f);
  r.number("spacing", t.spacing, 0.5f, 1000.0f);
  r.number("boulders", t.boulders, 0.0f, 1000.0f);
  r.seed("seed", t.seed);
}

void read_camera(ObjectReader& r, CameraSettings& c) {
  r.number("yaw_deg", c.yaw_deg, -360.0f, 360.0f);
  r.number("pitch_deg", c.pitch_deg, -89.0f, 89.0f);
  r.number("distance", c.distance, 1e-4f, 100.0f);
  r.number("target_height", c.target_height, -1e5f, 1e5f);
  r.number("fov_deg", c.fov_deg, 5.0f, 150.0f);
}

// Builds the document like nlohmann's own parser, but knows where it is: a number too large for a double
// (1e999) is then reported by the key it belongs to, a key given twice is refused instead of the last
// one silently winning, and nesting deeper than max_preset_depth is refused while it is read (a value
// that deep would overflow the stack of every recursive walk over it, from dump() to the destructor).
class DocumentBuilder {
 public:
  struct Failure {
    std::size_t position = 0;  // bytes read when the error was found
    std::string token;
    std::string message;
    bool overflow = false;  // a number beyond the range of a double
  };
  struct TooDeep {
    std::size_t deepest = 0;  // of the whole text: the parse goes on, counting without building
  };

  json document;
  std::optional<Failure> failure;
  std::optional<std::string> duplicate_key;
  std::optional<TooDeep> too_deep;

  bool null() { return put(nullptr); }
  bool boolean(bool value) { return put(value); }
  bool number_integer(json::number_integer_t value) { return put(value); }
  bool number_unsigned(json::number_unsigned_t value) { return put(value); }
  bool number_float(json::number_float_t value, const json::string_t&) { return put(value); }
  bool string(json::string_t& value) { return put(std::move(value)); }
  bool binary(json::binary_t& value) { return put(json::binary(std::move(value))); }

  // nlohmann's SAX parser keeps its own state on the heap, so counting on past the limit is safe.
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& name) {
    if (too_deep) return true;
    Frame& frame = frames_.back();
    if (frame.container->contains(name)) {
      duplicate_key = path_text(name);
      return false;
    }
    frame.key = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token, const json::exception& error) {
    failure = Failure{position, token, error.what(), error.id == 406};
    // The overflowing number becomes infinity at its place in the document read so far, so that the
    // ordinary reader names its key and range exactly as for any other value out of range.
    if (failure->overflow && !too_deep) {
      put(token.starts_with('-') ? -std::numeric_limits<double>::infinity()
                                 : std::numeric_limits<double>::infinity());
    }
    return false;
  }

 private:
  struct Frame {
    json* container;
    std::string key;
  };

  // Returns where the value went; containers stay put while they are filled (a parent array only grows
  // after its child is closed, and object members never move).
  json* place(json value) {
    if (frames_.empty()) {
      document = std::move(value);
      return &document;
    }
    Frame& frame = frames_.back();
    if (frame.container->is_array()) {
      frame.container->push_back(std::move(value));
      return &frame.container->back();
    }
    json& slot = (*frame.container)[frame.key];
    slot = std::move(value);
    return &slot;
  }
  bool put(json value) {
    if (!too_deep) place(std::move(value));
    return true;
  }
  bool open(json container) {
    ++depth_;
    if (depth_ > max_preset_depth && !too_deep) too_deep = TooDeep{depth_};
    if (too_deep) {
      too_deep->deepest = std::max(too_deep->deepest, depth_);
      return true;
    }
    frames_.push_back({place(std::move(container)), {}});
    return true;
  }
  bool close() {
    --depth_;
    if (!too_deep) frames_.pop_back();
    return true;
  }
  // An open child is already in its parent array; the value being read is not yet in the innermost one.
  std::size_t index_in(const Frame& frame) const {
    const std::size_t size = frame.container->size();
    return &frame == &frames_.back() ? size : size - 1;
  }
  std::string path_text(const std::string& last) const {
    std::string text;
    for (const Frame& frame : frames_) {
      if (&frame == &frames_.back()) break;
      if (frame.container->is_array()) {
        text += "[" + std::to_string(index_in(frame)) + "]";
      } else {
        text += (text.empty() ? "" : ".") + frame.key;
      }
    }
    return text + (text.empty() ? "" : ".") + last;
  }

  std::vector<Frame> frames_;
  std::size_t depth_ = 0;
};

std::string line_and_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const auto newlines = std::count(before.begin(), before.end(), '\n');
  const std::size_t line_start = before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1;
  return "line " + std::to_string(newlines + 1) + ", column " + std::to_string(offset - line_start + 1);
}

// The message of the reader for the document read up to the overflowing number (DocumentBuilder puts
// infinity in its place).
std::string describe_overflow(const json& document_so_far) {
  try {
    (void)preset_from_json(document_so_far);
  } catch (const Error& error) {
    return error.what();
  }
  return "a number is too large";
}

}  // namespace

std::string_view to_string(LodMode mode) {
  return mode == LodMode::tess ? "tess" : "grid";
}

LodMode parse_lod_mode(std::string_view name) {
  if (name == "grid") return LodMode::grid;
  if (name == "tess") return LodMode::tess;
  throw Error("unknown level-of-detail mode '" + std::string(name) + "' (known: grid, tess)");
}

double world_sea_level(const TerrainPreset& preset) {
  return preset.shading.water ? static_cast<double>(preset.shading.sea_level)
                              : -std::numeric_limits<double>::infinity();
}

void validate(const TerrainPreset& preset) {
  // One set of ranges: a round trip through JSON applies exactly the checks a file gets.
  (void)preset_from_json(to_json(preset));
}

json to_json(const TerrainPreset& p) {
  json layers = json::array();
  for (const noise::TerrainLayer& layer : p.terrain.layers) layers.push_back(layer_json(layer));
  json stages = json::array();
  for (const terrain::Stage& stage : p.stages) stages.push_back(stage_json(stage));
  return json{
      {"version", TerrainPreset::format_version},
      {"name", p.name},
      {"description", p.description},
      {"layers", layers},
      {"stages", stages},
      {"window",
       {{"origin_x", p.window.origin_x},
        {"origin_z", p.window.origin_z},
        {"extent", float_value(p.window.extent)}}},
      {"heightmap_size", p.heightmap_size},
      {"grid_size", p.grid_size},
      {"shading",
       {{"sun_azimuth_deg", float_value(p.shading.sun_azimuth_deg)},
        {"sun_elevation_deg", float_value(p.shading.sun_elevation_deg)},
        {"ambient", float_value(p.shading.ambient)},
        {"height_scale", float_value(p.shading.height_scale)},
        {"sea_level", float_value(p.shading.sea_level)},
        {"water", p.shading.water},
        {"beach_height", float_value(p.shading.beach_height)},
        {"rock_height", float_value(p.shading.rock_height)},
        {"snow_height", float_value(p.shading.snow_height)},
        {"rock_slope_deg", float_value(p.shading.rock_slope_deg)},
        {"fog_density", float_value(p.shading.fog_density)},
        {"shadows", p.shading.shadows},
        {"ambient_occlusion", p.shading.ambient_occlusion},
        {"atmosphere", p.shading.atmosphere},
        {"materials", p.shading.materials},
        {"exposure_ev", float_value(p.shading.exposure_ev)}}},
      {"lod",
       {{"mode", std::string(to_string(p.lod.mode))},
        {"target_edge_px", float_value(p.lod.target_edge_px)},
        {"patches", p.lod.patches}}},
      {"camera",
       {{"yaw_deg", float_value(p.camera.yaw_deg)},
        {"pitch_deg", float_value(p.camera.pitch_deg)},
        {"distance", float_value(p.camera.distance)},
        {"target_height", float_value(p.camera.target_height)},
        {"fov_deg", float_value(p.camera.fov_deg)}}},
      {"materials",
       {{"bark", material_json(p.materials.bark)},
        {"wood", material_json(p.materials.wood)},
        {"marble", material_json(p.materials.marble)},
        {"granite", material_json(p.materials.granite)}}},
      {"trees",
       {{"density", float_value(p.trees.density)},
        {"spacing", float_value(p.trees.spacing)},
        {"boulders", float_value(p.trees.boulders)},
        {"seed", p.trees.seed}}},
  };
}

TerrainPreset preset_from_json(const json& document) {
  TerrainPreset preset;
  ObjectReader top(document, "");
  top.version("version", TerrainPreset::format_version);
  top.string("name", preset.name);
  top.string("description", preset.description);
  // Version 1 stored one fBm; it is the one-layer terrain, and "fbm" stays accepted as that shorthand.
  if (top.has("fbm") && top.has("layers")) {
    throw Error("preset keys 'fbm' and 'layers' are both given: 'fbm' is the one-layer form of 'layers'");
  }
  read_section(top, "fbm", [&](ObjectReader& r) { read_fbm(r, preset.terrain.layers.front().noise); });
  if (top.has("layers")) {
    const auto elements = top.array("layers");
    if (elements.empty() || elements.size() > noise::LayeredTerrain::max_layers) {
      throw Error("preset key 'layers' has " + std::to_string(elements.size()) + " layers, outside [1, " +
                  std::to_string(noise::LayeredTerrain::max_layers) + "]");
    }
    preset.terrain.layers.assign(elements.size(), noise::TerrainLayer{});
    for (std::size_t i = 0; i < elements.size(); ++i) {
      ObjectReader layer(*elements[i].first, elements[i].second);
      read_layer(layer, preset.terrain.layers[i]);
      layer.finish();
    }
  } else {
    (void)top.array("layers");  // known here, for the message about unknown keys
  }
  for (const auto& [element, path] : top.array("stages")) {
    if (preset.stages.size() == max_stages)
      throw Error("preset key 'stages' has more than " + std::to_string(max_stages) + " stages");
    ObjectReader stage(*element, path);
    preset.stages.push_back(read_stage(stage, path));
    stage.finish();
  }
  read_section(top, "window", [&](ObjectReader& r) { read_window(r, preset.window); });
  top.integer("heightmap_size", preset.heightmap_size, noise::min_heightmap_size, noise::max_heightmap_size);
  top.integer("grid_size", preset.grid_size, min_grid_size, max_grid_size);
  read_section(top, "shading", [&](ObjectReader& r) { read_shading(r, preset.shading); });
  read_section(top, "camera", [&](ObjectReader& r) { read_camera(r, preset.camera); });
  read_section(top, "lod", [&](ObjectReader& r) { read_lod(r, preset.lod); });
  read_section(top, "materials", [&](ObjectReader& r) {
    read_section(r, "bark", [&](ObjectReader& m) { read_material(m, preset.materials.bark); });
    read_section(r, "wood", [&](ObjectReader& m) { read_material(m, preset.materials.wood); });
    read_section(r, "marble", [&](ObjectReader& m) { read_material(m, preset.materials.marble); });
    read_section(r, "granite", [&](ObjectReader& m) { read_material(m, preset.materials.granite); });
  });
  read_section(top, "trees", [&](ObjectReader& r) { read_trees(r, preset.trees); });
  top.finish();
  // What single keys cannot show: combinations (a derivative fractal of Worley noise, a period with a
  // fractional lacunarity).
  try {
    noise::validate(preset.terrain);
  } catch (const Error& error) {
    throw Error(std::string("preset terrain: ") + error.what());
  }
  return preset;
}

TerrainPreset parse_preset(std::string_view text) {
  DocumentBuilder builder;
  const bool parsed = json::sax_parse(text, &builder);
  if (builder.too_deep) {
    throw Error("preset nests arrays and objects " + std::to_string(builder.too_deep->deepest) +
                " levels deep, more than the limit of " + std::to_string(max_preset_depth));
  }
  if (!parsed) {
    if (builder.duplicate_key) throw Error("preset key '" + *builder.duplicate_key + "' is given twice");
    if (!builder.failure) throw Error("malformed preset");
    const DocumentBuilder::Failure& failure = *builder.failure;
    if (failure.overflow) {
      const std::size_t start = failure.position - std::min(failure.position, failure.token.size());
      throw Error(describe_overflow(builder.document) + " (the file has " + failure.token + " at " +
                  line_and_column(text, start) + ")");
    }
    // nlohmann's message carries "at line L, column C"; keep that, drop its exception prefix.
    const std::string& message = failure.message;
    const auto start = message.find("parse error");
    throw Error("malformed preset: " + (start == std::string::npos ? message : message.substr(start)));
  }
  return preset_from_json(builder.document);
}

TerrainPreset load_preset(const std::filesystem::path& path) {
  const std::string text = read_input_text(path, "preset");
  try {
    return parse_preset(text);
  } catch (const Error& failure) {
    throw Error(path.string() + ": " + failure.what());
  }
}

void save_preset(const std::filesystem::path& path, const TerrainPreset& preset) {
  validate(preset);
  write_file_atomically(path, [&](std::ostream& out) { out << to_json(preset).dump(2) << "\n"; });
}

}  // namespace relief
