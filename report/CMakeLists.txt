# Reads mapsim bench run folders and writes the report (tables, SVG plots, graph pictures, index.html).
# No Torch: it reads results.json and selections.json only, so it builds and runs where LibTorch does not.
mapsim_library(mapsim_report
  SOURCES src/run.cpp src/paper.cpp src/tables.cpp src/sweep.cpp src/svg.cpp src/plots.cpp src/graph_figure.cpp
    src/relations.cpp src/verdicts.cpp src/html.cpp src/output_dir.cpp src/report.cpp
  PUBLIC_DEPS mapsim_common
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp opencv_core opencv_imgproc)
