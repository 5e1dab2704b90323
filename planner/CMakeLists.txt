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
  simulate_compensation.cpp
  simulate_dynamics.cpp
  static_plan.cpp
  summary.cpp
  version.cpp
)
liftplan_include_view(liftplan_planner PUBLIC planner)
target_link_libraries(liftplan_planner PUBLIC liftplan_render liftplan_engine liftplan_io
                      PRIVATE yaml-cpp liftplan_options)
# The release, from project(... VERSION) at the top: `liftplan --version`, the report page and
# the report marker print this one string.
set_source_files_properties(version.cpp PROPERTIES
                            COMPILE_DEFINITIONS LIFTPLAN_VERSION="${PROJECT_VERSION}")
