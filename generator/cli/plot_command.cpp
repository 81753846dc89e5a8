// recoverdyn plot run.csv [-o PREFIX]: figures of a simulation CSV with gnuplot, PNG and SVG:
//   PREFIX_time.*    time histories like paper 1 Figs. 4 and 6: joint angles and the
//                    spacecraft attitude (deg), and the joint torques
//   PREFIX_motion.*  the inertial motion like Figs. 5 and 7: stick figures of spacecraft and arm
//                    at intervals and the end-effector path (spatial runs: x-y projection)
//   PREFIX_animation.gif / .svg   with --animation N: the motion as an animation of N frames
//                    (paper 2 Fig. 16): arm, spacecraft, the end-effector path travelled so far
//                    and the desired path where the CSV has ee_x_des / ee_y_des. The GIF comes
//                    from gnuplot's animated gif terminal; the SVG animates the same frames with
//                    SVG's own <animate> elements (discrete key frames), so a browser plays it
//                    from the HTML index without a plug-in.
// Columns are found by name (see `recoverdyn simulate`), so any robot's run can be plotted.
#include "generator/cli/cli_common.hpp"
#include "generator/cli/plot_figure.hpp"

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
  int animation_frames = 0;  // 0: no animation
  double animation_seconds = 10;  // playing time of the whole animation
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

using Polyline = std::vector<std::pair<double, double>>;

// One animation frame: a polyline per branch of the stick figure (a serial chain: base CM ->
// joints -> end effector), the spacecraft outline (planar runs with theta0) and the index of the
// last CSV row shown.
struct MotionFrame {
  std::vector<Polyline> arms;
  Polyline base;
  std::size_t row = 0;
};

std::vector<std::pair<double, double>> spacecraft_outline(const Table& t, const std::vector<double>& row) {
  const int theta = t.index("theta0");
  if (theta < 0 || t.index("joint1_x") < 0) return {};
  const double bx = row[t.index("base_x")], by = row[t.index("base_y")];
  // A square of half-side |joint 1 - base CM| turned by theta0.
  const double half = std::hypot(row[t.index("joint1_x")] - bx, row[t.index("joint1_y")] - by);
  const double c = std::cos(row[theta]), s = std::sin(row[theta]);
  const double corners[5][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {1, 1}};
  std::vector<std::pair<double, double>> out;
  for (const auto& k : corners) out.emplace_back(bx + half * (c * k[0] - s * k[1]), by + half * (s * k[0] + c * k[1]));
  return out;
}

std::vector<MotionFrame> motion_frames(const Table& t, const StickFigure& figure, int count) {
  std::vector<MotionFrame> frames;
  const std::size_t n = t.rows.size();
  count = std::max(2, count);
  for (int f = 0; f < count; ++f) {
    MotionFrame frame;
    frame.row = static_cast<std::size_t>(std::llround(static_cast<double>(f) * static_cast<double>(n - 1) / (count - 1)));
    const auto& row = t.rows[frame.row];
    for (const auto& branch : figure.branches) {
      frame.arms.emplace_back();
      for (const auto& p : branch) frame.arms.back().emplace_back(row[t.index(p + "_x")], row[t.index(p + "_y")]);
    }
    frame.base = spacecraft_outline(t, row);
    frames.push_back(std::move(frame));
  }
  return frames;
}

