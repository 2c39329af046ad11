// ggk experiment under mpirun (docs/distributed.md): the tables of any number of ranks and threads
// equal one process's in every column but the timings, a run cut short by a dead rank resumes
// with another number of ranks, and failures reach the user once, naming their rank.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/test_support.h"
#include "testing/trial_files.h"

namespace ggk {
namespace {

using testing::CommandResult;
using testing::Ggk;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ReadAll;
using testing::Shell;
using testing::TemporaryFolder;
using testing::WithoutTimings;

// Trials long enough (a few tenths of a second) that faults land while others still run.
std::string Config(const TemporaryFolder& folder, int trials, int length = 150) {
  return folder.Write(
      "mpi.json",
      "{\"name\": \"mpi\", \"domain\": \"maze:" + ggk::testing::SourceDir() +
          "/data/mazes/sutton.txt\", \"walks\": 20, \"length\": " + std::to_string(length) +
          ", \"trials\": " + std::to_string(trials) +
          ", \"seed\": 5, \"policy_errors\": true, \"methods\": ["
          "{\"name\": \"GGK\", \"basis\": \"ggk\", \"extension\": \"shift\", \"centers\": "
          "\"goals-uniform\", \"sigma\": [2, 5], \"kernels\": [10, 30]},"
          "{\"name\": \"OGK\", \"basis\": \"ogk\", \"extension\": \"copy\", \"centers\": "
          "\"goals-uniform\", \"sigma\": [5], \"kernels\": [20]},"
          "{\"name\": \"GLE\", \"basis\": \"gle\", \"kernels\": [20]}]}");
}

// mpirun as CI runs it: as root when root, more ranks than cores allowed.
CommandResult Mpirun(int ranks, const std::string& arguments, const std::string& env = "") {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return Shell(ggk::testing::MpiExec() + " --oversubscribe -np " + std::to_string(ranks) + " " +
               env + " " + ggk::testing::GgkBinary() + " " + arguments);
}

// summary.csv without the columns that hold times (NAME_ms_mean).
std::string SummaryWithoutTimings(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  std::vector<bool> timing;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    for (std::size_t i = 0; std::getline(fields, field, ','); ++i) {
      if (timing.size() <= i) {
        timing.push_back(field.size() > 8 && field.substr(field.size() - 8) == "_ms_mean");
      }
      if (!timing[i]) out += field + ",";
    }
    out += "\n";
  }
  return out;
}

struct Tables {
  std::string trials, summary, errors;
};

Tables Read(const std::string& folder) {
  return {WithoutTimings(ReadAll(folder + "/trials.csv")),
          SummaryWithoutTimings(ReadAll(folder + "/summary.csv")),
          ReadAll(folder + "/policy_errors.csv")};
}

void ExpectSameTables(const Tables& a, const Tables& b) {
  ASSERT_FALSE(a.trials.empty());
  EXPECT_EQ(a.trials, b.trials);
  EXPECT_EQ(a.summary, b.summary);
  EXPECT_EQ(a.errors, b.errors);
}

int Occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Mpi, AnyNumberOfRanksAndThreadsWritesTheTablesOfOneProcess) {
  TemporaryFolder folder;
  const std::string config = Config(folder, 6);
  const CommandResult alone = Ggk("experiment " + config + " --out " + folder.File("alone"));
  ASSERT_EQ(alone.status, 0) << alone.err;
  const Tables reference = Read(folder.File("alone"));
  for (const auto& [ranks, jobs] :
       std::vector<std::pair<int, int>>{{1, 1}, {2, 1}, {2, 2}, {3, 1}}) {
    SCOPED_TRACE(::testing::Message() << ranks << " ranks, --jobs " << jobs);
    const std::string out = folder.File("np" + std::to_string(ranks) + "j" + std::to_string(jobs));
    const CommandResult r =
        Mpirun(ranks, "experiment " + config + " --out " + out + " --jobs " + std::to_string(jobs));
    ASSERT_EQ(r.status, 0) << r.err;
    ExpectSameTables(reference, Read(out));
    // Rank 0 alone prints the table; with several ranks it reports the queue's cost.
    EXPECT_EQ(Occurrences(r.out, "results in"), 1);
    if (ranks > 1) {
      EXPECT_THAT(r.err, HasSubstr(std::to_string(ranks) + " ranks ran"));
    }
  }
}

