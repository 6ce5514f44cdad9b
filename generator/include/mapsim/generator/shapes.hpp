#pragma once
// The 3D-shape case of `mapsim generate` (SPEC section 6; docs/dataset-format.md, "The 3D-shape case"):
// the MVCNN rig's views of every model, rendered once, and trials of 9 agents in 3 triplets (3 views
// of one model each), one view per triplet degraded. The same work units, resume, shards and MPI ranks
// as the swarm cases, so the bytes never depend on how the work was split.
#include <vector>

#include "mapsim/common/math.hpp"
#include "mapsim/generator/dataset.hpp"

namespace mapsim {

// world_from_camera of the rig's cameras, looking at the origin with image up towards +z: camera k at
// azimuth k * 360 / views degrees (counter-clockwise from +x seen from above), `elevation_deg` above the
// horizon, `distance` from the origin (unitless, as the models).
std::vector<Pose> mvcnn_rig(int views, double elevation_deg, double distance);

// The rig's distance for a horizontal field of view: the unit sphere spans 90% of the image width.
double rig_distance(double hfov_deg);

// Throws mapsim::Error naming the `shapes` key (or the source folder) for a config that cannot be made,
// an output folder that holds something else, and for I/O failures.
GenerateSummary generate_shapes_dataset(const GenerateConfig& config, const GenerateOptions& options);

}  // namespace mapsim
