// SPDX-License-Identifier: MIT
// Progress of a long run on stderr. The library reports through callbacks
// in its options (FitOptions::progress, TuneOptions::progress,
// FeOptions::progress, ...); a command turns them into text and hands it
// here, which decides what reaches stderr:
//   -q         nothing;
//   default    on a terminal one line rewritten in place; otherwise the
//              first report, then one line every few seconds, and the last
//              state at Finish();
//   -v         every event (a fit iteration, a finished window) on its own
//              line, and states at most twice a second.
#ifndef RAILID_IDENTIFY_PROGRESS_H_
#define RAILID_IDENTIFY_PROGRESS_H_

#include <chrono>
#include <mutex>
#include <string>

namespace railid::cli {

class ProgressLine {
 public:
  /// `prefix` starts every line ("identify tune"). Interval between lines
  /// when stderr is not a terminal [s].
  ProgressLine(std::string prefix,
               bool quiet,
               bool verbose,
               double interval_s = 3.0);
  ~ProgressLine();  // Finish()
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// False under -q: the command need not format anything.
  bool enabled() const { return mode_ != Mode::kOff; }
  /// Wall time since construction [s].
  double Elapsed() const;
  /// A new state of the run (thread-safe); `event`: a line worth keeping
  /// under -v (an iteration, a finished item), not only the latest state.
  void Update(const std::string& text, bool event = false);
  /// A line that must not be throttled away (a note): printed at once on
  /// its own line unless -q (thread-safe).
  void Note(const std::string& text);
  /// Ends the line (terminal) or prints the last state not yet printed.
  /// Call before printing anything else on stderr; idempotent.
  void Finish();

 private:
  enum class Mode { kOff, kTerminal, kLines, kEveryReport };
  using Clock = std::chrono::steady_clock;
  void Print(const std::string& text);  // mutex_ held

  std::string prefix_;
  Mode mode_;
  double interval_s_;
  Clock::time_point start_;
  Clock::time_point last_print_;
  bool printed_ = false;    // anything printed yet
  bool open_line_ = false;  // kTerminal: a line without its newline
  std::string pending_;     // the last state not printed
  std::size_t width_ = 0;   // kTerminal: length of the open line
  std::mutex mutex_;
};

/// "12 s", "3 min 20 s", "1 h 05 min": a duration for people.
std::string FormatDuration(double seconds);

}  // namespace railid::cli

#endif  // RAILID_IDENTIFY_PROGRESS_H_
