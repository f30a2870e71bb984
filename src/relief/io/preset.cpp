#include "relief/io/preset.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "relief/core/atomic_file.hpp"
#include "relief/core/error.hpp"

namespace relief {

using nlohmann::json;

namespace {

std::string describe(const json& value) {
  std::string text = value.dump();
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Walks one JSON object, taking the keys it knows and refusing everything else with its path.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
    if (!object_.is_object()) throw Error(where() + " must be an object, not " + describe(object_));
  }

  void number(const char* key, float& value, double low, double high) {
    const json* item = take(key);
    if (!item) return;
    if (!item->is_number()) throw Error(where(key) + " must be a number, not " + describe(*item));
    const double number = item->get<double>();
    check(key, number, low, high);
    value = static_cast<float>(number);
  }

  void integer(const char* key, int& value, int low, int high) {
    const json* item = take(key);
    if (!item) return;
    if (!item->is_number_integer()) throw Error(where(key) + " must be an integer, not " + describe(*item));
    const double number = item->get<double>();
    check(key, number, low, high);
    value = item->get<int>();
  }

  void seed(const char* key, std::uint32_t& value) {
    const json* item = take(key);
    if (!item) return;
    const double max = std::numeric_limits<std::uint32_t>::max();
    if (!item->is_number_integer()) throw Error(where(key) + " must be an integer, not " + describe(*item));
    check(key, item->get<double>(), 0, max);
    value = item->get<std::uint32_t>();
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
    value = item->get<std::string>();
  }

  // Returns the child object's reader, or nullopt when the key is absent.
  const json* object(const char* key) { return take(key); }
  std::string child_path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

