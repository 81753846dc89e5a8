// The output of a sweep: OUT/cases.csv, written in case order through a checkpoint, and
// OUT/summary.json. Rows arrive in any order (threads, ranks); they are appended to
// OUT/cases.csv.partial strictly in case order and flushed, so the partial file is always a
// prefix of the final cases.csv. `--resume` reads that prefix back (dropping a last line without
// its newline: a row the interrupted process was writing), checks that OUT/checkpoint.json names
// the same sweep, and continues at the next case. When every case is in, the partial file is
// renamed to cases.csv (atomic) and the summary written next to it.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace recoverdyn::cli {

class SweepOutput {
 public:
  // identity: a fingerprint of the spec (the checkpoint refuses to continue another sweep).
  SweepOutput(std::string directory, std::string header, std::size_t cases, std::uint64_t identity, bool resume);

  std::size_t next() const { return next_; }  // the first case still to compute
  std::size_t total() const { return total_; }
  bool complete() const { return next_ == total_; }

  // Buffers a row; writes every row now in order and flushes.
  void add(std::size_t index, std::string row);
  // Renames the finished partial file to cases.csv (call when complete()).
  void finish();
  std::string cases_path() const;

 private:
  void write_ready();
  std::string dir_, header_;
  std::size_t total_ = 0, next_ = 0;
  std::map<std::size_t, std::string> pending_;
  std::ofstream partial_;
};

// One CSV line's fields (csv_field's quoting undone).
std::vector<std::string> split_csv_line(const std::string& line);

// FNV-1a of text (the checkpoint's fingerprint).
std::uint64_t fingerprint(const std::string& text, std::uint64_t seed = 1469598103934665603ULL);

// OUT/summary.json from OUT/cases.csv: counts per verdict, per failed joint set and per stop
// reason, and quantiles of every numeric metric column.
void write_sweep_summary(const std::string& directory, const std::string& sweep_name, std::size_t input_columns);

}  // namespace recoverdyn::cli
