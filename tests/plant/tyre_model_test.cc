#include "plant/tyre_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"

namespace autopath::plant {
namespace {

constexpr double kLoad = 4500.0;

TEST(TyreModel, LinearRangeIsTheStiffness) {
  const TyreModel tyre{TyreParams{}};
  const double alpha = 0.002, kappa = 0.001;
  const TyreForce lat = tyre.SteadyState(kLoad, 0.0, alpha);
  EXPECT_NEAR(lat.fy_n, -tyre.CorneringStiffness(kLoad) * std::tan(alpha), 1e-3 * std::abs(lat.fy_n));
  EXPECT_NEAR(lat.fx_n, 0.0, 1e-9);
  const TyreForce lon = tyre.SteadyState(kLoad, kappa, 0.0);
  EXPECT_NEAR(lon.fx_n, tyre.SlipStiffness(kLoad) * kappa, 1e-3 * lon.fx_n);
}

TEST(TyreModel, CorneringStiffnessIsDegressiveWithLoad) {
  const TyreModel tyre{TyreParams{}};
  EXPECT_GT(tyre.CorneringStiffness(2.0 * kLoad), tyre.CorneringStiffness(kLoad));
  EXPECT_LT(tyre.CorneringStiffness(2.0 * kLoad), 2.0 * tyre.CorneringStiffness(kLoad));
  EXPECT_EQ(tyre.CorneringStiffness(0.0), 0.0);
}

TEST(TyreModel, SaturatesAtTheGripLimitWithAPeak) {
  const TyreParams params;
  const TyreModel tyre{params};
  double peak = 0.0, peak_alpha = 0.0;
  for (double alpha = 0.0; alpha < 0.6; alpha += 0.001) {
    const double fy = std::abs(tyre.SteadyState(kLoad, 0.0, alpha).fy_n);
    EXPECT_LE(fy, params.mu * kLoad * (1.0 + 1e-9));
    if (fy > peak) {
      peak = fy;
      peak_alpha = alpha;
    }
  }
  EXPECT_NEAR(peak, params.mu * kLoad, 1e-3 * kLoad);
  // A passenger-car tyre peaks at several degrees of slip and falls off beyond.
  EXPECT_GT(peak_alpha, 0.08);
  EXPECT_LT(peak_alpha, 0.35);
  EXPECT_LT(std::abs(tyre.SteadyState(kLoad, 0.0, 0.59).fy_n), 0.99 * peak);
}

TEST(TyreModel, CombinedSlipSharesTheGrip) {
  const TyreModel tyre{TyreParams{}};
  const double pure = std::abs(tyre.SteadyState(kLoad, 0.0, 0.05).fy_n);
  const TyreForce combined = tyre.SteadyState(kLoad, 0.08, 0.05);
  EXPECT_LT(std::abs(combined.fy_n), 0.8 * pure);
  EXPECT_LE(std::hypot(combined.fx_n, combined.fy_n), kLoad * (1.0 + 1e-9));
  EXPECT_GT(combined.fx_n, 0.0);
}

TEST(TyreModel, AligningMomentOpposesTheSideForceAndFadesWhenSliding) {
  const TyreModel tyre{TyreParams{}};
  const TyreForce small = tyre.SteadyState(kLoad, 0.0, 0.01);
  EXPECT_LT(small.mz_nm * small.fy_n, 0.0);
  EXPECT_NEAR(tyre.SteadyState(kLoad, 0.0, 0.5).mz_nm, 0.0, 1e-9);
}

TEST(TyreModel, LateralSlipRelaxesOverTheRelaxationLength) {
  const TyreParams params;
  const TyreModel tyre{params};
  const double v = 10.0, vy = 0.1, dt = 0.0005;
  TyreSlipState state;
  // After travelling one relaxation length, 1 - 1/e of the steady slip is built up.
  const int steps = static_cast<int>(std::lround(params.relaxation_length_y_m / v / dt));
  for (int i = 0; i < steps; ++i) tyre.Step({kLoad, v, 0.0, vy}, dt, &state);
  EXPECT_NEAR(state.sy / (-vy / v), 1.0 - std::exp(-1.0), 0.01);
  for (int i = 0; i < 20 * steps; ++i) tyre.Step({kLoad, v, 0.0, vy}, dt, &state);
  EXPECT_NEAR(state.sy, -vy / v, 1e-6);
}

TEST(TyreModel, StandstillIsASpringNotADivisionByZero) {
  const TyreModel tyre{TyreParams{}};
  TyreSlipState state;
  const TyreForce still = tyre.Step({kLoad, 0.0, 0.0, 0.0}, 0.002, &state);
  EXPECT_EQ(still.fx_n, 0.0);
  EXPECT_EQ(still.fy_n, 0.0);
  // Pushed 1 cm sideways at zero speed: the tread deflects and pushes back.
  for (int i = 0; i < 100; ++i) tyre.Step({kLoad, 0.0, 0.0, 0.05}, 0.002, &state);
  const TyreForce held = tyre.Step({kLoad, 0.0, 0.0, 0.0}, 0.002, &state);
  EXPECT_TRUE(std::isfinite(held.fy_n));
  EXPECT_LT(held.fy_n, -100.0);
}

TEST(TyreModel, OffTheGroundThereIsNoForceAndTheTreadRelaxes) {
  const TyreModel tyre{TyreParams{}};
  TyreSlipState state{0.1, 0.1};
  const TyreForce f = tyre.Step({0.0, 10.0, 1.0, 1.0}, 0.002, &state);
  EXPECT_EQ(f.fx_n, 0.0);
  EXPECT_EQ(f.fy_n, 0.0);
  EXPECT_EQ(state.sx, 0.0);
  EXPECT_EQ(state.sy, 0.0);
}

TEST(TyreModel, InvalidParametersAreRefusedWithTheirName) {
  TyreParams params;
  params.shape_c = 2.5;
  try {
    TyreModel tyre{params};
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shape_c"), std::string::npos) << e.what();
  }
  params = TyreParams{};
  params.relaxation_length_y_m = -1.0;
  EXPECT_THROW(TyreModel{params}, InputError);
}

}  // namespace
}  // namespace autopath::plant
