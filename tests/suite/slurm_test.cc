// The Slurm backend: suites/smoke.yaml as one job array on a private single-node cluster
// (scripts/slurm-local.sh run: munged, slurmctld and slurmd in a network namespace of their own) gives
// the same cases and the same summary.json metrics as the local backend. Skipped, saying why, only
// where the cluster cannot be started (scripts/slurm-local.sh check: not root, Slurm not installed,
// no network namespaces).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "suite_files.h"

namespace {

namespace fs = std::filesystem;
using autopath::testing::Shell;
using autopath::testing::Slurp;

const std::string kBinary = AUTOPATH_BINARY;
const std::string kSource = AUTOPATH_SOURCE_DIR;

TEST(SuiteSlurm, SmokeAsAJobArrayMatchesTheLocalBackend) {
  const fs::path d = autopath::testing::TempDir("slurm");
  const std::string script = kSource + "/scripts/slurm-local.sh";
  if (Shell("bash " + script + " check", d / "check") != 0) {
    const std::string why = Slurp(d / "check");
    fs::remove_all(d);
    GTEST_SKIP() << "Slurm cannot be started here: " << why;
  }
  const std::string smoke = kSource + "/suites/smoke.yaml";
  ASSERT_EQ(Shell(kBinary + " suite run " + smoke + " --jobs 2 --out " + (d / "local").string(), d / "local.log"), 0)
      << Slurp(d / "local.log");
  ASSERT_EQ(Shell("bash " + script + " run " + (d / "cluster").string() + " -- " + kBinary + " suite run " + smoke +
                      " --backend slurm --jobs 2 --out " + (d / "slurm").string(), d / "slurm.log"), 0)
      << Slurp(d / "slurm.log");
  const nlohmann::json local = nlohmann::json::parse(Slurp(d / "local" / "summary.json"));
  const nlohmann::json slurm = nlohmann::json::parse(Slurp(d / "slurm" / "summary.json"));
  EXPECT_EQ(slurm["backend"], "slurm");
  EXPECT_TRUE(fs::is_regular_file(d / "slurm" / ".slurm" / "array.sh"));
  EXPECT_NE(Slurp(d / "slurm" / ".slurm" / "sbatch.out").find("Submitted batch job"), std::string::npos);
  ASSERT_EQ(local["cases"].size(), slurm["cases"].size());
  for (std::size_t i = 0; i < local["cases"].size(); ++i) {
    EXPECT_EQ(local["cases"][i]["id"], slurm["cases"][i]["id"]);
    EXPECT_EQ(local["cases"][i]["passed"], slurm["cases"][i]["passed"]);
    EXPECT_EQ(local["cases"][i]["metrics"], slurm["cases"][i]["metrics"]) << local["cases"][i]["id"];
    EXPECT_TRUE(fs::is_regular_file(d / "slurm" / slurm["cases"][i]["id"].get<std::string>() / "case.json"));
  }
  EXPECT_NE(Slurp(d / "slurm.log").find("suite smoke: 5/5 done, 0 failed"), std::string::npos) << Slurp(d / "slurm.log");
  fs::remove_all(d);
}

}  // namespace
