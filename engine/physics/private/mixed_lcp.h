// Small dense linear algebra for the direct solve (row_solver.h), and its mixed LCP. Plain
// arrays, row-major: at these sizes (a few to a few tens) Eigen's dynamic-size products take a
// general GEMM path that costs more than the arithmetic. PRIVATE to the physics layer.
#pragma once

#include <vector>

namespace liftplan {

// a (n x n, lower triangle read) = L L^T in place (lower triangle written); false unless
// positive definite.
bool Cholesky(double* a, int n);
// x = L^-1 x; x = L^-T x; x = (L L^T)^-1 x.
void ForwardSub(const double* __restrict l, int n, double* __restrict x);
void BackSub(const double* __restrict l, int n, double* __restrict x);
void CholeskySolve(const double* l, int n, double* x);
double Dot(const double* a, const double* b, int n);

// The mixed LCP of n rows with K (n x n, symmetric positive definite):
//   w = K x - b;  bilateral rows: w = 0;  unilateral rows: x >= 0, w >= 0, x w = 0.
// By block principal pivoting (Judice & Pires 1994) from the free set given (the rows with
// x != 0 expected: bilateral rows must be in it), switching to single pivots on the last
// infeasible row (Murty 1974) once three block steps in a row fail to shrink the infeasible
// set; finite for a positive definite K. On return `free_set` is the solution's and x (n) holds
// it. False if a principal block is not positive definite or the pivots do not settle in 10 n
// + 20 passes (then x is not a solution).
struct MixedLcpStats {
  int passes = 0;         // factorisations
  int single_pivots = 0;  // Murty's steps among them
};
class MixedLcp {
 public:
  bool Solve(const double* K, const double* b, const char* unilateral, int n,
             std::vector<char>& free_set, double* x, MixedLcpStats* stats = nullptr);

 private:
  bool Infeasible(const double* K, const double* b, const char* unilateral, int n,
                  const std::vector<char>& free_set, const double* x, int i) const;
  std::vector<double> K_ff_, x_f_;
  std::vector<int> index_f_;
  std::vector<char> flip_;
};

}  // namespace liftplan
