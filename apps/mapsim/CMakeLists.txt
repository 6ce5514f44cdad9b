# mapsim links no Torch, so its commands start at once; `mapsim bench` runs mapsim-bench beside it.
add_library(mapsim_cli STATIC run_cli.cpp)
target_link_libraries(mapsim_cli PUBLIC mapsim_common CLI11::CLI11 PRIVATE mapsim_options)

add_executable(mapsim main.cpp render_command.cpp compare_command.cpp shapes_command.cpp city_command.cpp
  generate_command.cpp preview_command.cpp stats_command.cpp report_command.cpp bench_forward.cpp)
target_link_libraries(mapsim PRIVATE mapsim_cli mapsim_report mapsim_generator mapsim_scenes mapsim_renderer
  mapsim_common mapsim_options)
if(MAPSIM_WITH_BENCHMARK)
  add_executable(mapsim-bench bench_main.cpp)
  target_link_libraries(mapsim-bench PRIVATE mapsim_cli mapsim_benchmark mapsim_common mapsim_options)
  # `mapsim bench` needs it beside mapsim.
  add_dependencies(mapsim mapsim-bench)
endif()
