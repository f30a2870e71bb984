// The drawing programs choose their paths by compile-time defines, not mode uniforms: llvmpipe runs both
// sides of a branch on a uniform and masks one (issue 11). Every combination the renderers can ask for
// compiles, and none of them still holds a uniform that used to pick a path.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "../gl/gl_test_environment.hpp"
#include "relief/gl/program_variants.hpp"

namespace relief {
namespace {

struct Switch {
  const char* define;
  std::vector<int> values;
};

struct DrawingProgram {
  const char* name;
  std::vector<gl::ShaderStage> stages;
  std::string fixed;  // defines every variant has
  std::vector<Switch> switches;
};

// The uniforms that selected a path before the defines replaced them.
const char* const mode_uniforms[] = {"u_wireframe", "u_water",    "u_planet_water", "u_show_levels",
                                     "u_cull",      "u_textured", "u_two_sided",    "u_material"};

// Every combination of the switches' values, as define lines.
std::vector<std::string> combinations(const std::vector<Switch>& switches) {
  std::vector<std::string> result = {""};
  for (const Switch& s : switches) {
    std::vector<std::string> next;
    for (const std::string& prefix : result)
      for (int value : s.values) next.push_back(prefix + gl::shader_defines({{s.define, value}}));
    result = std::move(next);
  }
  return result;
}

TEST_F(GlTest, DrawingProgramsHaveNoModeUniformsInAnyVariant) {
  const std::vector<int> off_on = {0, 1};
  const std::vector<DrawingProgram> programs = {
      {"window terrain, grid",
       {{GL_VERTEX_SHADER, "terrain.vert.glsl"}, {GL_FRAGMENT_SHADER, "terrain.frag.glsl"}},
       "",
       {{"RELIEF_WIREFRAME", off_on}}},
      {"window terrain, tessellated",
       {{GL_VERTEX_SHADER, "terrain_tess.vert.glsl"},
        {GL_TESS_CONTROL_SHADER, "terrain.tesc.glsl"},
        {GL_TESS_EVALUATION_SHADER, "terrain.tese.glsl"},
        {GL_FRAGMENT_SHADER, "terrain.frag.glsl"}},
       "#define RELIEF_TESSELLATED 1\n",
       {{"RELIEF_WIREFRAME", off_on}, {"RELIEF_SHOW_LEVELS", off_on}, {"RELIEF_CULL", off_on}}},
      {"tiled surfaces (endless, planet)",
       {{GL_VERTEX_SHADER, "surface.vert.glsl"},
        {GL_TESS_CONTROL_SHADER, "surface.tesc.glsl"},
        {GL_TESS_EVALUATION_SHADER, "surface.tese.glsl"},
        {GL_FRAGMENT_SHADER, "surface.frag.glsl"}},
       "",
       {{"RELIEF_SURFACE", {0, 1}},
        {"RELIEF_WIREFRAME", off_on},
        {"RELIEF_WATER", off_on},
        {"RELIEF_SHOW_LEVELS", off_on},
        {"RELIEF_CULL", off_on}}},
      {"meshes",
       {{GL_VERTEX_SHADER, "mesh.vert.glsl"}, {GL_FRAGMENT_SHADER, "mesh.frag.glsl"}},
       "",
       {{"RELIEF_TEXTURED", off_on}, {"RELIEF_TWO_SIDED", off_on}, {"RELIEF_MATERIAL", {-1, 0, 1, 2}}}},
  };
  for (const DrawingProgram& drawing : programs) {
    for (const std::string& defines : combinations(drawing.switches)) {
      SCOPED_TRACE(std::string(drawing.name) + ":\n" + defines);
      std::unique_ptr<gl::Program> program;
      ASSERT_NO_THROW(program =
                          std::make_unique<gl::Program>(shaders(), drawing.stages, drawing.fixed + defines));
      for (const char* uniform : mode_uniforms)
        EXPECT_EQ(glGetUniformLocation(program->id(), uniform), -1) << uniform << " still chooses a path";
    }
  }
}

}  // namespace
}  // namespace relief
