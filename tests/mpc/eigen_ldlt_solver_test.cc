#include "mpc/eigen_ldlt_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

namespace autopath::mpc {
namespace {

// A symmetric matrix as Ipopt hands it over: CSR of the upper triangle, 0 offset.
struct UpperCsr {
  std::vector<Ipopt::Index> ia, ja;
  std::vector<double> values;
};

// [[4, 1, 0], [1, -3, 1], [0, 1, 2]]: one negative eigenvalue.
UpperCsr Indefinite() { return {{0, 2, 4, 5}, {0, 1, 1, 2, 2}, {4.0, 1.0, -3.0, 1.0, 2.0}}; }

Eigen::Matrix3d Dense(const UpperCsr& m) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int k = m.ia[i]; k < m.ia[i + 1]; ++k) a(i, m.ja[k]) = a(m.ja[k], i) = m.values[k];
  }
  return a;
}

Ipopt::ESymSolverStatus Load(EigenLdltSolver* solver, const UpperCsr& m) {
  const Ipopt::ESymSolverStatus s =
      solver->InitializeStructure(static_cast<Ipopt::Index>(m.ia.size() - 1), static_cast<Ipopt::Index>(m.ja.size()),
                                  m.ia.data(), m.ja.data());
  std::copy(m.values.begin(), m.values.end(), solver->GetValuesArrayPtr());
  return s;
}

TEST(EigenLdltSolver, SolvesSeveralRightHandSidesAndCountsTheNegativeEigenvalues) {
  const UpperCsr m = Indefinite();
  EigenLdltSolver solver;
  ASSERT_EQ(Load(&solver, m), Ipopt::SYMSOLVER_SUCCESS);
  std::vector<double> rhs = {1.0, 2.0, 3.0, -1.0, 0.5, 4.0};  // two columns
  ASSERT_EQ(solver.MultiSolve(true, m.ia.data(), m.ja.data(), 2, rhs.data(), true, 1), Ipopt::SYMSOLVER_SUCCESS);
  EXPECT_EQ(solver.NumberOfNegEVals(), 1);
  const Eigen::Matrix3d a = Dense(m);
  const Eigen::Vector3d x1 = a.ldlt().solve(Eigen::Vector3d(1.0, 2.0, 3.0));
  const Eigen::Vector3d x2 = a.ldlt().solve(Eigen::Vector3d(-1.0, 0.5, 4.0));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(rhs[i], x1[i], 1e-12);
    EXPECT_NEAR(rhs[3 + i], x2[i], 1e-12);
  }
}

TEST(EigenLdltSolver, ReportsAWrongInertiaAndASingularMatrix) {
  UpperCsr m = Indefinite();
  EigenLdltSolver solver;
  ASSERT_EQ(Load(&solver, m), Ipopt::SYMSOLVER_SUCCESS);
  std::vector<double> rhs = {1.0, 2.0, 3.0};
  EXPECT_EQ(solver.MultiSolve(true, m.ia.data(), m.ja.data(), 1, rhs.data(), true, 0),
            Ipopt::SYMSOLVER_WRONG_INERTIA);
  // Row 2 = 0: singular.
  m.values = {4.0, 1.0, -3.0, 0.0, 0.0};
  ASSERT_EQ(Load(&solver, m), Ipopt::SYMSOLVER_SUCCESS);
  EXPECT_EQ(solver.MultiSolve(true, m.ia.data(), m.ja.data(), 1, rhs.data(), false, 0), Ipopt::SYMSOLVER_SINGULAR);
}

TEST(EigenLdltSolver, AnalysesAPatternOnce) {
  const UpperCsr m = Indefinite();
  EigenLdltSolver solver;
  ASSERT_EQ(Load(&solver, m), Ipopt::SYMSOLVER_SUCCESS);
  ASSERT_EQ(Load(&solver, m), Ipopt::SYMSOLVER_SUCCESS);  // a new solve with the same structure
  EXPECT_EQ(solver.analyses(), 1);
  const UpperCsr diagonal{{0, 1, 2, 3}, {0, 1, 2}, {1.0, -2.0, 3.0}};
  ASSERT_EQ(Load(&solver, diagonal), Ipopt::SYMSOLVER_SUCCESS);
  EXPECT_EQ(solver.analyses(), 2);
  std::vector<double> rhs = {1.0, 1.0, 1.0};
  ASSERT_EQ(solver.MultiSolve(true, diagonal.ia.data(), diagonal.ja.data(), 1, rhs.data(), true, 1),
            Ipopt::SYMSOLVER_SUCCESS);
  EXPECT_NEAR(rhs[1], -0.5, 1e-15);
}

TEST(EigenLdltSolver, RefusesAnInconsistentStructure) {
  const UpperCsr m = Indefinite();
  EigenLdltSolver solver;
  EXPECT_EQ(solver.InitializeStructure(3, 4, m.ia.data(), m.ja.data()), Ipopt::SYMSOLVER_FATAL_ERROR);
  std::vector<double> rhs = {1.0, 2.0, 3.0};
  EXPECT_EQ(solver.MultiSolve(true, m.ia.data(), m.ja.data(), 1, rhs.data(), false, 0), Ipopt::SYMSOLVER_FATAL_ERROR);
}

// The ordering applied once (eigen_ldlt_solver.h) gives the bits of Eigen's SimplicialLDLT with AMD on
// the matrix as Ipopt hands it over: a banded indefinite matrix of 60 rows, random values (fixed seed).
TEST(EigenLdltSolver, GivesTheBitsOfEigensAmdLdlt) {
  constexpr int n = 60;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  UpperCsr m;
  m.ia.push_back(0);
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < std::min(n, i + 7); ++j) {
      if (j != i && (i * 7 + j) % 3 == 0) continue;  // some holes in the band
      m.ja.push_back(j);
      m.values.push_back(j == i ? (i % 4 == 0 ? -5.0 : 5.0) + u(rng) : u(rng));
    }
    m.ia.push_back(static_cast<Ipopt::Index>(m.ja.size()));
  }
  EigenLdltSolver solver;
  ASSERT_EQ(Load(&solver, m), Ipopt::SYMSOLVER_SUCCESS);
  std::vector<double> rhs(2 * n);
  for (double& r : rhs) r = u(rng);
  Eigen::VectorXd b1 = Eigen::Map<Eigen::VectorXd>(rhs.data(), n), b2 = Eigen::Map<Eigen::VectorXd>(rhs.data() + n, n);
  ASSERT_EQ(solver.MultiSolve(true, m.ia.data(), m.ja.data(), 2, rhs.data(), false, 0), Ipopt::SYMSOLVER_SUCCESS);
  // CSR of the upper triangle is CSC of the lower one.
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, Ipopt::Index>;
  const Matrix a = Eigen::Map<const Matrix>(n, n, static_cast<Ipopt::Index>(m.ja.size()), m.ia.data(), m.ja.data(),
                                            m.values.data());
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<Ipopt::Index>> ldlt(a);
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::VectorXd x1 = ldlt.solve(b1), x2 = ldlt.solve(b2);
  Ipopt::Index negative = 0;
  for (Eigen::Index i = 0; i < n; ++i) negative += ldlt.vectorD()[i] < 0.0 ? 1 : 0;
  EXPECT_EQ(solver.NumberOfNegEVals(), negative);
  EXPECT_GT(negative, 0);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(rhs[i], x1[i]) << i;
    EXPECT_EQ(rhs[n + i], x2[i]) << i;
  }
}

}  // namespace
}  // namespace autopath::mpc
