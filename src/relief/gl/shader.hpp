#pragma once

#include <epoxy/gl.h>

#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace relief::gl {

// Where shader text comes from: the copies embedded in the binary, or a folder on disk (`relief view
// --shader-dir`), read anew each time so that edits can be picked up while running.
class ShaderLibrary {
 public:
  ShaderLibrary() = default;
  explicit ShaderLibrary(std::filesystem::path folder);

  std::string read(const std::string& name) const;
  // Modification time of a file on disk; nullopt for embedded shaders.
  std::optional<std::filesystem::file_time_type> modified(const std::string& name) const;
  bool on_disk() const { return folder_.has_value(); }

 private:
  std::optional<std::filesystem::path> folder_;
};

// Resolves `#include "file.glsl"` (each file once) and inserts #line directives whose source numbers
// index `files`, so compiler messages can be mapped back to file and line.
// `defines` (lines such as "#define RELIEF_OCTAVES 8") go right after the #version line.
std::string preprocess_shader(const ShaderLibrary& library, const std::string& name,
                              std::vector<std::string>& files, const std::string& defines = "");

// Rewrites "0:12(5): error" (Mesa) and "0(12) : error" (NVIDIA) prefixes to "file.glsl:12: error".
std::string annotate_shader_log(const std::string& log, const std::vector<std::string>& files);

struct ShaderStage {
  GLenum type;
  std::string file;
};

class Program {
 public:
  // Compiles and links; throws relief::Error with the annotated compiler log on failure.
  Program(const ShaderLibrary& library, const std::vector<ShaderStage>& stages,
          const std::string& defines = "");
  ~Program();
  Program(Program&& other) noexcept;
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const { glUseProgram(id_); }
  GLuint id() const { return id_; }
  // Every file the program was built from, includes too.
  const std::vector<std::string>& files() const { return files_; }

  GLint location(const std::string& name) const;
  void set(const std::string& name, int value) const;
  void set(const std::string& name, unsigned value) const;
  void set(const std::string& name, float value) const;
  void set(const std::string& name, const glm::vec2& value) const;
  void set(const std::string& name, const glm::ivec2& value) const;
  void set(const std::string& name, const glm::vec3& value) const;
  void set(const std::string& name, const glm::vec4& value) const;
  void set(const std::string& name, const glm::mat4& value) const;

 private:
  GLuint id_ = 0;
  std::vector<std::string> files_;
  mutable std::map<std::string, GLint, std::less<>> locations_;
};

// A program that rebuilds itself when one of its files changes on disk and keeps the last program that
// compiled when a new version does not.
class ReloadableProgram {
 public:
  ReloadableProgram(const ShaderLibrary& library, std::vector<ShaderStage> stages, std::string defines = "");

  // Returns true when a new program was built. On a compile error logs it, keeps the old program and
  // remembers the error until the files change again.
  bool reload_if_changed();
  const Program& program() const { return *program_; }
  const std::string& last_error() const { return last_error_; }

 private:
  std::map<std::string, std::filesystem::file_time_type> current_times() const;

  const ShaderLibrary* library_;
  std::vector<ShaderStage> stages_;
  std::string defines_;
  std::unique_ptr<Program> program_;
  std::map<std::string, std::filesystem::file_time_type> times_;
  std::string last_error_;
};

}  // namespace relief::gl
