#include "cli/dbw_commands.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <system_error>

#include "cli/data_paths.h"
#include "common/input_error.h"
#include "common/realtime.h"
#include "config/dbw_vehicle_loader.h"
#include "config/scenario_loader.h"
#include "dbw/clock.h"
#include "dbw/dbw_plant.h"
#include "dbw/pose_stream.h"
#include "dbw/socketcan_bus.h"
#include "dbw/udp_bus.h"
#include "dbw/vehicle_side.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"

namespace autopath::cli {
namespace {

constexpr const char* kDefaultVehicle = "models/vehicles/bolt_euv_2022_dbw.yaml";
constexpr const char* kDefaultPose = "udp://127.0.0.1:47201";

std::string ResolveVehicle(const std::string& path, const std::string& key) {
  for (const std::filesystem::path& p : {std::filesystem::path(path), std::filesystem::path(AUTOPATH_SOURCE_ROOT) / path}) {
    if (std::filesystem::is_regular_file(p)) return p.string();
  }
  throw InputError(path, 0, key, "vehicle file not found (also looked under " + std::string(AUTOPATH_SOURCE_ROOT) + ")");
}

// --fault KIND=VALUE into the injection set.
void ParseFault(const std::string& text, dbw::FaultInjection& f) {
  const auto eq = text.find('=');
  const std::string kind = text.substr(0, eq);
  double v = 0.0;
  try {
    std::size_t used = 0;
    if (eq == std::string::npos) throw std::invalid_argument("no value");
    v = std::stod(text.substr(eq + 1), &used);
    if (used != text.size() - eq - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError("", 0, "--fault", "must be KIND=NUMBER, got '" + text + "'");
  }
  const auto need = [&](bool ok, const char* rule) {
    if (!ok) throw InputError("", 0, "--fault " + kind, std::string(rule) + ", got " + std::to_string(v));
  };
  if (kind == "loss") {
    need(v >= 0.0 && v <= 1.0, "a share in [0, 1]");
    f.frame_loss_share = v;
  } else if (kind == "delay") {
    need(v >= 0.0 && v <= 5.0, "seconds in [0, 5]");
    f.added_delay_s = v;
  } else if (kind == "reports-stop") {
    need(v >= 0.0, "a time >= 0 s");
    f.reports_stop_at_s = v;
  } else if (kind == "corrupt-counter") {
    need(v >= 0.0, "a time >= 0 s");
    f.corrupt_global_cmd_at_s = v;
  } else if (kind == "override") {
    need(v >= 0.0, "a time >= 0 s");
    f.override_at_s = v;
  } else {
    throw InputError("", 0, "--fault", "unknown kind '" + kind + "' (loss, delay, reports-stop, corrupt-counter, override)");
  }
}

struct EmulateArgs {
  std::string bus;
  std::string pose = kDefaultPose;
  std::string scenario;
  std::string plant = "mujoco";
  std::string vehicle = kDefaultVehicle;
  std::vector<std::string> faults;
  std::uint64_t seed = 1;
  double duration_s = 0.0;
};

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

int Emulate(const EmulateArgs& args) {
  dbw::VehicleSideOptions options;
  options.vehicle = config::LoadDbwVehicleConfig(ResolveVehicle(args.vehicle, "--vehicle"));
  for (const std::string& f : args.faults) ParseFault(f, options.faults);
  options.faults.seed = args.seed;
  std::vector<Obstacle> obstacles;
  if (!args.scenario.empty()) {
    const scenario::Scenario sc = config::LoadScenario(ResolveScenario(args.scenario, "--scenario"));
    options.initial = {sc.start, sc.start_speed_mps, 0.0};
    obstacles = sc.obstacles;
  }
  std::unique_ptr<plant::Plant> car;
  if (args.plant == "mujoco") {
    car = std::make_unique<plant::MujocoPlant>(plant::MujocoPlantConfig{}, obstacles);
  } else {
    car = std::make_unique<plant::BicyclePlant>();
  }
  auto bus = dbw::UdpBus::Listen(dbw::ParseUdpUrl(args.bus, "--bus"));
  auto pose = dbw::UdpPoseChannel::Sender(dbw::ParseUdpUrl(args.pose, "--pose"));
  dbw::VehicleSide vehicle(options, *car, *bus, pose.get());
  dbw::WallClock clock;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  // The car's ECUs keep their own time: this loop asks for a real-time priority (common/realtime.h).
  const bool realtime = RequestRealtimePriority();
  std::printf("emulate-vehicle: %s car '%s' on %s, pose to %s (%s); waiting for the first frame\n", args.plant.c_str(),
              options.vehicle.name.c_str(), bus->name().c_str(), args.pose.c_str(),
              realtime ? "real-time priority" : "no real-time priority: not permitted");
  std::fflush(stdout);

  dbw::CanFrame frame;
  bool started = false;
  double start_s = 0.0;
  while (!g_stop) {
    const double now = clock.Now();
    if (started && args.duration_s > 0.0 && now - start_s >= args.duration_s) break;
    if (started) vehicle.RunUntil(now);
    const double wait = started ? std::clamp(vehicle.NextEventTime() - clock.Now(), 0.0, 0.005) : 0.05;
    if (bus->Receive(&frame, wait) != dbw::ReceiveResult::kFrame) continue;
    if (!started) {
      started = true;
      start_s = clock.Now();
      vehicle.Start(start_s);
    }
    vehicle.OnFrame(frame, clock.Now());
  }
  const plant::Measurement m = vehicle.plant().Measure();
  const dbw::VehicleSideStats& s = vehicle.stats();
  std::printf("emulate-vehicle: stopped after %.1f s; %ld commands taken, %ld frames lost; car at (%.2f, %.2f) "
              "%.2f m/s, %s; largest commands: |POSITION| %.3f rad, accel %.3f, brake %.3f\n",
              started ? clock.Now() - start_s : 0.0, s.commands_received, s.frames_lost, m.pose.x_m, m.pose.y_m,
              m.speed_mps, vehicle.automated() ? "automated" : "manual", s.max_abs_position_rad, s.max_accel_pedal,
              s.max_brake_pedal);
  return 0;
}

struct DbwRunArgs {
  std::string bus;
  std::string pose = "udp://:47201";
  std::string vehicle = kDefaultVehicle;
};

// The run subcommand's --bus/--pose/--dbw-vehicle land here; MakeDbwPlant reads them once parsing is done
// (the plant factory takes only a name and a scenario, so the dbw options travel this way).
DbwRunArgs& RunArgs() {
  static DbwRunArgs args;
  return args;
}

std::unique_ptr<dbw::Bus> OpenBus(const std::string& url) {
  if (url.empty()) throw InputError("", 0, "--bus", "--plant dbw needs --bus udp://HOST:PORT or socketcan://IFACE");
  const std::string can = "socketcan://";
  if (url.rfind(can, 0) == 0) {
    try {
      return std::make_unique<dbw::SocketCanBus>(url.substr(can.size()));
    } catch (const std::system_error& e) {
      throw InputError("", 0, "--bus", std::string("cannot open ") + url + ": " + e.what());
    }
  }
  return dbw::UdpBus::Connect(dbw::ParseUdpUrl(url, "--bus"));
}

}  // namespace

void AddEmulateVehicleCommand(CLI::App& app, CommandFn* run) {
  auto args = std::make_shared<EmulateArgs>();
  CLI::App* cmd = app.add_subcommand("emulate-vehicle", "run the emulated Bolt behind the PACMod3 protocol, in real time");
  cmd->add_option("--bus", args->bus, "CAN-over-UDP address to listen on, udp://HOST:PORT")->required();
  cmd->add_option("--pose", args->pose, "where to stream the pose, udp://HOST:PORT")->capture_default_str();
  cmd->add_option("--scenario", args->scenario, "scenario whose start pose and obstacles the car takes");
  cmd->add_option("--plant", args->plant, "the simulated car")->check(CLI::IsMember({"mujoco", "bicycle"}))->capture_default_str();
  cmd->add_option("--vehicle", args->vehicle, "drive-by-wire vehicle file")->capture_default_str();
  cmd->add_option("--fault", args->faults, "loss=SHARE, delay=S, reports-stop=T, corrupt-counter=T, override=T");
  cmd->add_option("--seed", args->seed, "seed of the frame-loss draw")->capture_default_str();
  cmd->add_option("--duration", args->duration_s, "seconds to run after the first frame (0: until SIGINT/SIGTERM)");
  cmd->callback([args, run] { *run = [args] { return Emulate(*args); }; });
}

void AddDbwRunOptions(CLI::App& app) {
  CLI::App* cmd = app.get_subcommand("run");
  DbwRunArgs& a = RunArgs();
  cmd->add_option("--bus", a.bus, "with --plant dbw: udp://HOST:PORT of the gateway / emulated car, or socketcan://IFACE");
  cmd->add_option("--pose", a.pose, "with --plant dbw: where the pose stream is received")->capture_default_str();
  cmd->add_option("--dbw-vehicle", a.vehicle, "with --plant dbw: drive-by-wire vehicle file")->capture_default_str();
}

std::unique_ptr<plant::Plant> MakeDbwPlant() {
  const DbwRunArgs& a = RunArgs();
  dbw::DbwVehicleConfig config = config::LoadDbwVehicleConfig(ResolveVehicle(a.vehicle, "--dbw-vehicle"));
  std::unique_ptr<dbw::Bus> bus = OpenBus(a.bus);
  auto pose = dbw::UdpPoseChannel::Receiver(dbw::ParseUdpUrl(a.pose, "--pose"));
  return std::make_unique<dbw::DbwPlant>(std::move(config), dbw::DbwPlantOptions{.link_thread = true}, std::move(bus), std::move(pose),
                                         std::make_unique<dbw::WallClock>());
}

}  // namespace autopath::cli
