#include "app/progress_printer.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace tumbledock::app {
namespace {

/// A terminal's bar is redrawn at most this often [s] (a redraw per case would flicker).
constexpr double kBarRefresh = 0.25;
/// A log gets a count line at most this often [s], and at least every 5 % of the total.
constexpr double kLogRefresh = 10.0;
constexpr double kLogStepFraction = 0.05;
constexpr int kBarWidth = 30;

std::string Duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  std::ostringstream out;
  if (s >= 3600) out << s / 3600 << "h";
  if (s >= 60) out << (s / 60) % 60 << "m";
  out << s % 60 << "s";
  return out.str();
}

class Printer {
 public:
  explicit Printer(std::string label)
      : label_(std::move(label)), interactive_(::isatty(STDERR_FILENO) != 0),
        start_(std::chrono::steady_clock::now()) {}

  void operator()(const engine::ProgressEvent& e) {
    if (!e.note.empty()) {
      EndBar();
      std::cerr << label_ << ": " << e.note << "\n" << std::flush;
    }
    if (e.unit.empty()) return;
    const double t = Elapsed();
    const bool last = e.total > 0 && e.done >= e.total;
    if (!last && !Due(e, t)) return;
    shown_at_ = t;
    shown_done_ = e.done;
    std::cerr << Line(e, t) << std::flush;
    bar_open_ = interactive_;
    if (last) EndBar();
  }

 private:
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  bool Due(const engine::ProgressEvent& e, double t) const {
    if (interactive_) return t - shown_at_ >= kBarRefresh;
    const bool step = e.total > 0 && e.done - shown_done_ >= kLogStepFraction * e.total;
    return step || t - shown_at_ >= kLogRefresh;
  }
  std::string Line(const engine::ProgressEvent& e, double t) const {
    std::ostringstream line;
    if (interactive_) {
      line << "\r" << label_ << " ";
      if (e.total > 0) {
        const int filled = static_cast<int>(kBarWidth * std::min(1.0, e.done / e.total));
        line << "[" << std::string(static_cast<std::size_t>(filled), '#')
             << std::string(static_cast<std::size_t>(kBarWidth - filled), '.') << "] ";
      }
    } else {
      line << label_ << ": ";
    }
    char count[64];
    std::snprintf(count, sizeof count, e.unit == "s" ? "t = %.0f" : "%.0f", e.done);
    line << count;
    if (e.total > 0) line << " / " << static_cast<long>(std::lround(e.total));
    line << " " << e.unit;
    if (e.not_ok > 0) line << ", " << e.not_ok << " not ok";
    if (!e.detail.empty()) line << ", " << e.detail;
    if (e.total > 0 && e.unit != "s" && t > 0) {
      const double rate = e.done / t;
      char rate_text[32];
      std::snprintf(rate_text, sizeof rate_text, "%.2f", rate);
      line << ", " << rate_text << " " << e.unit << "/s, ETA "
           << Duration(rate > 0 ? (e.total - e.done) / rate : -1.0);
    }
    line << (interactive_ ? "   " : "\n");
    return line.str();
  }
  void EndBar() {
    if (bar_open_) std::cerr << "\n";
    bar_open_ = false;
  }

  std::string label_;
  bool interactive_;
  std::chrono::steady_clock::time_point start_;
  double shown_at_ = -1e9;
  double shown_done_ = 0;
  bool bar_open_ = false;
};

}  // namespace

engine::ProgressObserver ProgressPrinter(const std::string& label, bool quiet) {
  if (quiet) return {};
  auto printer = std::make_shared<Printer>(label);
  return [printer](const engine::ProgressEvent& e) { (*printer)(e); };
}

}  // namespace tumbledock::app
