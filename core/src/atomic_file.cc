#include "ggk/core/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "ggk/core/error.h"

namespace ggk {
namespace {

namespace fs = std::filesystem;

// Temporary files of the writes in progress, in fixed buffers so that a signal handler can read
// them without allocating. A slot is in use when its first byte is not 0.
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
std::array<std::array<char, kPathBytes>, kSlots> g_temporaries{};
std::array<std::atomic<bool>, kSlots> g_in_use{};

int Register(const std::string& path) {
  if (path.size() >= kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_in_use[i].compare_exchange_strong(expected, true)) {
      std::memcpy(g_temporaries[i].data(), path.c_str(), path.size() + 1);
      return i;
    }
  }
  return -1;  // more than kSlots writes at once: this one is not cleaned on a signal
}

void Unregister(int slot) {
  if (slot < 0) return;
  g_temporaries[slot][0] = '\0';
  g_in_use[slot].store(false);
}

extern "C" void OnSignal(int signal_number) {
  for (int i = 0; i < kSlots; ++i) {
    if (g_in_use[i].load() && g_temporaries[i][0] != '\0') ::unlink(g_temporaries[i].data());
  }
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

// fsync of a file or folder; folders may refuse (some file systems), which is not an error.
void Sync(const std::string& path, bool folder) {
  const int fd = ::open(path.c_str(), folder ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    if (folder) return;
    throw IoError(
        fmt::format("{}: cannot open it to sync it to disk ({})", path, std::strerror(errno)));
  }
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  if (rc != 0 && !folder) {
    throw IoError(fmt::format("{}: cannot sync it to disk ({})", path, std::strerror(saved)));
  }
}

// The PID in "NAME.tmp-PID-N", or 0 when `name` is not such a file (or not of `target` when
// given).
long TemporaryPid(const std::string& name, const std::string& target) {
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return 0;
  if (!target.empty() && name.substr(0, at) != target) return 0;
  const char* begin = name.c_str() + at + 5;
  const char* end = name.c_str() + name.size();
  long pid = 0;
  const auto [next, ec] = std::from_chars(begin, end, pid);
  if (ec != std::errc() || next == end || *next != '-' || pid <= 0) return 0;
  long counter = 0;
  const auto [last, ec2] = std::from_chars(next + 1, end, counter);
  if (ec2 != std::errc() || last != end) return 0;
  return pid;
}

bool Running(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

int RemoveStale(const fs::path& folder, const std::string& target) {
  int removed = 0;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const long pid = TemporaryPid(name, target);
    if (pid == 0 || Running(pid)) continue;
    std::error_code ignored;
    if (fs::remove(it->path(), ignored)) ++removed;
  }
  return removed;
}

}  // namespace

int RemoveStaleTemporaryFiles(const std::string& folder) { return RemoveStale(folder, ""); }

void RemoveTemporaryFilesOnSignal() {
  ::signal(SIGINT, OnSignal);
  ::signal(SIGTERM, OnSignal);
}

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  RemoveStale(folder, target.filename().string());
  const std::string temporary =
      fmt::format("{}.tmp-{}-{}", path, static_cast<long>(::getpid()), counter.fetch_add(1));
  const int slot = Register(temporary);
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
    if (!out) throw IoError(fmt::format("{}: write failed (disk full?)", path));
    Sync(temporary, false);
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
      throw IoError(
          fmt::format("{}: cannot rename {} onto it ({})", path, temporary, std::strerror(errno)));
    }
    Unregister(slot);
    Sync(folder.string(), true);
  } catch (...) {
    std::remove(temporary.c_str());
    Unregister(slot);
    throw;
  }
}

}  // namespace ggk
