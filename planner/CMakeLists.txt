# planner: plans, checks and the command line. Sees the engine through its public headers only.
add_library(liftplan_planner STATIC
  checks.cpp
  cli.cpp
  expect.cpp
  lifts.cpp
  output_files.cpp
  path_checks.cpp
  report.cpp
  report_data.cpp
  report_hash.cpp
  report_sections.cpp
  results.cpp
  simulate.cpp
  static_plan.cpp
  summary.cpp
)
target_include_directories(liftplan_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liftplan_planner PUBLIC liftplan_render liftplan_engine PRIVATE yaml-cpp liftplan_options)
# The version on the report's cover sheet (report_sections.cpp).
set_source_files_properties(report_sections.cpp PROPERTIES
                            COMPILE_DEFINITIONS LIFTPLAN_VERSION="${PROJECT_VERSION}")
