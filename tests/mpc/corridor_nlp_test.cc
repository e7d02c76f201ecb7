// The exact derivatives of the MPC's NLP against central finite differences of its own constraint and
// cost functions, at a random point (fixed seed) with random multipliers and active corridor planes.
#include "mpc/corridor_nlp.h"

#include <IpIpoptApplication.hpp>
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "tests/mpc/lane_nlp.h"

namespace autopath::mpc {
namespace {

class CorridorNlpTest : public ::testing::Test {
 protected:
  CorridorNlpTest() : nlp_(new CorridorNlp(Config())) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    n_ = nlp_->num_vars();
    m_ = nlp_->num_cons();
    z_.resize(n_);
    for (int k = 0; k < Config().horizon; ++k) {
      double* s = z_.data() + CorridorNlp::kStageVars * k;
      s[CorridorNlp::kA] = u(rng);
      s[CorridorNlp::kDpsi] = 0.05 * u(rng);
      s[CorridorNlp::kX] = k + 1 + 0.3 * u(rng);
      s[CorridorNlp::kY] = 0.5 * u(rng);
      s[CorridorNlp::kTheta] = 0.4 * u(rng);
      s[CorridorNlp::kV] = 5.0 + u(rng);
      s[CorridorNlp::kPsi] = 0.3 * u(rng);
      s[CorridorNlp::kSigmaL] = 0.1 + 0.05 * u(rng);
      s[CorridorNlp::kSigmaR] = 0.1 + 0.05 * u(rng);
      s[CorridorNlp::kElasticL] = 0.05 + 0.02 * u(rng);
      s[CorridorNlp::kElasticR] = 0.05 + 0.02 * u(rng);
      CorridorNlp::Stage& st = nlp_->stages[k];
      const double al = 0.3 * u(rng), ar = 0.3 * u(rng);
      st = {std::sin(al), std::cos(al), 2.0, std::sin(ar), -std::cos(ar), 2.0, k + 1.0, 0.2, 6.0, k % 2 == 0};
    }
    nlp_->start[3] = 4.0;
    nlp_->previous_accel = 0.4;
    lambda_.resize(m_);
    for (double& l : lambda_) l = u(rng);
  }

  static MpcConfig Config() {
    MpcConfig c;
    c.horizon = 6;
    return c;
  }

  std::vector<double> Gradient(const std::vector<double>& z) {
    std::vector<double> g(n_);
    nlp_->eval_grad_f(n_, z.data(), true, g.data());
    return g;
  }
  double Objective(const std::vector<double>& z) {
    double f = 0.0;
    nlp_->eval_f(n_, z.data(), true, f);
    return f;
  }
  // Gradient of obj_factor f + lambda' g, with the Jacobian from eval_jac_g.
  std::vector<double> LagrangianGradient(const std::vector<double>& z, double obj_factor) {
    std::vector<double> grad = Gradient(z);
    for (double& g : grad) g *= obj_factor;
    int nnz = 0, nnz_h = 0, n = 0, m = 0;
    Ipopt::TNLP::IndexStyleEnum style;
    nlp_->get_nlp_info(n, m, nnz, nnz_h, style);
    std::vector<int> rows(nnz), cols(nnz);
    std::vector<double> vals(nnz);
    nlp_->eval_jac_g(n_, z.data(), true, m_, nnz, rows.data(), cols.data(), nullptr);
    nlp_->eval_jac_g(n_, z.data(), true, m_, nnz, nullptr, nullptr, vals.data());
    for (int e = 0; e < nnz; ++e) grad[cols[e]] += lambda_[rows[e]] * vals[e];
    return grad;
  }

