// The equilibrium iteration of one statics solve (internal to engine/statics).
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <string>
#include <utility>
#include <vector>

#include "engine/statics/problem.h"

namespace liftplan {

// The last Jacobian (scaled) and its factorization, kept by a StaticsSolver between solves.
struct JacobianCache {
  std::vector<int> signature;  // the unknowns it was taken for
  Eigen::BDCSVD<Eigen::MatrixXd> svd;
  bool valid = false;
};

namespace statics_detail {

struct NewtonOutcome {
  bool converged = false;
  bool nonfinite = false;  // a non-finite balance: no continuation helps
  bool runaway = false;    // a body left the region where it can be
  int iterations = 0;
  std::string failure;
};

// Newton's method on the balances of `problem` from `state` (which it moves), with the
// globalization described in solver.cpp. `eval` holds the balances at `state` on entry and on
// return.
class Newton {
 public:
  Newton(const Problem& problem, const StaticsSettings& settings, const StaticsResult& tolerances,
         JacobianCache& cache);
  NewtonOutcome Run(State& state, Evaluation& eval, int max_iterations);

 private:
  double Merit(const Evaluation& e) const;
  bool Finite(const State& state, const Evaluation& eval, std::string& why) const;
  void Jacobian(const State& state, const Evaluation& eval, Eigen::MatrixXd& J) const;
  Eigen::VectorXd LimitStep(Eigen::VectorXd dy) const;
  bool LineSearch(State& state, Evaluation& eval, const Eigen::VectorXd& dy, bool correct) const;
  bool SecondOrderCorrection(State& trial, Evaluation& eval, const std::vector<bool>& here,
                             double target) const;
  bool ChordStep(State& state, Evaluation& eval) const;
  bool EnergyStep(State& state, Evaluation& eval, const Eigen::MatrixXd& J) const;
  bool LevenbergStep(State& state, Evaluation& eval, const Eigen::MatrixXd& Js) const;
  // Pseudo-transient continuation from where the steps above gave up; see solver.cpp.
  bool PseudoTransient(State& state, Evaluation& eval, int& iterations, int max_iterations);
  double LagrangianEnergy(const State& state, const Evaluation& eval) const;
  bool Stalled(const std::vector<std::pair<double, double>>& progress) const;

  const Problem& problem_;
  const StaticsSettings& settings_;
  const StaticsResult& tolerances_;
  JacobianCache& cache_;
  Eigen::VectorXd row_scale_, col_scale_;
  std::vector<int> signature_;
  std::vector<Eigen::Vector3d> origin_;  // per body, where it was when the first run began
};

}  // namespace statics_detail
}  // namespace liftplan
