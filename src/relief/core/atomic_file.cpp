#include "relief/core/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>
#include <system_error>

#include "relief/core/error.hpp"

namespace relief {
namespace fs = std::filesystem;

namespace {
fs::path temporary_for(const fs::path& destination) {
  static std::atomic<unsigned> counter{0};
  std::string name = destination.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                     std::to_string(counter.fetch_add(1));
  return destination.parent_path() / name;
}
}  // namespace

void require_output_folder(const fs::path& path) {
  fs::path folder = path.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code error;
  if (!fs::exists(folder, error)) throw Error("output folder '" + folder.string() + "' does not exist");
  if (!fs::is_directory(folder, error)) throw Error("'" + folder.string() + "' is not a folder");
  if (fs::is_directory(path, error)) throw Error("output path '" + path.string() + "' is a folder");
}

AtomicFileSet::~AtomicFileSet() {
  std::error_code ignored;
  for (const Pending& file : pending_) fs::remove(file.temporary, ignored);
}

void AtomicFileSet::add(const fs::path& destination, const Writer& writer) {
  require_output_folder(destination);
  Pending file{temporary_for(destination), destination};
  pending_.push_back(file);
  std::ofstream stream(file.temporary, std::ios::binary | std::ios::trunc);
  if (!stream) throw Error("cannot create '" + file.temporary.string() + "'");
  writer(stream);
  stream.flush();
  if (!stream) throw Error("writing '" + destination.string() + "' failed");
}

void AtomicFileSet::commit() {
  for (const Pending& file : pending_) {
    std::error_code error;
    fs::rename(file.temporary, file.destination, error);
    if (error)
      throw Error("cannot move '" + file.temporary.string() + "' to '" + file.destination.string() +
                  "': " + error.message());
  }
  pending_.clear();
}

void write_file_atomically(const fs::path& destination, const AtomicFileSet::Writer& writer) {
  AtomicFileSet files;
  files.add(destination, writer);
  files.commit();
}

}  // namespace relief
