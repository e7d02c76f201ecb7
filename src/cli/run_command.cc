// `autopath run SCENARIO [--planning-problem ID] [--controller NAME] [--plant mujoco|bicycle] [--seed N]
// [--out DIR] [--perturb-obstacles-sigma M] [--perturb-start-radius M] [--video FILE ...]` (the video
// flags: render/recorder_args.h), `autopath validate FILE [--planning-problem ID]` and
// `autopath import FILE.xml --out FILE.yaml [--planning-problem ID]`.
// SCENARIO is a YAML scenario or a CommonRoad file (.xml); what a CommonRoad import could not honour
// (its dynamic obstacles, a goal the planners cannot reach) is printed on stderr, one line each.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/command.h"
#include "cli/data_paths.h"
#include "cli/plant_factory.h"
#include "common/input_error.h"
#include "common/output_file.h"
#include "config/controller_loader.h"
#include "config/scenario_loader.h"
#include "config/scenario_writer.h"
#include "render/recorder_args.h"
#include "sim/run_output.h"
#include "sim/runner.h"
#include "sim/video_observer.h"
#include "sim/world.h"
#include "study/perturbation.h"

namespace autopath::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::optional<std::string> planning_problem;
  std::string controller = "autopath";
  std::string plant = "mujoco";
  std::optional<std::uint64_t> seed;
  std::string out;
  double perturb_obstacles_sigma_m = 0.0;
  double perturb_start_radius_m = 0.0;
  render::RecorderArgs video;
};

// The studies' perturbations (study/perturbation.h), drawn from the run's seed: the barrels moved by
// N(0, sigma) in x and y and the start uniformly within a disc, each kept on the road.
scenario::Scenario Perturbed(const scenario::Scenario& sc, const RunArgs& args) {
  if (args.perturb_obstacles_sigma_m <= 0.0 && args.perturb_start_radius_m <= 0.0) return sc;
  // A zero sigma draws nothing: a disc of radius 0 (a normal distribution needs sigma > 0).
  const study::Perturbation barrels =
      args.perturb_obstacles_sigma_m > 0.0
          ? study::Perturbation{study::Perturbation::Kind::kNormal, args.perturb_obstacles_sigma_m}
          : study::Perturbation{study::Perturbation::Kind::kUniformDisc, 0.0};
  const study::Perturbation start{study::Perturbation::Kind::kUniformDisc, args.perturb_start_radius_m};
  std::mt19937_64 rng = study::TrialGenerator(sc.seed, 0);
  return study::Perturb(sc, sim::BuildMap(sc), barrels, args.perturb_start_radius_m > 0.0 ? &start : nullptr, rng);
}

config::ScenarioOptions Options(const std::optional<std::string>& planning_problem) {
  config::ScenarioOptions options;
  options.planning_problem = planning_problem;
  return options;
}

void PrintNotes(const std::string& file, const scenario::Scenario& sc) {
  for (const std::string& note : sc.notes) std::fprintf(stderr, "autopath: note: %s: %s\n", file.c_str(), note.c_str());
}

