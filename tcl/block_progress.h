// A word on stderr while a tclinit block runs long (a loop creating 10^6 points takes
// half a minute, before any window exists): after kQuietSeconds, and then every
// kEverySeconds, "tclinit at scene.slf:15 still running (12 s, 450000 statements
// created)". A watcher thread only marks a Tcl async handler; the line is printed on
// the interpreter's thread between two Tcl commands, so the script is not disturbed
// and a quick block costs one thread start and stop.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include <tcl.h>

namespace slv::tcl {

class BlockProgress {
 public:
  static constexpr double kQuietSeconds = 2.0, kEverySeconds = 2.0;

  // `where` names the block ("tclinit at scene.slf:15"); `created` counts the
  // statements made so far (read on the interpreter's thread).
  BlockProgress(std::string where, std::function<size_t()> created)
      : where_(std::move(where)), created_(std::move(created)), start_(Clock::now()) {
    token_ = Tcl_AsyncCreate(&BlockProgress::report, this);
    watcher_ = std::thread([this] { watch(); });
  }
  ~BlockProgress() {
    {
      std::lock_guard<std::mutex> l(m_);
      done_ = true;
    }
    cv_.notify_all();
    watcher_.join();
    Tcl_AsyncDelete(token_);
    if (printed_) std::fprintf(stderr, "slideview: %s finished after %.0f s\n", where_.c_str(), seconds());
  }
  BlockProgress(const BlockProgress&) = delete;
  BlockProgress& operator=(const BlockProgress&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  void watch() {
    std::unique_lock<std::mutex> l(m_);
    auto next = start_ + std::chrono::milliseconds(static_cast<int>(kQuietSeconds * 1000));
    while (!cv_.wait_until(l, next, [this] { return done_; })) {
      Tcl_AsyncMark(token_);
      next += std::chrono::milliseconds(static_cast<int>(kEverySeconds * 1000));
    }
  }

  static int report(ClientData cd, Tcl_Interp*, int code) {
    auto* self = static_cast<BlockProgress*>(cd);
    std::fprintf(stderr, "slideview: %s still running (%.0f s, %zu statements created)\n", self->where_.c_str(),
                 self->seconds(), self->created_());
    self->printed_ = true;
    return code;
  }

  std::string where_;
  std::function<size_t()> created_;
  Clock::time_point start_;
  Tcl_AsyncHandler token_;
  std::thread watcher_;
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
  bool printed_ = false;  // on the interpreter's thread only
};

}  // namespace slv::tcl
