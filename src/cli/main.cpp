// trike: the command line. Each subcommand lives in its own file and is
// registered here with one line. Exit status: 0 when the requested work ran,
// 2 on bad input or usage, 1 on an internal failure.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/compare_command.hpp"
#include "cli/export_command.hpp"
#include "cli/render_command.hpp"
#include "cli/batch_command.hpp"
#include "cli/replay_command.hpp"
#include "cli/run_command.hpp"
#include "cli/run_support.hpp"
#include "recording/output_path.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"

int main(int argc, char** argv) {
  using namespace trike::cli;
  CLI::App app{"trike: Kim (1992) impedance control of a tricycle mobile robot, on the thesis loop, an exact "
               "analytic plant and Bullet"};
  app.require_subcommand(1);

  add_run_command(app);
  add_replay_command(app);
  add_batch_command(app);
  add_render_command(app);
  add_compare_command(app);
  add_export_command(app);

  // A misspelt subcommand would otherwise get CLI11's "A subcommand is required".
  std::vector<std::string> names;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
  if (argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    std::cerr << "trike: unknown subcommand '" << argv[1] << "'; did you mean '"
              << trike::nearest_valid_name(argv[1], names) << "'?\nRun with --help for usage.\n";
    return kExitBadInput;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "trike: " << e.what() << "\nRun with --help for usage.\n";
    return kExitBadInput;
  } catch (const trike::InputError& e) {
    std::cerr << "trike: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // Every path trike touches comes from the command line or a file the
    // user gave: a path the file system refuses (a name over 255 bytes, a
    // symlink loop, a permission) is bad input, named. The checks before
    // each command's work catch these first; this is the net behind them.
    std::cerr << "trike: error: " << trike::printable(e.path1().string()) << ": " << e.code().message() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "trike: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitRan;
}
