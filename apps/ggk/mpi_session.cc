#include "mpi_session.h"

#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "ggk/core/error.h"

#if GGK_HAVE_MPI
#include <mpi.h>
#endif

namespace ggk::cli {
namespace {

// An environment variable as a positive count, 0 when unset or not a number.
int Count(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return 0;
  char* end = nullptr;
  const long n = std::strtol(value, &end, 10);
  if (*end != '\0' || n < 0 || n > 1 << 24) return 0;
  return static_cast<int>(n);
}

}  // namespace

int LaunchedAsRanks() {
  if (const int n = Count("OMPI_COMM_WORLD_SIZE")) return n;
  if (const int n = Count("PMI_SIZE")) return n;
  if (std::getenv("PMIX_RANK") != nullptr) return std::max(1, Count("PMIX_SIZE"));
  if (Count("SLURM_STEP_NUM_TASKS") > 1) {
    throw InvalidArgument(fmt::format(
        "srun started {} tasks without an MPI plugin, so each would run every trial; launch "
        "with 'srun --mpi=pmix' (or mpirun inside the allocation), see docs/distributed.md",
        Count("SLURM_STEP_NUM_TASKS")));
  }
  return 0;
}

std::string MpiSession::Prefix() const {
  return size_ > 1 ? fmt::format("rank {} of {}: ", rank_, size_) : std::string();
}

#if GGK_HAVE_MPI

bool BuiltWithMpi() { return true; }

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw InvalidArgument(
        "the MPI library gives no MPI_THREAD_SERIALIZED support, which ggk's threads need; "
        "run with --jobs 1 per rank under an MPI built with threads");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::Abort(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

#else

bool BuiltWithMpi() { return false; }

MpiSession::MpiSession() {
  throw InvalidArgument(
      "this ggk was built without MPI, so its ranks cannot share the trials (each would run "
      "all of them); install libopenmpi-dev (scripts/bootstrap) and build again, or run "
      "without mpirun");
}

MpiSession::~MpiSession() = default;

void MpiSession::Abort(int status) { std::_Exit(status); }

#endif

}  // namespace ggk::cli
