// trike: the command line. Each subcommand lives in its own file and is
// registered here with one line. Exit status: 0 when the requested work ran,
// 2 on bad input or usage, 1 on an internal failure.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/compare_command.hpp"
#include "cli/render_command.hpp"
#include "cli/batch_command.hpp"
#include "cli/replay_command.hpp"
#include "cli/run_command.hpp"
#include "cli/run_support.hpp"
#include "scene/input_error.hpp"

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
  } catch (const std::exception& e) {
    std::cerr << "trike: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitRan;
}