TEST(Mpi, ARunCutShortByADeadRankResumesWithAnotherNumberOfRanks) {
  TemporaryFolder folder;
  // The Figure 8-9 methods (about half a second per trial), so that the other ranks are still busy
  // when mpirun ends the job.
  const std::string config = folder.Write(
      "heavy.json", "{\"name\": \"heavy\", \"domain\": \"maze:" + testing::MazePath("sutton") +
                        "\", \"walks\": 20, \"length\": 300, \"trials\": 12, \"seed\": 1, "
                        "\"policy_errors\": true, \"methods\": ["
                        "{\"name\": \"GGK\", \"basis\": \"ggk\", \"extension\": \"shift\", "
                        "\"sigma\": [1, 5, 9], \"kernels\": [5, 10, 15, 20, 25, 30, 35, 40]},"
                        "{\"name\": \"OGK\", \"basis\": \"ogk\", \"extension\": \"copy\", "
                        "\"sigma\": [1, 5, 9], \"kernels\": [5, 10, 15, 20, 25, 30, 35, 40]}]}");
  const CommandResult alone =
      Ggk("experiment " + config + " --jobs 2 --out " + folder.File("alone"));
  ASSERT_EQ(alone.status, 0) << alone.err;
  const std::string out = folder.File("cut");
  // Rank 1 dies (exits without a word) after its first trial: mpirun ends the job.
  const CommandResult cut =
      Mpirun(3, "experiment " + config + " --out " + out, "-x GGK_MPI_FAULT=1:1:exit");
  EXPECT_NE(cut.status, 0);
  // Issue 31, item 12: ggk printed nothing; now rank 0 says how to go on (mpirun names the rank).
  // Rank 0 says it from its SIGTERM handler, which only runs if mpirun's SIGKILL (one second
  // later) has not come first: under a loaded machine it can (CI, 2026-12-21: rank 0 printed
  // nothing, mpirun's notice named process 1). Then mpirun's notice is what the user gets; the
  // deterministic path of the message is ARanksErrorReachesTheUserOnceWithItsRank's.
  const bool ggk_said =
      cut.err.find("rerun the same command (with any number of ranks)") != std::string::npos;
  const bool mpirun_said = cut.err.find("exited with non-zero status") != std::string::npos &&
                           cut.err.find(",1]") != std::string::npos;
  EXPECT_TRUE(ggk_said || mpirun_said) << cut.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/summary.csv"));
  int kept = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out + "/trials"))
    kept += entry.path().filename().string().rfind("trial_", 0) == 0;
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, 12);
  const CommandResult resumed = Mpirun(2, "experiment " + config + " --out " + out);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  ExpectSameTables(Read(folder.File("alone")), Read(out));
  // And once more on one process: every trial is kept.
  const CommandResult again = Ggk("experiment " + config + " --out " + out);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_THAT(again.err, Not(HasSubstr("done (")));
  ExpectSameTables(Read(folder.File("alone")), Read(out));
  // A resume under MPI that runs nothing says so.
  const CommandResult nothing = Mpirun(2, "experiment " + config + " --out " + out);
  ASSERT_EQ(nothing.status, 0) << nothing.err;
  EXPECT_THAT(nothing.err, HasSubstr("heavy: nothing to run: all 12 trials were complete already"));
}

