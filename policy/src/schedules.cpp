#include "uavnav/policy/schedules.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace uavnav::policy {
namespace {

[[noreturn]] void Bad(const char* type, const char* field, const char* rule, double value) {
  std::ostringstream msg;
  msg << type << "." << field << ": " << rule << ", got " << value;
  throw std::invalid_argument(msg.str());
}

bool InUnit(double v) { return v >= 0.0 && v <= 1.0; }

}  // namespace

void ExplorationConfig::Validate() const {
  const char* t = "ExplorationConfig";
  if (!InUnit(epsilon_initial)) Bad(t, "epsilon_initial", "must be in [0, 1]", epsilon_initial);
  if (!InUnit(epsilon_min)) Bad(t, "epsilon_min", "must be in [0, 1]", epsilon_min);
  if (!(epsilon_decay > 0.0 && epsilon_decay <= 1.0))
    Bad(t, "epsilon_decay", "must be in (0, 1]", epsilon_decay);
  if (!(noise_sigma0 >= 0.0) || !std::isfinite(noise_sigma0))
    Bad(t, "noise_sigma0", "must be >= 0", noise_sigma0);
  if (!(noise_sigma_min >= 0.0) || !std::isfinite(noise_sigma_min)) {
    Bad(t, "noise_sigma_min", "must be >= 0", noise_sigma_min);
  }
  if (!(noise_decay > 0.0 && noise_decay <= 1.0))
    Bad(t, "noise_decay", "must be in (0, 1]", noise_decay);
}

ExplorationSchedule::ExplorationSchedule(const ExplorationConfig& config) : config_(config) {
  config_.Validate();
}

double ExplorationSchedule::epsilon(int64_t episode) const {
  return std::max(
      config_.epsilon_min,
      config_.epsilon_initial * std::pow(config_.epsilon_decay, static_cast<double>(episode)));
}

double ExplorationSchedule::noise_sigma(int64_t episode) const {
  return std::max(
      config_.noise_sigma_min,
      config_.noise_sigma0 * std::pow(config_.noise_decay, static_cast<double>(episode)));
}

void ExplorationSchedule::Perturb(int64_t episode, Rng& rng, Eigen::Ref<Action> action) const {
  if (rng.Uniform() < epsilon(episode)) {
    for (Eigen::Index i = 0; i < action.size(); ++i)
      action(i) = static_cast<float>(rng.Uniform(-1.0, 1.0));
    return;
  }
  const double sigma = noise_sigma(episode);
  if (sigma <= 0.0) return;
  for (Eigen::Index i = 0; i < action.size(); ++i) {
    action(i) = static_cast<float>(std::clamp(action(i) + sigma * rng.Normal(), -1.0, 1.0));
  }
}

void LrScheduleConfig::Validate() const {
  const char* t = "LrScheduleConfig";
  if (type != "exponential" && type != "linear" && type != "constant") {
    throw std::invalid_argument(
        std::string(t) + ".type: must be exponential, linear or constant, got '" + type + "'");
  }
  if (!(decay > 0.0 && decay <= 1.0)) Bad(t, "decay", "must be in (0, 1]", decay);
  if (!(floor > 0.0 && floor <= 1.0)) Bad(t, "floor", "must be in (0, 1]", floor);
  if (!(linear_episodes > 0.0) || !std::isfinite(linear_episodes)) {
    Bad(t, "linear_episodes", "must be > 0", linear_episodes);
  }
}

LrSchedule::LrSchedule(const LrScheduleConfig& config) : config_(config) { config_.Validate(); }

double LrSchedule::Lambda(int64_t episode) const {
  const double k = static_cast<double>(episode);
  if (config_.type == "constant") return 1.0;
  if (config_.type == "linear") return std::max(config_.floor, 1.0 - k / config_.linear_episodes);
  return std::max(config_.floor, std::pow(config_.decay, k));
}

}  // namespace uavnav::policy
