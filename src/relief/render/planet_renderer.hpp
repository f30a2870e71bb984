#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "relief/core/image.hpp"
#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/noise/planet.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/heightmap_generator.hpp"

namespace relief::render {

// The planet seen from space (issue 5, first step): the six cube faces generated on the GPU as height
// maps of 3D noise on the sphere (HeightmapGenerator::generate_planet_face) into a 6-layer array,
// drawn as tessellated patches around the eye (the planet's centre relative to the eye is computed in
// double), shaded with polar ice, ocean and an atmosphere tint, over black space with the atmosphere's
// glow around the limb. Not yet: level of detail near the ground (one fixed face resolution) and
// precision there (positions are centre + direction * radius in float: about 0.5 m at Earth radius).
class PlanetRenderer {
 public:
  explicit PlanetRenderer(const gl::ShaderLibrary& library, int face_size = 513, int patches_per_face = 16);

  void generate(const noise::PlanetParams& planet);

  struct Frame {
    glm::dvec3 eye{0.0, 0.0, 2.0e7};  // metres from the planet's centre
    Camera camera;                    // orientation and lens; its position is ignored
    float aspect = 16.0f / 9.0f;
    ShadingSettings shading;
    bool wireframe = false;
    bool count_triangles = false;  // a query that waits for the GPU
  };
  void draw(const Frame& frame);
  std::size_t last_triangle_count() const { return last_triangle_count_; }
  double radius() const { return radius_; }

 private:
  HeightmapGenerator generator_;
  int face_size_;
  gl::Texture faces_;
  gl::ReloadableProgram program_;
  gl::ReloadableProgram space_program_;
  gl::Buffer patch_vertices_;
  gl::VertexArray patch_array_;
  gl::VertexArray empty_array_;
  int patch_vertex_count_ = 0;
  double radius_ = 0.0;
  std::size_t last_triangle_count_ = 0;
};

// The background of a planet view with `program` = sky.vert + space.frag: black space, the limb's glow,
// the sky inside the atmosphere; drawn at the far plane behind what was drawn before.
void draw_planet_background(const gl::Program& program, const gl::VertexArray& empty_array,
                            const glm::mat4& view_projection, const glm::vec3& centre, double radius,
                            const ShadingSettings& shading);

ImageRgba8 render_planet_image(PlanetRenderer& planet, const PlanetRenderer::Frame& frame, int width,
                               int height, int samples = 4);

// The default terrain of a planet: continents of simplex fBm a few thousand km across, ridged mountain
// ranges masked onto them, below and above a sea level of 0.
noise::LayeredTerrain default_planet_terrain();

}  // namespace relief::render
