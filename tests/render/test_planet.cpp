// The planet from space: a round planet where the projection puts it, space around it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <set>
#include <utility>

#include "../gl/gl_test_environment.hpp"
#include "image_compare.hpp"
#include "relief/render/planet_camera.hpp"
#include "relief/render/planet_terrain.hpp"

using namespace relief;

namespace {
// Pixels inside 90 % of the disk's radius (around the image centre) and beyond 115 % of it, and how
// many of them are lit (some channel above 20) and dark (every channel below 12).
struct DiskCount {
  int inside = 0, inside_lit = 0, outside = 0, outside_dark = 0;
};
DiskCount count_disk(const ImageRgba8& image, double disk) {
  DiskCount c;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double r = std::hypot(x + 0.5 - image.width / 2.0, y + 0.5 - image.height / 2.0);
      const std::uint8_t* p = image.pixel(x, y);
      const int brightest = std::max({int(p[0]), int(p[1]), int(p[2])});
      if (r < 0.9 * disk) {
        ++c.inside;
        c.inside_lit += brightest > 20;
      } else if (r > 1.15 * disk) {
        ++c.outside;
        c.outside_dark += brightest < 12;
      }
    }
  return c;
}
}  // namespace

// Rendered from 2.56 radii with a 50° vertical field of view the planet covers a disk of radius
// tan(asin(R / d)) / tan(25°) * (height / 2) pixels around the image centre. Inside 90 % of that radius
// every pixel shows ground or sea (not black); beyond 115 % (past the atmosphere's glow) every pixel is
// black space. A planet off centre, flattened or missing fails one of the two.
TEST_F(GlTest, PlanetFromOrbitIsRoundAndCentredInSpace) {
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  render::PlanetTerrain planet(shaders(), params, {});
  render::PlanetTerrain::Frame frame;
  frame.eye = glm::dvec3(0.3, 0.9, 2.38) * params.radius;
  frame.camera = render::camera_looking_from(frame.eye, glm::dvec3(0.0), 50.0f);
  planet.update(frame.eye, true);
  EXPECT_GT(planet.drawn_tiles(), 6u);
  const int width = 320, height = 180;
  const ImageRgba8 image = render::render_planet_terrain_image(planet, frame, width, height, 1);
  const double disk = std::tan(std::asin(params.radius / glm::length(frame.eye))) /
                      std::tan(glm::radians(25.0)) * (height / 2.0);
  const auto [inside, inside_lit, outside, outside_dark] = count_disk(image, disk);
  EXPECT_EQ(inside_lit, inside);
  EXPECT_EQ(outside_dark, outside);
}

namespace {
// The eye `altitude` metres above the ground of the default planet at a land point (latitude -30.5°,
// longitude 98.5°, about 420 m high), looking east and a little down.
struct GroundView {
  glm::dvec3 eye, target;
};
GroundView ground_view(const noise::PlanetParams& params, double altitude) {
  const noise::PlanetEvaluator evaluator(params);
  const noise::Direction d = noise::direction_at(glm::radians(-30.5), glm::radians(98.5));
  const glm::dvec3 up(d.x, d.y, d.z);
  const glm::dvec3 east = glm::normalize(glm::dvec3(-up.z, 0.0, up.x));
  GroundView view;
  view.eye = up * (params.radius + double(evaluator.height(d)) + altitude);
  view.target = view.eye + east * 1000.0 - up * 80.0;
  return view;
}

double luminance_spread(const ImageRgba8& image, int first_row, int last_row) {
  double sum = 0.0, squares = 0.0;
  int n = 0;
  for (int y = first_row; y < last_row; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      sum += l;
      squares += l * l;
      ++n;
    }
  const double mean = sum / n;
  return std::sqrt(std::max(squares / n - mean * mean, 0.0));
}
}  // namespace

