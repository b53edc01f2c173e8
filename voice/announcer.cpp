#include "voice/announcer.h"

#include <algorithm>

namespace handover::voice {

bool Announcer::recentlySaid(double now_s, const std::string& text) const {
  return text == last_text_ && now_s - last_text_s_ < settings_.repeat_window_s;
}

bool Announcer::push(double now_s, const std::string& text, bool urgent) {
  if (text.empty())
    return false;
  const bool waiting_urgent = std::any_of(urgent_.begin(), urgent_.end(),
                                          [&](const Utterance& u) { return u.text == text; });
  const bool being_said = current_ && current_->text == text;
  // An urgent repeat of a normal one being said is still said again, urgently: it may have
  // been the start of a sentence the person missed, and errors must not wait.
  const bool merge = waiting_urgent || (being_said && (current_->urgent || !urgent)) ||
                     (normal_ && normal_->text == text && !urgent) ||
                     (!being_said && recentlySaid(now_s, text));
  if (merge) {
    ++merged_;
    return false;
  }
  Utterance u{next_id_++, text, urgent};
  if (urgent) {
    if (normal_) {  // what the robot was about to say no longer holds
      normal_.reset();
      ++replaced_;
    }
    urgent_.push_back(std::move(u));
  } else {
    if (normal_)
      ++replaced_;
    normal_ = std::move(u);
  }
  return true;
}

Announcer::Step Announcer::poll(double now_s) {
  Step step;
  if (!urgent_.empty() && current_ && !current_->urgent) {
    step.interrupt = std::move(current_);
    current_.reset();
  }
  if (current_)
    return step;
  if (!urgent_.empty()) {
    current_ = std::move(urgent_.front());
    urgent_.pop_front();
  } else if (normal_ && now_s >= last_normal_start_s_ + settings_.min_interval_s) {
    current_ = std::move(normal_);
    normal_.reset();
    last_normal_start_s_ = now_s;
  }
  if (current_) {
    last_text_ = current_->text;
    last_text_s_ = now_s;
    step.start = current_;
  }
  return step;
}

void Announcer::finished(double now_s) {
  if (current_) {
    // The repeat window counts from the end of what was said.
    last_text_ = current_->text;
    last_text_s_ = now_s;
  }
  current_.reset();
}

void Announcer::clear() {
  current_.reset();
  urgent_.clear();
  normal_.reset();
}

std::optional<double> Announcer::nextDueS() const {
  if (current_ || !urgent_.empty() || !normal_)
    return std::nullopt;  // due at once (urgent), at the current's end, or never
  return last_normal_start_s_ + settings_.min_interval_s;
}

}  // namespace handover::voice
