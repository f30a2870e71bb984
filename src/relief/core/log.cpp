#include "relief/core/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace relief::log {
namespace {
std::atomic<Level> current_level{Level::info};
std::mutex output_mutex;
constexpr const char* level_names[] = {"debug", "info", "warning", "error"};
}  // namespace

void set_level(Level new_level) {
  current_level = new_level;
}
Level level() {
  return current_level;
}

void write(Level message_level, std::string_view message) {
  if (message_level < current_level.load()) return;
  std::lock_guard lock(output_mutex);
  std::fprintf(stderr, "relief: %s: %.*s\n", level_names[static_cast<int>(message_level)],
               static_cast<int>(message.size()), message.data());
}

}  // namespace relief::log
