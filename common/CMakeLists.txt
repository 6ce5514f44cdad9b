mapsim_library(mapsim_common
  SOURCES src/error.cpp src/io.cpp src/deflate.cpp src/jpeg.cpp src/labels.cpp src/config.cpp src/interrupt.cpp src/cases.cpp
  PUBLIC_DEPS Eigen3::Eigen fmt::fmt yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::SPNG PkgConfig::TURBOJPEG PkgConfig::DEFLATE ZLIB::ZLIB)
# The version, from project(VERSION), for every library and executable: mapsim/version.hpp.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/include/mapsim/version.hpp
  @ONLY)
target_include_directories(mapsim_common PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
install(DIRECTORY ${PROJECT_BINARY_DIR}/generated/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
