// ErrorReport: prints a CollectiveError once, on rank 0, with what the other ranks know besides.
#pragma once
#include <mpi.h>

#include <cstdio>
#include <string>

namespace sph {

/// Collective over comm; every rank passes its message of the same error. Rank 0 writes
/// "sph: PREFIX: MESSAGE" to `out`, then, for every other rank whose message differs from rank 0's
/// (neither is part of the other), "sph: rank N: THEIR MESSAGE": a cause known to one rank only (the
/// others saying "see rank N") is never lost.
void reportCollectiveError(MPI_Comm comm, const char* prefix, const std::string& message, std::FILE* out);

}  // namespace sph
