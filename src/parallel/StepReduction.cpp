// StepReduction: the user operation that combines two ranks' StepTotals, and the one Allreduce.
#include "sph/parallel/StepReduction.hpp"

#include <algorithm>
#include <cstring>

namespace sph {
namespace {

/// inout = in (+) inout, element by element. For a non-commutative operation MPI passes the lower
/// ranks' partial result as `in` (MPI 4.0, section 6.9.5), so the sums run in rank order.
void combine(void* inRaw, void* inoutRaw, int* len, MPI_Datatype*) {
  const auto* in = static_cast<const StepTotals*>(inRaw);
  auto* inout = static_cast<StepTotals*>(inoutRaw);
  for (int k = 0; k < *len; ++k) {
    const StepTotals& a = in[k];
    StepTotals& b = inout[k];
    if (a.dt < b.dt || (a.dt == b.dt && a.rank < b.rank)) {
      b.dt = a.dt;
      b.rank = a.rank;
      std::memcpy(b.limit, a.limit, sizeof b.limit);
    }
    for (int f = 0; f < StepTotals::kFlags; ++f) b.flags[f] = std::max(a.flags[f], b.flags[f]);
    b.hMax = std::max(a.hMax, b.hMax);
    b.hMinNegated = std::max(a.hMinNegated, b.hMinNegated);
    b.maxSpeed2 = std::max(a.maxSpeed2, b.maxSpeed2);
    b.maxDriftSpeed = std::max(a.maxDriftSpeed, b.maxDriftSpeed);
    b.maxAcceleration = std::max(a.maxAcceleration, b.maxAcceleration);
    b.kineticEnergy = a.kineticEnergy + b.kineticEnergy;
    b.workMax = std::max(a.workMax, b.workMax);
    b.workSum = a.workSum + b.workSum;
    for (int c = 0; c < 3; ++c) b.census[c] = a.census[c] + b.census[c];
  }
}

}  // namespace

StepTotals reduceStepTotals(const StepTotals& local, MPI_Comm comm) {
  // One element of sizeof(StepTotals) bytes: the library never splits an element between calls
  // of the operation (it may split a run of MPI_BYTEs).
  MPI_Datatype type;
  MPI_Type_contiguous(static_cast<int>(sizeof(StepTotals)), MPI_BYTE, &type);
  MPI_Type_commit(&type);
  MPI_Op op;
  MPI_Op_create(combine, 0, &op);
  StepTotals global;
  MPI_Allreduce(&local, &global, 1, type, op, comm);
  MPI_Op_free(&op);
  MPI_Type_free(&type);
  return global;
}

}  // namespace sph
