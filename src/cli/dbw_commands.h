// The drive-by-wire side of the command line (issue 7):
//   autopath emulate-vehicle --bus udp://HOST:PORT [--pose udp://HOST:PORT] [--scenario NAME|FILE]
//       [--plant mujoco|bicycle] [--vehicle FILE] [--fault KIND=VALUE ...] [--seed N] [--duration S]
//     runs the Bolt (MuJoCo by default) in real time behind the vehicle side of the PACMod3 subset,
//     listening for CAN-over-UDP on --bus and streaming the pose to --pose. The car waits at the
//     scenario's start until the first frame arrives. Faults: loss=SHARE, delay=SECONDS,
//     reports-stop=T, corrupt-counter=T, override=T (T in seconds after the first frame).
//   autopath run SCENARIO --plant dbw --bus udp://HOST:PORT|socketcan://IFACE [--pose udp://[HOST]:PORT]
//       [--dbw-vehicle FILE]
//     drives that car (or the real one) through dbw::DbwPlant; --pose is where the pose stream is
//     received (default udp://:47201, the emulator's default target).
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

#include "cli/command.h"
#include "plant/plant.h"

namespace autopath::cli {

void AddEmulateVehicleCommand(CLI::App& app, CommandFn* run);
// Adds --bus, --pose and --dbw-vehicle to the `run` subcommand (call after AddRunCommand).
void AddDbwRunOptions(CLI::App& app);
// The plant `--plant dbw` names, built from the options above. Throws InputError for a bad option, a bad
// vehicle file or a bus that cannot be opened.
std::unique_ptr<plant::Plant> MakeDbwPlant();

}  // namespace autopath::cli
