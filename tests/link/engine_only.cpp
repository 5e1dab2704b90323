// A program that links the engine and the io library and nothing else: it compiles a scene,
// finds its statics equilibrium, steps the physics world and writes what it found with the io
// library. check_links.cmake reads the shared libraries it needs: no GL, OSMesa or assimp.
#include <cstdio>
#include <iostream>
#include <optional>

#include "engine/compile/compiler.h"
#include "engine/io/format.h"
#include "engine/io/json_writer.h"
#include "engine/io/svg_chart.h"
#include "engine/model/kinematics.h"
#include "engine/physics/scene_world.h"
#include "engine/statics/statics.h"

int main(int argc, char** argv) {
  using namespace liftplan;
  if (argc != 2) {
    std::cerr << "usage: liftplan_engine_only SCENE\n";
    return 2;
  }
  Diagnostics diagnostics;
  const std::optional<SceneModel> model = CompileScene(argv[1], {}, diagnostics);
  if (!model) {
    std::cerr << diagnostics.Format();
    return 2;
  }
  const StaticsSolver solver(*model);
  Configuration config = solver.kinematics().Initial();
  const StaticsResult statics = solver.Solve(config, {});
  SceneWorld world(*model, config);
  for (int i = 0; i < 10; ++i) world.Step();
  LineChart chart;
  chart.title = "probe";
  chart.x = {0.0, 1.0};
  ChartSeries series;
  series.name = "y";
  series.y = {0.0, 1.0};
  chart.series.push_back(series);
  JsonWriter json(false);
  json.BeginObject()
      .Key("converged")
      .Bool(statics.converged)
      .Key("mass")
      .String(FormatMass(model->bodies.empty() ? 0.0 : model->bodies[0].mass))
      .Key("steps")
      .Int(world.step_count())
      .Key("chart")
      .Bool(!SvgLineChart(chart).empty())
      .EndObject();
  std::cout << json.str() << "\n";
  return statics.converged && world.Failure().empty() ? 0 : 3;
}
