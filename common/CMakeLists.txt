mapsim_library(mapsim_common
  SOURCES src/error.cpp src/io.cpp src/jpeg.cpp src/labels.cpp src/config.cpp src/interrupt.cpp src/cases.cpp
  PUBLIC_DEPS Eigen3::Eigen fmt::fmt yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::SPNG PkgConfig::TURBOJPEG ZLIB::ZLIB)
