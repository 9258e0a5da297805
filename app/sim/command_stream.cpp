#include "sim/command_stream.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ppfc/error.hpp"

namespace ppfc::app {

CommandStream::CommandStream(int dof, CommandStreamConfig config) : config_(std::move(config)) {
  if (dof <= 0) throw Error("command stream: no joints");
  if (!(config_.dt > 0) || !(config_.command_period >= config_.dt)) {
    throw Error(
        "command stream: the sample period must be positive and at most the command "
        "period, found " +
        std::to_string(config_.dt) + " s and " + std::to_string(config_.command_period) + " s");
  }
  if (!(config_.latency >= 0) || !std::isfinite(config_.latency)) {
    throw Error("command stream: latency must be finite and >= 0, found " +
                std::to_string(config_.latency));
  }
  const Eigen::Index v = config_.velocity_limit.size(), a = config_.acceleration_limit.size(),
                     j = config_.jerk_limit.size();
  const bool none = v == 0 && a == 0 && j == 0, all = v == dof && a == dof && j == dof;
  if (!none && !all) {
    throw Error("command stream: velocity, acceleration and jerk limits for every one of the " +
                std::to_string(dof) + " joints or for none");
  }
  if (all && ((config_.velocity_limit.array() <= 0).any() ||
              (config_.acceleration_limit.array() <= 0).any() ||
              (config_.jerk_limit.array() <= 0).any())) {
    throw Error("command stream: limits must be positive");
  }
  ramp_samples_ = std::max(1, static_cast<int>(std::lround(config_.command_period / config_.dt)));
  delay_samples_ = config_.latency / config_.dt;
  ramp_start_ = target_ = wanted_ = sent_ = accel_ = received_ = Eigen::VectorXd::Zero(dof);
  history_.assign(static_cast<std::size_t>(std::ceil(delay_samples_)) + 2,
                  Eigen::VectorXd::Zero(dof));
  reset();
}

void CommandStream::reset() {
  ramp_start_.setZero();
  target_.setZero();
  wanted_.setZero();
  sent_.setZero();
  accel_.setZero();
  received_.setZero();
  for (Eigen::VectorXd& h : history_) h.setZero();
  newest_ = 0;
  ramp_left_ = 0;
  limited_ = 0;
}

void CommandStream::set_command(const Eigen::Ref<const Eigen::VectorXd>& qd_cmd) {
  // the ramp starts where the previous one was heading
  ramp_start_ = target_;
  target_ = qd_cmd;
  ramp_left_ = ramp_samples_;
}

// per joint: limit the jerk, then the acceleration, then integrate
void CommandStream::limit(const Eigen::VectorXd& wanted) {
  const double dt = config_.dt;
  if (config_.jerk_limit.size() == 0) {
    accel_ = (wanted - sent_) / dt;
    sent_ = wanted;
    return;
  }
  for (Eigen::Index i = 0; i < sent_.size(); ++i) {
    const double v_max = config_.velocity_limit(i), a_max = config_.acceleration_limit(i),
                 j_max = config_.jerk_limit(i);
    const double jerk = std::clamp(((wanted(i) - sent_(i)) / dt - accel_(i)) / dt, -j_max, j_max);
    // from acceleration a, taking it to 0 at j_max one sample at a time, the
    // velocity still grows by about a^2 / (2 j_max) + 1.5 a dt (this sample
    // included): the acceleration that can still stop at the velocity limit
    const auto stoppable = [&](double room) {
      room = std::max(0.0, room);
      return j_max * (std::sqrt(2.25 * dt * dt + 2 * room / j_max) - 1.5 * dt);
    };
    const double a_hi = std::min(a_max, stoppable(v_max - sent_(i)));
    const double a_lo = -std::min(a_max, stoppable(v_max + sent_(i)));
    const double a = std::clamp(accel_(i) + jerk * dt, a_lo, a_hi);
    const double v = sent_(i) + a * dt;
    if (std::abs(v - wanted(i)) > 1e-12 * std::max(1.0, std::abs(wanted(i)))) ++limited_;
    accel_(i) = a;
    sent_(i) = v;
  }
}

const Eigen::VectorXd& CommandStream::next() {
  // 1. the interpolated command
  if (ramp_left_ > 0) {
    --ramp_left_;
    const double f = 1.0 - static_cast<double>(ramp_left_) / ramp_samples_;
    wanted_ = ramp_start_ + f * (target_ - ramp_start_);
  } else {
    wanted_ = target_;
  }
  // 2. the limiter
  limit(wanted_);
  // 3. the delay line
  newest_ = (newest_ + 1) % history_.size();
  history_[newest_] = sent_;
  const std::size_t whole = static_cast<std::size_t>(std::floor(delay_samples_));
  const double frac = delay_samples_ - static_cast<double>(whole);
  const std::size_t n = history_.size();
  const Eigen::VectorXd& late = history_[(newest_ + n - whole) % n];
  if (frac == 0.0) {
    received_ = late;
  } else {
    const Eigen::VectorXd& later = history_[(newest_ + 2 * n - whole - 1) % n];
    received_ = (1.0 - frac) * late + frac * later;
  }
  return received_;
}

}  // namespace ppfc::app
