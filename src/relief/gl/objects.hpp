#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace relief::gl {

// A move-only owner of one GL object name. `Kind` supplies create() and destroy().
template <class Kind>
class Object {
 public:
  Object() : id_(Kind::create()) {}
  ~Object() {
    if (id_ != 0) Kind::destroy(id_);
  }
  Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Object& operator=(Object&& other) noexcept {
    if (this != &other) {
      if (id_ != 0) Kind::destroy(id_);
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;

  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

struct BufferKind {
  static GLuint create();
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayKind {
  static GLuint create();
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct FramebufferKind {
  static GLuint create();
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferKind {
  static GLuint create();
  static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};

// Immutable storage buffer (glNamedBufferStorage) with its contents given at creation.
class Buffer {
 public:
  Buffer(std::size_t bytes, const void* data);
  // A buffer whose contents update() may rewrite (GL_DYNAMIC_STORAGE_BIT), e.g. per-frame draw lists.
  static Buffer dynamic(std::size_t bytes);
  void update(std::size_t offset, std::size_t bytes, const void* data);
  template <class T>
  explicit Buffer(std::span<const T> items) : Buffer(items.size_bytes(), items.data()) {}

  template <class T>
  std::vector<T> read(std::size_t count) const {
    std::vector<T> items(count);
    read_bytes(0, count * sizeof(T), items.data());
    return items;
  }
  void read_bytes(std::size_t offset, std::size_t bytes, void* out) const;

  GLuint id() const { return object_.id(); }
  std::size_t size() const { return bytes_; }

 private:
  Buffer(std::size_t bytes, const void* data, GLbitfield flags);
  Object<BufferKind> object_;
  std::size_t bytes_ = 0;
};

class VertexArray {
 public:
  VertexArray() = default;
  // Float attribute `location` with `components` floats, read from `buffer` at binding `binding`.
  void attach_vertices(GLuint binding, const Buffer& buffer, GLsizei stride, GLintptr offset = 0);
  void float_attribute(GLuint location, GLuint binding, GLint components, GLuint relative_offset);
  void attach_indices(const Buffer& buffer);
  void bind() const { glBindVertexArray(object_.id()); }
  GLuint id() const { return object_.id(); }

 private:
  Object<VertexArrayKind> object_;
};

struct TextureDesc {
  GLenum internal_format = GL_RGBA8;
  int width = 1;
  int height = 1;
  GLenum min_filter = GL_LINEAR;
  GLenum mag_filter = GL_LINEAR;
  GLenum wrap = GL_CLAMP_TO_EDGE;
  int layers = 0;  // > 0: a 2D array texture of this many layers
  int depth = 0;   // > 0: a 3D texture this deep (layers must be 0)
};

class Texture {
 public:
  explicit Texture(const TextureDesc& desc);
  ~Texture();
  Texture(Texture&& other) noexcept;
  Texture& operator=(Texture&& other) noexcept;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  // Uploads a whole level-0 image of the given client format and type.
  void upload(GLenum format, GLenum type, const void* pixels);
  void bind(GLuint unit) const { glBindTextureUnit(unit, id_); }

  GLuint id() const { return id_; }
  const TextureDesc& desc() const { return desc_; }
  int width() const { return desc_.width; }
  int height() const { return desc_.height; }
  GLenum internal_format() const;  // as the driver reports it, not as requested

 private:
  GLuint id_ = 0;
  TextureDesc desc_;
};

// Saves the framebuffer binding and viewport on construction and puts them back on destruction, so a
// pass into an offscreen target cannot leave the caller drawing into it.
class FramebufferScope {
 public:
  FramebufferScope();
  ~FramebufferScope();
  FramebufferScope(const FramebufferScope&) = delete;
  FramebufferScope& operator=(const FramebufferScope&) = delete;

 private:
  GLint framebuffer_ = 0;
  GLint viewport_[4] = {0, 0, 0, 0};
};

class Framebuffer {
 public:
  Framebuffer() = default;
  void attach_color(const Texture& texture, GLenum attachment = GL_COLOR_ATTACHMENT0);
  void attach_depth_renderbuffer(int width, int height, int samples = 0);
  // Throws relief::Error naming the completeness status if the framebuffer cannot be drawn into.
  void check_complete() const;
  void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, object_.id()); }
  GLuint id() const { return object_.id(); }

 private:
  Object<FramebufferKind> object_;
  std::vector<Object<RenderbufferKind>> renderbuffers_;
};

// GPU time of a span of commands (GL_TIME_ELAPSED). Two queries alternate so that reading the previous
// result never stalls the pipeline.
// Counts the primitives (triangles) the draws between construction and finish() produce: a
// GL_PRIMITIVES_GENERATED query. finish() waits for the GPU.
class PrimitiveCounter {
 public:
  PrimitiveCounter();
  ~PrimitiveCounter();
  PrimitiveCounter(const PrimitiveCounter&) = delete;
  PrimitiveCounter& operator=(const PrimitiveCounter&) = delete;
  std::size_t finish();

 private:
  GLuint query_ = 0;
  bool running_ = true;
};

class GpuTimer {
 public:
  GpuTimer();
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  void begin();
  void end();
  // Milliseconds of the most recent finished span, or a negative value if none finished yet.
  double last_ms();
  // Waits for the span just ended and returns its milliseconds.
  double wait_ms();

 private:
  GLuint queries_[2] = {0, 0};
  int current_ = 0;
  bool pending_[2] = {false, false};
  double last_ms_ = -1.0;
};

}  // namespace relief::gl
