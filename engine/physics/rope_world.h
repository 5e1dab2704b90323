// A world of free rigid bodies hung on elastic, tension-only ropes from anchors that follow a
// prescribed path: the first piece of the physics engine. No Bullet type appears here.
//
// Frames and units: world W (z up in liftplan scenes), body frame B with its origin at the body's
// COG, anchor point A. SI throughout (m, kg, s, N, rad).
// Integration: Bullet Featherstone at a fixed step, semi-implicit Euler for the bodies and an
// implicit (backward Euler) spring for each rope, which is stable for any rope stiffness.
// Determinism: same calls in the same order => bit-identical results on one build.
// Preconditions are checked; a violated one throws std::invalid_argument.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>

namespace liftplan {

class RopeWorld {
 public:
  struct BodyId {
    int index = -1;
  };
  struct AnchorId {
    int index = -1;
  };
  struct RopeId {
    int index = -1;
  };

  // A free rigid body: six DOF, moved by gravity and ropes only (no damping of its own).
  struct BodySpec {
    double mass = 0.0;                                        // kg, > 0
    Eigen::Matrix3d inertia_B = Eigen::Matrix3d::Identity();  // kg m^2 about the COG, B axes; SPD
    Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();           // m, COG position
    Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();       // orientation, a rotation matrix
    Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();           // m/s, COG velocity, W axes
    Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();           // rad/s, angular velocity, W axes
  };

  // Prescribed anchor position (m, world) as a function of time (s). Called once per step, at
  // increasing times; must be deterministic. A lambda should declare `-> Eigen::Vector3d`: one
  // that returns an Eigen expression of its temporaries dangles.
  using AnchorPath = std::function<Eigen::Vector3d(double time_sec)>;

  // Where a rope end is fastened: a point fixed in a body (B frame) or at an offset from an
  // anchor (W axes; an anchor translates only).
  struct Attachment {
    static Attachment OnBody(BodyId body, const Eigen::Vector3d& p_BQ) {
      return {body.index, -1, p_BQ};
    }
    static Attachment OnAnchor(AnchorId anchor,
                               const Eigen::Vector3d& p_AQ = Eigen::Vector3d::Zero()) {
      return {-1, anchor.index, p_AQ};
    }
    int body = -1;
    int anchor = -1;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  // m, body frame or anchor offset
  };

  // A rope reeved in n parallel parts between two attachments: total stiffness n EA / L0, line
  // tension = total / n. Mass, bending and sag are ignored.
  struct RopeSpec {
    Attachment end_a;
    Attachment end_b;
    double ea = 0.0;                // N, axial stiffness EA of one part, > 0
    double unstretched_length = 0;  // m, L0 between the attachments, > 0
    int parts = 1;                  // n >= 1
    // Material damping as a fraction of critical for the rope's own axial mode:
    // c = 2 zeta sqrt(k m_eff), k = n EA / L0, m_eff = the effective mass of the two ends along
    // the rope, 1 / (J M^-1 J^T), re-evaluated every step at the current pose. For a point mass
    // on an anchor that is the body mass. Acts only while taut. >= 0.
    double damping_ratio = 0.0;
  };

  // time_step_sec > 0: the fixed step of every Step().
  explicit RopeWorld(double time_step_sec = 1e-3);
  ~RopeWorld();
  RopeWorld(const RopeWorld&) = delete;
  RopeWorld& operator=(const RopeWorld&) = delete;

  // Ids are indices in the order of addition. Anything may be added between steps.
  BodyId AddBody(const BodySpec& spec);
  AnchorId AddAnchor(const Eigen::Vector3d& p_WA);  // fixed anchor
  AnchorId AddMovingAnchor(AnchorPath path);        // p_WA(t) = path(t)
  // Both ends known, not the same body or both anchors.
  RopeId AddRope(const RopeSpec& spec);
  void SetGravity(const Eigen::Vector3d& g_W);  // m/s^2; default (0, 0, -9.80665)

  // Advance by one time step.
  void Step();

  double time_sec() const;
  double time_step_sec() const;
  int64_t step_count() const;

  // Body state at time_sec().
  Eigen::Vector3d BodyPosition(BodyId body) const;         // p_WB, m
  Eigen::Matrix3d BodyOrientation(BodyId body) const;      // R_WB
  Eigen::Vector3d BodyVelocity(BodyId body) const;         // v_WB, m/s
  Eigen::Vector3d BodyAngularVelocity(BodyId body) const;  // w_WB, rad/s, W axes
  Eigen::Vector3d AnchorPosition(AnchorId anchor) const;   // p_WA, m

  // Rope tension is the force the rope carried during the last step (0 before the first step).
  double RopeLineTension(RopeId rope) const;   // N, one part: total / n
  double RopeTotalTension(RopeId rope) const;  // N, all parts together
  // True when the last step's tension is exactly zero (the rope did not pull at all); also
  // before the first step.
  bool RopeSlack(RopeId rope) const;
  double RopeLength(RopeId rope) const;  // m, current distance between the attachments

  // Kinetic + gravitational potential (zero at p_W = 0) + elastic energy of taut ropes
  // (1/2 k e^2), J, at time_sec(). Anchors carry no energy.
  double MechanicalEnergy() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace liftplan