int Run(const RunArgs& args) {
  scenario::Scenario sc = config::LoadScenario(args.scenario, Options(args.planning_problem));
  PrintNotes(args.scenario, sc);
  if (args.seed) sc.seed = *args.seed;
  sc = Perturbed(sc, args);
  const control::ControllerConfig controller_config = config::LoadControllerConfig(ResolveController(args.controller));
  const sim::World world(sc);
  std::unique_ptr<plant::Plant> plant = MakePlant(args.plant, world.scenario(), world.traffic_lights());
  std::unique_ptr<control::Controller> controller = control::MakeController(controller_config);
  const sim::RunSetup setup = world.Setup(controller_config, plant.get());
  std::unique_ptr<sim::VideoObserver> recorder;
  std::vector<sim::TickObserver*> observers;
  if (args.video.any()) {
    recorder = std::make_unique<sim::VideoObserver>(*plant, world.scenario(), world.map(), setup.traffic_lights, setup.sensor_mount,
                                                    render::ToRecorderOptions(args.video));
    observers.push_back(recorder.get());
  }
  const sim::RunResult result = sim::RunClosedLoop(setup, *plant, *controller, observers);

  const std::string out = args.out.empty() ? "renders/" + sc.name : args.out;
  sim::WriteRunOutputs(out, result);
  const sim::RunMetrics& m = result.metrics;
  std::printf("%s: %s (%s) after %.1f s; %d collisions; min clearance %.2f m; wall %.2f s (%.0fx real time); wrote %s\n",
              sc.name.c_str(), m.success() ? "success" : "FAILED", m.end_reason.c_str(), m.sim_time_s, m.collisions,
              m.min_obstacle_distance_m, m.wall_time_s, m.wall_time_s > 0 ? m.sim_time_s / m.wall_time_s : 0.0, out.c_str());
  if (recorder && !recorder->recorder().error().empty()) return 1;  // the recorder has said why on stderr
  return m.success() ? 0 : 1;
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandFn* run) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "drive a scenario in closed loop, headless");
  cmd->add_option("scenario", args->scenario, "scenario file (scenarios/*.yaml), or a CommonRoad scenario (.xml)")->required();
  cmd->add_option("--planning-problem", args->planning_problem, "a CommonRoad file's planning problem, by id (default: its first)");
  cmd->add_option("--controller", args->controller, "controller stack: a name in controllers/ or a file")
      ->capture_default_str();
  cmd->add_option("--plant", args->plant, "vehicle plant")->check(CLI::IsMember(PlantNames()))->capture_default_str();
  cmd->add_option("--seed", args->seed, "overrides the scenario's seed");
  cmd->add_option("--out", args->out, "output folder for metrics.json and trajectory.csv (default renders/SCENARIO)");
  cmd->add_option("--perturb-obstacles-sigma", args->perturb_obstacles_sigma_m,
                  "move each barrel by N(0, M) metres in x and in y, drawn from the seed (kept on the road)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--perturb-start-radius", args->perturb_start_radius_m,
                  "move the start uniformly within M metres, drawn from the seed (kept in a lane)")
      ->check(CLI::Range(0.0, 10.0));
  render::RecorderArgs& v = args->video;
  cmd->add_option("--video", v.video, "write an H.264 mp4 of the run to this file");
  cmd->add_option("--camera", v.camera, "main view: chase, top or overview")->capture_default_str();
  cmd->add_option("--inset", v.inset, "second view in an inset: chase, top or overview");
  cmd->add_option("--size", v.size, "video frame size WxH")->capture_default_str();
  cmd->add_option("--fps", v.fps, "video frames per second")->capture_default_str();
  cmd->add_option("--quality", v.quality, "fast, review (anti-aliased) or full (also shadows, reflections)")
      ->capture_default_str();
  cmd->add_option("--snapshot", v.snapshots, "T:FILE.png: the frame at sim time T as PNG (repeatable)");
  cmd->callback([args, run] { *run = [args] { return Run(*args); }; });
}

void AddValidateCommand(CLI::App& app, CommandFn* run) {
  auto file = std::make_shared<std::string>();
  auto problem = std::make_shared<std::optional<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "check a scenario file (YAML or CommonRoad) without running it");
  cmd->add_option("file", *file, "scenario file")->required();
  cmd->add_option("--planning-problem", *problem, "a CommonRoad file's planning problem, by id (default: its first)");
  cmd->callback([file, problem, run] {
    *run = [file, problem] {
      const scenario::Scenario sc = config::LoadScenario(*file, Options(*problem));
      PrintNotes(*file, sc);
      const sim::World world(sc);   // the map, and the traffic lights joined with it
      const map::RoadMap& map = world.map();
      std::printf("%s: valid (%zu lanes, %zu map points, %zu obstacles", file->c_str(), map.lanes.size(), map.points.size(),
                  sc.obstacles.size());
      if (!world.traffic_lights().empty()) std::printf(", %zu traffic lights", world.traffic_lights().size());
      if (!sc.planning_problem.empty()) std::printf(", planning problem %s", sc.planning_problem.c_str());
      if (!sc.ignored_dynamic_obstacles.empty()) {
        std::string ids;
        for (const std::string& id : sc.ignored_dynamic_obstacles) ids += (ids.empty() ? "" : ", ") + id;
        std::printf(", dynamic obstacles ignored: %s", ids.c_str());
      }
      std::printf(")\n");
      return 0;
    };
  });
}

void AddImportCommand(CLI::App& app, CommandFn* run) {
  struct ImportArgs {
    std::string file;
    std::string out;
    std::optional<std::string> planning_problem;
  };
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand("import", "write a CommonRoad scenario (.xml) as a YAML scenario file");
  cmd->add_option("file", args->file, "CommonRoad scenario file (2018b or 2020a)")->required();
  cmd->add_option("--out", args->out, "the YAML scenario to write (its map refers to the CommonRoad file)")->required();
  cmd->add_option("--planning-problem", args->planning_problem, "the planning problem, by id (default: the file's first)");
  cmd->callback([args, run] {
    *run = [args] {
      if (!config::IsCommonRoadFile(args->file)) {
        throw InputError(args->file, 0, "file", "import reads CommonRoad scenario files (.xml)");
      }
      scenario::Scenario sc = config::LoadScenario(args->file, Options(args->planning_problem));
      PrintNotes(args->file, sc);
      sim::BuildMap(sc);   // the map file the YAML refers to must load
      const std::string yaml = config::ScenarioToYaml(sc, args->out, "Imported by `autopath import " + args->file + "`.");
      WriteWholeFile(args->out, yaml, "--out");
      std::printf("%s: wrote %s (planning problem %s, %zu obstacles)\n", args->file.c_str(), args->out.c_str(),
                  sc.planning_problem.c_str(), sc.obstacles.size());
      return 0;
    };
  });
}

}  // namespace autopath::cli
