// The DBW vehicle file: the committed Bolt file loads and passes IsValid; every kind of bad input throws
// InputError with the file, the line and the key path.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "common/input_error.h"
#include "config/dbw_vehicle_loader.h"
#include "dbw/messages.h"

namespace autopath {
namespace {

const std::string kFile = std::string(AUTOPATH_SOURCE_DIR) + "/models/vehicles/bolt_euv_2022_dbw.yaml";

std::string FileText() {
  std::ifstream in(kFile);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The committed text with one regex replacement applied (must match).
std::string Edited(const std::string& pattern, const std::string& replacement) {
  const std::string text = FileText();
  const std::string out = std::regex_replace(text, std::regex(pattern), replacement);
  EXPECT_NE(out, text) << "pattern did not match: " << pattern;
  return out;
}

InputError LoadError(const std::string& text) {
  try {
    config::LoadDbwVehicleConfigFromString(text, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "", "");
}

TEST(DbwVehicleConfig, BoltFileLoadsAndIsValid) {
  const dbw::DbwVehicleConfig c = config::LoadDbwVehicleConfig(kFile);
  std::string error;
  EXPECT_TRUE(c.IsValid(&error)) << error;
  EXPECT_EQ(c.name, "bolt_euv_2022");
  EXPECT_DOUBLE_EQ(c.steering_ratio, 16.8);
  EXPECT_DOUBLE_EQ(c.max_road_wheel_rad, 0.52);
  EXPECT_DOUBLE_EQ(c.accel_pedal_to_mps2.y.front(), -0.3);
  EXPECT_EQ(c.status_path, dbw::StatusPath::kGlobalRpt2);
  EXPECT_TRUE(c.Sends(dbw::id::kComponentRpt00));
  EXPECT_FALSE(c.Sends(dbw::id::kGlobalRpt));
  EXPECT_EQ(c.timeout_periods, 3);
  // The code defaults describe the same car.
  const dbw::DbwVehicleConfig d;
  EXPECT_TRUE(d.IsValid(&error)) << error;
  EXPECT_EQ(d.reports, c.reports);
  EXPECT_EQ(d.accel_pedal_to_mps2.x, c.accel_pedal_to_mps2.x);
  EXPECT_EQ(d.brake_pedal_to_decel_mps2.y, c.brake_pedal_to_decel_mps2.y);
}

TEST(DbwVehicleConfig, UnknownKey) {
  const InputError e = LoadError(Edited("  sign: 1", "  sign: 1\n  sing: 1"));
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_EQ(e.key(), "steering.sing");
  EXPECT_EQ(e.line(), 10);
}

TEST(DbwVehicleConfig, MissingKey) {
  const InputError e = LoadError(Edited("  timeout_periods: 3\n", ""));
  EXPECT_EQ(e.key(), "protocol.timeout_periods");
  EXPECT_GT(e.line(), 0);
}

TEST(DbwVehicleConfig, WrongType) {
  const InputError e = LoadError(Edited("ratio: 16.8", "ratio: sixteen"));
  EXPECT_EQ(e.key(), "steering.ratio");
  EXPECT_EQ(e.line(), 8);
  const InputError b = LoadError(Edited("sanity_check_required: true", "sanity_check_required: 3"));
  EXPECT_EQ(b.key(), "protocol.sanity_check_required");
}

TEST(DbwVehicleConfig, OutOfRange) {
  const InputError e = LoadError(Edited("max_brake_pedal: 0.8", "max_brake_pedal: 1.5"));
  EXPECT_EQ(e.key(), "longitudinal.max_brake_pedal");
  EXPECT_EQ(e.line(), 16);
  EXPECT_NE(std::string(e.what()).find("(0, 1]"), std::string::npos) << e.what();
  const InputError s = LoadError(Edited("  sign: 1", "  sign: 0"));
  EXPECT_EQ(s.key(), "steering.sign");
}

TEST(DbwVehicleConfig, UnknownReportName) {
  const InputError e = LoadError(Edited("ESTOP_RPT\\]", "ESTOP_REPORT]"));
  // The shared reader names list items without their parent path (reported to the lead).
  EXPECT_NE(e.key().find("reports[8]"), std::string::npos) << e.key();
  EXPECT_GT(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("ESTOP_REPORT"), std::string::npos);
}

TEST(DbwVehicleConfig, CrossFieldRules) {
  // A calibration that is not increasing cannot be inverted.
  const InputError curve = LoadError(Edited("\\[-0.3, 0.6, 2.0, 3.8\\]", "[-0.3, 2.0, 0.6, 3.8]"));
  EXPECT_NE(curve.key().find("longitudinal.accel_pedal"), std::string::npos) << curve.key();
  EXPECT_NE(std::string(curve.what()).find("strictly increasing"), std::string::npos) << curve.what();
  EXPECT_GT(curve.line(), 0);
  // The status path's global report must be among the reports.
  const InputError path = LoadError(Edited("status_path: global_rpt_2", "status_path: global_rpt"));
  EXPECT_NE(path.key().find("protocol"), std::string::npos) << path.key();
  EXPECT_NE(std::string(path.what()).find("global report"), std::string::npos) << path.what();
  // Lists of different lengths.
  const InputError len = LoadError(Edited("decel_mps2: \\[0.0, 1.5, 4.0, 8.0\\]", "decel_mps2: [0.0, 1.5, 4.0]"));
  EXPECT_EQ(len.key(), "longitudinal.brake_pedal.decel_mps2");
}

TEST(DbwVehicleConfig, MissingFile) {
  try {
    config::LoadDbwVehicleConfig("/nonexistent/dbw.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dbw.yaml");
  }
}

}  // namespace
}  // namespace autopath
