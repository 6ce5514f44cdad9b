add_executable(mapsim main.cpp render_command.cpp compare_command.cpp shapes_command.cpp city_command.cpp
  generate_command.cpp preview_command.cpp stats_command.cpp report_command.cpp)
target_link_libraries(mapsim PRIVATE mapsim_report mapsim_generator mapsim_scenes mapsim_renderer mapsim_common mapsim_options CLI11::CLI11)
if(MAPSIM_WITH_BENCHMARK)
  target_sources(mapsim PRIVATE bench_command.cpp)
  target_link_libraries(mapsim PRIVATE mapsim_benchmark)
  target_compile_definitions(mapsim PRIVATE MAPSIM_WITH_BENCHMARK=1)
endif()
