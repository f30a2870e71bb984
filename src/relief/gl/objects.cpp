#include "relief/gl/objects.hpp"

#include <string>
#include <utility>

#include "relief/core/error.hpp"

namespace relief::gl {

GLuint BufferKind::create() {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  return id;
}
GLuint VertexArrayKind::create() {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  return id;
}
GLuint FramebufferKind::create() {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  return id;
}
GLuint RenderbufferKind::create() {
  GLuint id = 0;
  glCreateRenderbuffers(1, &id);
  return id;
}

Buffer::Buffer(std::size_t bytes, const void* data) : Buffer(bytes, data, 0) {}

Buffer::Buffer(std::size_t bytes, const void* data, GLbitfield flags) : bytes_(bytes) {
  glNamedBufferStorage(object_.id(), static_cast<GLsizeiptr>(bytes), data, flags);
}

Buffer Buffer::dynamic(std::size_t bytes) {
  return Buffer(bytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
}

void Buffer::update(std::size_t offset, std::size_t bytes, const void* data) {
  if (offset + bytes > bytes_) {
    throw Error("buffer update of " + std::to_string(bytes) + " bytes at " + std::to_string(offset) +
                " overruns its " + std::to_string(bytes_));
  }
  glNamedBufferSubData(object_.id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void Buffer::read_bytes(std::size_t offset, std::size_t bytes, void* out) const {
  glGetNamedBufferSubData(object_.id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), out);
}

void VertexArray::attach_vertices(GLuint binding, const Buffer& buffer, GLsizei stride, GLintptr offset) {
  glVertexArrayVertexBuffer(object_.id(), binding, buffer.id(), offset, stride);
}

void VertexArray::float_attribute(GLuint location, GLuint binding, GLint components, GLuint relative_offset) {
  glEnableVertexArrayAttrib(object_.id(), location);
  glVertexArrayAttribFormat(object_.id(), location, components, GL_FLOAT, GL_FALSE, relative_offset);
  glVertexArrayAttribBinding(object_.id(), location, binding);
}

void VertexArray::attach_indices(const Buffer& buffer) {
  glVertexArrayElementBuffer(object_.id(), buffer.id());
}

Texture::Texture(const TextureDesc& desc) : desc_(desc) {
  if (desc.width <= 0 || desc.height <= 0) {
    throw Error("texture size " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                " must be positive");
  }
  if (desc.layers > 0 && desc.depth > 0) throw Error("a texture is an array or 3D, not both");
  if (desc.depth > 0) {
    glCreateTextures(GL_TEXTURE_3D, 1, &id_);
    glTextureStorage3D(id_, 1, desc.internal_format, desc.width, desc.height, desc.depth);
    glTextureParameteri(id_, GL_TEXTURE_WRAP_R, static_cast<GLint>(desc.wrap));
  } else if (desc.layers > 0) {
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &id_);
    glTextureStorage3D(id_, 1, desc.internal_format, desc.width, desc.height, desc.layers);
  } else {
    glCreateTextures(GL_TEXTURE_2D, 1, &id_);
    glTextureStorage2D(id_, 1, desc.internal_format, desc.width, desc.height);
  }
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(desc.min_filter));
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(desc.mag_filter));
  glTextureParameteri(id_, GL_TEXTURE_WRAP_S, static_cast<GLint>(desc.wrap));
  glTextureParameteri(id_, GL_TEXTURE_WRAP_T, static_cast<GLint>(desc.wrap));
}

Texture::~Texture() {
  if (id_ != 0) glDeleteTextures(1, &id_);
}

Texture::Texture(Texture&& other) noexcept : id_(std::exchange(other.id_, 0)), desc_(other.desc_) {}

Texture& Texture::operator=(Texture&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteTextures(1, &id_);
    id_ = std::exchange(other.id_, 0);
    desc_ = other.desc_;
  }
  return *this;
}

void Texture::upload(GLenum format, GLenum type, const void* pixels) {
  if (desc_.layers > 0 || desc_.depth > 0) throw Error("Texture::upload fills 2D textures only");
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(id_, 0, 0, 0, desc_.width, desc_.height, format, type, pixels);
}

GLenum Texture::internal_format() const {
  GLint format = 0;
  glGetTextureLevelParameteriv(id_, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
  return static_cast<GLenum>(format);
}

FramebufferScope::FramebufferScope() {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer_);
  glGetIntegerv(GL_VIEWPORT, viewport_);
}

FramebufferScope::~FramebufferScope() {
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer_));
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
}

void Framebuffer::attach_color(const Texture& texture, GLenum attachment) {
  glNamedFramebufferTexture(object_.id(), attachment, texture.id(), 0);
}

void Framebuffer::attach_depth_renderbuffer(int width, int height, int samples) {
  Object<RenderbufferKind> depth;
  glNamedRenderbufferStorageMultisample(depth.id(), samples, GL_DEPTH_COMPONENT24, width, height);
  glNamedFramebufferRenderbuffer(object_.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
  renderbuffers_.push_back(std::move(depth));
}

void Framebuffer::check_complete() const {
  const GLenum status = glCheckNamedFramebufferStatus(object_.id(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error("framebuffer is incomplete (status 0x" + std::to_string(status) + ")");
  }
}

GpuTimer::GpuTimer() {
  glCreateQueries(GL_TIME_ELAPSED, 2, queries_);
}
GpuTimer::~GpuTimer() {
  glDeleteQueries(2, queries_);
}

void GpuTimer::begin() {
  // Collect the other query's result first if it is ready; it was issued a frame ago.
  last_ms();
  glBeginQuery(GL_TIME_ELAPSED, queries_[current_]);
}

void GpuTimer::end() {
  glEndQuery(GL_TIME_ELAPSED);
  pending_[current_] = true;
  current_ ^= 1;
}

double GpuTimer::last_ms() {
  for (int k = 0; k < 2; ++k) {
    const int index = current_ ^ k ^ 1;
    if (!pending_[index]) continue;
    GLint available = 0;
    glGetQueryObjectiv(queries_[index], GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) continue;
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(queries_[index], GL_QUERY_RESULT, &nanoseconds);
    pending_[index] = false;
    last_ms_ = static_cast<double>(nanoseconds) * 1e-6;
  }
  return last_ms_;
}

double GpuTimer::wait_ms() {
  const int index = current_ ^ 1;
  if (pending_[index]) {
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(queries_[index], GL_QUERY_RESULT, &nanoseconds);
    pending_[index] = false;
    last_ms_ = static_cast<double>(nanoseconds) * 1e-6;
  }
  return last_ms_;
}

}  // namespace relief::gl

namespace relief::gl {

PrimitiveCounter::PrimitiveCounter() {
  glCreateQueries(GL_PRIMITIVES_GENERATED, 1, &query_);
  glBeginQuery(GL_PRIMITIVES_GENERATED, query_);
}

PrimitiveCounter::~PrimitiveCounter() {
  if (running_) glEndQuery(GL_PRIMITIVES_GENERATED);
  glDeleteQueries(1, &query_);
}

std::size_t PrimitiveCounter::finish() {
  if (running_) {
    glEndQuery(GL_PRIMITIVES_GENERATED);
    running_ = false;
  }
  GLuint64 count = 0;
  glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &count);
  return static_cast<std::size_t>(count);
}

}  // namespace relief::gl
