#include "mpc/eigen_ldlt_solver.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace autopath::mpc {

bool EigenLdltSolver::InitializeImpl(const Ipopt::OptionsList&, const std::string&) {
  factorised_ = false;
  return true;
}

Ipopt::ESymSolverStatus EigenLdltSolver::InitializeStructure(Ipopt::Index dim, Ipopt::Index nonzeros,
                                                             const Ipopt::Index* ia, const Ipopt::Index* ja) {
  factorised_ = false;
  if (dim < 0 || nonzeros < 0 || ia[dim] != nonzeros) return Ipopt::SYMSOLVER_FATAL_ERROR;
  const bool same = analysed_ && matrix_.rows() == dim && matrix_.nonZeros() == nonzeros &&
                    std::equal(ia, ia + dim + 1, matrix_.outerIndexPtr()) &&
                    std::equal(ja, ja + nonzeros, matrix_.innerIndexPtr());
  if (same) return Ipopt::SYMSOLVER_SUCCESS;
  // CSR of the upper triangle == CSC of the lower triangle. Its values are the entries' indices, so
  // that permuting it tells where each entry goes (indices below 2^53 are exact doubles).
  std::vector<double> index(static_cast<std::size_t>(nonzeros));
  for (Ipopt::Index i = 0; i < nonzeros; ++i) index[i] = static_cast<double>(i);
  matrix_ = Eigen::Map<const Matrix>(dim, dim, nonzeros, ia, ja, index.data());
  values_.assign(static_cast<std::size_t>(nonzeros), 0.0);
  // As SimplicialCholeskyBase::ordering with AMDOrdering.
  {
    const Matrix full = matrix_.selfadjointView<Eigen::Lower>();
    Eigen::AMDOrdering<Ipopt::Index>()(full, p_inverse_);
  }
  p_ = p_inverse_.inverse();
  permuted_.resize(dim, dim);
  permuted_.selfadjointView<Eigen::Upper>() = matrix_.selfadjointView<Eigen::Lower>().twistedBy(p_);
  source_.resize(static_cast<std::size_t>(permuted_.nonZeros()));
  for (Eigen::Index j = 0; j < permuted_.nonZeros(); ++j) source_[j] = static_cast<Ipopt::Index>(permuted_.valuePtr()[j]);
  ldlt_.analyzePattern(permuted_);
  if (ldlt_.info() != Eigen::Success) return Ipopt::SYMSOLVER_FATAL_ERROR;
  analysed_ = true;
  ++analyses_;
  return Ipopt::SYMSOLVER_SUCCESS;
}

Ipopt::ESymSolverStatus EigenLdltSolver::Factorize(bool check_inertia, Ipopt::Index expected_negative) {
  factorised_ = false;
  double* permuted = permuted_.valuePtr();
  for (std::size_t j = 0; j < source_.size(); ++j) permuted[j] = values_[source_[j]];
  ldlt_.factorize(permuted_);
  if (ldlt_.info() != Eigen::Success) return Ipopt::SYMSOLVER_SINGULAR;
  const auto& d = ldlt_.vectorD();
  Ipopt::Index negative = 0;
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (d[i] == 0.0 || !std::isfinite(d[i])) return Ipopt::SYMSOLVER_SINGULAR;
    if (d[i] < 0.0) ++negative;
  }
  negative_ = negative;
  factorised_ = true;
  if (check_inertia && negative != expected_negative) return Ipopt::SYMSOLVER_WRONG_INERTIA;
  return Ipopt::SYMSOLVER_SUCCESS;
}

Ipopt::ESymSolverStatus EigenLdltSolver::MultiSolve(bool new_matrix, const Ipopt::Index*, const Ipopt::Index*,
                                                    Ipopt::Index nrhs, double* rhs_vals, bool check_NegEVals,
                                                    Ipopt::Index numberOfNegEVals) {
  if (!analysed_) return Ipopt::SYMSOLVER_FATAL_ERROR;
  if (new_matrix || !factorised_) {
    const Ipopt::ESymSolverStatus status = Factorize(check_NegEVals, numberOfNegEVals);
    if (status != Ipopt::SYMSOLVER_SUCCESS) return status;
  }
  const Eigen::Index n = matrix_.rows();
  for (Ipopt::Index r = 0; r < nrhs; ++r) {
    Eigen::Map<Eigen::VectorXd> b(rhs_vals + r * n, n);
    permuted_rhs_ = p_ * b;
    permuted_solution_ = ldlt_.solve(permuted_rhs_);
    if (!permuted_solution_.allFinite()) return Ipopt::SYMSOLVER_SINGULAR;
    b = p_inverse_ * permuted_solution_;
  }
  return Ipopt::SYMSOLVER_SUCCESS;
}

}  // namespace autopath::mpc
