// The planet from space: a round planet where the projection puts it, space around it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "../gl/gl_test_environment.hpp"
#include "relief/render/planet_renderer.hpp"
#include "relief/render/planet_terrain.hpp"

using namespace relief;

// Rendered from 2.56 radii with a 50° vertical field of view the planet covers a disk of radius
// tan(asin(R / d)) / tan(25°) * (height / 2) pixels around the image centre. Inside 90 % of that radius
// every pixel shows ground or sea (not black); beyond 115 % (past the atmosphere's glow) every pixel is
// black space. A planet off centre, flattened or missing fails one of the two.
TEST_F(GlTest, PlanetFromOrbitIsRoundAndCentredInSpace) {
  render::PlanetRenderer planet(shaders(), 129, 8);
  noise::PlanetParams params;
  params.terrain = render::default_planet_terrain();
  planet.generate(params);
  render::PlanetRenderer::Frame frame;
  frame.eye = glm::dvec3(0.3, 0.9, 2.38) * params.radius;
  frame.camera = render::camera_looking_from(frame.eye, glm::dvec3(0.0), 50.0f);
  const int width = 320, height = 180;
  const ImageRgba8 image = render::render_planet_image(planet, frame, width, height, 1);
  const double distance = glm::length(frame.eye);
  const double disk =
      std::tan(std::asin(params.radius / distance)) / std::tan(glm::radians(25.0)) * (height / 2.0);
  int inside = 0, inside_lit = 0, outside = 0, outside_dark = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double r = std::hypot(x + 0.5 - width / 2.0, y + 0.5 - height / 2.0);
      const std::uint8_t* p = image.pixel(x, y);
      const int brightest = std::max({int(p[0]), int(p[1]), int(p[2])});
      if (r < 0.9 * disk) {
        ++inside;
        inside_lit += brightest > 20;
      } else if (r > 1.15 * disk) {
        ++outside;
        outside_dark += brightest < 12;
      }
    }
  RecordProperty("disk_radius_px", std::to_string(disk));
  EXPECT_GT(inside, 10000);
  EXPECT_GT(outside, 20000);
  EXPECT_EQ(inside_lit, inside) << "dark pixels on the planet's disk";
  EXPECT_EQ(outside_dark, outside) << "lit pixels in space";
}

// The tiled planet (what `relief render --planet` draws) from orbit: the same round, centred disk.
TEST_F(GlTest, TiledPlanetFromOrbitIsRoundAndCentredInSpace) {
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
  int inside = 0, inside_lit = 0, outside = 0, outside_dark = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double r = std::hypot(x + 0.5 - width / 2.0, y + 0.5 - height / 2.0);
      const std::uint8_t* p = image.pixel(x, y);
      const int brightest = std::max({int(p[0]), int(p[1]), int(p[2])});
      if (r < 0.9 * disk) {
        ++inside;
        inside_lit += brightest > 20;
      } else if (r > 1.15 * disk) {
        ++outside;
        outside_dark += brightest < 12;
      }
    }
  EXPECT_EQ(inside_lit, inside);
  EXPECT_EQ(outside_dark, outside);
}
