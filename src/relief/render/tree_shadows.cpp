#include "relief/render/tree_shadows.hpp"

#include "relief/gl/program_variants.hpp"
#include "relief/render/gpu_layout.hpp"

namespace relief::render {

std::string tree_shadow_defines(const TreeShadows* shadows) {
  return gl::shader_defines({{"RELIEF_TREE_SHADOWS", shadows && shadows->depth ? 1 : 0}});
}

void set_tree_shadows(const gl::Program& program, const TreeShadows* shadows) {
  if (!shadows || !shadows->depth) return;
  shadows->depth->bind(RELIEF_UNIT_TREE_SHADOWS);
  program.set("u_tree_shadow_matrix", shadows->matrix);
}

namespace {
gl::TextureDesc depth_desc(int size) {
  gl::TextureDesc desc;
  desc.internal_format = GL_DEPTH_COMPONENT32F;
  desc.width = size;
  desc.height = size;
  return desc;
}
}  // namespace

TreeShadowMap::TreeShadowMap(int size) : size_(size), depth_(depth_desc(size)) {
  // Compared in the shader (sampler2DShadow), filtered over 2 x 2 texels by the sampler; outside, lit.
  glTextureParameteri(depth_.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTextureParameteri(depth_.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glNamedFramebufferTexture(framebuffer_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
  glNamedFramebufferDrawBuffer(framebuffer_.id(), GL_NONE);
  glNamedFramebufferReadBuffer(framebuffer_.id(), GL_NONE);
  framebuffer_.check_complete();
}

void TreeShadowMap::begin() const {
  framebuffer_.bind();
  glViewport(0, 0, size_, size_);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
}

}  // namespace relief::render
