// recoverdyn plot run.csv [-o PREFIX]: figures of a simulation CSV with gnuplot, PNG and SVG:
//   PREFIX_time.*    time histories like paper 1 Figs. 4 and 6: joint angles and the
//                    spacecraft attitude (deg), and the joint torques
//   PREFIX_motion.*  the inertial motion like Figs. 5 and 7: stick figures of spacecraft and arm
//                    at intervals and the end-effector path (spatial runs: x-y projection)
// Columns are found by name (see `recoverdyn simulate`), so any robot's run can be plotted.
#include "generator/cli/cli_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace recoverdyn::cli {

namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::string csv;
  std::string prefix;
  int figures = 8;  // stick figures drawn along the run
};

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int index(const std::string& name) const {
    auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  }
};

Table read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot open '" + path + "'");
  Table t;
  std::string line;
  if (!std::getline(in, line)) throw UsageError(path + ": empty file (no CSV header)");
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) t.columns.push_back(cell);
  if (t.index("t") != 0) throw UsageError(path + ":1: the first column must be t (a `recoverdyn simulate` CSV)");
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      try {
        row.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw UsageError(fmt::format("{}:{}: '{}' is not a number", path, line_number, cell));
      }
    }
    if (row.size() != t.columns.size())
      throw UsageError(fmt::format("{}:{}: {} values for {} columns", path, line_number, row.size(), t.columns.size()));
    t.rows.push_back(std::move(row));
  }
  if (t.rows.empty()) throw UsageError(path + ": no data rows");
  return t;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Coordinates are the columns X with an X_dot column (plus theta0 when present).
std::vector<std::string> coordinates(const Table& t) {
  std::vector<std::string> out;
  for (const auto& c : t.columns)
    if (c != "t" && t.index(c + "_dot") >= 0) out.push_back(c);
  return out;
}

