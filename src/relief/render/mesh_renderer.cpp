#include "relief/render/mesh_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <span>

#include "relief/gl/debug.hpp"
#include "relief/noise/basis.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/terrain_renderer.hpp"
#include "relief/terrain/boulder.hpp"

namespace relief::render {

namespace {
// GL refuses empty buffer storage: an empty mesh (a leafless tree's leaves) gets one unused element.
template <class T>
gl::Buffer mesh_buffer(const std::vector<T>& items) {
  const T none{};
  return items.empty() ? gl::Buffer(sizeof(T), &none) : gl::Buffer(std::span<const T>(items));
}
}  // namespace

GpuMesh::GpuMesh(const Mesh& mesh)
    : vertices_(mesh_buffer(mesh.vertices)),
      indices_(mesh_buffer(mesh.indices)),
      index_count_(static_cast<GLsizei>(mesh.indices.size())) {
  array_.attach_vertices(0, vertices_, sizeof(MeshVertex));
  array_.float_attribute(0, 0, 3, offsetof(MeshVertex, position));
  array_.float_attribute(1, 0, 3, offsetof(MeshVertex, normal));
  array_.float_attribute(2, 0, 2, offsetof(MeshVertex, uv));
  array_.attach_indices(indices_);
}

void GpuMesh::draw_instanced(GLsizei instances) const {
  if (index_count_ == 0 || instances == 0) return;
  array_.bind();
  glDrawElementsInstanced(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr, instances);
}

MeshRenderer::MeshRenderer(const gl::ShaderLibrary& library)
    : programs_(library, {{GL_VERTEX_SHADER, "mesh.vert.glsl"}, {GL_FRAGMENT_SHADER, "mesh.frag.glsl"}}),
      atmosphere_(library) {}

void set_material_uniforms(const gl::Program& program,
                           const std::optional<noise::SolidTextureParams>& material) {
  if (!material) return;
  program.set("u_seed_key", noise::seed_key(material->seed));
  program.set("u_jitter", 1.0f);
  // Worley's distance and result are noise.glsl's defaults (euclidean F1), compiled in.
  program.set("u_material_light", glm::vec3(material->light[0], material->light[1], material->light[2]));
  program.set("u_material_dark", glm::vec3(material->dark[0], material->dark[1], material->dark[2]));
  program.set("u_material_scale", material->scale);
  program.set("u_ring_spacing", material->ring_spacing);
  program.set("u_ring_wobble", material->ring_wobble);
  program.set("u_grain", material->grain);
  program.set("u_vein_frequency", material->vein_frequency);
  program.set("u_turbulence", material->turbulence);
  program.set("u_crystal_size", material->crystal_size);
}

std::string material_defines(const std::optional<noise::SolidTextureParams>& material) {
  return gl::shader_defines({{"RELIEF_MATERIAL", material ? static_cast<int>(material->kind) : -1}});
}

void MeshRenderer::upload(const std::vector<MeshInstance>& instances) {
  const std::size_t bytes = instances.size() * sizeof(MeshInstance);
  if (bytes == 0) return;
  if (!instances_ || instances_->size() < bytes) {
    instances_ = std::make_unique<gl::Buffer>(
        gl::Buffer::dynamic(std::max<std::size_t>(bytes, 64 * sizeof(MeshInstance))));
  }
  instances_->update(0, bytes, instances.data());
}

void MeshRenderer::draw(const GpuMesh& mesh, const MeshSurface& surface,
                        const std::vector<MeshInstance>& instances, const Frame& frame) {
  upload(instances);
  draw(mesh, surface, 0, instances.size(), frame);
}

void MeshRenderer::draw(const GpuMesh& mesh, const MeshSurface& surface, std::size_t first, std::size_t count,
                        const Frame& frame) {
  if (count == 0) return;
  const gl::Program& program =
      programs_.get(material_defines(surface.material) + air_defines(frame.shading) +
                    gl::shader_defines({{"RELIEF_TEXTURED", surface.picture ? 1 : 0},
                                        {"RELIEF_TWO_SIDED", surface.two_sided ? 1 : 0}}));
  // The meshes' own frame block: the light and fog of `frame`, positions relative to the eye.
  FrameDesc desc;
  desc.view_projection = frame.view_projection;
  desc.shading = frame.shading;
  desc.fog_distance = frame.fog_distance;
  desc.eye_height = frame.eye_height;
  frame_block_.set(frame_uniforms(desc));
  if (frame.shading.atmosphere) atmosphere_.prepare(frame_block_.uniforms());
  program.set("u_view_projection", frame.view_projection);
  program.set("u_base_colour", surface.base_colour);
  set_material_uniforms(program, surface.material);
  program.set("u_first_instance", static_cast<int>(first));
  if (surface.picture) surface.picture->bind(3);  // mesh.frag.glsl's u_picture
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, RELIEF_BUFFER_MESH_INSTANCES, instances_->id());
  glEnable(GL_DEPTH_TEST);
  if (surface.two_sided) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
  }
  program.use();
  mesh.draw_instanced(static_cast<GLsizei>(count));
  glEnable(GL_CULL_FACE);
  gl::check_errors("mesh drawing");
}

