// SteadyState: the cell-averaged velocity field and its change between windows (SteadyState.hpp).
#include "sph/analysis/SteadyState.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

std::vector<double> SteadyStateDetector::cellVelocityField(const Particles& p) const {
  const SceneConfig& scene = *scene_;
  const int n = scene.time.steadyCells, d = scene.dimension;
  const std::size_t cells = static_cast<std::size_t>(n) * (d >= 2 ? n : 1) * (d >= 3 ? n : 1);
  std::vector<double> local(4 * cells, 0.0), field(4 * cells, 0.0);  // sum m v (3), sum m
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    if (p.isBoundary[i]) continue;
    std::size_t cell = 0;
    for (int a = d - 1; a >= 0; --a) {
      const double f = (p.pos[i][a] - scene.domainMin[a]) / (scene.domainMax[a] - scene.domainMin[a]);
      const int c = std::min(std::max(static_cast<int>(std::floor(f * n)), 0), n - 1);
      cell = cell * static_cast<std::size_t>(n) + static_cast<std::size_t>(c);
    }
    for (int a = 0; a < 3; ++a) local[4 * cell + static_cast<std::size_t>(a)] += p.mass[i] * p.vel[i][a];
    local[4 * cell + 3] += p.mass[i];
  }
  MPI_Allreduce(local.data(), field.data(), static_cast<int>(field.size()), MPI_DOUBLE, MPI_SUM, comm_);
  std::vector<double> mean(3 * cells, 0.0);
  for (std::size_t c = 0; c < cells; ++c)
    if (field[4 * c + 3] > 0)
      for (std::size_t a = 0; a < 3; ++a) mean[3 * c + a] = field[4 * c + a] / field[4 * c + 3];
  return mean;
}

void SteadyStateDetector::sample(const Particles& p) {
  const std::vector<double> field = cellVelocityField(p);
  if (windowSum_.empty()) windowSum_.assign(field.size(), 0.0);
  for (std::size_t k = 0; k < field.size(); ++k) windowSum_[k] += field[k];
  ++windowSamples_;
}

double SteadyStateDetector::change(const Particles& p) {
  std::vector<double> mean;
  if (scene_->time.steadySampleEvery > 0) {  // the mean over the window just ended
    mean = windowSum_;
    for (double& value : mean) value /= static_cast<double>(std::max(windowSamples_, 1L));
    windowSum_.assign(mean.size(), 0.0);
    windowSamples_ = 0;
  } else {
    mean = cellVelocityField(p);
  }
  double change = 0.0, size = 0.0;
  const bool first = reference_.empty();
  for (std::size_t k = 0; k < mean.size(); ++k) {
    const double previous = first ? 0.0 : reference_[k];
    change += (mean[k] - previous) * (mean[k] - previous);
    size += mean[k] * mean[k];
  }
  reference_ = mean;
  return size > 0 ? std::sqrt(change / size) : (change > 0 ? 1.0 : 0.0);
}

}  // namespace sph
