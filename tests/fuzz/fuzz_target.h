#pragma once
// Shared by the fuzz harnesses: inputs that must be files are written to one temporary file per
// process; FUZZ_CHECK aborts (a finding) when a property of a parsed input does not hold.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ggk::fuzz {

/// Writes `data` to this process's scratch file with `extension` and returns its path.
inline std::string WriteScratch(const std::uint8_t* data, std::size_t size,
                                std::string_view extension) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("ggk_fuzz_" + std::to_string(::getpid()) + std::string(extension)))
                               .string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// A second scratch file (for re-serialised output).
inline std::string ScratchPath(std::string_view name) {
  return (std::filesystem::temp_directory_path() /
          ("ggk_fuzz_" + std::to_string(::getpid()) + "_" + std::string(name)))
      .string();
}

}  // namespace ggk::fuzz

#define FUZZ_CHECK(condition)                                                                      \
  do {                                                                                             \
    if (!(condition)) {                                                                            \
      std::fprintf(stderr, "fuzz property failed: %s at %s:%d\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                                \
    }                                                                                              \
  } while (false)
