#include "uavnav/hybrid/disturbances.h"

#include <cmath>
#include <sstream>

#include "uavnav/geometry/config_error.h"
#include "yaml_fields.h"

namespace uavnav::hybrid {
namespace {

using geometry::ConfigError;

// The block's range settings, in key order (one table for reading, checks and writing).
struct RangeKey {
  const char* key;
  DisturbanceRange DisturbanceConfig::*field;
  double max;        // largest allowed value
  bool integer;      // whole numbers only (latency)
  bool positive;     // > 0 (the speed scale) rather than >= 0
};

const std::vector<RangeKey>& RangeKeys() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const std::vector<RangeKey> keys = {
      {"position_noise", &DisturbanceConfig::position_noise, kInf, false, false},
      {"velocity_noise", &DisturbanceConfig::velocity_noise, kInf, false, false},
      {"obstacle_position_noise", &DisturbanceConfig::obstacle_position_noise, kInf, false, false},
      {"obstacle_velocity_noise", &DisturbanceConfig::obstacle_velocity_noise, kInf, false, false},
      {"ray_noise", &DisturbanceConfig::ray_noise, kInf, false, false},
      {"track_loss", &DisturbanceConfig::track_loss, 1.0, false, false},
      {"latency", &DisturbanceConfig::latency, 100.0, true, false},
      {"response_time", &DisturbanceConfig::response_time, 10.0, false, false},
      {"command_gain_error", &DisturbanceConfig::command_gain_error, 0.9, false, false},
      {"wind", &DisturbanceConfig::wind, kInf, false, false},
      {"wind_gust", &DisturbanceConfig::wind_gust, kInf, false, false},
      {"obstacle_speed_scale", &DisturbanceConfig::obstacle_speed_scale, 100.0, false, true},
  };
  return keys;
}

std::string Text(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

std::string Text(const DisturbanceRange& r) {
  return r.min == r.max ? Text(r.min) : "[" + Text(r.min) + ", " + Text(r.max) + "]";
}

DisturbanceRange ReadRange(const core::YamlReader& reader, const YAML::Node& node,
                           const std::string& key) {
  if (node.IsSequence()) {
    const Eigen::Vector2d v = reader.Vector<2>(node, key);
    return {v[0], v[1]};
  }
  if (!node.IsScalar()) reader.Fail(key, "expected a number or [min, max], got " + core::DescribeYaml(node));
  return DisturbanceRange::Fixed(reader.Number(node, key));
}

// A draw in [min, max]: uniform, or a uniform whole number for integer settings.
double Draw(const DisturbanceRange& r, bool integer, core::Rng& rng) {
  if (r.min == r.max) return r.min;
  if (integer) {
    const auto lo = static_cast<int64_t>(r.min), hi = static_cast<int64_t>(r.max);
    return static_cast<double>(lo + static_cast<int64_t>(rng.UniformInt(hi - lo + 1)));
  }
  return rng.Uniform(r.min, r.max);
}

// The random streams of an episode (core::MixSeed of the episode seed).
enum Stream : uint64_t { kLevelStream = 0xD1, kWindStream, kTrackStream, kNoiseStream };

}  // namespace

bool DisturbanceConfig::Enabled() const {
  for (const RangeKey& k : RangeKeys()) {
    const DisturbanceRange& r = this->*k.field;
    if (k.field == &DisturbanceConfig::obstacle_speed_scale ? (r.min != 1.0 || r.max != 1.0)
                                                            : r.Any()) {
      return true;
    }
  }
  return false;
}

bool DisturbanceConfig::EstimatesState() const {
  return position_noise.Any() || velocity_noise.Any() || obstacle_position_noise.Any() ||
         obstacle_velocity_noise.Any() || ray_noise.Any() || track_loss.Any() || latency.Any();
}

void DisturbanceConfig::Validate(const std::string& source) const {
  for (const RangeKey& k : RangeKeys()) {
    const DisturbanceRange& r = this->*k.field;
    const std::string key = std::string("disturbances.") + k.key;
    if (!std::isfinite(r.min) || !std::isfinite(r.max)) {
      throw ConfigError(source, key, "must be finite, got " + Text(r));
    }
    if (r.min > r.max) throw ConfigError(source, key, "needs min <= max, got " + Text(r));
    if (k.positive ? !(r.min > 0.0) : !(r.min >= 0.0)) {
      throw ConfigError(source, key, std::string("must be ") + (k.positive ? "> 0" : ">= 0") +
                                         ", got " + Text(r));
    }
    if (r.max > k.max) throw ConfigError(source, key, "must be <= " + Text(k.max) + ", got " + Text(r));
    if (k.integer && (r.min != std::floor(r.min) || r.max != std::floor(r.max))) {
      throw ConfigError(source, key, "must be a whole number of physics steps, got " + Text(r));
    }
  }
  if (track_loss_decisions < 1 || track_loss_decisions > 1000) {
    throw ConfigError(source, "disturbances.track_loss_decisions",
                      "must be in [1, 1000], got " + std::to_string(track_loss_decisions));
  }
  if (!std::isfinite(wind_gust_time_s) || !(wind_gust_time_s > 0.0)) {
    throw ConfigError(source, "disturbances.wind_gust_time", "must be > 0, got " + Text(wind_gust_time_s));
  }
}

DisturbanceConfig DisturbancesFromYaml(const YAML::Node& node, const std::string& source,
                                       const std::string& section) {
  DisturbanceConfig config;
  if (!node || node.IsNull()) return config;
  const core::YamlReader reader(source);
  reader.RequireMap(node, section);
  for (const auto& item : node) {
    const std::string name = reader.Key(item.first, section);
    const std::string key = core::YamlReader::Join(section, name);
    if (name == "track_loss_decisions") {
      config.track_loss_decisions = reader.Integer(item.second, key);
      continue;
    }
    if (name == "wind_gust_time") {
      config.wind_gust_time_s = reader.Number(item.second, key);
      continue;
    }
    bool known = false;
    for (const RangeKey& k : RangeKeys()) {
      if (name != k.key) continue;
      config.*k.field = ReadRange(reader, item.second, key);
      known = true;
    }
    if (!known) {
      std::string allowed;
      for (const RangeKey& k : RangeKeys()) allowed += std::string(k.key) + ", ";
      reader.Fail(key, "unknown key (allowed: " + allowed + "track_loss_decisions, wind_gust_time)");
    }
  }
  config.Validate(source);
  return config;
}

DisturbanceConfig DisturbancesFromYamlText(const std::string& text, const std::string& source) {
  return DisturbancesFromYaml(core::LoadYamlText(text, source), source);
}

DisturbanceConfig LoadDisturbances(const std::string& path) {
  const YAML::Node root = internal::LoadYamlMapFile(path);
  if (root.IsMap() && root.size() == 1 && root["disturbances"]) {
    return DisturbancesFromYaml(root["disturbances"], path);
  }
  return DisturbancesFromYaml(root, path);
}

std::map<std::string, std::string> FieldValues(const DisturbanceConfig& config) {
  std::map<std::string, std::string> values;
  if (!config.Enabled()) return values;
  const DisturbanceConfig off;
  for (const RangeKey& k : RangeKeys()) {
    const DisturbanceRange& r = config.*k.field;
    const DisturbanceRange& o = off.*k.field;
    if (r.min != o.min || r.max != o.max) values[std::string("disturbances.") + k.key] = Text(r);
  }
  if (config.track_loss.Any()) {
    values["disturbances.track_loss_decisions"] = std::to_string(config.track_loss_decisions);
  }
  if (config.wind_gust.Any()) values["disturbances.wind_gust_time"] = Text(config.wind_gust_time_s);
  return values;
}

DisturbanceProcess::DisturbanceProcess(const DisturbanceConfig& config, uint64_t episode_seed)
    : track_loss_decisions_(config.track_loss_decisions),
      gust_time_s_(config.wind_gust_time_s),
      wind_rng_(core::MixSeed(episode_seed, kWindStream)),
      track_rng_(core::MixSeed(episode_seed, kTrackStream)),
      noise_rng_(core::MixSeed(episode_seed, kNoiseStream)) {
  // Every range takes a draw (fixed ones none), in key order: a level is a function of the
  // config and the seed alone.
  core::Rng rng(core::MixSeed(episode_seed, kLevelStream));
  DisturbanceLevel& l = level_;
  l.position_noise_m = Draw(config.position_noise, false, rng);
  l.velocity_noise_mps = Draw(config.velocity_noise, false, rng);
  l.obstacle_position_noise_m = Draw(config.obstacle_position_noise, false, rng);
  l.obstacle_velocity_noise_mps = Draw(config.obstacle_velocity_noise, false, rng);
  l.ray_noise_m = Draw(config.ray_noise, false, rng);
  l.track_loss = Draw(config.track_loss, false, rng);
  l.latency_steps = static_cast<int>(Draw(config.latency, true, rng));
  l.response_time_s = Draw(config.response_time, false, rng);
  const double gain_error = Draw(config.command_gain_error, false, rng);
  if (gain_error > 0.0) {
    for (int i = 0; i < 3; ++i) l.command_gain[i] = rng.Uniform(1.0 - gain_error, 1.0 + gain_error);
  }
  const double wind_speed = Draw(config.wind, false, rng);
  if (wind_speed > 0.0) {
    const double heading = rng.Uniform(0.0, 6.283185307179586);
    l.mean_wind = wind_speed * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  }
  l.wind_gust_mps = Draw(config.wind_gust, false, rng);
  l.obstacle_speed_scale = Draw(config.obstacle_speed_scale, false, rng);
  // The gusts start from their stationary distribution.
  if (l.wind_gust_mps > 0.0) {
    for (int i = 0; i < 3; ++i) gust_[i] = wind_rng_.Normal(0.0, l.wind_gust_mps);
  }
  wind_ = l.mean_wind + gust_;
}

void DisturbanceProcess::AdvanceWind(double dt) {
  if (!(level_.wind_gust_mps > 0.0)) return;
  // Exact OU step: x' = a·x + σ·sqrt(1 − a²)·N, a = exp(−dt/T): stationary σ for any dt.
  const double a = std::exp(-dt / gust_time_s_);
  const double s = level_.wind_gust_mps * std::sqrt(1.0 - a * a);
  for (int i = 0; i < 3; ++i) gust_[i] = a * gust_[i] + s * wind_rng_.Normal();
  wind_ = level_.mean_wind + gust_;
}

Eigen::Vector3d DisturbanceProcess::Noise(double sigma) {
  if (!(sigma > 0.0)) return Eigen::Vector3d::Zero();
  double n[3];
  noise_rng_.FillNormal(n, 3);
  return sigma * Eigen::Vector3d(n[0], n[1], n[2]);
}

double DisturbanceProcess::Noise1(double sigma) {
  return sigma > 0.0 ? sigma * noise_rng_.Normal() : 0.0;
}

void DisturbanceProcess::AdvanceTracks(const std::vector<int>& moving, int num_obstacles) {
  if (!(level_.track_loss > 0.0)) return;
  lost_for_.resize(num_obstacles, 0);
  for (int i : moving) {
    if (lost_for_[i] > 0) {
      --lost_for_[i];
    } else if (track_rng_.Uniform() < level_.track_loss) {
      lost_for_[i] = 1 + static_cast<int>(track_rng_.UniformInt(track_loss_decisions_));
    }
  }
}

}  // namespace uavnav::hybrid
