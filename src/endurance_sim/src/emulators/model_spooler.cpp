#include "endurance_sim/emulators/device_models.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "model_util.h"

namespace endurance_sim {
namespace emulators {

// --------------------------------------------------------------------------------- spooler
SpoolerModel::SpoolerModel(const SpoolerConfig& config) : config_(config) {}

double SpoolerModel::payout() const { return std::max(0.0, position_ / config_.counts_per_meter); }

double SpoolerModel::current() const {
  if (!loaded_) {
    return config_.unloaded_current;
  }
  return config_.idle_current +
         config_.current_per_speed * std::abs(velocity_) / config_.counts_per_meter;
}

std::string SpoolerModel::handle(const std::uint8_t* data, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    const char ch = static_cast<char>(data[i]);
    if (ch == '\r' || ch == '\n') {
      if (!line_.empty()) {
        out += reply(line_);
      }
      line_.clear();
    } else if (line_.size() < 64) {
      line_ += ch;
    }
  }
  return out;
}

std::string SpoolerModel::reply(const std::string& line) {
  copley::Reply r;
  const std::optional<copley::Command> c = copley::CopleyParser::parseCommand(line);
  if (!c) {
    r.type = copley::Reply::Type::kError;
    r.error_code = 3;  // unknown command
    return copley::encodeReply(r);
  }
  const double max_counts_per_s = config_.max_speed * config_.counts_per_meter;
  if (c->type == copley::Command::Type::kGet) {
    r.type = copley::Reply::Type::kValue;
    switch (c->reg) {
      case copley::kRegMotorPosition:
        r.value = positionCounts();
        break;
      case copley::kRegActualCurrent:
        r.value = std::llround(current() / copley::kCurrentAmpsPerUnit);
        break;
      case copley::kRegEventStatus:
        r.value = moving_ ? (1 << 27) : 0;  // bit 27: trajectory generator running
        break;
      case copley::kRegLatchedFaults:
        r.value = 0;
        break;
      case copley::kRegDesiredState:
        r.value = desired_state_;
        break;
      default:
        r.type = copley::Reply::Type::kError;
        r.error_code = 3;
    }
    return copley::encodeReply(r);
  }
  r.type = copley::Reply::Type::kOk;
  if (c->type == copley::Command::Type::kTrajectory) {
    moving_ = c->value == 1 && desired_state_ == copley::kStatePosition;
    return copley::encodeReply(r);
  }
  const double v = static_cast<double>(c->value);
  switch (c->reg) {
    case copley::kRegDesiredState:
      desired_state_ = c->value;
      moving_ = false;
      break;
    case copley::kRegProgrammedVelocity:
      programmed_velocity_ = std::max(-max_counts_per_s, std::min(max_counts_per_s, v / 10.0));
      break;
    case copley::kRegTrajectoryPosition:
      target_ = v;
      break;
    case copley::kRegTrajectoryMaxVelocity:
      move_velocity_ = std::min(max_counts_per_s, v / 10.0);
      break;
    case copley::kRegTrajectoryMaxAccel:
      move_accel_ = v * 10.0;
      break;
    case copley::kRegTrajectoryMaxDecel:
    case copley::kRegProfileType:
    case copley::kRegLatchedFaults:
      break;
    default:
      r.type = copley::Reply::Type::kError;
      r.error_code = 10;
  }
  return copley::encodeReply(r);
}

double SpoolerModel::advanceTo(double time) {
  if (!std::isfinite(time)) {
    return 0.0;
  }
  if (!have_time_ || time < time_) {
    have_time_ = true;
    time_ = time;
    return 0.0;
  }
  double dt = time - time_;
  time_ = time;
  if (dt > kMaxGap) {
    return dt;
  }
  while (dt > 0.0) {
    const double h = std::min(dt, kMaxStep);
    step(h);
    dt -= h;
  }
  return 0.0;
}

void SpoolerModel::step(double dt) {
  double v = 0.0;
  if (desired_state_ == copley::kStateVelocity) {
    v = programmed_velocity_;
  } else if (desired_state_ == copley::kStatePosition && moving_) {
    const double error = target_ - position_;
    const double speed = move_velocity_ > 0.0 ? move_velocity_ : 0.0;
    // Trapezoid: decelerate so as to stop on the target.
    const double a = move_accel_ > 0.0 ? move_accel_ : 1.0e9;
    const double stop_speed = std::sqrt(2.0 * a * std::abs(error));
    v = std::copysign(std::min(speed, stop_speed), error);
    if (std::abs(error) <= std::abs(v) * dt) {
      position_ = target_;
      v = 0.0;
      moving_ = false;
    }
  }
  position_ += v * dt;
  const double max_counts = config_.max_payout * config_.counts_per_meter;
  position_ = std::max(0.0, std::min(max_counts, position_));
  velocity_ = v;
}

}  // namespace emulators
}  // namespace endurance_sim
