#include "generator/cli/plot_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace recoverdyn::cli {

namespace {

int index_of(const std::vector<std::string>& columns, const std::string& name) {
  auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::string joint_point(int k) { return k == 0 ? "base" : fmt::format("joint{}", k); }

}  // namespace

StickFigure stick_figure(const std::vector<std::string>& columns, const std::vector<double>& row) {
  // Joints 1..N; parent[k] the joint whose link joint k is mounted on (0: the base).
  int joints = 0;
  while (index_of(columns, fmt::format("joint{}_x", joints + 1)) >= 0) ++joints;
  std::vector<int> parent(static_cast<std::size_t>(joints) + 1, 0);
  auto valid = [&](int c, int low, int high) {
    if (c < 0 || static_cast<std::size_t>(c) >= row.size() || !std::isfinite(row[c])) return -1;
    const long v = std::lround(row[c]);
    return v >= low && v <= high ? static_cast<int>(v) : -1;
  };
  for (int k = 1; k <= joints; ++k) {
    const int p = valid(index_of(columns, fmt::format("joint{}_parent", k)), 0, k - 1);
    parent[k] = p >= 0 ? p : k - 1;
  }
  // Terminal points and the joint whose link holds each: the named end effectors (<ee>_link
  // with <ee>_x), else `ee` on the last link. The first named one is also `ee`: not twice.
  std::vector<std::pair<std::string, int>> terminals;
  const std::string suffix = "_link";
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string& name = columns[c];
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string point = name.substr(0, name.size() - suffix.size());
    const int link = valid(static_cast<int>(c), 1, joints);
    if (link > 0 && index_of(columns, point + "_x") >= 0 && index_of(columns, point + "_y") >= 0)
      terminals.emplace_back(point, link);
  }
  StickFigure figure;
  for (const auto& t : terminals) figure.paths.push_back(t.first);
  if (terminals.empty() && index_of(columns, "ee_x") >= 0) {
    terminals.emplace_back("ee", joints);
    figure.paths.push_back("ee");
  }
  // Bare leaves (links with no child and no end effector) end at their joint.
  std::vector<bool> has_child(static_cast<std::size_t>(joints) + 1, false), holds(has_child);
  for (int k = 1; k <= joints; ++k) has_child[parent[k]] = true;
  for (const auto& t : terminals) holds[t.second] = true;
  for (int k = 1; k <= joints; ++k)
    if (!has_child[k] && !holds[k]) terminals.emplace_back("", k);

  // One polyline per terminal, from the first joint already drawn (or the base) outwards.
  std::set<int> drawn;
  for (const auto& [point, link] : terminals) {
    std::vector<std::string> branch;
    if (!point.empty()) branch.push_back(point);
    int k = link;
    for (; k > 0 && !drawn.count(k); k = parent[k]) {
      branch.push_back(joint_point(k));
      drawn.insert(k);
    }
    branch.push_back(joint_point(k));
    std::reverse(branch.begin(), branch.end());
    figure.branches.push_back(std::move(branch));
  }
  if (figure.branches.empty()) figure.branches.push_back({"base"});
  return figure;
}

std::string path_file(std::size_t k) { return k == 0 ? "path.dat" : fmt::format("path{}.dat", k); }

std::string path_colour(std::size_t k) {
  static const char* const colours[] = {"#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"};
  return colours[k % 6];
}

std::string path_title(const StickFigure& figure, std::size_t k) {
  return figure.paths[k] == "ee" ? "end-effector path" : figure.paths[k] + " path";
}

}  // namespace recoverdyn::cli
