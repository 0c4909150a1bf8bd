// uavnav: the command-line front end. Parsing only; every subcommand calls the library.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "cli_util.h"
#include "commands.h"
#include "uavnav/core/build_info.h"
#include "uavnav/core/data_files.h"
#include "uavnav/policy/checkpoint.h"

int main(int argc, char** argv) {
  CLI::App app{"uavnav: learning-based UAV navigation among moving obstacles (SAC, TD3, DDPG, "
               "a safety supervisor, OMPL RRT* baselines)."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show the help of every subcommand");
  app.set_version_flag("--version", uavnav::core::VersionString(),
                       "Print the build (version, git commit, build type, compiler, SIMD flags)");
  // The data folder of the default files (core/data_files.h): this executable's own, unless
  // --data-dir or $UAVNAV_DATA_DIR says otherwise.
  uavnav::core::SetInstalledDataDir(uavnav::apps::InstalledDataDir());
  app.add_option_function<std::string>(
         "--data-dir", [](const std::string& dir) { uavnav::core::SetDataDir(dir); },
         "The data folder for default files (configs/, models/, viewer/), over $" +
             std::string(uavnav::core::kDataDirVariable) + " and the installed one")
      ->type_name("DIR");
  app.footer([] { return uavnav::apps::DataFolderHelp(uavnav::core::CurrentDataFolder().path); });
  // --data-dir and --version also after the subcommand (`uavnav eval --data-dir D ...`).
  app.fallthrough();
  uavnav::apps::AddSceneCommand(app);
  uavnav::apps::AddClearanceCommand(app);
#ifdef UAVNAV_HAVE_TRAIN_COMMAND
  uavnav::apps::AddTrainCommand(app);
#endif
#ifdef UAVNAV_HAVE_EVAL_COMMAND
  uavnav::apps::AddEvalCommand(app);
#endif
#ifdef UAVNAV_HAVE_BENCH_COMMAND
  uavnav::apps::AddBenchCommand(app);
#endif
#ifdef UAVNAV_HAVE_VIEW_COMMAND
  uavnav::apps::AddViewCommand(app);
#endif
#ifdef UAVNAV_HAVE_MERGE_COMMAND
  uavnav::apps::AddMergeCommand(app);
#endif
#ifdef UAVNAV_HAVE_SWEEP_COMMAND
  uavnav::apps::AddSweepCommand(app);
#endif
#ifdef UAVNAV_HAVE_EXPORT_COMMAND
  uavnav::apps::AddExportCommand(app);
#endif
#ifdef UAVNAV_HAVE_PLAN_COMMAND
  uavnav::apps::AddPlanCommand(app);
#endif
  const auto subcommands = app.get_subcommands({});
  const bool known = argc > 1 && std::any_of(subcommands.begin(), subcommands.end(),
                                             [&](const CLI::App* s) { return s->get_name() == argv[1]; });
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::string names;
    for (const CLI::App* sub : subcommands) names += (names.empty() ? "" : ", ") + sub->get_name();
    std::cerr << "uavnav: unknown subcommand '" << argv[1] << "' (expected " << names << ")\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Bad flags are bad input: one line, exit code 2 (DESIGN §7).
    std::cerr << "uavnav: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const uavnav::policy::CheckpointError& e) {
    std::cerr << "uavnav: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    // Bad input in a file, flag or value (geometry::ConfigError and friends).
    std::cerr << "uavnav: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "uavnav: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