int run_plot(const PlotOptions& o) {
  const Table t = read_csv(o.csv);
  const std::string prefix = o.prefix.empty() ? (fs::path(o.csv).parent_path() / fs::path(o.csv).stem()).string() : o.prefix;
  const std::string title = fs::path(o.csv).stem().string();
  const fs::path work = fs::temp_directory_path() / fmt::format("recoverdyn-plot-{}", static_cast<long>(::getpid()));
  fs::create_directories(work);

  // Time histories (angles in degrees: the papers' coordinates are revolute; a prismatic one
  // would show in m * 57.3, labelled by name).
  const auto coords = coordinates(t);
  std::vector<std::string> torques;
  for (const auto& c : t.columns)
    if (c.rfind("tau_", 0) == 0) torques.push_back(c);
  {
    std::ofstream data(work / "time.dat");
    for (const auto& row : t.rows) {
      for (std::size_t c = 0; c < row.size(); ++c) data << (c ? " " : "") << fmt::format("{:.10g}", row[c]);
      data << "\n";
    }
  }
  // Motion: stick figures base CM -> joint 1 -> ... -> end effector, the spacecraft as a square
  // of half-side |joint 1 - base CM| turned by theta0 (planar), and the end-effector path.
  std::vector<std::string> chain{"base"};
  for (int k = 1; t.index(fmt::format("joint{}_x", k)) >= 0; ++k) chain.push_back(fmt::format("joint{}", k));
  chain.push_back("ee");
  const bool have_positions = t.index("ee_x") >= 0 && t.index("base_x") >= 0;
  const bool spatial = t.index("ee_z") >= 0;
  const int theta = t.index("theta0");
  if (have_positions) {
    std::ofstream sticks(work / "sticks.dat"), path(work / "path.dat"), bodies(work / "base.dat");
    const std::size_t n = t.rows.size();
    const int figures = std::max(2, o.figures);
    for (int f = 0; f < figures; ++f) {
      const auto& row = t.rows[static_cast<std::size_t>(std::llround(static_cast<double>(f) * static_cast<double>(n - 1) / (figures - 1)))];
      for (const auto& p : chain) sticks << row[t.index(p + "_x")] << " " << row[t.index(p + "_y")] << "\n";
      sticks << "\n";
      if (theta >= 0 && chain.size() > 2) {
        const double bx = row[t.index("base_x")], by = row[t.index("base_y")];
        const double half = std::hypot(row[t.index("joint1_x")] - bx, row[t.index("joint1_y")] - by);
        const double c = std::cos(row[theta]), s = std::sin(row[theta]);
        const double corners[5][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {1, 1}};
        for (const auto& k : corners)
          bodies << bx + half * (c * k[0] - s * k[1]) << " " << by + half * (s * k[0] + c * k[1]) << "\n";
        bodies << "\n";
      }
    }
    for (const auto& row : t.rows) path << row[t.index("ee_x")] << " " << row[t.index("ee_y")] << "\n";
  }

  std::string script;
  for (const auto& [terminal, ext] : {std::pair<std::string, std::string>{"pngcairo size 1000,800", "png"}, {"svg size 1000,800", "svg"}}) {
    script += fmt::format("set terminal {} noenhanced\nset output {}\n", terminal, quote((work / ("time." + ext)).string()));
    script += "set multiplot layout 2,1\nset grid\nset key outside right\n";
    script += fmt::format("set title {}\nset xlabel 't (s)'\nset ylabel 'angle (deg)'\nplot ", quote(title + ": joint angles and spacecraft attitude"));
    for (std::size_t k = 0; k < coords.size(); ++k)
      script += fmt::format("{}{} using 1:(${}*180/pi) with lines lw 2 title {}", k ? ", " : "", quote((work / "time.dat").string()),
                            t.index(coords[k]) + 1, quote(coords[k]));
    script += "\n";
    script += "set title 'joint torques'\nset ylabel 'torque (N m)'\nplot ";
    for (std::size_t k = 0; k < torques.size(); ++k)
      script += fmt::format("{}{} using 1:{} with lines lw 2 title {}", k ? ", " : "", quote((work / "time.dat").string()),
                            t.index(torques[k]) + 1, quote(torques[k]));
    script += "\nunset multiplot\nunset output\n";
    if (have_positions) {
      script += fmt::format("set terminal {} noenhanced\nset output {}\n", terminal, quote((work / ("motion." + ext)).string()));
      script += fmt::format("set title {}\nset size ratio -1\nset grid\nset key outside right\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nplot ",
                            quote(title + (spatial ? ": inertial motion (x-y projection)" : ": inertial motion")));
      script += fmt::format("{} with lines lw 1 lc rgb '#1f77b4' title 'end-effector path', ", quote((work / "path.dat").string()));
      script += fmt::format("{} with linespoints lw 2 pt 7 ps 0.6 lc rgb '#444444' title 'arm at intervals'", quote((work / "sticks.dat").string()));
      if (theta >= 0) script += fmt::format(", {} with lines lw 1 lc rgb '#d62728' title 'spacecraft'", quote((work / "base.dat").string()));
      script += "\nset size noratio\nunset output\n";
    }
  }
  {
    std::ofstream(work / "plot.gp") << script;
  }
  const std::string command = "gnuplot " + quote((work / "plot.gp").string()) + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    fs::remove_all(work);
    throw std::runtime_error("gnuplot failed (is it installed? scripts/install-deps.sh installs it)");
  }
  std::vector<std::string> written;
  for (const std::string figure : {"time", "motion"})
    for (const std::string ext : {"png", "svg"}) {
      const fs::path from = work / (figure + "." + ext);
      if (!fs::exists(from)) continue;
      const std::string to = prefix + "_" + figure + "." + ext;
      fs::copy_file(from, to + ".tmp", fs::copy_options::overwrite_existing);
      fs::rename(to + ".tmp", to);  // no half-written figure
      written.push_back(to);
    }
  fs::remove_all(work);
  for (const auto& w : written) std::cout << "wrote " << w << "\n";
  return 0;
}

}  // namespace

void register_plot(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand("plot", "Plot a simulation CSV with gnuplot (PNG and SVG)");
  cmd->add_option("csv", o->csv, "CSV written by `recoverdyn simulate`")->required();
  cmd->add_option("-o,--prefix", o->prefix, "output prefix (default: the CSV path without .csv)");
  cmd->add_option("--figures", o->figures, "stick figures along the run (default 8)");
  cmd->callback([o, &run] { run = [o] { return run_plot(*o); }; });
}

}  // namespace recoverdyn::cli
