#pragma once

#include <map>
#include <string>
#include <string_view>

namespace relief::gl {

// Every .glsl file of src/relief/shaders, embedded at build time (cmake/EmbedShadersScript.cmake).
const std::map<std::string, std::string_view>& embedded_shaders();

}  // namespace relief::gl
