#pragma once
// Swarm flights (SPEC section 5): the formation's centre flies an edge from its start to its end at a
// constant altitude and speed; each drone keeps its formation offset (in the frame of the edge: along,
// across to the left) and turns at its own yaw rate. The simulation clock steps at a fixed rate and a
// frame is captured every N steps. Poses are closed-form in the step number, so any process computes
// bit-identical poses for any frame.
#include <vector>

#include "mapsim/generator/config.hpp"
#include "mapsim/scenes/road_graph.hpp"

namespace mapsim {

// The fixed camera mount: camera (OpenCV) looking along body x, pitched down by `pitch_deg`.
Pose body_from_camera(double pitch_deg);

// The number of frames captured along an edge: every capture step while the centre is on the edge.
int frames_on_edge(const RoadEdge& edge, const GenerateConfig& config);

struct CapturedFrame {
  int frame = 0;                        // 0-based along the edge
  int64_t step = 0;                     // simulation step
  double time_s = 0;                    // step / step_hz
  std::vector<Pose> world_from_body;    // one per agent
  std::vector<Pose> world_from_camera;  // world_from_body * body_from_camera
};

CapturedFrame capture_frame(const RoadEdge& edge, const GenerateConfig& config, int frame);

}  // namespace mapsim
