# planner: plans, checks and the command line. Sees the engine through its public headers only.
add_library(liftplan_planner STATIC
  check_marks.cpp
  checks.cpp
  cli.cpp
  expect.cpp
  lifts.cpp
  operability.cpp
  operability_cli.cpp
  operability_files.cpp
  operability_heatmap.cpp
  operability_tables.cpp
  outcome.cpp
  output_files.cpp
  path_checks.cpp
  report.cpp
  report_data.cpp
  report_charts.cpp
  report_hash.cpp
  report_sections.cpp
  report_waves.cpp
  results.cpp
  simulate.cpp
  simulate_player.cpp
  simulate_output.cpp
  simulate_compensation.cpp
  simulate_dynamics.cpp
  static_plan.cpp
  step_inputs.cpp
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

# The interactive window (`liftplan gui`, planner/gui/): GLFW and Dear ImGui 1.86 from Debian
# (libglfw3-dev, libimgui-dev: headers and a static libimgui.a with the GLFW and OpenGL3
# backends; no CMake config, so through pkg-config). Its 3D view is the report's renderer. No GL
# library is linked: GLFW and ImGui's OpenGL3 backend load libGL at run time, and OSMesa stays
# the renderer's GL (render/CMakeLists.txt).
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
target_sources(liftplan_planner PRIVATE
  gui/panels.cpp
  gui/run.cpp
  gui/script.cpp
  gui/session.cpp
  gui/session_time.cpp
  gui/time_play.cpp
  gui/window.cpp
)
liftplan_include_view(liftplan_planner PUBLIC planner/gui)
target_link_libraries(liftplan_planner PRIVATE PkgConfig::IMGUI PkgConfig::GLFW3)
