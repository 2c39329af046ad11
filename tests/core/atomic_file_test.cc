#include "ggk/core/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>

#include "ggk/core/error.h"
#include "testing/cli_runner.h"
#include "testing/test_support.h"

namespace ggk {
namespace {

int TemporaryFiles(const std::string& folder) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    count += entry.path().filename().string().find(".tmp-") != std::string::npos;
  return count;
}

TEST(WriteFileAtomically, ReplacesTheFileWhole) {
  testing::TemporaryFolder folder;
  const std::string path = folder.File("a.txt");
  WriteFileAtomically(path, [](std::ostream& o) { o << "first"; });
  WriteFileAtomically(path, [](std::ostream& o) { o << "second"; });
  EXPECT_EQ(testing::ReadAll(path), "second");
  EXPECT_EQ(TemporaryFiles(folder.File("")), 0);
}

TEST(WriteFileAtomically, AFailingWriterLeavesTheOldFile) {
  testing::TemporaryFolder folder;
  const std::string path = folder.File("a.txt");
  WriteFileAtomically(path, [](std::ostream& o) { o << "kept"; });
  EXPECT_THROW(WriteFileAtomically(path,
                                   [](std::ostream& o) {
                                     o << "half";
                                     throw InvalidArgument("stop");
                                   }),
               InvalidArgument);
  EXPECT_EQ(testing::ReadAll(path), "kept");
  EXPECT_EQ(TemporaryFiles(folder.File("")), 0);
  EXPECT_THROW(WriteFileAtomically(folder.File("no/such/folder/x"), [](std::ostream&) {}), IoError);
}

TEST(WriteFileAtomically, StaleTemporaryFilesOfDeadProcessesAreRemoved) {
  testing::TemporaryFolder folder;
  const std::string path = folder.File("a.txt");
  // PID 999999999 cannot run (Linux PIDs stay below 2^22); our own PID runs.
  std::ofstream(path + ".tmp-999999999-3") << "stale";
  const std::string live = path + ".tmp-" + std::to_string(::getpid()) + "-999";
  std::ofstream(live) << "in progress";
  std::ofstream(folder.File("other.txt.tmp-999999999-0")) << "stale, another file";
  std::ofstream(folder.File("unrelated.tmp-x")) << "not ours";
  WriteFileAtomically(path, [](std::ostream& o) { o << "new"; });
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp-999999999-3"));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(folder.File("other.txt.tmp-999999999-0")));
  EXPECT_EQ(RemoveStaleTemporaryFiles(folder.File("")), 1);
  EXPECT_FALSE(std::filesystem::exists(folder.File("other.txt.tmp-999999999-0")));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(folder.File("unrelated.tmp-x")));
}

// In a folder that several machines share (MPI ranks), a machine removes its own dead processes'
// temporaries (PATH.tmp-HOST-PID-N with HOST its name, letters, digits and dots) and never
// another machine's, whose PIDs it cannot check.
TEST(WriteFileAtomically, TemporaryFilesOfOtherMachinesAreKept) {
  testing::TemporaryFolder folder;
  const std::string path = folder.File("a.txt");
  char name[256] = {0};
  ASSERT_EQ(::gethostname(name, sizeof(name) - 1), 0);
  std::string host;
  for (const char* c = name; *c != '\0' && host.size() < 64; ++c) {
    if (std::isalnum(static_cast<unsigned char>(*c)) || *c == '.') host += *c;
  }
  if (host.empty()) host = "host";
  const std::string mine = path + ".tmp-" + host + "-999999999-1";
  const std::string theirs = path + ".tmp-" + host + "x.other-999999999-2";
  const std::string live = path + ".tmp-" + host + "-" + std::to_string(::getpid()) + "-7";
  std::ofstream(mine) << "stale, this machine";
  std::ofstream(theirs) << "another machine's write";
  std::ofstream(live) << "in progress here";
  WriteFileAtomically(path, [](std::ostream& o) { o << "new"; });
  EXPECT_FALSE(std::filesystem::exists(mine));
  EXPECT_TRUE(std::filesystem::exists(theirs));
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_EQ(RemoveStaleTemporaryFiles(folder.File("")), 0);
  EXPECT_TRUE(std::filesystem::exists(theirs));
  EXPECT_EQ(testing::ReadAll(path), "new");
}

// A process interrupted by SIGINT in the middle of a write leaves neither the file nor its
// temporary file, and still dies of the signal.
TEST(WriteFileAtomically, InterruptedWriteRemovesItsTemporaryFile) {
  testing::TemporaryFolder folder;
  const std::string path = folder.File("big.csv");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RemoveTemporaryFilesOnSignal();
    WriteFileAtomically(path, [](std::ostream& o) {
      o << "partial\n";
      o.flush();
      ::raise(SIGINT);
      o << "never\n";
    });
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(TemporaryFiles(folder.File("")), 0);
}

}  // namespace
}  // namespace ggk
