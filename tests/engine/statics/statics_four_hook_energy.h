// An independent model of tests/data/statics/statics_four_hook.yaml for the statics tests (not the
// solver's code): rigid bodies, point-mass hooks and tension-only springs, minimised directly.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace liftplan {

// An independent model of statics_four_hook.yaml: the two spreader bars and the module as
// rigid bodies, each hook a point mass at its lug, ropes and slings as tension-only springs;
// the equilibrium as the minimum of the potential energy by Newton's method with numerical
// derivatives.
struct FourHookEnergy {
  double g = 9.80665;
  double k_rope = 2e8 / 10.0, L_rope = 10.0;
  std::array<double, 4> k_sling{1e8 / 8.0, 1e8 / 8.0, 1e8 / 8.0, 1e8 / 8.0};
  std::array<double, 4> L_sling{8.0, 8.0, 8.0, 8.0};
  Eigen::Vector3d tops[4] = {{-6, 4, 30}, {-6, -4, 30}, {6, 4, 30}, {6, -4, 30}};
  Eigen::Vector3d lug[2] = {{0, 4, 0}, {0, -4, 0}};
  Eigen::Vector3d end[2] = {{0, 5, -0.5}, {0, -5, -0.5}};
  Eigen::Vector3d pads[4] = {{-6, 5, 0}, {-6, -5, 0}, {6, 5, 0}, {6, -5, 0}};
  // Bodies: spreader a, spreader b, module. x = [p, theta] per body, rotations as
  // increments on a reference orientation.
  Eigen::Matrix3d R0[3] = {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(),
                           Eigen::Matrix3d::Identity()};

  static Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
    const double a = w.norm();
    return a < 1e-300 ? Eigen::Matrix3d::Identity()
                      : Eigen::Matrix3d(Eigen::AngleAxisd(a, w / a).toRotationMatrix());
  }
  static double Spring(double k, double L0, double L) {
    return L > L0 ? 0.5 * k * (L - L0) * (L - L0) : 0.0;
  }
  double Energy(const Eigen::VectorXd& x) const {
    Eigen::Vector3d p[3];
    Eigen::Matrix3d R[3];
    for (int b = 0; b < 3; ++b) {
      p[b] = x.segment<3>(6 * b);
      R[b] = R0[b] * Exp(x.segment<3>(6 * b + 3));
    }
    double V = 0.0;
    for (int s = 0; s < 2; ++s) {
      V += 20e3 * g * p[s].z();  // bar COG at its origin
      for (int l = 0; l < 2; ++l) {
        const Eigen::Vector3d at = p[s] + R[s] * lug[l];
        V += 5e3 * g * at.z();  // hook
        V += Spring(k_rope, L_rope, (tops[2 * s + l] - at).norm());
        const Eigen::Vector3d from = p[s] + R[s] * end[l];
        const Eigen::Vector3d to = p[2] + R[2] * pads[2 * s + l];
        V += Spring(k_sling[2 * s + l], L_sling[2 * s + l], (to - from).norm());
      }
    }
    V += 200e3 * g * (p[2] + R[2] * Eigen::Vector3d(1, 0, -2)).z();
    return V;
  }
  Eigen::VectorXd Minimize(Eigen::VectorXd x) {
    const int n = 18;
    for (int it = 0; it < 100; ++it) {
      const double h = 1e-5;
      Eigen::VectorXd grad(n);
      Eigen::MatrixXd H(n, n);
      const double E0 = Energy(x);
      for (int i = 0; i < n; ++i) {
        Eigen::VectorXd a = x, b = x;
        a[i] += h;
        b[i] -= h;
        grad[i] = (Energy(a) - Energy(b)) / (2 * h);
        H(i, i) = (Energy(a) - 2 * E0 + Energy(b)) / (h * h);
        for (int j = 0; j < i; ++j) {
          Eigen::VectorXd pp = x, pm = x, mp = x, mm = x;
          pp[i] += h, pp[j] += h, pm[i] += h, pm[j] -= h, mp[i] -= h, mp[j] += h, mm[i] -= h,
              mm[j] -= h;
          H(i, j) = H(j, i) = (Energy(pp) - Energy(pm) - Energy(mp) + Energy(mm)) / (4 * h * h);
        }
      }
      Eigen::VectorXd dx = -H.ldlt().solve(grad);
      double step = 1.0;
      while (Energy(x + step * dx) > E0 && step > 1e-6) step *= 0.5;
      x += step * dx;
      // Fold the rotation increments into the references.
      for (int b = 0; b < 3; ++b) {
        R0[b] = R0[b] * Exp(x.segment<3>(6 * b + 3));
        x.segment<3>(6 * b + 3).setZero();
      }
      if (grad.norm() < 1e-3 && (step * dx).norm() < 1e-10) break;
    }
    return x;
  }
  double SlingTension(const Eigen::VectorXd& x, int i) const {
    const int s = i / 2, l = i % 2;
    const Eigen::Vector3d from = x.segment<3>(6 * s) + R0[s] * end[l];
    const Eigen::Vector3d to = x.segment<3>(12) + R0[2] * pads[i];
    const double L = (to - from).norm();
    return L > L_sling[i] ? k_sling[i] * (L - L_sling[i]) : 0.0;
  }
};

}  // namespace liftplan
