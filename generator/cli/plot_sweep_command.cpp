// recoverdyn plot-sweep OUT/ [--x COL --y COL] [--success METRIC] [--bins N]: figures of a
// sweep's OUT/cases.csv with gnuplot, PNG and SVG, into OUT/:
//   success_map.*    every case at (x, y) - by default the first two swept inputs - green where
//                    the success metric is 1, red where 0, grey where it is empty (a case that
//                    could not run, or has no set point)
//   success_rate.*   the fraction of cases with success 1 against each swept input: grid
//                    inputs by value, random ones in --bins bins (paper 1: drift-free recovery
//                    against l2)
//   histograms.*     one histogram per numeric metric column
// The success metric is drift_free where the sweep has it, else reached.
#include "generator/cli/sweep_command.hpp"
#include "generator/cli/sweep_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace recoverdyn::cli {

namespace {

namespace fs = std::filesystem;

struct PlotSweepOptions {
  std::string dir;
  std::string x, y, success;
  int bins = 10;
};

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

bool number(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(v);
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  }
  bool has(const std::string& name) const { return column(name) < header.size(); }
};

Table read_cases(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("plot-sweep: cannot read " + path.string() + " (run `recoverdyn sweep ... -o DIR` first)");
  Table t;
  std::string line;
  std::getline(in, line);
  t.header = split_csv_line(line);
  while (std::getline(in, line)) {
    auto f = split_csv_line(line);
    if (f.size() == t.header.size()) t.rows.push_back(std::move(f));
  }
  return t;
}

// The swept inputs: the columns between seed and failed.
std::vector<std::string> inputs(const Table& t) {
  std::vector<std::string> out;
  for (std::size_t c = 2; c < t.header.size() && t.header[c] != "failed"; ++c) out.push_back(t.header[c]);
  return out;
}

// Success rate against one input: exact groups when it takes few values, else equal bins.
std::string rate_data(const Table& t, const std::string& input, std::size_t success, int bins) {
  const std::size_t c = t.column(input);
  std::map<double, std::pair<int, int>> groups;  // value -> (successes, cases with a success value)
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : t.rows) {
    double v = 0;
    if (!number(r[c], v)) continue;
    lo = std::min(lo, v), hi = std::max(hi, v);
    groups[v];
  }
  const bool binned = groups.size() > static_cast<std::size_t>(2 * bins);
  groups.clear();
  for (const auto& r : t.rows) {
    double v = 0;
    if (!number(r[c], v) || r[success].empty()) continue;
    if (binned) {
      const int b = std::min(bins - 1, static_cast<int>((v - lo) / (hi - lo) * bins));
      v = lo + (b + 0.5) * (hi - lo) / bins;
    }
    auto& g = groups[v];
    g.first += r[success] == "1";
    ++g.second;
  }
  std::string out;
  for (const auto& [v, g] : groups) out += fmt::format("{} {} {}\n", v, static_cast<double>(g.first) / g.second, g.second);
  return out;
}

