# A `mapsim generate --config` file with every key. Each value is the paper preset's, except those
# marked "(paper: X)", which make this file a small, quick run; tests/generator/config_test.cpp holds
# the marks to the preset. Keys left out keep the preset's value (--preset, default paper). Lengths in
# metres, angles in degrees, rates per second.
seed: 2019              # seeds the procedural city
case: mrmps             # srms, mrms or mrmps: camera names and default formation (SPEC section 6); or shapes
world:
  graph: grid           # (paper: reference) reference (107 edges), grid, or a road graph JSON file (relative to this file)
  grid: [3, 2, 80]      # NX, NY, spacing of the grid graph
  scene: ""             # a scene file (YAML or mesh) to render instead of the procedural city
  city_detail: 1        # tessellation of round shapes, 1..8
edges:
  split: all            # all, train, val or test
  indices: []           # graph edge indices to fly (empty: every edge of the split)
  max_count: 2          # (paper: 0) fly the first N selected edges (0: all)
swarm:
  altitude_m: 40
  speed_mps: 10         # (paper: 5)
  formation_spacing_m: 10  # scales the case's default formation when `agents` is not given
  agents:               # one per drone of the case, in its camera order (these: mrmps's default formation)
    - {offset_m: [-10, -10], yaw_deg: 0, yaw_rate_dps: 6}
    - {offset_m: [-10, 10], yaw_deg: 0, yaw_rate_dps: -6}
    - {offset_m: [10, -10], yaw_deg: 0, yaw_rate_dps: 6}
    - {offset_m: [10, 10], yaw_deg: 0, yaw_rate_dps: -6}
    - {offset_m: [0, 0], yaw_deg: 0, yaw_rate_dps: 0}
camera:
  pitch_deg: 45         # down from the horizon
  hfov_deg: 90
  width: 128            # (paper: 512)
  height: 128           # (paper: 512)
sim:
  step_hz: 10           # (paper: 30) the simulation clock
  capture_every: 20     # (paper: 30) a frame every N steps (here 0.5 Hz)
  max_frames_per_edge: 3  # (paper: 0) 0: the whole edge
render:
  supersampling: 1      # N x N RGB samples per pixel
  shadows: true
degradation:            # which images are degraded, and how (docs/dataset-format.md, "Degradations")
  fraction: 0.5         # srms: of the target's frames; mrms, mrmps: each agent's chance; shapes: unused
  options:              # picked by weight; severity in [0, 1]
    - {name: gaussian_noise, severity: 1, weight: 1}
    - {name: occlusion, severity: 1, weight: 1}
shapes:                 # the 3D-shape case only (case: shapes)
  source: cad           # cad (the procedural library) or a ModelNet40 folder
  classes: []           # ModelNet40 class names (empty: all 40)
  models_per_class: 100 # cad source: models made per class, train and test
  test_fraction: 0.2    # cad source: the last models of a class are test
  val_fraction: 0.1     # the last of a class's train models are val models
  views: 12             # cameras every 360/views degrees around the up axis
  elevation_deg: 30
  size: 224             # square images
  hfov_deg: 50
  train_trials: 8000
  val_trials: 1000
  test_trials: 2000
