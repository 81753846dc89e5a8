// A deterministic sample of the workspace (every angle uniform on the circle, prismatic and
// translation coordinates uniform in [-1, 1]) used ONLY to rank candidate joints to sacrifice
// (paper 1 Sec. III: keep h_ij away from zero); verdicts never come from it.
#pragma once

#include "generator/symbolic/coordinates.hpp"

#include <ginac/ginac.h>

#include <vector>

namespace recoverdyn::analysis {

struct SampleStatistics {
  double min_abs = 0;
  double mean_abs = 0;
};

class WorkspaceSampler {
 public:
  WorkspaceSampler(std::vector<Coordinate> coordinates, int points = 2048, unsigned seed = 1991);
  // |e| over the sample, for each expression (no design symbols left in them).
  std::vector<SampleStatistics> statistics(const std::vector<GiNaC::ex>& expressions) const;
  // |H_ab| over the sample: every entry of the symmetric H from one straight-line program, run
  // once per sample point on the first call and kept (each failure ranks one row of it).
  const SampleStatistics& inertia_entry(const GiNaC::matrix& inertia, unsigned a, unsigned b) const;
  int points() const { return static_cast<int>(samples_.size()); }

 private:
  std::vector<Coordinate> coordinates_;
  std::vector<std::vector<double>> samples_;  // tape inputs per point
  mutable std::vector<SampleStatistics> inertia_statistics_;  // upper triangle, row-major
};

}  // namespace recoverdyn::analysis
