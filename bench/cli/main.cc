// eodbench: one binary, one verb per job. Exit codes: 0 ok, 1 a check failed, 2 bad input (or an
// output that could not be written), 3 an internal error (a bug: please report it).
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <system_error>

#include "bench/catalog/control_laws.h"
#include "bench/catalog/plugins.h"
#include "bench/catalog/run_guard.h"
#include "bench/cli/commands.h"
#include "bench/cli/list_laws.h"
#include "bench/io/files.h"
#include "bench/io/input_error.h"
#include "bench/io/utf8.h"
#include "bench/plant/mujoco_model.h"
#include "bench/runner/isolation.h"

namespace {

// Prints one line on stderr and returns `code`; a lost stderr cannot change the code.
int Fail(const std::string& line, int code) {
  std::cerr << line << "\n" << std::flush;
  return code;
}

// Whether `error` is the machine's or the user's doing rather than a bug: a full disk or
// quota, a read-only or unwritable place, a name too long, something other than what was
// expected at a path (a folder, a file, a loop of links). std::filesystem's calls on output
// paths (creating a campaign's folders, say) report these as filesystem_error.
bool IsUserCondition(const std::error_code& error) {
  if (error.category() != std::generic_category() && error.category() != std::system_category()) {
    return false;
  }
  switch (error.value()) {
    case ENOSPC:
    case EDQUOT:
    case EROFS:
    case ENAMETOOLONG:
    case EACCES:
    case EPERM:
    case EISDIR:
    case ENOTDIR:
    case EEXIST:
    case ELOOP:
    case EMLINK:
    case ENOTEMPTY:
    case EXDEV:
    case EIO:
      return true;
    default:
      return false;
  }
}

}  // namespace

int Main(int argc, char** argv) {
  eodbench::ReserveStandardDescriptors();
  eodbench::InstallInterruptCleanup();
  eodbench::InstallMujocoHandlers();
  eodbench::InstallLawFailureHandlers();
  // Plugins first, so that every verb (and --help) sees their laws like the built-ins.
  try {
    eodbench::CheckArgumentsAreUtf8(argc, argv);
    eodbench::CheckEnvironmentIsUtf8();
    eodbench::LoadPlugins(eodbench::PluginPathLibraries());
    eodbench::LoadPlugins(eodbench::PluginsToLoad(argc, argv));
  } catch (const eodbench::InputError& e) {
    return Fail(std::string("eodbench: error: ") + e.what(), 2);
  }
  // Other people's code: a verb with a plugin loaded runs in a child process that this one
  // watches, so that a law that crashes, exits or hangs is one line and exit 2 (sweep isolates
  // each run instead).
  if (eodbench::ShouldWatchVerb(argc, argv)) eodbench::WatchVerbInChild();
  CLI::App app{"eodbench: benchmark robust trajectory-tracking controllers on the EOD-3 arm"};
  app.require_subcommand(0, 1);  // one verb, or --list-laws / --list-effects
  app.fallthrough();             // --plugin may come after the verb too
  std::vector<std::string>
      plugins;  // loaded above; declared so that CLI11 accepts and documents it
  app.add_option("--plugin", plugins,
                 "Load a controller plugin (a shared library, bench/plugin/plugin_api.h) before "
                 "anything else; repeatable. EODBENCH_PLUGIN_PATH=a.so:b.so does the same");
  bool list_laws = false;
  bool list_json = false;
  app.add_flag("--list-laws", list_laws,
               "List the control laws (built-ins, then plugins) and exit; with --json as JSON");
  app.add_flag("--json", list_json,
               "With --list-laws or --list-effects: print JSON instead of "
               "a table");
  eodbench::AddRunCommand(app);
  eodbench::AddMetricsCommand(app);
  eodbench::AddTablesCommand(app);
  eodbench::AddTuneCommand(app);
  eodbench::AddProtocolCommand(app);
  eodbench::AddRenderCommand(app);
  eodbench::AddSweepCommand(app);
  eodbench::AddConformCommand(app);
  eodbench::AddSensitivityCommand(app);
  eodbench::AddIdentifyCommand(app);
  eodbench::AddCompareCommand(app);
  eodbench::AddListEffectsFlag(app);
  for (const char* verb : {"run", "tables", "tune", "conform", "sweep"}) {
    eodbench::AddContainmentOptions(*app.get_subcommand(verb));
  }
  try {
    app.parse(argc, argv);
    if (list_laws) {
      eodbench::PrintLaws(list_json);
    } else if (app.get_subcommands().empty()) {
      throw CLI::RequiredError("A subcommand");
    }
    // What the verb printed must have reached stdout: a full disk, /dev/full or a closed
    // stdout is a failure, not exit 0.
    eodbench::FlushStdout();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::Success& e) {  // a listing flag printed what was asked
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A bad flag is bad input like any other: one line, exit 2.
    return Fail(std::string("eodbench: error: ") + e.what() + " (see --help)", 2);
  } catch (const eodbench::InputError& e) {
    return Fail(std::string("eodbench: error: ") + e.what(), 2);
  } catch (const eodbench::MujocoError& e) {
    // The commands name the scenario when they can; this is the fallback.
    return Fail(std::string("eodbench: error: MuJoCo stopped the simulation: ") + e.what(), 2);
  } catch (const eodbench::LawFailure& e) {  // a law threw in Reset or overran its deadline
    return Fail(std::string("eodbench: error: ") + e.what(), 2);
  } catch (const eodbench::CheckFailed& e) {
    return Fail(e.what(), 1);
  } catch (const std::filesystem::filesystem_error& e) {
    if (!IsUserCondition(e.code())) {
      return Fail(std::string("eodbench: internal error: ") + e.what(), 3);
    }
    return Fail("eodbench: error: " + e.path1().string() + ": " + e.code().message(), 2);
  } catch (const std::bad_alloc&) {
    // The campaign's size is checked up front (sweep.h, kSweepBytesPerRun) and every run's
    // (memory_budget.h); this is a memory limit below what those allow (ulimit -v, a cgroup).
    return Fail(
        "eodbench: error: out of memory: this command needs more than the process may "
        "have (ulimit -v, a container's limit); give it more, or make the job smaller",
        2);
  } catch (const nlohmann::json::type_error& e) {
    // 316: a string that is not UTF-8 on its way into a JSON output. Every JSON input is
    // checked UTF-8 and arguments are checked at the door (bench/io/utf8.h), so what is left is
    // a path made from the current folder's name: the user's, not a bug.
    if (e.id != 316) return Fail(std::string("eodbench: internal error: ") + e.what(), 3);
    return Fail(std::string("eodbench: error: a path to be recorded in a JSON output is not valid "
                            "UTF-8 (the current folder's name?): ") +
                    e.what(),
                2);
  } catch (const std::exception& e) {
    return Fail(std::string("eodbench: internal error: ") + e.what(), 3);
  }
  return 0;
}

int main(int argc, char** argv) {
  const int code = Main(argc, argv);
  eodbench::VerbFinished(code);  // a watched child tells its parent that it ended by itself
  return code;
}