std::unique_ptr<gl::Texture> render_impostor(MeshRenderer& renderer, const std::vector<MeshPart>& parts,
                                             const glm::vec3& low, const glm::vec3& high, int size,
                                             const ShadingSettings& shading) {
  gl::TextureDesc desc;
  desc.internal_format = GL_RGBA8;
  desc.width = desc.height = size;
  desc.min_filter = desc.mag_filter = GL_LINEAR;
  auto picture = std::make_unique<gl::Texture>(desc);
  gl::Framebuffer framebuffer;
  framebuffer.attach_color(*picture);
  framebuffer.attach_depth_renderbuffer(size, size);
  framebuffer.check_complete();
  gl::FramebufferScope restore;
  framebuffer.bind();
  glViewport(0, 0, size, size);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // The eye in front of the box (+z), looking along -z: positions relative to it.
  const float half = std::max({std::abs(low.x), std::abs(high.x), std::abs(low.z), std::abs(high.z), 1e-3f});
  const glm::vec3 eye(0.0f, 0.0f, high.z + half + 1.0f);
  const glm::mat4 projection =
      glm::ortho(-half, half, low.y - eye.y, high.y - eye.y, 0.01f, 2.0f * (half + 1.0f) + (high.z - low.z));
  MeshRenderer::Frame frame;
  frame.view_projection = projection;  // looking along -z already
  frame.shading = shading;
  frame.shading.fog_density = 0.0f;
  const std::vector<MeshInstance> one = {{glm::vec4(-eye, 1.0f), glm::vec4(0.0f)}};
  for (const MeshPart& part : parts) renderer.draw(GpuMesh(*part.mesh), part.surface, one, frame);
  return picture;
}

namespace {
// One offscreen picture of meshes over a plain sky: `draw` places them relative to the eye.
ImageRgba8 render_mesh_scene(const gl::ShaderLibrary& library, int width, int height, int samples,
                             const glm::vec3& eye, const glm::vec3& look_at, float near_plane,
                             float far_plane, const ShadingSettings& shading,
                             const std::function<void(MeshRenderer&, const MeshRenderer::Frame&)>& draw) {
  const glm::mat4 view = glm::lookAt(glm::vec3(0.0f), look_at - eye, glm::vec3(0.0f, 1.0f, 0.0f));
  const glm::mat4 projection = glm::perspective(
      glm::radians(40.0f), static_cast<float>(width) / static_cast<float>(height), near_plane, far_plane);
  OffscreenTarget target(width, height, samples);
  gl::FramebufferScope restore;
  target.bind();
  glClearColor(0.70f, 0.80f, 0.92f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  MeshRenderer renderer(library);
  MeshRenderer::Frame frame;
  frame.view_projection = projection * view;
  frame.shading = shading;
  frame.shading.fog_density = 0.0f;
  draw(renderer, frame);
  return target.read_pixels();
}
}  // namespace

ImageRgba8 render_material_showcase(const gl::ShaderLibrary& library, const MaterialSettings& materials,
                                    int width, int height, int samples) {
  const glm::vec3 eye(0.0f, 2.0f, 4.6f);
  ShadingSettings light;
  light.sun_azimuth_deg = 150.0f;
  light.sun_elevation_deg = 40.0f;
  return render_mesh_scene(
      library, width, height, samples, eye, {0.0f, 0.35f, 0.0f}, 0.05f, 50.0f, light,
      [&](MeshRenderer& renderer, const MeshRenderer::Frame& frame) {
        auto at = [&](float x, float y, float z, float turn = 0.0f) {
          return std::vector<MeshInstance>{
              {glm::vec4(glm::vec3(x, y, z) - eye, 1.0f), glm::vec4(turn, 0.0f, 0.0f, 0.0f)}};
        };
        MeshSurface floor;
        floor.base_colour = glm::vec3(0.45f, 0.47f, 0.42f);
        renderer.draw(GpuMesh(make_box(6.0f, 0.1f, 4.0f)), floor, at(0.0f, -0.05f, 0.0f), frame);
        const GpuMesh log(make_cylinder(0.32f, 0.9f, 48));
        const GpuMesh rock(terrain::make_boulder(4, 0.42f, 4));
        const noise::SolidTextureParams* kinds[3] = {&materials.wood, &materials.marble, &materials.granite};
        for (int k = 0; k < 3; ++k) {
          MeshSurface surface;
          surface.material = *kinds[k];
          const float x = -1.5f + 1.5f * static_cast<float>(k);
          renderer.draw(log, surface, at(x, 0.0f, -0.55f), frame);
          renderer.draw(rock, surface, at(x, 0.0f, 0.65f, 0.7f * static_cast<float>(k)), frame);
        }
      });
}

ImageRgba8 render_mesh_preview(const gl::ShaderLibrary& library, const std::vector<MeshPart>& parts,
                               int width, int height, float yaw_deg, int samples) {
  glm::vec3 low(1e30f), high(-1e30f);
  for (const MeshPart& part : parts)
    for (const MeshVertex& v : part.mesh->vertices) {
      low = glm::min(low, v.position);
      high = glm::max(high, v.position);
    }
  if (low.x > high.x) low = high = glm::vec3(0.0f);
  const glm::vec3 centre = (low + high) * 0.5f;
  const float radius = std::max(glm::length(high - low) * 0.5f, 1e-3f);
  // Far enough that the bounding sphere fits the 40-degree view, looking slightly down.
  const float distance = radius / std::sin(glm::radians(20.0f)) * 1.05f;
  const float yaw = glm::radians(yaw_deg), pitch = glm::radians(12.0f);
  const glm::vec3 eye = centre + distance * glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                                                      std::cos(yaw) * std::cos(pitch));
  return render_mesh_scene(library, width, height, samples, eye, centre, distance * 0.05f, distance * 4.0f,
                           {}, [&](MeshRenderer& renderer, const MeshRenderer::Frame& frame) {
                             const std::vector<MeshInstance> one = {{glm::vec4(-eye, 1.0f), glm::vec4(0.0f)}};
                             for (const MeshPart& part : parts)
                               renderer.draw(GpuMesh(*part.mesh), part.surface, one, frame);
                           });
}

}  // namespace relief::render
