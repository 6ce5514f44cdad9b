# An outside project built against an installed MAPSim (scripts/check_install.sh).
cmake_minimum_required(VERSION 3.25)
project(mapsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(MAPSim 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE mapsim::scenes mapsim::renderer mapsim::generator)
