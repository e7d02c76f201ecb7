// Hand-made corridor NLPs for the MPC's tests: a straight lane along +x, |y| <= half_width_m, the car at
// the origin at 5 m/s heading along it, stage k's reference at x = k + 1 (y_ref, v_ref and track as
// given) and the starting point on it at 5 m/s; and an Ipopt application that prints nothing.
#pragma once

#include <IpIpoptApplication.hpp>
#include <gtest/gtest.h>

#include <algorithm>

#include "mpc/corridor_nlp.h"

namespace autopath::mpc::testing_nlp {

inline Ipopt::SmartPtr<CorridorNlp> LaneNlp(const MpcConfig& config, double half_width_m, double y_ref, double v_ref,
                                            bool track) {
  Ipopt::SmartPtr<CorridorNlp> nlp = new CorridorNlp(config);
  const double start[5] = {0.0, 0.0, 0.0, 5.0, 0.0};
  std::copy(start, start + 5, nlp->start);
  for (int k = 0; k < config.horizon; ++k) {
    nlp->stages[k] = {0.0, 1.0, half_width_m, 0.0, -1.0, half_width_m, k + 1.0, y_ref, v_ref, track};
    double* s = nlp->x0.data() + CorridorNlp::kStageVars * k;
    s[CorridorNlp::kX] = k + 1.0;
    s[CorridorNlp::kV] = 5.0;
  }
  return nlp;
}

inline Ipopt::SmartPtr<Ipopt::IpoptApplication> QuietIpopt() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  EXPECT_EQ(app->Initialize(""), Ipopt::Solve_Succeeded);
  return app;
}

}  // namespace autopath::mpc::testing_nlp
