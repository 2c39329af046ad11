#pragma once
// MPI for ggk experiment and ggk reproduce (docs/distributed.md): how this process was launched,
// and the MPI library's lifetime in it. Built without MPI, LaunchedAsRanks still detects a
// launcher and MpiSession refuses to start.

#include <string>

namespace ggk::cli {

/// The number of processes a launcher started this one among: mpirun / mpiexec (Open MPI,
/// MPICH) or srun with an MPI plugin set OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE; 0 when
/// none did (a plain run). \throws InvalidArgument when srun started several tasks without an
/// MPI plugin (each would run every trial), naming the fix.
int LaunchedAsRanks();

/// True when this ggk was built with MPI.
bool BuiltWithMpi();

/// MPI_Init_thread (MPI_THREAD_SERIALIZED) on construction, MPI_Finalize on destruction. One per
/// process.
class MpiSession {
 public:
  /// \throws InvalidArgument when ggk was built without MPI, or the library cannot give
  ///   MPI_THREAD_SERIALIZED.
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// "rank R of N: ", the prefix of this process's messages when N > 1.
  std::string Prefix() const;
  /// Ends every rank of the job with `status` (MPI_Abort); for a rank that cannot finish
  /// normally because another one is gone.
  [[noreturn]] void Abort(int status);

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace ggk::cli
