#pragma once
/**
 * @file
 * Whole-area maps in the layout generator (DESIGN §14, `layout.map`): static features placed
 * over the whole flight area, independent of the mission, then several missions per map.
 *
 * Layout index i flies map i / missions_per_map. A map is drawn from its own stream (of
 * layout.seed and the map index, apart from the missions' stream of layout.seed and i), so
 * every mission of a map sees the same area and obstacles; the mission (start, goal, the
 * corridor obstacles and the moving ones) is then drawn as for any layout, with the map's
 * obstacles counting as static obstacles in every constraint (endpoint clearance, cuts, the
 * path check).
 *
 * Algorithm of a map: the area (layout.area, when given) from the map stream; then, kind by
 * kind in the order forests, walls, pockets, dead_ends, overhangs, ceilings, the count (or
 * its density per hectare of the area's floor, rounded stochastically) of features, each with
 * its sizes uniform in their ranges, a uniform heading, and its centre uniform over the area's
 * floor. A feature is redrawn (at most max_attempts times) until its footprint (a rectangle
 * that holds it, grown by spacing / 2 on every side) overlaps none of the features placed
 * before it, so that features keep `spacing` apart; one that finds no place is left out (the
 * map holds fewer). Every part stands on the floor (z = bounds.min.z) unless said.
 */

#include <optional>

#include "uavnav/geometry/layout.h"

namespace uavnav::geometry {

/** How many features of one kind a map holds: a count, or a density per hectare. */
struct FeatureCount {
  /** Features per map (when per_ha is absent). */
  IntRange count;
  /**
   * Features per hectare (10 000 m²) of the area's floor instead: u ~ U(per_ha), the count
   * floor(u·A) plus one with the fractional part's probability (A in hectares).
   */
  std::optional<Range> per_ha;
};

/** Pillar forests (`map.forests`): clusters of vertical cylinders standing on the floor. */
struct ForestSpec {
  /** Forests per map. */
  FeatureCount count;
  /** Radius of the disc the pillars' axes are drawn in, metres. */
  Range radius_m;
  /** Pillars per forest (each redrawn until it keeps gap_m from the others, else left out). */
  IntRange pillars;
  /** Pillar radius, metres. */
  Range pillar_radius_m;
  /** Pillar height from the floor, metres. */
  Range height_m;
  /** Smallest surface-to-surface gap between two pillars of a forest, metres. */
  double gap_m = 5.0;
};

/** Walls with gaps (`map.walls`): a vertical slab on the floor cut by openings. */
struct WallSpec {
  /** Walls per map. */
  FeatureCount count;
  /** Overall length including the gaps, metres. */
  Range length_m;
  /** Thickness, metres. */
  Range thickness_m;
  /** Height from the floor, metres. */
  Range height_m;
  /** Openings per wall (0: a solid wall). */
  IntRange gaps{1, 1};
  /** Width of each opening, metres. */
  Range gap_width_m;
};

/**
 * U-shaped pockets (`map.pockets`) and dead ends (`map.dead_ends`, the same shape, long and
 * narrow): a back wall and two side walls on the floor, open on one side.
 */
struct PocketSpec {
  /** Pockets per map. */
  FeatureCount count;
  /** Inner width between the side walls, metres. */
  Range width_m;
  /** Inner depth from the opening to the back wall, metres. */
  Range depth_m;
  /** Wall thickness, metres. */
  Range thickness_m;
  /** Wall height from the floor, metres. */
  Range height_m;
};

/**
 * Overhangs (`map.overhangs`): a horizontal slab whose underside is at `altitude`, carried by
 * a wall from the floor along one of its long edges: a shelf the UAV can fly under into a
 * dead end closed from above.
 */
struct OverhangSpec {
  /** Overhangs per map. */
  FeatureCount count;
  /** Slab length along its support wall, metres. */
  Range length_m;
  /** Slab reach out from the support wall, metres. */
  Range reach_m;
  /** Slab thickness (and the support wall's thickness), metres. */
  Range thickness_m;
  /** Altitude of the slab's underside, metres above the floor. */
  Range altitude_m;
};

/**
 * Low ceilings (`map.ceilings`): a block from a low underside up to the area's top, so that
 * the UAV flies under it (through a gap of `clearance` above the floor) or around it.
 */
struct CeilingSpec {
  /** Ceilings per map. */
  FeatureCount count;
  /** Footprint length, metres. */
  Range length_m;
  /** Footprint width, metres. */
  Range width_m;
  /** Altitude of the underside, metres above the floor. */
  Range clearance_m;
};

/** A layout's `map:` section. */
struct MapSpec {
  /** Layout index i flies map i / missions_per_map (>= 1). */
  int missions_per_map = 10;
  /** Smallest gap between two features' footprints, metres. */
  double spacing_m = 2.0;
  /** Pillar forests; absent: none. */
  std::optional<ForestSpec> forests;
  /** Walls with gaps. */
  std::optional<WallSpec> walls;
  /** U-shaped pockets. */
  std::optional<PocketSpec> pockets;
  /** Dead ends (long, narrow pockets). */
  std::optional<PocketSpec> dead_ends;
  /** Overhangs (shelves). */
  std::optional<OverhangSpec> overhangs;
  /** Low ceilings. */
  std::optional<CeilingSpec> ceilings;
};

/** The map index of layout `layout_index`: layout_index / missions_per_map (itself without a map).
 */
uint64_t MapIndex(const LayoutSpec& spec, uint64_t layout_index);

}  // namespace uavnav::geometry
