#include "relief/gl/shader.hpp"

#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <utility>

#include "relief/core/error.hpp"
#include "relief/core/log.hpp"
#include "relief/gl/embedded_shaders.hpp"

namespace relief::gl {

ShaderLibrary::ShaderLibrary(std::filesystem::path folder) : folder_(std::move(folder)) {
  if (!std::filesystem::is_directory(*folder_))
    throw Error("shader folder '" + folder_->string() + "' does not exist");
}

std::string ShaderLibrary::read(const std::string& name) const {
  if (folder_) {
    std::ifstream file(*folder_ / name, std::ios::binary);
    if (!file) throw Error("cannot read shader '" + (*folder_ / name).string() + "'");
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
  }
  const auto& shaders = embedded_shaders();
  auto found = shaders.find(name);
  if (found == shaders.end()) throw Error("no embedded shader named '" + name + "'");
  return std::string(found->second);
}

std::optional<std::filesystem::file_time_type> ShaderLibrary::modified(const std::string& name) const {
  if (!folder_) return std::nullopt;
  std::error_code error;
  auto time = std::filesystem::last_write_time(*folder_ / name, error);
  if (error) return std::nullopt;
  return time;
}

namespace {

std::size_t file_index(std::vector<std::string>& files, const std::string& name) {
  for (std::size_t i = 0; i < files.size(); ++i)
    if (files[i] == name) return i;
  files.push_back(name);
  return files.size() - 1;
}

void expand(const ShaderLibrary& library, const std::string& name, std::vector<std::string>& files,
            std::set<std::string>& included, std::string& out, bool top_level, const std::string& defines) {
  static const std::regex include_line(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
  const std::size_t index = file_index(files, name);
  std::istringstream text(library.read(name));
  std::string line;
  int number = 0;
  while (std::getline(text, line)) {
    ++number;
    std::smatch match;
    if (std::regex_match(line, match, include_line)) {
      const std::string child = match[1];
      if (included.insert(child).second) {
        out += "#line 1 " + std::to_string(file_index(files, child)) + "\n";
        expand(library, child, files, included, out, false, defines);
      }
      out += "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
      continue;
    }
    out += line;
    out += '\n';
    if (top_level && number == 1)
      out += defines + (defines.empty() || defines.back() == '\n' ? "" : "\n") + "#line 2 " +
             std::to_string(index) + "\n";
  }
}

}  // namespace

std::string preprocess_shader(const ShaderLibrary& library, const std::string& name,
                              std::vector<std::string>& files, const std::string& defines) {
  std::set<std::string> included{name};
  std::string out;
  expand(library, name, files, included, out, true, defines);
  return out;
}

std::string annotate_shader_log(const std::string& log, const std::vector<std::string>& files) {
  static const std::regex mesa(R"((\d+):(\d+)\((\d+)\))");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*)");
  std::istringstream lines(log);
  std::string line;
  std::string out;
  auto name = [&](const std::string& number) {
    const std::size_t index = std::stoul(number);
    return index < files.size() ? files[index] : "source " + number;
  };
  while (std::getline(lines, line)) {
    std::smatch match;
    if (std::regex_search(line, match, mesa) && match.position(0) == 0) {
      line = name(match[1]) + ":" + match[2].str() + ":" + match[3].str() + match.suffix().str();
    } else if (std::regex_search(line, match, nvidia)) {
      line = name(match[1]) + ":" + match[2].str() + ": " + match.suffix().str();
    }
    out += line + "\n";
  }
  return out;
}

namespace {
// The info log of a shader or program: the same two calls exist for both object kinds.
template <class GetParameter, class GetLog>
std::string info_log(GLuint object, GetParameter get_parameter, GetLog get_log) {
  GLint length = 0;
  get_parameter(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  get_log(object, length, nullptr, log.data());
  return log.c_str();  // without the terminating zero the driver counted
}
}  // namespace

namespace {
std::string stage_name(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER:
      return "vertex";
    case GL_FRAGMENT_SHADER:
      return "fragment";
    case GL_COMPUTE_SHADER:
      return "compute";
    case GL_TESS_CONTROL_SHADER:
      return "tessellation control";
    case GL_TESS_EVALUATION_SHADER:
      return "tessellation evaluation";
    case GL_GEOMETRY_SHADER:
      return "geometry";
    default:
      return "unknown";
  }
}
}  // namespace

Program::Program(const ShaderLibrary& library, const std::vector<ShaderStage>& stages,
                 const std::string& defines) {
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint shader : shaders) glDeleteShader(shader);
  };
  for (const ShaderStage& stage : stages) {
    std::vector<std::string> stage_files;
    const std::string source = preprocess_shader(library, stage.file, stage_files, defines);
    for (const std::string& file : stage_files)
      if (std::find(files_.begin(), files_.end(), file) == files_.end()) files_.push_back(file);
    const GLuint shader = glCreateShader(stage.type);
    shaders.push_back(shader);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      const std::string log = info_log(shader, glGetShaderiv, glGetShaderInfoLog);
      cleanup();
      throw Error("cannot compile " + stage_name(stage.type) + " shader " + stage.file + ":\n" +
                  annotate_shader_log(log, stage_files));
    }
  }
  id_ = glCreateProgram();
  for (GLuint shader : shaders) glAttachShader(id_, shader);
  glLinkProgram(id_);
  cleanup();
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(id_, glGetProgramiv, glGetProgramInfoLog);
    glDeleteProgram(id_);
    std::string names;
    for (const ShaderStage& stage : stages) names += (names.empty() ? "" : ", ") + stage.file;
    throw Error("cannot link program (" + names + "):\n" + log);
  }
}

