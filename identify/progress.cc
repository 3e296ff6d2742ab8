// SPDX-License-Identifier: MIT
#include "progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace railid::cli {

ProgressLine::ProgressLine(std::string prefix,
                           bool quiet,
                           bool verbose,
                           double interval_s)
    : prefix_(std::move(prefix)),
      mode_(quiet         ? Mode::kOff
            : verbose     ? Mode::kEveryReport
            : ::isatty(2) ? Mode::kTerminal
                          : Mode::kLines),
      interval_s_(interval_s),
      start_(Clock::now()),
      last_print_(start_) {}

ProgressLine::~ProgressLine() { Finish(); }

double ProgressLine::Elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void ProgressLine::Update(const std::string& text, bool event) {
  if (mode_ == Mode::kOff) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const Clock::time_point now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  // A terminal line is rewritten at most ten times a second; -v prints
  // states at most twice a second.
  const double interval = mode_ == Mode::kTerminal      ? 0.1
                          : mode_ == Mode::kEveryReport ? 0.5
                                                        : interval_s_;
  if ((mode_ == Mode::kEveryReport && event) || !printed_ ||
      since >= interval) {
    Print(text);
    last_print_ = now;
    pending_.clear();
  } else {
    pending_ = text;
  }
}

void ProgressLine::Note(const std::string& text) {
  if (mode_ == Mode::kOff) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (open_line_) std::fputc('\n', stderr);
  open_line_ = false;
  width_ = 0;
  std::fprintf(stderr, "%s: %s\n", prefix_.c_str(), text.c_str());
  std::fflush(stderr);
}

void ProgressLine::Finish() {
  if (mode_ == Mode::kOff) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!pending_.empty()) Print(pending_);
  pending_.clear();
  if (open_line_) std::fputc('\n', stderr);
  open_line_ = false;
  width_ = 0;
}

void ProgressLine::Print(const std::string& text) {
  const std::string line = prefix_ + ": " + text;
  if (mode_ == Mode::kTerminal) {
    // Blank out what is left of a longer previous line.
    const std::size_t pad = width_ > line.size() ? width_ - line.size() : 0;
    std::fprintf(stderr, "\r%s%*s", line.c_str(), static_cast<int>(pad), "");
    open_line_ = true;
    width_ = line.size();
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
  printed_ = true;
}

std::string FormatDuration(double seconds) {
  char text[48];
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const long s = std::lround(seconds);
  if (s < 60) {
    std::snprintf(text, sizeof text, "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, s / 60 % 60);
  }
  return text;
}

}  // namespace railid::cli
