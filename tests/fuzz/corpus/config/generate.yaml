# A `mapsim generate --config` file: every key, with the paper preset's values unless noted. Keys left
# out keep the preset's value (--preset, default paper). Lengths in metres, angles in degrees.
seed: 2019              # seeds the procedural city
case: mrmps             # srms, mrms or mrmps: camera names and default formation (SPEC section 6)
world:
  graph: grid           # reference (107 edges), grid, or a road graph JSON file (relative to this file)
  grid: [3, 2, 80]      # NX, NY, spacing of the grid graph
  scene: ""             # a scene file (YAML or mesh) to render instead of the procedural city
  city_detail: 1        # tessellation of round shapes, 1..8
edges:
  split: all            # all, train, val or test
  indices: []           # graph edge indices to fly (empty: every edge of the split)
  max_count: 2          # fly the first N selected edges (0: all)
swarm:
  altitude_m: 40
  speed_mps: 10
  formation_spacing_m: 10  # scales the case's default formation when `agents` is not given
  agents:               # one per drone of the case, in its camera order
    - {offset_m: [-10, -10], yaw_deg: 0, yaw_rate_dps: 6}
    - {offset_m: [-10, 10], yaw_deg: 0, yaw_rate_dps: -6}
    - {offset_m: [10, -10], yaw_deg: 0, yaw_rate_dps: 6}
    - {offset_m: [10, 10], yaw_deg: 0, yaw_rate_dps: -6}
    - {offset_m: [0, 0], yaw_deg: 0, yaw_rate_dps: 0}
camera:
  pitch_deg: 45         # down from the horizon
  hfov_deg: 90
  width: 128
  height: 128
sim:
  step_hz: 10           # the simulation clock
  capture_every: 20     # a frame every N steps (here 0.5 Hz)
  max_frames_per_edge: 3  # 0: the whole edge
render:
  supersampling: 1
  shadows: true
