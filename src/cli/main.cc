// autopath: the testbed's command-line program. See README.md for the commands.
#include <exception>
#include <iostream>

#include "cli/bench_planners.h"
#include "cli/bench_studies.h"
#include "cli/command.h"
#include "cli/dbw_commands.h"
#include "cli/plot_plan.h"
#include "common/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"autopath: the aUToPath planning and control stack and its MuJoCo testbed"};
  app.require_subcommand(1);
  autopath::cli::CommandFn run;
  autopath::cli::AddRunCommand(app, &run);
  autopath::cli::AddDbwRunOptions(app);
  autopath::cli::AddEmulateVehicleCommand(app, &run);
  autopath::cli::AddValidateCommand(app, &run);
  autopath::cli::AddImportCommand(app, &run);
  autopath::cli::AddBenchCommand(app, &run);
  autopath::cli::AddStudyCommands(*app.get_subcommand("bench"), &run);
  autopath::cli::AddPlotPlanCommand(app, &run);
  autopath::cli::AddSuiteCommand(app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the parse error
    return code == 0 ? 0 : 2;
  }
  try {
    return run();
  } catch (const autopath::InputError& e) {
    std::cerr << "autopath: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "autopath: error: " << e.what() << "\n";
    return 1;
  }
}
