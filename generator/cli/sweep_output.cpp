#include "generator/cli/sweep_output.hpp"

#include "generator/cli/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace recoverdyn::cli {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

std::uint64_t fingerprint(const std::string& text, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

SweepOutput::SweepOutput(std::string directory, std::string header, std::size_t cases, std::uint64_t identity, bool resume)
    : dir_(std::move(directory)), header_(std::move(header)), total_(cases) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) throw UsageError("sweep: -o " + dir_ + ": cannot create the output folder");
  const fs::path partial = fs::path(dir_) / "cases.csv.partial", checkpoint = fs::path(dir_) / "checkpoint.json";
  const std::string id = fmt::format("{:016x}", identity);
  std::string kept = header_;
  if (resume) {
    const bool done = fs::exists(cases_path()) && fs::exists(checkpoint) && !fs::exists(partial);
    if (fs::exists(checkpoint)) {
      nlohmann::json j = nlohmann::json::parse(read_text(checkpoint), nullptr, false);
      if (j.is_discarded() || !j.contains("identity") || j["identity"] != id)
        throw UsageError("sweep --resume: " + checkpoint.string() + " belongs to another sweep (or another version of this one)");
    }
    if (done) {
      next_ = total_;
      return;
    }
    if (fs::exists(partial)) {
      std::string text = read_text(partial);
      text.erase(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);
      if (text.compare(0, header_.size(), header_) != 0)
        throw UsageError("sweep --resume: " + partial.string() + " has another header");
      next_ = static_cast<std::size_t>(std::count(text.begin() + static_cast<long>(header_.size()), text.end(), '\n'));
      if (next_ > total_) throw UsageError("sweep --resume: " + partial.string() + " has more rows than the sweep has cases");
      kept = text;
    }
  }
  write_file_atomically(checkpoint.string(), nlohmann::json{{"identity", id}, {"cases", total_}}.dump(2) + "\n");
  write_file_atomically(partial.string(), kept);
  std::error_code removed;
  fs::remove(cases_path(), removed);
  partial_.open(partial, std::ios::binary | std::ios::app);
  if (!partial_) throw UsageError("sweep: cannot write " + partial.string());
}

std::string SweepOutput::cases_path() const { return (fs::path(dir_) / "cases.csv").string(); }

void SweepOutput::add(std::size_t index, std::string row) {
  pending_.emplace(index, std::move(row));
  write_ready();
}

void SweepOutput::write_ready() {
  bool wrote = false;
  for (auto it = pending_.find(next_); it != pending_.end(); it = pending_.find(next_)) {
    partial_ << it->second;
    pending_.erase(it);
    ++next_;
    wrote = true;
  }
  if (wrote) partial_.flush();
}

void SweepOutput::finish() {
  if (!partial_.is_open()) return;  // resumed a finished sweep: cases.csv is already in place
  partial_.close();
  fs::rename(fs::path(dir_) / "cases.csv.partial", cases_path());
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted) {
      if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') out.back() += '"', ++k;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

void write_sweep_summary(const std::string& directory, const std::string& sweep_name, std::size_t input_columns) {
  std::ifstream in(fs::path(directory) / "cases.csv");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t failed_col = column("failed"), verdict_col = column("verdict"), stop_col = column("stop_reason");
  std::map<std::string, std::size_t> verdicts, stops;
  std::map<std::string, std::map<std::string, std::size_t>> per_failed;
  std::map<std::size_t, std::vector<double>> numeric;
  std::size_t cases = 0;
  const std::size_t first_metric = 2 + input_columns + 2;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != header.size()) continue;
    ++cases;
    const std::string verdict = f[verdict_col].empty() ? "none" : f[verdict_col];
    ++verdicts[verdict];
    auto& pf = per_failed[f[failed_col]];
    ++pf["cases"];
    ++pf[verdict];
    if (stop_col < f.size()) ++stops[f[stop_col]];
    const std::size_t reached = column("reached");
    if (reached < f.size() && f[reached] == "1") ++pf["reached"];
    for (std::size_t c = first_metric; c < f.size(); ++c) {
      if (c == stop_col || f[c].empty()) continue;
      try {
        std::size_t used = 0;
        const double v = std::stod(f[c], &used);
        if (used == f[c].size() && std::isfinite(v)) numeric[c].push_back(v);
      } catch (const std::exception&) {
      }
    }
  }
  nlohmann::json j;
  j["schema"] = "recoverdyn.sweep_summary/1";
  j["sweep"] = sweep_name;
  j["cases"] = cases;
  j["verdicts"] = verdicts;
  j["failed"] = per_failed;
  j["stop_reasons"] = stops;
  nlohmann::json metrics = nlohmann::json::object();
  for (auto& entry : numeric) {
    std::vector<double>& values = entry.second;  // a plain reference: lambdas cannot capture bindings (C++17)
    const std::size_t c = entry.first;
    std::sort(values.begin(), values.end());
    // Quantiles by linear interpolation between order statistics.
    auto quantile = [&](double p) {
      const double x = p * static_cast<double>(values.size() - 1);
      const std::size_t lo = static_cast<std::size_t>(std::floor(x));
      const std::size_t hi = std::min(lo + 1, values.size() - 1);
      return values[lo] + (x - static_cast<double>(lo)) * (values[hi] - values[lo]);
    };
    double sum = 0;
    for (double v : values) sum += v;
    metrics[header[c]] = {{"count", values.size()}, {"mean", sum / static_cast<double>(values.size())},
                          {"min", values.front()},  {"q05", quantile(0.05)},
                          {"q25", quantile(0.25)},  {"median", quantile(0.5)},
                          {"q75", quantile(0.75)},  {"q95", quantile(0.95)},
                          {"max", values.back()}};
  }
  j["metrics"] = metrics;
  write_file_atomically((fs::path(directory) / "summary.json").string(), j.dump(2) + "\n");
}

}  // namespace recoverdyn::cli
