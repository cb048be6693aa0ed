#pragma once
/// Small pieces every trainer shares: a terminal progress bar, a CSV log, the cosine learning-rate
/// schedule and a wall clock.

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace seamnet::train {

/// One line on stderr, redrawn in place (at most ~4 times a second):
///   "epoch 3/20 [#########.........]  412/2105  loss 0.4312  18.2 garments/s  ETA 1m32s"
/// When stderr is not a terminal it prints a plain line every `plain_every_s` seconds instead, so
/// logs of background runs stay readable.
class ProgressBar {
 public:
  ProgressBar(std::string prefix, int64_t total, std::string unit, bool enabled = true);
  /// Sets the absolute position and the text after the counters (e.g. "loss 0.43").
  void update(int64_t done, const std::string& postfix = "");
  /// Final redraw and a newline.
  void finish(const std::string& postfix = "");
  double elapsed_s() const;

 private:
  void draw(bool force);
  std::string prefix_, unit_, postfix_;
  int64_t total_ = 0, done_ = 0;
  bool enabled_ = true, tty_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  double plain_every_s_ = 30;
};

/// "1h02m", "3m07s", "12s".
std::string format_duration(double seconds);

/// A CSV file with a fixed header. Opening an existing file with the same header appends (resume);
/// a different header throws seamnet::Error. Every row is flushed.
class CsvLog {
 public:
  CsvLog(const std::string& path, const std::vector<std::string>& columns, bool append);
  void row(const std::vector<double>& values);

 private:
  std::string path_;
  size_t columns_ = 0;
  std::ofstream out_;
};

/// lr(step) = lr_min + ½ (lr_max − lr_min)(1 + cos(π · step / total)), after `warmup` linear steps.
double cosine_lr(double lr_max, double lr_min, int64_t step, int64_t total, int64_t warmup = 0);

}  // namespace seamnet::train
