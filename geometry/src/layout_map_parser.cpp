// Parsing and validation of a layout's `map:` section (internal::ParseMap).
#include "layout_map_parser.h"

#include <cmath>
#include <set>
#include <string>

#include "layout_ranges.h"

namespace uavnav::geometry::internal {
namespace {

using namespace ranges;

// The most features a count or a density can give on a floor of at most largest_ha.
int MostFeatures(const FeatureCount& c, double largest_ha) {
  if (!c.per_ha) return c.count.max;
  return static_cast<int>(std::ceil(c.per_ha->max * largest_ha));
}

// `count` (an integer range) or `per_ha` (a density per hectare of the area's floor).
FeatureCount ReadFeatureCount(const Reader& r, const YAML::Node& map, const std::string& path,
                              double largest_ha) {
  FeatureCount c;
  const bool has_count = map["count"].IsDefined(), has_density = map["per_ha"].IsDefined();
  if (has_count == has_density) {
    r.Fail(Reader::Join(path, "count"),
           has_count ? "give count or per_ha, not both" : "missing (or give per_ha, a density)");
  }
  if (has_count) {
    c.count = ReadIntRange(r, map, path, "count", 0);
  } else {
    c.per_ha = ReadRange(r, map, path, "per_ha", Bound::kNonNegative);
  }
  RequireAtMost(r, Reader::Join(path, has_count ? "count" : "per_ha"), MostFeatures(c, largest_ha),
                kMaxLayoutObstacles);
  return c;
}

// Fails `path.key` unless the range's upper end stays below the smallest area's top.
void RequireBelowTop(const Reader& r, const std::string& path, const std::string& key,
                     double highest, double lowest_top_m) {
  if (highest >= lowest_top_m) {
    r.Fail(Reader::Join(path, key), "must stay below the smallest area's top (" +
                                        FormatNumber(lowest_top_m) +
                                        " m above the floor), reaches " + FormatNumber(highest));
  }
}

ForestSpec ReadForests(const Reader& r, const YAML::Node& k, const std::string& path,
                       double largest_ha) {
  r.CheckKeys(k, path, {"count", "per_ha", "radius", "pillars", "pillar_radius", "height", "gap"});
  ForestSpec f;
  f.count = ReadFeatureCount(r, k, path, largest_ha);
  f.radius_m = ReadRange(r, k, path, "radius", Bound::kPositive);
  f.pillars = ReadIntRange(r, k, path, "pillars", 1);
  RequireAtMost(r, Reader::Join(path, "pillars"), f.pillars.max, kMaxLayoutObstacles);
  f.pillar_radius_m = ReadRange(r, k, path, "pillar_radius", Bound::kPositive);
  f.height_m = ReadRange(r, k, path, "height", Bound::kPositive);
  f.gap_m = r.NumberOr(k, path, "gap", f.gap_m);
  CheckBound(r, Reader::Join(path, "gap"), f.gap_m, Bound::kNonNegative);
  return f;
}

WallSpec ReadWalls(const Reader& r, const YAML::Node& k, const std::string& path,
                   double largest_ha) {
  r.CheckKeys(k, path, {"count", "per_ha", "length", "thickness", "height", "gaps", "gap_width"});
  WallSpec w;
  w.count = ReadFeatureCount(r, k, path, largest_ha);
  w.length_m = ReadRange(r, k, path, "length", Bound::kPositive);
  w.thickness_m = ReadRange(r, k, path, "thickness", Bound::kPositive);
  w.height_m = ReadRange(r, k, path, "height", Bound::kPositive);
  w.gaps = ReadIntRangeOr(r, k, path, "gaps", 0, {1, 1});
  RequireAtMost(r, Reader::Join(path, "gaps"), w.gaps.max, kMaxLayoutObstacles);
  if (w.gaps.max > 0) {
    w.gap_width_m = ReadRange(r, k, path, "gap_width", Bound::kPositive);
    // The openings of the widest kind must fit in the shortest wall, with wall left between.
    const double widest = w.gaps.max * w.gap_width_m.max;
    if (widest >= w.length_m.min) {
      r.Fail(Reader::Join(path, "gap_width"), "the widest openings (" + std::to_string(w.gaps.max) +
                                                  " x " + FormatNumber(w.gap_width_m.max) +
                                                  " m) do not fit in the shortest wall (" +
                                                  FormatNumber(w.length_m.min) + " m)");
    }
  } else if (k["gap_width"].IsDefined()) {
    r.Fail(Reader::Join(path, "gap_width"), "given, but gaps is 0");
  }
  return w;
}

PocketSpec ReadPockets(const Reader& r, const YAML::Node& k, const std::string& path,
                       double largest_ha) {
  r.CheckKeys(k, path, {"count", "per_ha", "width", "depth", "thickness", "height"});
  PocketSpec p;
  p.count = ReadFeatureCount(r, k, path, largest_ha);
  p.width_m = ReadRange(r, k, path, "width", Bound::kPositive);
  p.depth_m = ReadRange(r, k, path, "depth", Bound::kPositive);
  p.thickness_m = ReadRange(r, k, path, "thickness", Bound::kPositive);
  p.height_m = ReadRange(r, k, path, "height", Bound::kPositive);
  return p;
}

OverhangSpec ReadOverhangs(const Reader& r, const YAML::Node& k, const std::string& path,
                           double largest_ha, double lowest_top_m) {
  r.CheckKeys(k, path, {"count", "per_ha", "length", "reach", "thickness", "altitude"});
  OverhangSpec o;
  o.count = ReadFeatureCount(r, k, path, largest_ha);
  o.length_m = ReadRange(r, k, path, "length", Bound::kPositive);
  o.reach_m = ReadRange(r, k, path, "reach", Bound::kPositive);
  o.thickness_m = ReadRange(r, k, path, "thickness", Bound::kPositive);
  o.altitude_m = ReadRange(r, k, path, "altitude", Bound::kPositive);
  RequireBelowTop(r, path, "altitude", o.altitude_m.max + o.thickness_m.max, lowest_top_m);
  return o;
}

CeilingSpec ReadCeilings(const Reader& r, const YAML::Node& k, const std::string& path,
                         double largest_ha, double lowest_top_m) {
  r.CheckKeys(k, path, {"count", "per_ha", "length", "width", "clearance"});
  CeilingSpec c;
  c.count = ReadFeatureCount(r, k, path, largest_ha);
  c.length_m = ReadRange(r, k, path, "length", Bound::kPositive);
  c.width_m = ReadRange(r, k, path, "width", Bound::kPositive);
  c.clearance_m = ReadRange(r, k, path, "clearance", Bound::kPositive);
  // At least 0.5 m of ceiling under the smallest area's top.
  RequireBelowTop(r, path, "clearance", c.clearance_m.max + 0.5, lowest_top_m);
  return c;
}

}  // namespace

std::shared_ptr<const MapSpec> ParseMap(const Reader& r, const YAML::Node& node,
                                        double largest_floor_ha, double lowest_top_m) {
  const std::string path = "layout.map";
  r.RequireMap(node, path);
  r.CheckKeys(node, path,
              {"missions_per_map", "spacing", "forests", "walls", "pockets", "dead_ends",
               "overhangs", "ceilings"});
  auto spec = std::make_shared<MapSpec>();
  spec->missions_per_map = r.PositiveIntegerOr(node, path, "missions_per_map", 10);
  spec->spacing_m = r.NumberOr(node, path, "spacing", spec->spacing_m);
  CheckBound(r, path + ".spacing", spec->spacing_m, Bound::kNonNegative);
  const auto section = [&](const char* key) {
    const YAML::Node k = node[key];
    if (k.IsDefined()) r.RequireMap(k, Reader::Join(path, key));
    return k;
  };
  const auto sub = [&](const char* key) { return Reader::Join(path, key); };
  if (const YAML::Node k = section("forests"); k.IsDefined())
    spec->forests = ReadForests(r, k, sub("forests"), largest_floor_ha);
  if (const YAML::Node k = section("walls"); k.IsDefined())
    spec->walls = ReadWalls(r, k, sub("walls"), largest_floor_ha);
  if (const YAML::Node k = section("pockets"); k.IsDefined())
    spec->pockets = ReadPockets(r, k, sub("pockets"), largest_floor_ha);
  if (const YAML::Node k = section("dead_ends"); k.IsDefined())
    spec->dead_ends = ReadPockets(r, k, sub("dead_ends"), largest_floor_ha);
  if (const YAML::Node k = section("overhangs"); k.IsDefined())
    spec->overhangs = ReadOverhangs(r, k, sub("overhangs"), largest_floor_ha, lowest_top_m);
  if (const YAML::Node k = section("ceilings"); k.IsDefined())
    spec->ceilings = ReadCeilings(r, k, sub("ceilings"), largest_floor_ha, lowest_top_m);
  if (!spec->forests && !spec->walls && !spec->pockets && !spec->dead_ends && !spec->overhangs &&
      !spec->ceilings) {
    r.Fail(path,
           "lists no feature (give forests, walls, pockets, dead_ends, overhangs or ceilings)");
  }
  const int most = MostMapObstacles(*spec, largest_floor_ha);
  if (most > 10 * kMaxLayoutObstacles) {
    r.Fail(path, "a map can hold up to " + std::to_string(most) + " obstacles, more than " +
                     std::to_string(10 * kMaxLayoutObstacles));
  }
  return spec;
}

int MostMapObstacles(const MapSpec& spec, double largest_floor_ha) {
  long long most = 0;
  if (spec.forests)
    most += 1LL * MostFeatures(spec.forests->count, largest_floor_ha) * spec.forests->pillars.max;
  if (spec.walls)
    most += 1LL * MostFeatures(spec.walls->count, largest_floor_ha) * (spec.walls->gaps.max + 1);
  for (const auto* p : {&spec.pockets, &spec.dead_ends})
    if (*p) most += 3LL * MostFeatures((*p)->count, largest_floor_ha);
  if (spec.overhangs) most += 2LL * MostFeatures(spec.overhangs->count, largest_floor_ha);
  if (spec.ceilings) most += MostFeatures(spec.ceilings->count, largest_floor_ha);
  return static_cast<int>(std::min<long long>(most, 1LL << 30));
}

}  // namespace uavnav::geometry::internal
