// graspbox-cli: the command-line face of Graspbox. Thin: every command parses its options, calls
// core's planner facade and prints. Exit codes: 0 success, 1 bad input or failure (a one-line
// message on stderr), 2 usage error, 3 no grasp / no path found (docs/cli.md).
#include "Commands.h"
#include "util/Error.h"
#include "util/Log.h"
#include "util/Version.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

int main(int argc, char** argv)
{
  CLI::App app{ "Graspbox: fast grasp planning for hand/arm systems based on convex models",
    "graspbox-cli" };
  app.set_version_flag("--version", std::string("graspbox-cli ") + graspbox::kVersion);
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "log informational messages to stderr");
  graspbox::cli::Commands commands(app);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : 2;
  }
  graspbox::log::setLevel(verbose ? graspbox::log::Level::Info : graspbox::log::Level::Warn);
  try
  {
    return commands.run();
  }
  catch (const graspbox::Error& e)
  {
    std::cerr << "graspbox-cli: error: " << e.what() << "\n";
    return 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "graspbox-cli: internal error: " << e.what() << "\n";
    return 1;
  }
}