// Bounding box of everything the animation draws, with a 5 % margin, so that the axes stay put.
struct Box {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  void add(double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  void pad() {
    const double m = 0.05 * std::max({x1 - x0, y1 - y0, 1e-3});
    x0 -= m, x1 += m, y0 -= m, y1 += m;
  }
};

std::string svg_points(const std::vector<std::pair<double, double>>& pts, const Box& b, double scale) {
  std::string out;
  for (const auto& [x, y] : pts) out += fmt::format("{}{:.2f},{:.2f}", out.empty() ? "" : " ", (x - b.x0) * scale, (b.y1 - y) * scale);
  return out;
}

// The animated SVG: one polyline per drawn object whose `points` attribute steps through the
// frames (calcMode discrete), the travelled end-effector path growing with them.
std::string animated_svg(const Table& t, const StickFigure& figure, const std::vector<MotionFrame>& frames,
                         const Box& box, double seconds, const std::string& title) {
  const double width = 800, scale = width / (box.x1 - box.x0), height = (box.y1 - box.y0) * scale;
  const int dx = t.index("ee_x_des"), dy = t.index("ee_y_des");
  const int time = t.index("t");
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\">\n"
      "<title>{}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      width, height + 30, width, height + 30, title);
  auto animate = [&](const std::string& element, const std::string& style, const std::vector<std::string>& values) {
    std::string keys, joined;
    for (std::size_t k = 0; k < values.size(); ++k) {
      joined += (k ? ";" : "") + values[k];
      keys += fmt::format("{}{:.4f}", k ? ";" : "", static_cast<double>(k) / static_cast<double>(values.size()));
    }
    svg += fmt::format("<{} {} points=\"{}\"><animate attributeName=\"points\" dur=\"{:.3f}s\" repeatCount=\"indefinite\" "
                       "calcMode=\"discrete\" keyTimes=\"{}\" values=\"{}\"/></{}>\n",
                       element, style, values.front(), seconds, keys, joined, element);
  };
  if (dx >= 0 && dy >= 0) {
    std::vector<std::pair<double, double>> desired;
    const std::size_t stride = std::max<std::size_t>(1, t.rows.size() / 1000);
    for (std::size_t r = 0; r < t.rows.size(); r += stride) desired.emplace_back(t.rows[r][dx], t.rows[r][dy]);
    desired.emplace_back(t.rows.back()[dx], t.rows.back()[dy]);
    svg += fmt::format("<polyline fill=\"none\" stroke=\"#999999\" stroke-dasharray=\"6 4\" stroke-width=\"1\" points=\"{}\"/>\n",
                       svg_points(desired, box, scale));
  }
  std::vector<std::vector<std::string>> path_values(figure.paths.size()), arm_values(figure.branches.size());
  std::vector<std::string> base_values;
  for (const auto& f : frames) {
    for (std::size_t k = 0; k < figure.paths.size(); ++k) {
      const int ex = t.index(figure.paths[k] + "_x"), ey = t.index(figure.paths[k] + "_y");
      Polyline travelled;
      const std::size_t stride = std::max<std::size_t>(1, f.row / 400);  // at most ~400 points per frame
      for (std::size_t r = 0; r <= f.row; r += stride) travelled.emplace_back(t.rows[r][ex], t.rows[r][ey]);
      travelled.emplace_back(t.rows[f.row][ex], t.rows[f.row][ey]);
      path_values[k].push_back(svg_points(travelled, box, scale));
    }
    for (std::size_t b = 0; b < f.arms.size(); ++b) arm_values[b].push_back(svg_points(f.arms[b], box, scale));
    if (!f.base.empty()) base_values.push_back(svg_points(f.base, box, scale));
  }
  for (const auto& values : path_values) animate("polyline", "fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\"", values);
  if (!base_values.empty()) animate("polyline", "fill=\"#f4cccc\" stroke=\"#d62728\" stroke-width=\"2\"", base_values);
  for (const auto& values : arm_values)
    animate("polyline", "fill=\"none\" stroke=\"#444444\" stroke-width=\"4\" stroke-linejoin=\"round\"", values);
  // The clock: one <text> per frame, each visible during its own key-time interval.
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const double begin = seconds * static_cast<double>(k) / static_cast<double>(frames.size());
    svg += fmt::format("<text x=\"10\" y=\"{:.0f}\" font-family=\"sans-serif\" font-size=\"16\" visibility=\"hidden\">{} t = {:.2f} s"
                       "<set attributeName=\"visibility\" to=\"visible\" begin=\"{:.3f}s;anim_clock.end+{:.3f}s\" dur=\"{:.3f}s\"/></text>\n",
                       height + 22, title, t.rows[frames[k].row][time], begin, begin, seconds / static_cast<double>(frames.size()));
  }
  // A silent timer whose end restarts the clock texts on every loop.
  svg += fmt::format("<rect width=\"0\" height=\"0\"><animate id=\"anim_clock\" attributeName=\"width\" from=\"0\" to=\"0\" "
                     "begin=\"0s;anim_clock.end\" dur=\"{:.3f}s\"/></rect>\n</svg>\n",
                     seconds);
  return svg;
}

