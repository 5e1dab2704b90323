find_package(benchmark REQUIRED)

# Elastic ropes in SceneWorld on the physics fixtures (tests/data/physics/).
add_executable(rope_benchmark rope_benchmark.cpp)
target_link_libraries(rope_benchmark PRIVATE liftplan_engine benchmark::benchmark
                      liftplan_options)
target_compile_definitions(rope_benchmark PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(scene_world_benchmark scene_world_benchmark.cpp)
target_link_libraries(scene_world_benchmark PRIVATE liftplan_planner benchmark::benchmark
                      liftplan_options)
liftplan_include_view(scene_world_benchmark PRIVATE tests/benchmarks)
target_compile_definitions(scene_world_benchmark PRIVATE
                           LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(statics_benchmark statics_benchmark.cpp)
target_link_libraries(statics_benchmark PRIVATE liftplan_planner benchmark::benchmark
                      liftplan_options)
liftplan_include_view(statics_benchmark PRIVATE tests/benchmarks)
target_compile_definitions(statics_benchmark PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Rendering and reports (render/, planner/report/report.cpp).
add_executable(render_benchmark render_benchmark.cpp)
target_link_libraries(render_benchmark PRIVATE liftplan_planner benchmark::benchmark
                      liftplan_options)
target_compile_definitions(render_benchmark PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The scene reader against input size (engine/compile/document.cpp).
add_executable(document_benchmark document_benchmark.cpp)
target_link_libraries(document_benchmark PRIVATE liftplan_engine benchmark::benchmark
                      liftplan_options)

# The lift report of the sheer-leg scene and its parts (planner/report*.cpp, render/png.cpp).
add_executable(report_benchmark report_benchmark.cpp)
target_link_libraries(report_benchmark PRIVATE liftplan_planner benchmark::benchmark
                      liftplan_options)
target_compile_definitions(report_benchmark PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The interactive window's frame while a slider is dragged (planner/gui/); needs a display.
add_executable(gui_benchmark gui_benchmark.cpp)
target_link_libraries(gui_benchmark PRIVATE liftplan_planner benchmark::benchmark liftplan_options)
target_compile_definitions(gui_benchmark PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Runs in a sea state: synthesis, the FPSO crane's world for 3 hours, simulate with its checks.
add_executable(waves_benchmark waves_benchmark.cpp)
target_link_libraries(waves_benchmark PRIVATE liftplan_planner benchmark::benchmark
                      liftplan_options)
liftplan_include_view(waves_benchmark PRIVATE tests/benchmarks)
target_compile_definitions(waves_benchmark PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# An operability study on 1 and 2 worker processes (planner/cli/operability_cli.cpp): the command
# itself, run as a process.
add_executable(operability_benchmark operability_benchmark.cpp)
target_link_libraries(operability_benchmark PRIVATE benchmark::benchmark liftplan_options)
target_compile_definitions(operability_benchmark PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LIFTPLAN_CLI="$<TARGET_FILE:liftplan>")
add_dependencies(operability_benchmark liftplan)

# liftplan against MuJoCo 2.2 (Debian's libmujoco-dev) on the same sheer-leg lift, side by side;
# the MJCF model is written from the scene (mujoco_lift.cpp). Not built without MuJoCo.
find_path(LIFTPLAN_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(LIFTPLAN_MUJOCO_LIBRARY mujoco)
if(LIFTPLAN_MUJOCO_INCLUDE_DIR AND LIFTPLAN_MUJOCO_LIBRARY)
  add_executable(mujoco_benchmark mujoco_benchmark.cpp mujoco_lift.cpp)
  target_link_libraries(mujoco_benchmark PRIVATE liftplan_planner benchmark::benchmark
                        ${LIFTPLAN_MUJOCO_LIBRARY} liftplan_options)
  target_include_directories(mujoco_benchmark SYSTEM PRIVATE ${LIFTPLAN_MUJOCO_INCLUDE_DIR})
  liftplan_include_view(mujoco_benchmark PRIVATE tests/benchmarks)
  target_compile_definitions(mujoco_benchmark PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "MuJoCo (mujoco/mujoco.h, libmujoco) not found: mujoco_benchmark is not built "
                 "(Debian: libmujoco-dev)")
endif()
