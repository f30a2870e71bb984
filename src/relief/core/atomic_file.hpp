#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <vector>

namespace relief {

// Writes files so that a failure leaves nothing behind: each file is written to a temporary next to its
// destination, and all of them are renamed into place only after every one was written successfully.
// Throws relief::Error naming the path when the folder is missing or a write fails.
class AtomicFileSet {
 public:
  using Writer = std::function<void(std::ostream&)>;

  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();  // removes temporaries that were never committed

  // Writes to a temporary at once; the destination is untouched until commit().
  void add(const std::filesystem::path& destination, const Writer& writer);
  void commit();

 private:
  struct Pending {
    std::filesystem::path temporary;
    std::filesystem::path destination;
  };
  std::vector<Pending> pending_;
};

// Checks that the folder of `path` exists and is a folder; throws relief::Error naming it otherwise.
void require_output_folder(const std::filesystem::path& path);

void write_file_atomically(const std::filesystem::path& destination, const AtomicFileSet::Writer& writer);

}  // namespace relief
