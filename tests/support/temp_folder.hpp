#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "relief/core/error.hpp"

// A fresh, empty folder for one test under the system temporary folder, named after the test (ctest
// runs tests in parallel processes), removed with everything in it when the object goes.
class TempFolder {
 public:
  explicit TempFolder(std::string_view prefix = "relief-test") {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(prefix) + "-" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter++) + "-" + (info ? info->name() : "global");
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised test names contain slashes
    path = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempFolder() {
    if (std::getenv("RELIEF_KEEP_TEMP")) return;
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  // Names of the entries directly inside, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> result;
    for (const auto& entry : std::filesystem::directory_iterator(path)) {
      result.push_back(entry.path().filename().string());
    }
    std::sort(result.begin(), result.end());
    return result;
  }

  std::filesystem::path path;
};

// The message of the relief::Error that `action` throws, or a marker when it throws none.
template <class F>
std::string error_message(F&& action) {
  try {
    action();
  } catch (const relief::Error& error) {
    return error.what();
  }
  return "<no relief::Error thrown>";
}