namespace {
// A deleted program stays alive while it is current and dies when something else is bound; code that
// saves and restores the current program (Dear ImGui's back end does) would then restore a dead id.
void delete_program(GLuint id) {
  if (id == 0) return;
  GLint current = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  if (static_cast<GLuint>(current) == id) glUseProgram(0);
  glDeleteProgram(id);
}
}  // namespace

Program::~Program() {
  delete_program(id_);
}

Program::Program(Program&& other) noexcept
    : id_(std::exchange(other.id_, 0)),
      files_(std::move(other.files_)),
      locations_(std::move(other.locations_)) {}

Program& Program::operator=(Program&& other) noexcept {
  if (this != &other) {
    delete_program(id_);
    id_ = std::exchange(other.id_, 0);
    files_ = std::move(other.files_);
    locations_ = std::move(other.locations_);
  }
  return *this;
}

GLint Program::location(const std::string& name) const {
  auto found = locations_.find(name);
  if (found != locations_.end()) return found->second;
  const GLint location = glGetUniformLocation(id_, name.c_str());
  locations_.emplace(name, location);
  return location;
}

void Program::set(const std::string& name, int value) const {
  glProgramUniform1i(id_, location(name), value);
}
void Program::set(const std::string& name, unsigned value) const {
  glProgramUniform1ui(id_, location(name), value);
}
void Program::set(const std::string& name, float value) const {
  glProgramUniform1f(id_, location(name), value);
}
void Program::set(const std::string& name, const glm::vec2& value) const {
  glProgramUniform2fv(id_, location(name), 1, glm::value_ptr(value));
}
void Program::set(const std::string& name, const glm::ivec2& value) const {
  glProgramUniform2iv(id_, location(name), 1, glm::value_ptr(value));
}
void Program::set(const std::string& name, const glm::vec3& value) const {
  glProgramUniform3fv(id_, location(name), 1, glm::value_ptr(value));
}
void Program::set(const std::string& name, const glm::vec4& value) const {
  glProgramUniform4fv(id_, location(name), 1, glm::value_ptr(value));
}
void Program::set(const std::string& name, const glm::mat4& value) const {
  glProgramUniformMatrix4fv(id_, location(name), 1, GL_FALSE, glm::value_ptr(value));
}

ReloadableProgram::ReloadableProgram(const ShaderLibrary& library, std::vector<ShaderStage> stages,
                                     std::string defines)
    : library_(&library), stages_(std::move(stages)), defines_(std::move(defines)) {
  program_ = std::make_unique<Program>(library, stages_, defines_);
  times_ = current_times();
}

std::map<std::string, std::filesystem::file_time_type> ReloadableProgram::current_times() const {
  std::map<std::string, std::filesystem::file_time_type> times;
  for (const std::string& file : program_->files()) {
    if (auto time = library_->modified(file)) times[file] = *time;
  }
  return times;
}

bool ReloadableProgram::reload_if_changed() {
  if (!library_->on_disk()) return false;
  auto times = current_times();
  if (times == times_) return false;
  // Name the files that changed, not the program's first stage: an edit of the fragment shader says so.
  std::string changed;
  for (const auto& [file, time] : times) {
    const auto before = times_.find(file);
    if (before == times_.end() || before->second != time) changed += (changed.empty() ? "" : ", ") + file;
  }
  times_ = times;
  try {
    auto rebuilt = std::make_unique<Program>(*library_, stages_, defines_);
    program_ = std::move(rebuilt);
    times_ = current_times();
    last_error_.clear();
    log::info("reloaded " + changed);
    return true;
  } catch (const Error& error) {
    last_error_ = error.what();
    log::error(changed + ": " + error.what() + " (keeping the last program that compiled)");
    return false;
  }
}

}  // namespace relief::gl
