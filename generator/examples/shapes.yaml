# A `mapsim generate --config` file for the 3D-shape case (docs/dataset-format.md, "The 3D-shape case"):
# every key of the case, with small values (the paper preset's in the comments). Keys left out keep the
# preset's value (--preset, default paper).
seed: 2019              # makes the CAD models and every trial's draws
case: shapes
shapes:
  source: cad           # cad (the procedural library) or a ModelNet40 folder <class>/<train|test>/<name>.off
  classes: [airplane, chair, guitar, lamp]  # ModelNet40 names; [] = all 40 (paper)
  models_per_class: 3   # cad source only (paper 100)
  test_fraction: 0.34   # cad source only: the last round(fraction * models_per_class) of a class (paper 0.2)
  val_fraction: 0       # the last round(fraction * n) of a class's n train models are val (paper 0.1)
  views: 12             # rig cameras, 360 / views degrees apart around +z
  elevation_deg: 30
  size: 48              # square images (paper 224)
  hfov_deg: 50          # the rig's distance puts the unit sphere across 90% of the width
  train_trials: 4       # paper 8000
  val_trials: 2         # paper 1000
  test_trials: 2        # paper 2000
degradation:            # one view per triplet is degraded with one of these, by weight (SPEC section 7)
  options:
    - {name: gaussian_noise, severity: 1.0, weight: 1}
    - {name: occlusion, severity: 1.0, weight: 1}
render:
  supersampling: 1
  shadows: true