  Ipopt::SmartPtr<CorridorNlp> nlp_;
  int n_ = 0, m_ = 0;
  std::vector<double> z_, lambda_;
};

TEST_F(CorridorNlpTest, GradientMatchesFiniteDifferences) {
  const std::vector<double> g = Gradient(z_);
  for (int i = 0; i < n_; ++i) {
    std::vector<double> zp = z_, zm = z_;
    zp[i] += 1e-6;
    zm[i] -= 1e-6;
    EXPECT_NEAR(g[i], (Objective(zp) - Objective(zm)) / 2e-6, 1e-4) << "variable " << i;
  }
}

TEST_F(CorridorNlpTest, JacobianMatchesFiniteDifferencesAndHasNoDuplicates) {
  int nnz = 0, nnz_h = 0, n = 0, m = 0;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp_->get_nlp_info(n, m, nnz, nnz_h, style);
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> vals(nnz);
  nlp_->eval_jac_g(n_, z_.data(), true, m_, nnz, rows.data(), cols.data(), nullptr);
  nlp_->eval_jac_g(n_, z_.data(), true, m_, nnz, nullptr, nullptr, vals.data());
  std::vector<double> dense(static_cast<std::size_t>(n_) * m_, 0.0);
  for (int e = 0; e < nnz; ++e) {
    double& slot = dense[static_cast<std::size_t>(rows[e]) * n_ + cols[e]];
    EXPECT_EQ(slot, 0.0) << "duplicate entry " << rows[e] << "," << cols[e];
    slot = vals[e];
  }
  std::vector<double> gp(m_), gm(m_);
  for (int i = 0; i < n_; ++i) {
    std::vector<double> zp = z_, zm = z_;
    zp[i] += 1e-6;
    zm[i] -= 1e-6;
    nlp_->Constraints(zp.data(), gp.data());
    nlp_->Constraints(zm.data(), gm.data());
    for (int r = 0; r < m_; ++r) {
      EXPECT_NEAR(dense[static_cast<std::size_t>(r) * n_ + i], (gp[r] - gm[r]) / 2e-6, 1e-5)
          << "constraint " << r << " variable " << i;
    }
  }
}

TEST_F(CorridorNlpTest, HessianMatchesFiniteDifferencesOfTheLagrangianGradient) {
  int nnz = 0, nnz_h = 0, n = 0, m = 0;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp_->get_nlp_info(n, m, nnz, nnz_h, style);
  std::vector<int> rows(nnz_h), cols(nnz_h);
  std::vector<double> vals(nnz_h);
  const double obj_factor = 0.7;
  nlp_->eval_h(n_, z_.data(), true, obj_factor, m_, lambda_.data(), true, nnz_h, rows.data(), cols.data(), nullptr);
  nlp_->eval_h(n_, z_.data(), true, obj_factor, m_, lambda_.data(), true, nnz_h, nullptr, nullptr, vals.data());
  std::vector<double> dense(static_cast<std::size_t>(n_) * n_, 0.0);
  for (int e = 0; e < nnz_h; ++e) {
    ASSERT_GE(rows[e], cols[e]) << "not the lower triangle";
    dense[static_cast<std::size_t>(rows[e]) * n_ + cols[e]] = vals[e];
    dense[static_cast<std::size_t>(cols[e]) * n_ + rows[e]] = vals[e];
  }
  for (int i = 0; i < n_; ++i) {
    std::vector<double> zp = z_, zm = z_;
    zp[i] += 1e-6;
    zm[i] -= 1e-6;
    const std::vector<double> gp = LagrangianGradient(zp, obj_factor), gm = LagrangianGradient(zm, obj_factor);
    for (int j = 0; j < n_; ++j) {
      EXPECT_NEAR(dense[static_cast<std::size_t>(j) * n_ + i], (gp[j] - gm[j]) / 2e-6, 1e-4) << j << "," << i;
    }
  }
}

// The elastic slack: a corridor narrower than the car at every stage (the left and right half-planes
// 1 m apart leave no room for a 1.77 m rectangle even with the buffer's slack) is no longer an
// infeasible NLP: Ipopt solves it, every constraint holds, and the elastic slacks take up exactly
// what the buffer cannot.
TEST(CorridorNlpElastic, ACorridorNarrowerThanTheCarSolvesWithTheElasticSlack) {
  MpcConfig config;
  config.horizon = 8;
  // y + support <= -0.5 + slacks and -y + support <= -0.5 + slacks.
  Ipopt::SmartPtr<CorridorNlp> nlp = testing_nlp::LaneNlp(config, -0.5, 0.0, 5.0, false);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = testing_nlp::QuietIpopt();
  ASSERT_EQ(app->OptimizeTNLP(Ipopt::GetRawPtr(nlp)), Ipopt::Solve_Succeeded);
  std::vector<double> g(nlp->num_cons()), gl(g.size()), gu(g.size());
  nlp->Constraints(nlp->x.data(), g.data());
  nlp->ConstraintBounds(gl.data(), gu.data());
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_GE(g[i], gl[i] - 1e-6) << i;
    EXPECT_LE(g[i], gu[i] + 1e-6) << i;
  }
  for (int k = 0; k < config.horizon; ++k) {
    const double* s = nlp->x.data() + CorridorNlp::kStageVars * k;
    // Centred, the rectangle reaches half_width_m (+ the corner smoothing's 0.02 l) to either side.
    const double support = config.half_width_m + CorridorNlp::kCornerSmoothing * config.half_length_m;
    EXPECT_NEAR(s[CorridorNlp::kSigmaL], config.buffer_m, 1e-4) << k;
    EXPECT_NEAR(s[CorridorNlp::kElasticL] + s[CorridorNlp::kElasticR],
                2.0 * (support + 0.5 - config.buffer_m), 0.02) << k;
  }
}

