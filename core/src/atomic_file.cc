#include "ggk/core/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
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

// The line OnSignal writes to stderr, set before the work starts (SetSignalMessage).
constexpr std::size_t kMessageBytes = 1024;
std::array<char, kMessageBytes> g_message{};
std::atomic<std::size_t> g_message_size{0};

extern "C" void OnSignal(int signal_number) {
  for (int i = 0; i < kSlots; ++i) {
    if (g_in_use[i].load() && g_temporaries[i][0] != '\0') ::unlink(g_temporaries[i].data());
  }
  if (const std::size_t size = g_message_size.load(); size > 0) {
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, g_message.data(), size);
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

// This machine's name as it appears in temporary files: letters, digits and dots only, so that
// processes of several machines sharing a folder (MPI ranks, docs/distributed.md) can tell their
// own temporaries from the others'.
const std::string& HostTag() {
  static const std::string tag = [] {
    char name[256] = {0};
    if (::gethostname(name, sizeof(name) - 1) != 0) return std::string("host");
    std::string t;
    for (const char* c = name; *c != '\0' && t.size() < 64; ++c) {
      if (std::isalnum(static_cast<unsigned char>(*c)) || *c == '.') t += *c;
    }
    return t.empty() ? std::string("host") : t;
  }();
  return tag;
}

// The PID in "NAME.tmp-HOST-PID-N" written on this machine (or in the older "NAME.tmp-PID-N"),
// or 0 when `name` is not such a file, is another machine's, or is not of `target` when given.
long TemporaryPid(const std::string& name, const std::string& target) {
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return 0;
  if (!target.empty() && name.substr(0, at) != target) return 0;
  const std::string rest = name.substr(at + 5);
  const std::size_t last = rest.rfind('-');
  if (last == std::string::npos || last == 0) return 0;
  const std::size_t before = rest.rfind('-', last - 1);
  const std::string host = before == std::string::npos ? "" : rest.substr(0, before);
  const std::string pid_text = before == std::string::npos
                                   ? rest.substr(0, last)
                                   : rest.substr(before + 1, last - before - 1);
  const std::string counter_text = rest.substr(last + 1);
  if (before != std::string::npos && host != HostTag()) return 0;
  long pid = 0;
  const auto [end1, ec1] = std::from_chars(pid_text.data(), pid_text.data() + pid_text.size(), pid);
  if (ec1 != std::errc() || end1 != pid_text.data() + pid_text.size() || pid <= 0) return 0;
  long counter = 0;
  const auto [end2, ec2] =
      std::from_chars(counter_text.data(), counter_text.data() + counter_text.size(), counter);
  if (ec2 != std::errc() || end2 != counter_text.data() + counter_text.size() ||
      counter_text.empty()) {
    return 0;
  }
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

void SetSignalMessage(std::string_view line) {
  g_message_size.store(0);
  if (line.empty()) return;
  const std::size_t size = std::min(line.size(), kMessageBytes - 1);
  std::memcpy(g_message.data(), line.data(), size);
  g_message[size] = '\n';
  g_message_size.store(size + 1);
}

void RemoveTemporaryFilesOnSignal() {
  ::signal(SIGINT, OnSignal);
  ::signal(SIGTERM, OnSignal);
}

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  RemoveStale(folder, target.filename().string());
  const std::string temporary = fmt::format("{}.tmp-{}-{}-{}", path, HostTag(),
                                            static_cast<long>(::getpid()), counter.fetch_add(1));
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
