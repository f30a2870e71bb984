#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>

namespace relief {

// One shared T per seed, made by `make(seed)` the first time it is asked for and kept for the life of
// the process (noise tables: a few hundred KiB a seed, a terrain uses a handful). Thread-safe.
template <class T, class Make>
const T& per_seed(std::uint32_t seed, Make make) {
  static std::mutex mutex;
  static std::map<std::uint32_t, std::unique_ptr<T>> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[seed];
  if (!slot) slot = std::make_unique<T>(make(seed));
  return *slot;
}

}  // namespace relief