  void finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (!seen_.count(it.key())) {
        throw Error("unknown preset key '" + child_path(it.key().c_str()) + "'" +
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
  void check(const char* key, double number, double low, double high) const {
    if (!std::isfinite(number) || number < low || number > high) {
      throw Error(where(key) + " = " + format_number(number) + " is outside [" + format_number(low) + ", " +
                  format_number(high) + "]");
    }
  }
  std::string where(const char* key = nullptr) const {
    return "preset key '" + (key ? child_path(key) : (path_.empty() ? std::string("(top level)") : path_)) + "'";
  }

  const json& object_;
  std::string path_;
  std::set<std::string> seen_;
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
  r.integer("octaves", fbm.octaves, L::min_octaves, L::max_octaves);
  r.number("lacunarity", fbm.lacunarity, L::min_lacunarity, L::max_lacunarity);
  r.number("gain", fbm.gain, L::min_gain, L::max_gain);
  r.number("frequency", fbm.frequency, L::min_frequency, L::max_frequency);
  r.number("amplitude", fbm.amplitude, -L::max_abs_amplitude, L::max_abs_amplitude);
  r.number("offset", fbm.offset, -L::max_abs_offset, L::max_abs_offset);
  r.seed("seed", fbm.seed);
}

void read_window(ObjectReader& r, noise::WorldWindow& window) {
  r.number("origin_x", window.origin_x, -1e7, 1e7);
  r.number("origin_z", window.origin_z, -1e7, 1e7);
  r.number("extent", window.extent, 1e-3, 1e7);
}

void read_shading(ObjectReader& r, ShadingSettings& s) {
  r.number("sun_azimuth_deg", s.sun_azimuth_deg, -360, 360);
  r.number("sun_elevation_deg", s.sun_elevation_deg, -90, 90);
  r.number("ambient", s.ambient, 0, 1);
  r.number("height_scale", s.height_scale, 0, 100);
  r.number("sea_level", s.sea_level, -1e5, 1e5);
  r.boolean("water", s.water);
  r.number("beach_height", s.beach_height, 0, 1e5);
  r.number("rock_height", s.rock_height, 0, 1e5);
  r.number("snow_height", s.snow_height, 0, 1e5);
  r.number("rock_slope_deg", s.rock_slope_deg, 0, 90);
  r.number("fog_density", s.fog_density, 0, 100);
}

void read_camera(ObjectReader& r, CameraSettings& c) {
  r.number("yaw_deg", c.yaw_deg, -360, 360);
  r.number("pitch_deg", c.pitch_deg, -89, 89);
  r.number("distance", c.distance, 1e-4, 100);
  r.number("target_height", c.target_height, -1e5, 1e5);
  r.number("fov_deg", c.fov_deg, 5, 150);
}

}  // namespace

void validate(const TerrainPreset& preset) {
  // One set of ranges: a round trip through JSON applies exactly the checks a file gets.
  (void)preset_from_json(to_json(preset));
}

json to_json(const TerrainPreset& p) {
  return json{
      {"version", TerrainPreset::format_version},
      {"name", p.name},
      {"fbm",
       {{"noise", std::string(noise::to_string(p.fbm.basis))},
        {"octaves", p.fbm.octaves},
        {"lacunarity", p.fbm.lacunarity},
        {"gain", p.fbm.gain},
        {"frequency", p.fbm.frequency},
        {"amplitude", p.fbm.amplitude},
        {"offset", p.fbm.offset},
        {"seed", p.fbm.seed}}},
      {"window", {{"origin_x", p.window.origin_x}, {"origin_z", p.window.origin_z}, {"extent", p.window.extent}}},
      {"heightmap_size", p.heightmap_size},
      {"grid_size", p.grid_size},
      {"shading",
       {{"sun_azimuth_deg", p.shading.sun_azimuth_deg},
        {"sun_elevation_deg", p.shading.sun_elevation_deg},
        {"ambient", p.shading.ambient},
        {"height_scale", p.shading.height_scale},
        {"sea_level", p.shading.sea_level},
        {"water", p.shading.water},
        {"beach_height", p.shading.beach_height},
        {"rock_height", p.shading.rock_height},
        {"snow_height", p.shading.snow_height},
        {"rock_slope_deg", p.shading.rock_slope_deg},
        {"fog_density", p.shading.fog_density}}},
      {"camera",
       {{"yaw_deg", p.camera.yaw_deg},
        {"pitch_deg", p.camera.pitch_deg},
        {"distance", p.camera.distance},
        {"target_height", p.camera.target_height},
        {"fov_deg", p.camera.fov_deg}}},
  };
}

TerrainPreset preset_from_json(const json& document) {
  TerrainPreset preset;
  ObjectReader top(document, "");
  int version = TerrainPreset::format_version;
  top.integer("version", version, 1, TerrainPreset::format_version);
  top.string("name", preset.name);
  read_section(top, "fbm", [&](ObjectReader& r) { read_fbm(r, preset.fbm); });
  read_section(top, "window", [&](ObjectReader& r) { read_window(r, preset.window); });
  top.integer("heightmap_size", preset.heightmap_size, noise::min_heightmap_size, noise::max_heightmap_size);
  top.integer("grid_size", preset.grid_size, min_grid_size, max_grid_size);
  read_section(top, "shading", [&](ObjectReader& r) { read_shading(r, preset.shading); });
  read_section(top, "camera", [&](ObjectReader& r) { read_camera(r, preset.camera); });
  top.finish();
  return preset;
}

TerrainPreset load_preset(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error("cannot open preset '" + path.string() + "'");
  json document;
  try {
    document = json::parse(file);
  } catch (const json::parse_error& error) {
    // nlohmann's message carries "at line L, column C"; keep that, drop its exception prefix.
    std::string message = error.what();
    const auto start = message.find("parse error");
    throw Error("malformed preset '" + path.string() + "': " + (start == std::string::npos ? message : message.substr(start)));
  }
  try {
    return preset_from_json(document);
  } catch (const Error& error) {
    throw Error(path.string() + ": " + error.what());
  }
}

void save_preset(const std::filesystem::path& path, const TerrainPreset& preset) {
  validate(preset);
  write_file_atomically(path, [&](std::ostream& out) { out << to_json(preset).dump(2) << "\n"; });
}

}  // namespace relief
