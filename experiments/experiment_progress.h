#ifndef MPTEB_EXPERIMENTS_EXPERIMENT_PROGRESS_H_
#define MPTEB_EXPERIMENTS_EXPERIMENT_PROGRESS_H_

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace mpteb {

// A progress bar on stderr: redrawn in place on a terminal, one line per
// tenth of the work otherwise (logs of batch jobs stay short).
class ProgressBar {
 public:
  explicit ProgressBar(std::string what)
      : what_(std::move(what)),
        start_(std::chrono::steady_clock::now()),
        terminal_(isatty(fileno(stderr)) != 0) {}

  void Update(int done, int total) {
    const double elapsed = ElapsedSeconds();
    const double left =
        done > 0 ? elapsed * (total - done) / static_cast<double>(done) : 0.0;
    const int percent = total > 0 ? 100 * done / total : 100;
    if (!terminal_) {
      if (percent / 10 == last_decile_ && done != total) return;
      last_decile_ = percent / 10;
    }
    constexpr int kWidth = 30;
    const int filled = total > 0 ? kWidth * done / total : kWidth;
    std::string bar(filled, '=');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "%s[%s] %d/%d %s %3d%%  %.0f s elapsed, ~%.0f s left%s",
                 terminal_ ? "\r" : "", bar.c_str(), done, total,
                 what_.c_str(), percent, elapsed, left,
                 terminal_ ? "   " : "\n");
    std::fflush(stderr);
    drawn_ = true;
  }

  void Finish() {
    if (terminal_ && drawn_) std::fprintf(stderr, "\n");
  }

  double ElapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         start_)
        .count();
  }

 private:
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  bool terminal_;
  bool drawn_ = false;
  int last_decile_ = -1;
};

}  // namespace mpteb

#endif  // MPTEB_EXPERIMENTS_EXPERIMENT_PROGRESS_H_