// Two metres above the ground of an Earth-sized planet the picture shows ground below the horizon and
// sky above it, and moving the eye by a centimetre changes it by a fraction of a grey level: positions
// are computed in double and handed on relative to the eye.
TEST_F(GlTest, PlanetTwoMetresAboveTheGroundShowsStillTerrain) {
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  render::PlanetTerrain terrain(shaders(), params, {});
  const GroundView view = ground_view(params, 2.0);
  terrain.update(view.eye, true);
  render::PlanetTerrain::Frame frame;
  frame.eye = view.eye;
  frame.camera = render::camera_looking_from(view.eye, view.target, 50.0f);
  const ImageRgba8 a = render::render_planet_terrain_image(terrain, frame, 320, 180, 1);
  int ground_rows = 0;  // rows of the lower half that are ground, not sky
  for (int y = 100; y < 180; ++y) {
    const std::uint8_t* p = a.pixel(160, y);
    ground_rows += int(p[2]) < int(p[1]) + 10;  // sky is blue over green; the ground here is not
  }
  const std::uint8_t* sky = a.pixel(160, 5);
  EXPECT_GT(int(sky[2]), int(sky[1]) + 10) << "no blue sky above the horizon";
  EXPECT_EQ(ground_rows, 80) << "sky shows through the ground below the horizon";
  RecordProperty("ground_luminance_spread", std::to_string(luminance_spread(a, 100, 180)));

  const glm::dvec3 east = glm::normalize(view.target - view.eye);
  frame.eye = view.eye + east * 0.01;
  frame.camera = render::camera_looking_from(frame.eye, view.target + east * 0.01, 50.0f);
  const ImageRgba8 b = render::render_planet_terrain_image(terrain, frame, 320, 180, 1);
  long long total = 0;
  for (std::size_t k = 0; k < a.pixels.size(); ++k) total += std::abs(int(a.pixels[k]) - int(b.pixels[k]));
  const double mean = double(total) / double(a.pixels.size());
  RecordProperty("mean_difference_1cm", std::to_string(mean));
  EXPECT_LT(mean, 0.5);
}

namespace {
// Frames over the land point of ground_view from a PlanetCamera.
render::PlanetTerrain::Frame camera_frame(const render::PlanetTerrain& terrain, double altitude,
                                          double pitch_deg, double heading_deg, double latitude_deg = -30.5,
                                          double longitude_deg = 98.5) {
  render::PlanetCamera camera(terrain.planet().radius, [&](const glm::dvec3& direction) {
    return terrain.surface_height(direction, ShadingSettings{});
  });
  camera.place(glm::radians(latitude_deg), glm::radians(longitude_deg), altitude,
               glm::radians(90.0 - pitch_deg));
  camera.turn(glm::radians(heading_deg), 0.0);
  return render::planet_frame(camera, 50.0f);
}

}  // namespace

// Looking down across tiles of several levels with the background off, every pixel is ground or sea:
// the skirts close the steps where tiles of different levels meet. Without skirts the same views show
// holes, so the check can fail.
TEST_F(GlTest, PlanetTilesOfDifferentLevelsLeaveNoHoles) {
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  render::PlanetTerrain terrain(shaders(), params, {});
  int holes_without_skirts = 0;
  for (const auto& [altitude, pitch] :
       {std::pair{10.0, 30.0}, std::pair{200.0, 30.0}, std::pair{3000.0, 60.0}, std::pair{20000.0, 60.0}}) {
    render::PlanetTerrain::Frame frame = camera_frame(terrain, altitude, pitch, 70.0);
    frame.background = false;
    terrain.update(frame.eye, true);
    std::set<int> levels;
    for (const render::TileKey& key : terrain.drawn()) levels.insert(key.level);
    EXPECT_GE(levels.size(), 3u);
    EXPECT_EQ(count_undrawn(render::render_planet_terrain_image(terrain, frame, 640, 360, 1)), 0)
        << "altitude " << altitude;
    frame.skirts = false;
    holes_without_skirts += count_undrawn(render::render_planet_terrain_image(terrain, frame, 640, 360, 1));
  }
  RecordProperty("holes_without_skirts", std::to_string(holes_without_skirts));
  EXPECT_GT(holes_without_skirts, 0);
}