TEST(CorridorNlpStructure, IsTheBoundedSidesAndIpoptsGradientScalingAtTheStart) {
  MpcConfig config;
  config.horizon = 8;
  // A lane 3 m wide about y = 0, from 5 m/s straight ahead, tracking y = 0.3 at 6 m/s.
  Ipopt::SmartPtr<CorridorNlp> nlp = testing_nlp::LaneNlp(config, 1.5, 0.3, 6.0, true);
  const CorridorNlp::Structure lane = nlp->StructureAtStart(100.0);
  EXPECT_EQ(lane.bounded, std::vector<bool>(2 * config.horizon, true));
  // The elastic slack's weight is the largest gradient of the cost.
  EXPECT_EQ(lane.objective_scaling, 100.0 / config.weights.elastic);
  EXPECT_FALSE(lane.constraints_scaled);
  nlp->stages[3].gamma_r = std::numeric_limits<double>::infinity();
  const CorridorNlp::Structure open_right = nlp->StructureAtStart(100.0);
  EXPECT_FALSE(open_right.bounded[7]);
  EXPECT_FALSE(open_right == lane);
  // d(v^2 tan(psi) / L) / dpsi = v^2 / (L cos^2(psi)) > 100 at 15 m/s and psi 0.6.
  nlp->x0[CorridorNlp::kV] = 15.0;
  nlp->x0[CorridorNlp::kPsi] = 0.6;
  EXPECT_TRUE(nlp->StructureAtStart(100.0).constraints_scaled);
  EXPECT_FALSE(nlp->StructureAtStart(1000.0).constraints_scaled);
}

// What the MPC's re-optimisation (corridor_mpc.cc) rests on: Ipopt re-optimising a problem of the same
// structure with new data gives the bits a new algorithm gives.
TEST(CorridorNlpStructure, ReOptimisingTheSameStructureGivesTheSolutionOfANewSolve) {
  MpcConfig config;
  config.horizon = 8;
  // A lane 3 m wide about y = 0, from 5 m/s straight ahead, tracking y = 0.3 at 6 m/s.
  Ipopt::SmartPtr<CorridorNlp> nlp = testing_nlp::LaneNlp(config, 1.5, 0.3, 6.0, true);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> kept = testing_nlp::QuietIpopt();
  ASSERT_EQ(kept->OptimizeTNLP(Ipopt::GetRawPtr(nlp)), Ipopt::Solve_Succeeded);
  const std::vector<double> first = nlp->x;
  // New data: the lane narrows to the left and the car is asked to go faster.
  for (CorridorNlp::Stage& st : nlp->stages) {
    st.gamma_l = 0.9;
    st.v_ref = 8.0;
  }
  kept->Options()->SetStringValue("warm_start_same_structure", "yes");
  ASSERT_EQ(kept->ReOptimizeTNLP(Ipopt::GetRawPtr(nlp)), Ipopt::Solve_Succeeded);
  const std::vector<double> reoptimised = nlp->x;
  ASSERT_EQ(testing_nlp::QuietIpopt()->OptimizeTNLP(Ipopt::GetRawPtr(nlp)), Ipopt::Solve_Succeeded);
  EXPECT_EQ(reoptimised, nlp->x);
  EXPECT_NE(first, nlp->x);
}

}  // namespace
}  // namespace autopath::mpc
