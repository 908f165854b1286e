#pragma once
// The failure zones of a results folder as the final picture draws them: the
// same zones and planes as summary.json's metrics (docs/metrics.md), computed
// from the saved files by the metrics code, so the picture and the numbers agree.
#include <vector>

#include "metrics/cell_grid.hpp"
#include "metrics/failure_zone.hpp"
#include "metrics/plane_angle.hpp"
#include "pictures/bin_picture.hpp"
#include "pictures/saved_run.hpp"

namespace soilbin::pictures {

// The cell edges between the zone and the rest of the grid: its outline, holes included.
std::vector<std::pair<Vec2, Vec2>> zone_edges_m(const metrics::CellGrid& grid, const metrics::FailureZone& zone);

// The enclosing plane (enclosing_deg) from the tip up to the top of the
// zone's highest row; none for a plane the metrics leave null.
void set_plane(ZoneOutline& outline, const metrics::FailurePlane& plane);

// One per scenario tool, in order.
std::vector<ZoneOutline> zone_outlines(const SavedRun& run);

}  // namespace soilbin::pictures
