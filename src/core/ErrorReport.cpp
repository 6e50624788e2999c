// ErrorReport: prints a CollectiveError once, on rank 0, with what the other ranks know besides.
#include "sph/core/ErrorReport.hpp"

#include <vector>

namespace sph {

void reportCollectiveError(MPI_Comm comm, const char* prefix, const std::string& message, std::FILE* out) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  int length = static_cast<int>(message.size());
  std::vector<int> lengths(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm);
  std::string all;
  if (rank == 0) {
    for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
    all.resize(static_cast<std::size_t>(offsets[ranks - 1] + lengths[ranks - 1]));
  }
  MPI_Gatherv(message.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, comm);
  if (rank != 0) return;
  std::fprintf(out, "sph: %s: %s\n", prefix, message.c_str());
  for (int r = 1; r < ranks; ++r) {
    const std::string theirs = all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r]));
    if (message.find(theirs) == std::string::npos && theirs.find(message) == std::string::npos)
      std::fprintf(out, "sph: rank %d: %s\n", r, theirs.c_str());
  }
  std::fflush(out);
}

}  // namespace sph
