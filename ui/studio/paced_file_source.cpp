#include "ui/studio/paced_file_source.h"

#include <algorithm>
#include <cstdio>
#include <thread>

namespace fc::ui {

PacedFileSource::PacedFileSource(Opener open, bool loop, std::string name)
    : open_(std::move(open)), loop_(loop), name_(std::move(name)) {
  inner_ = open_();
  fps_ = inner_->fps() > 0 && inner_->fps() < 1000 ? inner_->fps() : 25.0;
  count_ = inner_->frameCount();
}

std::string PacedFileSource::describe() const {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.3g fps", fps_);
  return name_ + (loop_ ? " (looping, " : " (") + rate + ")";
}

std::optional<SourceFrame> PacedFileSource::next() {
  std::optional<SourceFrame> f = inner_->next();
  if (!f && loop_ && !interrupted_ && delivered_ > 0) {
    // Start the next pass one frame period after the last frame of this one.
    passStart_ += lastInner_ + 1.0 / fps_;
    lastInner_ = 0;
    inner_ = open_();
    ++loops_;
    f = inner_->next();
  }
  if (!f || interrupted_) return std::nullopt;
  lastInner_ = f->timeSec;
  f->timeSec = passStart_ + f->timeSec;  // strictly increasing across loops
  f->index = delivered_++;
  // Wait until this frame's time on the wall clock; in short steps so interrupt() is heard.
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    clockStart_ = now - std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(f->timeSec));
  }
  const auto due = clockStart_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(f->timeSec));
  while (!interrupted_ && std::chrono::steady_clock::now() < due)
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(due - std::chrono::steady_clock::now(),
                                                                                std::chrono::milliseconds(20)));
  if (interrupted_) return std::nullopt;
  return f;
}

}  // namespace fc::ui