TEST(Mpi, ARanksErrorReachesTheUserOnceWithItsRank) {
  TemporaryFolder folder;
  const std::string config = Config(folder, 6);
  const std::string out = folder.File("failed");
  const CommandResult r =
      Mpirun(2, "experiment " + config + " --out " + out, "-x GGK_MPI_FAULT=1:1:throw");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(Occurrences(r.err, "a fault injected by GGK_MPI_FAULT"), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rank 1 of 2: trial "));
  EXPECT_THAT(r.err, HasSubstr("rerun the same command"));
  EXPECT_FALSE(std::filesystem::exists(out + "/summary.csv"));
}

TEST(Mpi, ASilentRankIsTimedOutInsteadOfAwaitedForEver) {
  TemporaryFolder folder;
  const std::string config = Config(folder, 6);
  // Rank 1 stops (SIGSTOP: alive but silent) after its first trial; rank 0 gives up after 2 s
  // and ends the job.
  const CommandResult r =
      Mpirun(2, "experiment " + config + " --out " + folder.File("stopped") + " --rank-timeout 2",
             "-x GGK_MPI_FAULT=1:1:stop");
  EXPECT_EQ(r.status, 3);
  EXPECT_THAT(r.err, HasSubstr("rank 1 of 2 sent nothing for 2 s"));
}

TEST(Mpi, AConfigErrorIsPrintedOnceNotOncePerRank) {
  TemporaryFolder folder;
  const std::string config = folder.Write("bad.json", "{\"name\": \"bad\", \"trials\": -1}");
  const CommandResult r = Mpirun(3, "experiment " + config + " --out " + folder.File("bad"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(Occurrences(r.err, "ggk: "), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("bad.json"));
}

// srun without an MPI plugin starts plain processes that would each run every trial.
TEST(Mpi, SrunWithoutAnMpiPluginIsRefused) {
  TemporaryFolder folder;
  const CommandResult r =
      Shell("env SLURM_STEP_NUM_TASKS=4 " + ggk::testing::GgkBinary() + " experiment " +
            Config(folder, 2) + " --out " + folder.File("srun"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("srun --mpi=pmix"));
  EXPECT_FALSE(std::filesystem::exists(folder.File("srun")));
}

// The Slurm scripts of docs/distributed.md, run with a stand-in for srun (mpirun with
// SLURM_NTASKS ranks), since CI has no Slurm: the job script's command line works and writes the
// tables of one process; the job array's task i runs the i-th config.
TEST(Mpi, TheSlurmExamplesRun) {
  TemporaryFolder folder;
  const std::string config = Config(folder, 4);
  const CommandResult alone = Ggk("experiment " + config + " --out " + folder.File("alone"));
  ASSERT_EQ(alone.status, 0) << alone.err;
  std::filesystem::create_directories(folder.File("bin"));
  const std::string srun =
      folder.Write("bin/srun",
                   "#!/bin/sh\n[ \"$1\" = --mpi=pmix ] || { echo \"srun stand-in: no --mpi=pmix\" "
                   ">&2; exit 2; }\nshift\nexec " +
                       ggk::testing::MpiExec() + " --oversubscribe -np \"$SLURM_NTASKS\" \"$@\"\n");
  std::filesystem::permissions(srun, std::filesystem::perms::owner_all);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const CommandResult job =
      Shell("env PATH=" + folder.File("bin") + ":$PATH GGK=" + ggk::testing::GgkBinary() +
            " SLURM_NTASKS=2 SLURM_CPUS_PER_TASK=1 bash " +
            testing::SourcePath("docs/examples/slurm/experiment.sbatch") + " " + config + " " +
            folder.File("job"));
  ASSERT_EQ(job.status, 0) << job.err;
  ExpectSameTables(Read(folder.File("alone")), Read(folder.File("job")));

  std::filesystem::create_directories(folder.File("data/experiments"));
  std::filesystem::copy_file(config, folder.File("data/experiments/a.json"));
  std::filesystem::copy_file(config, folder.File("data/experiments/b.json"));
  const CommandResult task =
      Shell("env GGK=" + ggk::testing::GgkBinary() + " DATA=" + folder.File("data") +
            " OUT=" + folder.File("sweep") + " SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=2 bash " +
            testing::SourcePath("docs/examples/slurm/sweep.sbatch"));
  ASSERT_EQ(task.status, 0) << task.err;
  EXPECT_TRUE(std::filesystem::exists(folder.File("sweep/b/summary.csv")));
  EXPECT_FALSE(std::filesystem::exists(folder.File("sweep/a")));
  ExpectSameTables(Read(folder.File("alone")), Read(folder.File("sweep/b")));
}

TEST(Mpi, ReproduceRunsUnderMpirunToo) {
  TemporaryFolder folder;
  const CommandResult alone = Ggk("reproduce fig1-4 --quick --data " + ggk::testing::SourceDir() +
                                  "/data --out " + folder.File("alone"));
  ASSERT_EQ(alone.status, 0) << alone.err;
  const CommandResult r = Mpirun(2, "reproduce fig1-4 --quick --data " + ggk::testing::SourceDir() +
                                        "/data --out " + folder.File("mpi"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(WithoutTimings(ReadAll(folder.File("alone/fig1-4-quick/trials.csv"))),
            WithoutTimings(ReadAll(folder.File("mpi/fig1-4-quick/trials.csv"))));
}

}  // namespace
}  // namespace ggk