// Frustum and horizon culling drop patches, never pixels: culled and unculled renders are identical,
// near the ground (where the planet's far side is behind the horizon) and from orbit.
TEST_F(GlTest, PlanetCullingKeepsEverythingInView) {
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  render::PlanetTerrain terrain(shaders(), params, {});
  for (const auto& [altitude, pitch] :
       {std::pair{2.0, 5.0}, std::pair{3000.0, -10.0}, std::pair{1.4 * params.radius, 90.0}}) {
    render::PlanetTerrain::Frame frame = camera_frame(terrain, altitude, pitch, 200.0);
    terrain.update(frame.eye, true);
    frame.count_triangles = true;
    const ImageRgba8 culled = render::render_planet_terrain_image(terrain, frame, 240, 135, 1);
    const std::size_t culled_triangles = terrain.last_triangle_count();
    frame.cull = false;
    const ImageRgba8 all = render::render_planet_terrain_image(terrain, frame, 240, 135, 1);
    const std::size_t all_triangles = terrain.last_triangle_count();
    const ImageDifference difference = compare_images(culled, all);
    EXPECT_EQ(difference.max, 0) << "altitude " << altitude;
    // Near the ground most of the planet is out of view or behind the horizon; from orbit little is.
    if (altitude < 1e4) {
      EXPECT_LT(culled_triangles * 2, all_triangles) << "altitude " << altitude;
    } else {
      EXPECT_LE(culled_triangles, all_triangles);
    }
    RecordProperty("culled_fraction_" + std::to_string(int(altitude)),
                   std::to_string(1.0 - double(culled_triangles) / double(all_triangles)));
  }
}

// Over hills in the evening light, 1.5 km up: the ground below the horizon is shaded relief, neither a
// flat colour (along a row its luminance strays by over 4 % of the mean) nor noise (neighbouring pixels
// differ by far less than the spread across the picture, as for a smooth surface; white noise would differ by
// about 1.4 times it).
TEST_F(GlTest, PlanetNearTheGroundShowsShadedReliefNotNoise) {
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  render::PlanetTerrain terrain(shaders(), params, {});
  const render::PlanetTerrain::Frame frame = camera_frame(terrain, 1500.0, 12.0, 70.0, 40.0, 65.0);
  terrain.update(frame.eye, true);
  const ImageRgba8 image = render::render_planet_terrain_image(terrain, frame, 320, 180, 1);
  const int first_row = 62, last_row = 180;  // below the horizon (at about row 55)
  auto luminance = [&](int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
  };
  // Along each row (one distance, so fog and the horizon's gradient do not count): how far the
  // luminance strays from the row's mean, and how far it moves from one pixel to the next.
  double deviation_sum = 0.0, neighbour_sum = 0.0;
  for (int y = first_row; y < last_row; ++y) {
    double sum = 0.0, squares = 0.0, neighbours = 0.0;
    for (int x = 0; x < image.width; ++x) {
      const double l = luminance(x, y);
      sum += l;
      squares += l * l;
      if (x > 0) neighbours += std::abs(l - luminance(x - 1, y));
    }
    const double mean = sum / image.width;
    deviation_sum += std::sqrt(std::max(squares / image.width - mean * mean, 0.0)) / mean;
    neighbour_sum += neighbours / (image.width - 1) / mean;
  }
  const double deviation = deviation_sum / (last_row - first_row);
  const double neighbour = neighbour_sum / (last_row - first_row);
  RecordProperty("relative_deviation_along_rows", std::to_string(deviation));
  RecordProperty("neighbour_over_deviation", std::to_string(neighbour / deviation));
  EXPECT_GT(deviation, 0.04) << "a flat colour";  // 0.052 measured; 0.025 with the smoother hills of before
  EXPECT_LT(neighbour, 0.2 * deviation) << "noise, not a surface";
}