int run_plot(const PlotOptions& o) {
  const Table t = read_csv(o.csv);
  const std::string prefix = o.prefix.empty() ? (fs::path(o.csv).parent_path() / fs::path(o.csv).stem()).string() : o.prefix;
  const std::string title = fs::path(o.csv).stem().string();
  if (const fs::path folder = fs::path(prefix).parent_path(); !folder.empty() && !fs::is_directory(folder))
    throw UsageError("--prefix: folder '" + folder.string() + "' does not exist (create it, or give another prefix)");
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
  // Motion: stick figures base CM -> joint 1 -> ... -> end effector, branch by branch for a
  // tree (plot_figure.hpp), the spacecraft as a square of half-side |joint 1 - base CM| turned
  // by theta0 (planar), and the end-effector paths.
  const StickFigure figure = stick_figure(t.columns, t.rows.front());
  const bool jointed = t.index("joint1_x") >= 0;
  const bool have_positions = t.index("ee_x") >= 0 && t.index("base_x") >= 0;
  const bool spatial = t.index("ee_z") >= 0;
  const int theta = t.index("theta0");
  if (have_positions) {
    std::ofstream sticks(work / "sticks.dat"), bodies(work / "base.dat");
    for (const MotionFrame& frame : motion_frames(t, figure, o.figures)) {
      for (const auto& arm : frame.arms) {
        for (const auto& [x, y] : arm) sticks << x << " " << y << "\n";
        sticks << "\n";
      }
      if (jointed && !frame.base.empty()) {
        for (const auto& [x, y] : frame.base) bodies << x << " " << y << "\n";
        bodies << "\n";
      }
    }
    for (std::size_t k = 0; k < figure.paths.size(); ++k) {
      std::ofstream path(work / path_file(k));
      const int x = t.index(figure.paths[k] + "_x"), y = t.index(figure.paths[k] + "_y");
      for (const auto& row : t.rows) path << row[x] << " " << row[y] << "\n";
    }
  }
  std::string animation_script;
  std::string animation_svg;
  if (have_positions && o.animation_frames > 0) {
    const std::vector<MotionFrame> frames = motion_frames(t, figure, o.animation_frames);
    Box box;
    for (const auto& row : t.rows) {
      for (const auto& branch : figure.branches)
        for (const auto& p : branch) box.add(row[t.index(p + "_x")], row[t.index(p + "_y")]);
      for (const auto& [x, y] : spacecraft_outline(t, row)) box.add(x, y);
      if (t.index("ee_x_des") >= 0) box.add(row[t.index("ee_x_des")], row[t.index("ee_y_des")]);
    }
    box.pad();
    const bool desired = t.index("ee_x_des") >= 0 && t.index("ee_y_des") >= 0;
    {
      // gnuplot data: block S k = arm (its branches apart by blank lines), S k + 1 = spacecraft,
      // S k + 2 + p = travelled path p of frame k, S = 2 + number of paths.
      std::ofstream data(work / "animation.dat");
      for (const MotionFrame& f : frames) {
        for (std::size_t b = 0; b < f.arms.size(); ++b) {
          if (b) data << "\n";
          for (const auto& [x, y] : f.arms[b]) data << x << " " << y << "\n";
        }
        data << "\n\n";
        for (const auto& [x, y] : f.base) data << x << " " << y << "\n";
        if (f.base.empty()) data << "NaN NaN\n";
        data << "\n\n";
        for (const auto& point : figure.paths) {
          const int x = t.index(point + "_x"), y = t.index(point + "_y");
          for (std::size_t r = 0; r <= f.row; ++r) data << t.rows[r][x] << " " << t.rows[r][y] << "\n";
          data << "\n\n";
        }
      }
      if (desired) {
        std::ofstream des(work / "desired.dat");
        for (const auto& row : t.rows) des << row[t.index("ee_x_des")] << " " << row[t.index("ee_y_des")] << "\n";
      }
    }
    std::vector<std::string> clock;
    for (const MotionFrame& f : frames) clock.push_back(fmt::format("{:.2f}", t.rows[f.row][t.index("t")]));
    const int delay = std::max(2, static_cast<int>(std::lround(100 * o.animation_seconds / static_cast<double>(frames.size()))));
    const double aspect = (box.y1 - box.y0) / (box.x1 - box.x0);
    animation_script += fmt::format("set terminal gif animate delay {} loop 0 size 800,{} noenhanced\nset output {}\n", delay,
                                    std::clamp(static_cast<int>(std::lround(800 * aspect)) + 60, 200, 1600),
                                    quote((work / "animation.gif").string()));
    animation_script += fmt::format("set size ratio -1\nset grid\nset key top left opaque box\nset xrange [{}:{}]\nset yrange [{}:{}]\n", box.x0,
                                    box.x1, box.y0, box.y1);
    animation_script += "set xlabel 'x (m)'\nset ylabel 'y (m)'\nclock = '";
    for (std::size_t k = 0; k < clock.size(); ++k) animation_script += (k ? " " : "") + clock[k];
    animation_script += "'\n";
    const std::string data = quote((work / "animation.dat").string());
    animation_script += fmt::format("do for [k=0:{}] {{\n  set title sprintf('%s: motion, t = %s s', {}, word(clock, k+1))\n  plot ", frames.size() - 1,
                                    quote(title));
    if (desired) animation_script += fmt::format("{} with lines dt 2 lc rgb '#999999' title 'desired path', ", quote((work / "desired.dat").string()));
    const std::size_t stride = 2 + figure.paths.size();
    for (std::size_t k = 0; k < figure.paths.size(); ++k)
      animation_script += fmt::format("{} index {}*k+{} with lines lw 1.5 lc rgb {} title {}, ", data, stride, 2 + k,
                                      quote(path_colour(k)), quote(path_title(figure, k)));
    animation_script += fmt::format("{} index {}*k+1 with lines lw 2 lc rgb '#d62728' title 'spacecraft', ", data, stride);
    animation_script += fmt::format("{} index {}*k with linespoints lw 3 pt 7 ps 0.8 lc rgb '#444444' title 'arm'\n}}\nunset output\n",
                                    data, stride);
    animation_svg = animated_svg(t, figure, frames, box, o.animation_seconds, title);
    std::ofstream(work / "animation.svg") << animation_svg;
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
      for (std::size_t k = 0; k < figure.paths.size(); ++k)
        script += fmt::format("{} with lines lw 1 lc rgb {} title {}, ", quote((work / path_file(k)).string()),
                              quote(path_colour(k)), quote(path_title(figure, k)));
      script += fmt::format("{} with linespoints lw 2 pt 7 ps 0.6 lc rgb '#444444' title 'arm at intervals'", quote((work / "sticks.dat").string()));
      if (theta >= 0) script += fmt::format(", {} with lines lw 1 lc rgb '#d62728' title 'spacecraft'", quote((work / "base.dat").string()));
      script += "\nset size noratio\nunset output\n";
    }
  }
  {
    std::ofstream(work / "plot.gp") << script << animation_script;
  }
  const std::string command = "gnuplot " + quote((work / "plot.gp").string()) + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    fs::remove_all(work);
    throw std::runtime_error("gnuplot failed (is it installed? scripts/install-deps.sh installs it)");
  }
  std::vector<std::string> written;
  for (const std::string figure : {"time", "motion", "animation"})
    for (const std::string ext : {"png", "svg", "gif"}) {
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
  cmd->add_option("--animation", o->animation_frames,
                  "also write PREFIX_animation.gif and .svg, the motion in this many frames (paper 2 Fig. 16)")
      ->check(CLI::Range(2, 2000));
  cmd->add_option("--animation-seconds", o->animation_seconds, "playing time of the animation (default 10 s)")
      ->check(CLI::Range(0.1, 3600.0));
  cmd->callback([o, &run] { run = [o] { return run_plot(*o); }; });
}

}  // namespace recoverdyn::cli
