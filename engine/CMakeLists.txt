# engine: the scene compiler (document -> SceneModel) and, later, the physics. Bullet stays
# PRIVATE to this target: nothing above it sees a bt* type.
add_library(liftplan_engine STATIC
  compile/actuators.cpp
  compile/bodies.cpp
  compile/compiler.cpp
  compile/controllers.cpp
  compile/engine_limits.cpp
  compile/load_charts.cpp
  compile/plan.cpp
  compile/ropes.cpp
  compile/validation.cpp
  compile/vessel.cpp
  compile/diagnostics.cpp
  compile/document.cpp
  compile/scene_model.cpp
  compile/units.cpp
  model/kinematics.cpp
  model/rope_path.cpp
  statics/diagnosis.cpp
  statics/problem.cpp
  statics/solver.cpp
  statics/statics.cpp
  physics/rope_constraint.cpp
  physics/rope_world.cpp
  physics/support_rows.cpp
  physics/scene_world.cpp
  physics/clearance.cpp
)
target_include_directories(liftplan_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liftplan_engine
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp liftplan_options)

# Debian's double-precision Bullet. Its pkg-config cflags carry -DBT_USE_DOUBLE_PRECISION, which
# this PRIVATE link applies to every engine source (the only ones that include Bullet headers);
# rope_constraint.cpp static_asserts it. Imported include dirs are -isystem: Bullet's warnings
# stay out of -Werror.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
target_link_libraries(liftplan_engine PRIVATE PkgConfig::BULLET)
