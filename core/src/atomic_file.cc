#include "ggk/core/atomic_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "ggk/core/error.h"

namespace ggk {

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  static std::atomic<unsigned> counter{0};
  const std::string temporary =
      fmt::format("{}.tmp-{}-{}", path, static_cast<long>(::getpid()), counter.fetch_add(1));
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw IoError(
          fmt::format("{}: cannot create file ({}); check that the folder exists and is "
                      "writable",
                      path, std::strerror(errno)));
    }
    write(out);
    out.flush();
    if (!out) throw IoError(fmt::format("{}: write failed (disk full?)", path));
    out.close();
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
      throw IoError(
          fmt::format("{}: cannot rename {} onto it ({})", path, temporary, std::strerror(errno)));
    }
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
}

}  // namespace ggk
