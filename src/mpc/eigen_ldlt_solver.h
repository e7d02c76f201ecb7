// Ipopt's linear solver for the corridor MPC's KKT systems: Eigen's SimplicialLDLT behind Ipopt 3.11's
// SparseSymLinearSolverInterface (internal to src/mpc).
//
// Why: with MUMPS, the one sparse symmetric-indefinite solver Debian's Ipopt has, a tick of four SCP
// iterations at N = 40 spends ~70 % of its time in MUMPS (perf, shared/MPC-IPOPT.md: 75-87 %): a
// symbolic analysis per solve (~1 ms) and ~1.5 ms of set-up and factorisation per Ipopt iteration for a
// banded matrix of ~1000 rows, which a simplicial LDL^T factorises in tens of microseconds.
//
// How it plugs in: Ipopt 3.11 takes a custom AugSystemSolver through AlgorithmBuilder and
// linear_solver = custom; this class sits under Ipopt's own TSymLinearSolver and StdAugSystemSolver,
// whose headers Debian does not install (third_party/ipopt-3.11.9-internal, see its README).
//
// Choices:
// - Matrix format: CSR of the upper triangle with 0 offset, which is the lower triangle in compressed
//   column form, so Ipopt's arrays are mapped into an Eigen::Map without a copy.
// - Ordering: Eigen's AMD. The pattern is the same in every Ipopt iteration and, for a given horizon,
//   in every solve, so the symbolic analysis is done once and redone only when the pattern changes.
//   The permutation is applied once too: the analysis records where each entry of Ipopt's matrix goes
//   in the permuted upper triangle (Eigen's own twistedBy, run on the entries' indices), and each
//   factorisation gathers the values there and factorises that matrix in its natural order, which
//   is what SimplicialLDLT with AMD does inside, less its per-factorisation permutation of the whole
//   matrix (4 % of an MPC tick in perf, issue 17); the right-hand sides are permuted around the
//   solve as Eigen does. The factors and solutions are the same bits.
// - No pivoting: LDL^T of the permuted matrix as it is. Inertia (what Ipopt's regularisation needs) is
//   the count of negative entries of D (Sylvester's law). A pivot that is zero or below
//   kPivotTolerance x the largest |D| is reported as SYMSOLVER_SINGULAR: Ipopt then regularises the
//   constraint block (delta_c > 0) and retries, and a regularised KKT matrix is quasi-definite, for
//   which LDL^T without pivoting exists in any symmetric order. IncreaseQuality has no knob and
//   answers false, so Ipopt goes on to regularise instead.
// - Ipopt's iterative refinement (on by default) checks each solve's residual.
#pragma once

#include <IpSparseSymLinearSolverInterface.hpp>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include <vector>

namespace autopath::mpc {

class EigenLdltSolver : public Ipopt::SparseSymLinearSolverInterface {
 public:
  static constexpr double kPivotTolerance = 1e-14;

  bool InitializeImpl(const Ipopt::OptionsList& options, const std::string& prefix) override;
  Ipopt::ESymSolverStatus InitializeStructure(Ipopt::Index dim, Ipopt::Index nonzeros, const Ipopt::Index* ia,
                                              const Ipopt::Index* ja) override;
  double* GetValuesArrayPtr() override { return values_.data(); }
  Ipopt::ESymSolverStatus MultiSolve(bool new_matrix, const Ipopt::Index* ia, const Ipopt::Index* ja,
                                     Ipopt::Index nrhs, double* rhs_vals, bool check_NegEVals,
                                     Ipopt::Index numberOfNegEVals) override;
  Ipopt::Index NumberOfNegEVals() const override { return negative_; }
  bool IncreaseQuality() override { return false; }
  bool ProvidesInertia() const override { return true; }
  EMatrixFormat MatrixFormat() const override { return CSR_Format_0_Offset; }

  // Symbolic analyses done so far (once per pattern), for tests.
  int analyses() const { return analyses_; }

 private:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, Ipopt::Index>;
  Ipopt::ESymSolverStatus Factorize(bool check_inertia, Ipopt::Index expected_negative);

  Matrix matrix_;                        // Ipopt's pattern, the lower triangle (values unused)
  std::vector<double> values_;           // Ipopt writes the values here, in matrix_'s order
  Matrix permuted_;                      // the upper triangle of P A P^T
  std::vector<Ipopt::Index> source_;     // per entry of permuted_: its index in values_
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, Ipopt::Index> p_, p_inverse_;
  Eigen::SimplicialLDLT<Matrix, Eigen::Upper, Eigen::NaturalOrdering<Ipopt::Index>> ldlt_;
  Eigen::VectorXd permuted_rhs_, permuted_solution_;
  bool analysed_ = false;
  bool factorised_ = false;
  Ipopt::Index negative_ = 0;
  int analyses_ = 0;
};

}  // namespace autopath::mpc
