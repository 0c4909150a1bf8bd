#include "cli_util.h"

#include <cmath>
#include <sstream>

#include "uavnav/geometry/config_error.h"

namespace uavnav::apps {

Eigen::Vector3d ParsePoint(const std::string& flag, const std::string& text) {
  Eigen::Vector3d p;
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3) break;
    size_t used = 0;
    try {
      p[n] = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(p[n])) break;
    ++n;
  }
  if (n != 3 || in.rdbuf()->in_avail() > 0 || (!text.empty() && text.back() == ',')) {
    throw geometry::ConfigError("command line", flag, "expected x,y,z (three finite numbers), got '" + text + "'");
  }
  return p;
}

Json ToJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

void PrintJson(const Json& json) { std::cout << json.dump(2) << "\n"; }

}  // namespace uavnav::apps
