#include "planner/output/expect.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/base/numbers.h"
#include "engine/io/format.h"
#include "engine/io/json_writer.h"
#include "planner/output/results.h"

namespace liftplan {
namespace {

bool Tracked(BodyRole role) { return role == BodyRole::kHook || role == BodyRole::kLoad; }

std::string Signed(double metres) { return (metres >= 0.0 ? "+" : "") + FormatFixed(metres, 3); }

}  // namespace

std::string ExpectationJson(const SceneModel& m, const std::vector<StepResult>& steps,
                            const ExpectTolerance& tol) {
  JsonWriter w;
  w.BeginObject();
  w.Key("scene").String(std::filesystem::path(m.file).filename().string());
  w.Key("tolerance").BeginObject();
  w.Key("position_mm").Number(tol.position_mm);
  w.Key("angle_deg").Number(tol.angle_deg);
  w.EndObject();
  w.Key("steps").BeginArray();
  for (const StepResult& step : steps) {
    w.BeginObject();
    w.Key("name").String(step.name);
    for (const char* group : {"hooks", "loads"}) {
      const BodyRole role = std::string(group) == "hooks" ? BodyRole::kHook : BodyRole::kLoad;
      w.Key(group).BeginObject();
      for (size_t b = 0; b < m.bodies.size(); ++b) {
        if (m.bodies[b].role != role) continue;
        const Pose& X = step.statics.poses[b];
        w.Key(m.bodies[b].name);
        PoseJson(w, X);
      }
      w.EndObject();
    }
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str() + "\n";
}

std::vector<std::string> CompareWithExpectation(const SceneModel& m,
                                                const std::vector<StepResult>& steps,
                                                const std::string& path, std::string& error) {
  std::vector<std::string> diff;
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    error = path + ": error: cannot read the expectation file";
    return diff;
  } catch (const YAML::Exception& e) {
    error = path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
            ": error: expected an expectation file written by --write-expect: " + e.msg;
    return diff;
  }
  try {
    ExpectTolerance tol;
    if (doc["tolerance"]) {
      tol.position_mm = doc["tolerance"]["position_mm"].as<double>();
      tol.angle_deg = doc["tolerance"]["angle_deg"].as<double>();
    }
    const YAML::Node expected = doc["steps"];
    if (!expected || !expected.IsSequence()) {
      error = path + ": error: expected a 'steps' list written by --write-expect";
      return diff;
    }
    if (expected.size() != steps.size()) {
      diff.push_back("the plan has " + std::to_string(steps.size()) + " steps, the expectation " +
                     std::to_string(expected.size()));
    }
    for (size_t i = 0; i < std::min<size_t>(expected.size(), steps.size()); ++i) {
      const YAML::Node e = expected[i];
      const StepResult& step = steps[i];
      const std::string name = e["name"].as<std::string>();
      if (name != step.name) {
        diff.push_back("step " + std::to_string(i + 1) + " is '" + step.name +
                       "', the expectation has '" + name + "'");
        continue;
      }
      std::vector<std::string> seen;
      for (const char* group : {"hooks", "loads"}) {
        const YAML::Node bodies = e[group];
        if (!bodies) continue;
        for (const auto& kv : bodies) {
          const std::string body = kv.first.as<std::string>();
          seen.push_back(body);
          const int b = m.FindBody(body);
          const std::string what = std::string(group) == "hooks" ? "hook" : "load";
          if (b < 0 || !Tracked(m.bodies[b].role)) {
            diff.push_back("step '" + name + "': " + what + " '" + body +
                           "' is expected but not in the scene");
            continue;
          }
          const Pose& X = step.statics.poses[b];
          Eigen::Vector3d p;
          Eigen::Vector4d q;
          for (int k = 0; k < 3; ++k) p[k] = kv.second["position"][k].as<double>();
          for (int k = 0; k < 4; ++k) q[k] = kv.second["quaternion"][k].as<double>();
          const Eigen::Vector3d d = X.p - p;
          if (d.norm() * 1000.0 > tol.position_mm) {
            diff.push_back("step '" + name + "': " + what + " '" + body + "' moved " +
                           FormatFixed(d.norm() * 1000.0, 1) + " mm (dx " + Signed(d.x()) +
                           ", dy " + Signed(d.y()) + ", dz " + Signed(d.z()) + " m), tolerance " +
                           FormatFixed(tol.position_mm, 1) + " mm");
          }
          // A load's whole attitude counts. A hook is free to turn about its own rope (nothing
          // holds that turn, so its value is not a result): only the tilt of its axis counts.
          double angle = 0.0;
          if (m.bodies[b].role == BodyRole::kHook) {
            const Eigen::Quaterniond expected(q[0], q[1], q[2], q[3]);
            const Eigen::Vector3d z = expected.normalized().toRotationMatrix().col(2);
            angle = std::acos(std::clamp(z.dot(X.R.col(2)), -1.0, 1.0)) * 180.0 / kPi;
          } else {
            const double dot = std::min(1.0, std::abs(QuaternionWxyz(X.R).dot(q.normalized())));
            angle = 2.0 * std::acos(dot) * 180.0 / kPi;
          }
          if (angle > tol.angle_deg) {
            diff.push_back("step '" + name + "': " + what + " '" + body + "' " +
                           (m.bodies[b].role == BodyRole::kHook ? "tilted " : "turned ") +
                           FormatFixed(angle, 3) + " deg, tolerance " +
                           FormatFixed(tol.angle_deg, 3) + " deg");
          }
        }
      }
      for (size_t b = 0; b < m.bodies.size(); ++b) {
        if (!Tracked(m.bodies[b].role)) continue;
        if (std::find(seen.begin(), seen.end(), m.bodies[b].name) == seen.end()) {
          diff.push_back("step '" + name + "': '" + m.bodies[b].name +
                         "' is in the scene but not in the expectation");
        }
      }
    }
  } catch (const YAML::Exception& e) {
    error = path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
            ": error: expected an expectation file written by --write-expect: " + e.msg;
    diff.clear();
  }
  return diff;
}

}  // namespace liftplan
