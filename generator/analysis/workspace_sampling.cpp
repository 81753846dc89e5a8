#include "generator/analysis/workspace_sampling.hpp"

#include "generator/analysis/analysis_model.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace recoverdyn::analysis {

WorkspaceSampler::WorkspaceSampler(std::vector<Coordinate> coordinates, int points, unsigned seed)
    : coordinates_(std::move(coordinates)) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), unit(-1, 1);
  for (int p = 0; p < points; ++p) {
    std::vector<double> in;
    for (const auto& c : coordinates_) {
      if (c.trigonometric()) {
        double q = angle(rng);
        in.push_back(std::cos(q));
        in.push_back(std::sin(q));
      } else {
        in.push_back(unit(rng));
      }
      in.push_back(0);  // rate
    }
    samples_.push_back(std::move(in));
  }
}

std::vector<SampleStatistics> WorkspaceSampler::statistics(const std::vector<GiNaC::ex>& expressions) const {
  ExpressionTape tape(coordinate_inputs(coordinates_), expressions);
  std::vector<SampleStatistics> out(expressions.size());
  for (auto& s : out) s.min_abs = std::numeric_limits<double>::infinity();
  for (const auto& in : samples_) {
    std::vector<double> v = tape.evaluate(in);
    for (std::size_t k = 0; k < v.size(); ++k) {
      out[k].min_abs = std::min(out[k].min_abs, std::abs(v[k]));
      out[k].mean_abs += std::abs(v[k]) / static_cast<double>(samples_.size());
    }
  }
  return out;
}

const SampleStatistics& WorkspaceSampler::inertia_entry(const GiNaC::matrix& inertia, unsigned a, unsigned b) const {
  const unsigned n = inertia.rows();
  if (inertia_statistics_.empty()) {
    std::vector<GiNaC::ex> entries;
    for (unsigned r = 0; r < n; ++r)
      for (unsigned c = r; c < n; ++c) entries.push_back(inertia(r, c));
    inertia_statistics_ = statistics(entries);
  }
  const unsigned r = std::min(a, b), c = std::max(a, b);
  return inertia_statistics_.at(r * n - r * (r - 1) / 2 + (c - r));
}

}  // namespace recoverdyn::analysis
