// The stick figure `recoverdyn plot` draws from a simulation CSV's columns: the links follow
// the robot's parent array (Featherstone's lambda), one polyline per branch starting at its
// parent's joint, ending at the end effector on its last link. A serial chain is the one
// polyline base -> joint1 -> ... -> jointN -> ee. The tree's structure comes from the
// simulator's constant columns joint<k>_parent (0: the base) and <ee>_link (1-based joints);
// without them the CSV is a serial chain with its single end effector `ee`.
#pragma once

#include <string>
#include <vector>

namespace recoverdyn::cli {

struct StickFigure {
  // Point names P (columns P_x, P_y): base, joint<k>, ee or a named end effector.
  std::vector<std::vector<std::string>> branches;
  // The points whose paths are drawn: the named end effectors, or `ee` without them.
  std::vector<std::string> paths;
};

// `columns` the CSV header, `row` any data row (the structure columns are constant).
StickFigure stick_figure(const std::vector<std::string>& columns, const std::vector<double>& row);

// Path k's data file, colour and legend: `ee` as ever (path.dat, 'end-effector path'), named
// end effectors by name.
std::string path_file(std::size_t k);
std::string path_colour(std::size_t k);
std::string path_title(const StickFigure& figure, std::size_t k);

}  // namespace recoverdyn::cli
