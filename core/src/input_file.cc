#include "ggk/core/input_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "ggk/core/error.h"

namespace ggk {

std::uintmax_t CheckInputFile(const std::string& path, std::string_view what) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status))
    throw ParseError(path, 0, 0, fmt::format("cannot open {} (does it exist?)", what));
  if (fs::is_directory(status))
    throw ParseError(path, 0, 0, fmt::format("is a folder, not a {}", what));
  std::ifstream probe(path, std::ios::binary);
  if (!probe) {
    throw ParseError(path, 0, 0,
                     fmt::format("cannot open {} for reading ({})", what, std::strerror(errno)));
  }
  if (!fs::is_regular_file(status)) return 0;
  const std::uintmax_t size = fs::file_size(path, error);
  return error ? 0 : size;
}

}  // namespace ggk
