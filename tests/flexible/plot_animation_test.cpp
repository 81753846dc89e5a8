// `recoverdyn plot --animation N` (paper 2 Fig. 16, "motion animation of the space manipulator"):
// the GIF really has N frames, and the animated SVG draws, in every frame, the arm of the CSV's
// row for that frame - checked geometrically: the drawn segments base CM -> joint 1 -> joint 2 ->
// end effector keep the lengths of the rigid bodies they stand for, in the CSV's proportions.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int run(const std::string& command) {
  const int status = std::system((command + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Frames of a GIF89a: image descriptors, found by walking the block structure (header, logical
// screen descriptor, colour tables, extensions and image data as length-prefixed sub-blocks).
int gif_frame_count(const std::string& gif) {
  REQUIRE(gif.size() > 13);
  REQUIRE(gif.substr(0, 6) == "GIF89a");
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(gif.at(i)); };
  std::size_t p = 13;
  if (byte(10) & 0x80) p += 3u << ((byte(10) & 7) + 1);
  auto skip_sub_blocks = [&] {
    while (byte(p) != 0) p += byte(p) + 1u;
    ++p;
  };
  int frames = 0;
  while (true) {
    const unsigned char block = byte(p);
    if (block == 0x3B) return frames;  // trailer
    if (block == 0x21) {               // extension: label, sub-blocks
      p += 2;
      skip_sub_blocks();
    } else if (block == 0x2C) {  // image descriptor, local colour table, LZW code size, data
      const unsigned char flags = byte(p + 9);
      p += 10;
      if (flags & 0x80) p += 3u << ((flags & 7) + 1);
      ++p;
      skip_sub_blocks();
      ++frames;
    } else {
      FAIL("malformed GIF block " << int(block));
    }
  }
}

std::vector<std::vector<std::pair<double, double>>> frames_of(const std::string& values) {
  std::vector<std::vector<std::pair<double, double>>> frames;
  std::stringstream all(values);
  for (std::string frame; std::getline(all, frame, ';');) {
    std::vector<std::pair<double, double>> pts;
    std::stringstream in(frame);
    for (std::string xy; in >> xy;) {
      const auto comma = xy.find(',');
      pts.emplace_back(std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1)));
    }
    frames.push_back(pts);
  }
  return frames;
}

}  // namespace

TEST_CASE("plot --animation: GIF frames and an SVG whose arm keeps its link lengths", "[flexible][cli][plot]") {
  const fs::path dir = fs::temp_directory_path() / ("recoverdyn-animation-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string bin = std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn";
  // Example 2 for 3 s: enough motion of base and arm to test the drawing.
  std::string scenario = read_file(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/scenarios/np2015_ex2_circle.yaml");
  scenario = std::regex_replace(scenario, std::regex("robot: \\.\\./"), "robot: " + std::string(RECOVERDYN_SOURCE_DIR) + "/robots/");
  scenario = std::regex_replace(scenario, std::regex("\nduration: [0-9.]+"), "\nduration: 3");
  std::ofstream(dir / "short.yaml") << scenario;
  REQUIRE(run(bin + " simulate " + (dir / "short.yaml").string() + " -q -o " + (dir / "run.csv").string()) == 0);

  const int frames = 12;
  REQUIRE(run(bin + " plot " + (dir / "run.csv").string() + " -o " + (dir / "ex2").string() + " --animation " +
              std::to_string(frames)) == 0);
  CHECK(gif_frame_count(read_file(dir / "ex2_animation.gif")) == frames);

  const std::string svg = read_file(dir / "ex2_animation.svg");
  // The arm is the polyline drawn with stroke-width 4 (plain string search: std::regex recurses
  // per character and overflows the stack on attributes this long).
  auto attribute = [&](std::size_t from, const std::string& name) {
    const std::size_t begin = svg.find(name + "=\"", from);
    REQUIRE(begin != std::string::npos);
    const std::size_t start = begin + name.size() + 2;
    return svg.substr(start, svg.find('"', start) - start);
  };
  const std::size_t arm_at = svg.find("stroke-width=\"4\"");
  REQUIRE(arm_at != std::string::npos);
  const std::string key_times = attribute(arm_at, "keyTimes");
  const auto arm = frames_of(attribute(arm_at, "values"));
  REQUIRE(arm.size() == static_cast<std::size_t>(frames));
  CHECK(std::count(key_times.begin(), key_times.end(), ';') == frames - 1);
  auto length = [](const std::pair<double, double>& a, const std::pair<double, double>& b) {
    return std::hypot(a.first - b.first, a.second - b.second);
  };
  for (const auto& frame : arm) {
    REQUIRE(frame.size() == 4);  // base CM, joint 1, joint 2, end effector
    for (std::size_t k = 0; k < 3; ++k)
      CHECK(length(frame[k], frame[k + 1]) == Approx(length(arm.front()[k], arm.front()[k + 1])).epsilon(2e-3));
  }
  // Proportions as in the CSV's first row (SVG y points down: lengths are unaffected).
  std::ifstream csv(dir / "run.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  std::vector<std::string> names, cells;
  {
    std::stringstream h(header), r(first);
    for (std::string c; std::getline(h, c, ',');) names.push_back(c);
    for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
  }
  auto value = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    return std::stod(cells[static_cast<std::size_t>(it - names.begin())]);
  };
  const double link1 = std::hypot(value("joint2_x") - value("joint1_x"), value("joint2_y") - value("joint1_y"));
  const double link2 = std::hypot(value("ee_x") - value("joint2_x"), value("ee_y") - value("joint2_y"));
  CHECK(length(arm.front()[1], arm.front()[2]) / length(arm.front()[2], arm.front()[3]) == Approx(link1 / link2).epsilon(2e-3));

  // Bad frame counts are usage errors (exit status 2), and nothing is written for them.
  CHECK(run(bin + " plot " + (dir / "run.csv").string() + " -o " + (dir / "bad").string() + " --animation 1") == 2);
  CHECK_FALSE(fs::exists(dir / "bad_animation.gif"));
  fs::remove_all(dir);
}
