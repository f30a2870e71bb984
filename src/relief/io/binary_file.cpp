#include "relief/io/binary_file.hpp"

#include <fstream>
#include <string>
#include <system_error>

#include "relief/core/error.hpp"

namespace relief::io::detail {
namespace fs = std::filesystem;

std::string quoted(const fs::path& path) {
  return "'" + path.string() + "'";
}

std::vector<std::uint8_t> read_whole_file(const fs::path& path, std::string_view what) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw Error(std::string(what) + " " + quoted(path) + " does not exist");
  if (fs::is_directory(status))
    throw Error(std::string(what) + " " + quoted(path) + " is a folder, not a file");

  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw Error("cannot open " + std::string(what) + " " + quoted(path));
  const std::uintmax_t size = fs::file_size(path, error);
  if (error)
    throw Error("cannot read the size of " + std::string(what) + " " + quoted(path) + ": " + error.message());
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  stream.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::uintmax_t>(stream.gcount()) != size) {
    throw Error("reading " + std::string(what) + " " + quoted(path) + " failed");
  }
  return bytes;
}

}  // namespace relief::io::detail