int run_plot_sweep(const PlotSweepOptions& o) {
  const Table t = read_cases(fs::path(o.dir) / "cases.csv");
  const std::vector<std::string> in = inputs(t);
  const std::string success = !o.success.empty() ? o.success : t.has("drift_free") ? "drift_free" : "reached";
  if (!t.has(success)) throw UsageError("plot-sweep --success: cases.csv has no column '" + success + "'");
  const std::size_t sc = t.column(success);
  std::string x = o.x.empty() ? (in.empty() ? "" : in[0]) : o.x, y = o.y.empty() ? (in.size() > 1 ? in[1] : "") : o.y;
  for (const auto& name : {x, y})
    if (!name.empty() && !t.has(name)) throw UsageError("plot-sweep: cases.csv has no column '" + name + "'");
  const fs::path work = fs::path(o.dir) / ".plot-sweep";
  fs::create_directories(work);
  // Data: the success map (x y state), the rates per input, the metric values.
  std::string script;
  if (!x.empty() && !y.empty()) {
    std::ofstream map(work / "map.dat");
    for (const auto& r : t.rows) {
      double a = 0, b = 0;
      if (!number(r[t.column(x)], a) || !number(r[t.column(y)], b)) continue;
      map << a << " " << b << " " << (r[sc] == "1" ? 1 : r[sc] == "0" ? 0 : -1) << "\n";
    }
  }
  for (std::size_t k = 0; k < in.size(); ++k) std::ofstream(work / fmt::format("rate{}.dat", k)) << rate_data(t, in[k], sc, o.bins);
  std::vector<std::string> metrics;
  for (std::size_t c = t.column("verdict") + 1; c < t.header.size(); ++c) {
    std::ofstream values(work / fmt::format("metric{}.dat", metrics.size()));
    int n = 0;
    for (const auto& r : t.rows) {
      double v = 0;
      if (number(r[c], v)) values << v << "\n", ++n;
    }
    if (n > 0 && t.header[c] != success) metrics.push_back(t.header[c]);
    else fs::remove(work / fmt::format("metric{}.dat", metrics.size()));
  }
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max<std::size_t>(1, metrics.size())))));
  const int rows = static_cast<int>((std::max<std::size_t>(1, metrics.size()) + columns - 1) / columns);
  for (const auto& [terminal, ext] : {std::pair<std::string, std::string>{"pngcairo size 1000,800", "png"}, {"svg size 1000,800", "svg"}}) {
    if (!x.empty() && !y.empty()) {
      script += fmt::format("set terminal {} noenhanced\nset output {}\nset grid\nset key outside right\n", terminal,
                            quote((work / ("success_map." + ext)).string()));
      script += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", quote(success + " over " + x + " and " + y), quote(x), quote(y));
      const std::string data = quote((work / "map.dat").string());
      script += fmt::format("plot {0} using 1:($3==1?$2:1/0) with points pt 7 ps 0.6 lc rgb '#2ca02c' title '{1} = 1', "
                            "{0} using 1:($3==0?$2:1/0) with points pt 7 ps 0.6 lc rgb '#d62728' title '{1} = 0', "
                            "{0} using 1:($3<0?$2:1/0) with points pt 6 ps 0.6 lc rgb '#999999' title 'no value'\nunset output\n",
                            data, success);
    }
    if (!in.empty()) {
      script += fmt::format("set terminal {} noenhanced\nset output {}\nset grid\nset key off\nset yrange [0:1.05]\n", terminal,
                            quote((work / ("success_rate." + ext)).string()));
      script += fmt::format("set multiplot layout {},1\n", in.size());
      for (std::size_t k = 0; k < in.size(); ++k)
        script += fmt::format("set title {}\nset xlabel {}\nset ylabel 'fraction'\nplot {} using 1:2 with linespoints lw 2 pt 7\n",
                              quote("fraction with " + success + " = 1 against " + in[k]), quote(in[k]),
                              quote((work / fmt::format("rate{}.dat", k)).string()));
      script += "unset multiplot\nset autoscale y\nunset output\n";
    }
    if (!metrics.empty()) {
      script += fmt::format("set terminal {} noenhanced\nset output {}\nset grid\nset key off\nset style fill solid 0.6\n",
                            terminal, quote((work / ("histograms." + ext)).string()));
      script += fmt::format("set multiplot layout {},{}\n", rows, columns);
      for (std::size_t k = 0; k < metrics.size(); ++k) {
        const std::string data = quote((work / fmt::format("metric{}.dat", k)).string());
        // Bin width from the data's range (gnuplot's stats), 30 bins.
        script += fmt::format("stats {} using 1 nooutput\nw = (STATS_max - STATS_min) > 0 ? (STATS_max - STATS_min) / 30 : 1\n", data);
        script += fmt::format("set boxwidth w\nset title {}\nset xlabel ''\nset ylabel 'cases'\nplot {} using (w*floor($1/w)+w/2):(1) smooth freq with boxes\n",
                              quote(metrics[k]), data);
      }
      script += "unset multiplot\nunset output\n";
    }
  }
  std::ofstream(work / "plot.gp") << script;
  const std::string command = "gnuplot " + quote((work / "plot.gp").string()) + " > " + quote((work / "gnuplot.log").string()) + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    fs::remove_all(work);
    throw std::runtime_error("gnuplot failed (is it installed? scripts/install-deps.sh installs it)");
  }
  for (const std::string figure : {"success_map", "success_rate", "histograms"})
    for (const std::string ext : {"png", "svg"}) {
      const fs::path from = work / (figure + "." + ext);
      if (!fs::exists(from)) continue;
      const fs::path to = fs::path(o.dir) / (figure + "." + ext);
      fs::rename(from, to);
      std::cout << "wrote " << to.string() << "\n";
    }
  fs::remove_all(work);
  return 0;
}

}  // namespace

void register_plot_sweep(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<PlotSweepOptions>();
  CLI::App* cmd = app.add_subcommand("plot-sweep", "Plot a sweep's cases.csv with gnuplot: success map, success rate, histograms");
  cmd->add_option("dir", o->dir, "the sweep's output folder (recoverdyn sweep -o DIR)")->required();
  cmd->add_option("--x", o->x, "input column on the success map's x axis (default: the first swept input)");
  cmd->add_option("--y", o->y, "input column on its y axis (default: the second swept input)");
  cmd->add_option("--success", o->success, "0/1 metric column that counts as success (default: drift_free, else reached)");
  cmd->add_option("--bins", o->bins, "bins for random inputs in the success rate (default 10)")->check(CLI::Range(1, 1000));
  cmd->callback([o, &run] { run = [o] { return run_plot_sweep(*o); }; });
}

}  // namespace recoverdyn::cli
