// SteadyState: detection of a steady flow: the mass-weighted mean velocity on a grid of cells,
// sampled over windows, and its relative change from one window to the next.
#pragma once
#include <mpi.h>

#include <vector>

#include "sph/core/Particles.hpp"
#include "sph/io/SceneConfig.hpp"

namespace sph {

class SteadyStateDetector {
 public:
  SteadyStateDetector(MPI_Comm comm, const SceneConfig& scene) : comm_(comm), scene_(&scene) {}

  /// The fluid velocity field: the mass-weighted mean velocity V_c on time.steady_state.cells cells
  /// per axis over the domain (3 values per cell; collective).
  std::vector<double> cellVelocityField(const Particles& p) const;
  /// Adds the current field to the window sum (steady_state.sample_every > 0; collective).
  void sample(const Particles& p);
  /// Relative change of the velocity field since the last call, sqrt(sum_c |V_c - V_c,ref|^2 /
  /// sum_c |V_c|^2), V_c the current field or, with sample_every > 0, the mean of the samples of the
  /// window just ended (which then restarts); the reference becomes V_c (collective).
  double change(const Particles& p);

 private:
  MPI_Comm comm_;
  const SceneConfig* scene_;
  std::vector<double> reference_;  ///< the last cell-averaged velocity field, or window mean (3 per cell)
  std::vector<double> windowSum_;  ///< sum of the sampled fields in the current window
  long windowSamples_ = 0;
};

}  // namespace sph
