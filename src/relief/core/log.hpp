#pragma once

#include <string_view>

namespace relief::log {

enum class Level { debug = 0, info = 1, warning = 2, error = 3 };

// Messages go to standard error, prefixed with their level; results go to standard output, so that
// `relief sample` output can be piped while messages stay visible.
void set_level(Level level);
Level level();
void write(Level level, std::string_view message);

inline void debug(std::string_view message) {
  write(Level::debug, message);
}
inline void info(std::string_view message) {
  write(Level::info, message);
}
inline void warning(std::string_view message) {
  write(Level::warning, message);
}
inline void error(std::string_view message) {
  write(Level::error, message);
}

}  // namespace relief::log
