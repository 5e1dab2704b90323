#include "planner/run/simulate_compensation.h"

#include <algorithm>
#include <cmath>

#include "engine/physics/scene_world.h"

namespace liftplan {

CompensationRunner::CompensationRunner(const SceneModel& m, const SceneWorld& world) : m_(m) {
  for (const HeaveCompensation& c : m.heave_compensators) {
    if (!c.active) continue;
    Unit u;
    u.spec = &c;
    const int hook = HookAbove(m, c.body);
    if (hook >= 0) TipOf(m, hook, u.tip_body, u.tip_sheave);
    const Actuator& a = m.actuators[static_cast<size_t>(c.actuator)];
    HeaveCompensatorSettings s;
    s.kp = c.kp;
    s.ti = c.ti;
    s.td = c.td;
    s.delay = c.delay;
    s.kff = u.tip_body >= 0 ? c.feed_forward : 0.0;
    s.gain = c.conversion;
    s.max_speed = a.speed.At(world.ActuatorLoad(c.actuator));
    s.max_accel = a.acceleration;
    s.max_power = c.max_power;
    // Held to a target, the feed-forward takes the tip's heave relative to the deck point.
    const double tip0 = u.tip_body >= 0 ? TipWaveHeave(m, world, u.tip_body, u.tip_sheave) -
                                              ReferenceHeave(c, world.time_sec())
                                        : 0.0;
    u.control = std::make_unique<HeaveCompensator>(s, world.time_step_sec(), 0.0, tip0);
    units_.push_back(std::move(u));
  }
}

bool CompensationRunner::Drives(int actuator) const {
  return std::any_of(units_.begin(), units_.end(),
                     [&](const Unit& u) { return u.spec->actuator == actuator; });
}

void CompensationRunner::BeginStep(const std::vector<Pose>& from, const std::vector<Pose>& to) {
  for (Unit& u : units_) {
    u.z_from = from[static_cast<size_t>(u.spec->body)].p.z();
    u.z_to = to[static_cast<size_t>(u.spec->body)].p.z();
  }
}

void CompensationRunner::Apply(SceneWorld& world, const std::vector<double>& planned, double ramp) {
  for (Unit& u : units_) {
    const int body = u.spec->body;
    const double z = EarthPoint(world, world.BodyPose(body).p).z();
    const double deck = ReferenceHeave(*u.spec, world.time_sec());
    const double z_ref = u.z_from + ramp * (u.z_to - u.z_from) + deck;
    const double tip =
        u.tip_body >= 0 ? TipWaveHeave(m_, world, u.tip_body, u.tip_sheave) - deck : 0.0;
    const int a = u.spec->actuator;
    const double offset = u.control->Step(z, z_ref, tip, world.ActuatorLoad(a));
    world.SetActuatorTarget(a, planned[static_cast<size_t>(a)] + offset);
  }
}

std::vector<CompensationSaturation> CompensationRunner::Saturation(double start, double end) const {
  std::vector<CompensationSaturation> out;
  for (const Unit& u : units_) {
    for (const SaturationSpan& s : u.control->saturation()) {
      if (s.start >= start - 1e-12 && s.start <= end + 1e-12) out.push_back({u.spec->name, s});
    }
  }
  return out;
}

}  // namespace liftplan
