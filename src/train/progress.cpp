#include "seamnet/train/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "seamnet/core/error.h"

namespace seamnet::train {

ProgressBar::ProgressBar(std::string prefix, int64_t total, std::string unit, bool enabled)
    : prefix_(std::move(prefix)), unit_(std::move(unit)), total_(total), enabled_(enabled),
      tty_(isatty(fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

double ProgressBar::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::update(int64_t done, const std::string& postfix) {
  done_ = done;
  postfix_ = postfix;
  draw(false);
}

void ProgressBar::finish(const std::string& postfix) {
  if (!postfix.empty()) postfix_ = postfix;
  draw(true);
  if (enabled_ && tty_) std::cerr << "\n";
}

void ProgressBar::draw(bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (!force && since < (tty_ ? 0.25 : plain_every_s_)) return;
  last_draw_ = now;
  const double t = elapsed_s();
  const double rate = t > 0 ? done_ / t : 0;
  std::ostringstream o;
  o << prefix_ << " [";
  constexpr int kWidth = 24;
  const int filled = total_ > 0 ? static_cast<int>(kWidth * std::min<int64_t>(done_, total_) / total_) : 0;
  o << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done_ << "/" << total_;
  if (!postfix_.empty()) o << "  " << postfix_;
  o << "  " << std::fixed << std::setprecision(1) << rate << " " << unit_ << "/s";
  if (rate > 0 && done_ < total_) o << "  ETA " << format_duration((total_ - done_) / rate);
  else o << "  " << format_duration(t);
  if (tty_) std::cerr << "\r" << o.str() << "\033[K" << std::flush;
  else std::cerr << o.str() << "\n" << std::flush;
}

std::string format_duration(double seconds) {
  const int64_t s = static_cast<int64_t>(std::llround(std::max(0.0, seconds)));
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%lldh%02lldm", (long long)(s / 3600), (long long)(s % 3600 / 60));
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%lldm%02llds", (long long)(s / 60), (long long)(s % 60));
  else std::snprintf(buf, sizeof buf, "%llds", (long long)s);
  return buf;
}

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns, bool append)
    : path_(path), columns_(columns.size()) {
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  bool write_header = true;
  if (append) {
    std::ifstream in(path);
    std::string first;
    if (in && std::getline(in, first)) {
      SEAMNET_CHECK(first == header, path << ": existing log has other columns (" << first << ")");
      write_header = false;
    }
  }
  out_.open(path, append ? std::ios::app : std::ios::trunc);
  SEAMNET_CHECK(out_.good(), path << ": cannot open log for writing");
  if (write_header) out_ << header << "\n" << std::flush;
}

void CsvLog::row(const std::vector<double>& values) {
  SEAMNET_CHECK(values.size() == columns_, path_ << ": row has " << values.size() << " values, header "
                                                 << columns_);
  for (size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << std::setprecision(8) << values[i];
  out_ << "\n" << std::flush;
}

double cosine_lr(double lr_max, double lr_min, int64_t step, int64_t total, int64_t warmup) {
  if (warmup > 0 && step < warmup) return lr_max * (step + 1) / static_cast<double>(warmup);
  if (total <= warmup) return lr_max;
  const double x = std::min(1.0, static_cast<double>(step - warmup) / (total - warmup));
  return lr_min + 0.5 * (lr_max - lr_min) * (1 + std::cos(M_PI * x));
}

}  // namespace seamnet::train
