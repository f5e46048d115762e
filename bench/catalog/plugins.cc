#include "bench/catalog/plugins.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "bench/catalog/control_laws.h"
#include "bench/catalog/run_guard.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/names.h"
#include "bench/io/sha256.h"
#include "bench/plugin/plugin_api.h"

namespace eodbench {
namespace {

std::vector<LoadedPlugin>& Loaded() {
  static std::vector<LoadedPlugin> loaded;
  return loaded;
}

class Collector final : public PluginRegistry {
 public:
  void Add(LawEntry law) override { laws.push_back(std::move(law)); }
  std::vector<LawEntry> laws;
};

// A plugin's controller as the bench runs it: it names the law in the run's probe (for the
// messages of bench/catalog/run_guard.h) and turns an exception from Reset into a LawFailure,
// so that the run, not the program, ends. Update is the plugin's own noexcept one: an exception
// there calls std::terminate inside the plugin, before any caller could catch it, and is
// reported by the terminate handler (InstallLawFailureHandlers).
class PluginController final : public Controller {
 public:
  PluginController(std::string law, std::unique_ptr<Controller> inner)
      : law_(std::move(law)), inner_(std::move(inner)) {}

  void Reset(const Measurement& measurement, const Reference& reference) override {
    NameRunLaw(law_);
    try {
      inner_->Reset(measurement, reference);
    } catch (const std::exception& e) {
      throw LawFailure(LawFailureKind::kCrashed,
                       "law '" + law_ + "' threw in Reset at t = " + FormatExact(measurement.t) +
                           " s: " + e.what());
    } catch (...) {
      throw LawFailure(LawFailureKind::kCrashed,
                       "law '" + law_ + "' threw something that is not a std::exception in Reset");
    }
  }
  Vec3 Update(const Measurement& measurement, const Reference& reference) noexcept override {
    return inner_->Update(measurement, reference);
  }
  std::span<const SignalInfo> Signals() const override { return inner_->Signals(); }
  void ReadSignals(std::span<double> out) const noexcept override { inner_->ReadSignals(out); }

 private:
  std::string law_;
  std::unique_ptr<Controller> inner_;
};

// `law` with its factory wrapped in PluginController.
ControlLaw Adapted(ControlLaw law) {
  auto make = std::move(law.make);
  law.make = [name = law.name, make](const ParameterList& parameters,
                                     const ControllerContext& context) {
    std::unique_ptr<Controller> inner = make(parameters, context);
    if (inner == nullptr) return inner;
    return std::unique_ptr<Controller>(std::make_unique<PluginController>(name, std::move(inner)));
  };
  return law;
}

// What stands at a path that is not a regular file, for the message that refuses it.
std::string Found(std::filesystem::file_status status) {
  switch (status.type()) {
    case std::filesystem::file_type::directory:
      return "a folder";
    case std::filesystem::file_type::fifo:
      return "a FIFO";
    case std::filesystem::file_type::socket:
      return "a socket";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::not_found:
      return "no such file";
    default:
      return "something that is not a regular file";
  }
}

}  // namespace

std::vector<std::string> LoadPlugin(const std::filesystem::path& library) {
  const std::string file = library.string();
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(library, ec);
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(file, "--plugin", "expected a shared library (.so), found " + Found(status));
  }
  // One library named twice (EODBENCH_PLUGIN_PATH and --plugin, or two spellings of one
  // path) is loaded once: the same file, by device and inode, is ignored the second time.
  for (const LoadedPlugin& p : Loaded()) {
    if (std::filesystem::equivalent(p.library, library, ec)) return p.laws;
  }
  // What a result names as this plugin (bench/runner/provenance.h), and what a campaign
  // folder is bound to: the bytes about to be loaded.
  const std::filesystem::path absolute = std::filesystem::absolute(library).lexically_normal();
  const std::string sha256 = Sha256OfFile(absolute);
  // RTLD_LOCAL: a plugin's own copy of the controllers library stays its own.
  void* handle = ::dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw InputError(file, "--plugin", std::string("cannot load it: ") + ::dlerror());
  }
  using Entry = const EodbenchPlugin* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, "eodbench_plugin_v1"));
  if (entry == nullptr) {
    throw InputError(file, "--plugin",
                     "no eodbench_plugin_v1 entry point: not an eodbench "
                     "plugin, or one for another ABI (define it with "
                     "EODBENCH_PLUGIN, bench/plugin/plugin_api.h)");
  }
  const EodbenchPlugin* record = entry();
  if (record == nullptr) throw InputError(file, "--plugin", "eodbench_plugin_v1() returned null");
  if (record->abi_version != EODBENCH_PLUGIN_ABI_VERSION) {
    throw InputError(file, "--plugin",
                     "built for plugin ABI " + std::to_string(record->abi_version) +
                         ", this eodbench loads ABI " +
                         std::to_string(EODBENCH_PLUGIN_ABI_VERSION) +
                         "; rebuild it against this version's package");
  }
  if (record->law_size != sizeof(LawEntry) || record->registry_size != sizeof(PluginRegistry)) {
    throw InputError(file, "--plugin",
                     "built against other eodbench headers (type sizes "
                     "differ); rebuild it against this version's package");
  }
  if (record->register_laws == nullptr)
    throw InputError(file, "--plugin", "no registration function");
  const std::string name = record->name != nullptr ? record->name : "";
  Collector collector;
  try {
    record->register_laws(collector);
  } catch (const std::exception& e) {
    throw InputError(file, "--plugin", "its registration threw: " + std::string(e.what()));
  } catch (...) {
    throw InputError(file, "--plugin",
                     "its registration threw something that is not a std::exception");
  }
  if (collector.laws.empty()) throw InputError(file, "--plugin", "it registered no control law");
  std::vector<std::string> names;
  for (const LawEntry& e : collector.laws) {
    // The name becomes part of file names and fills tables: the one rule (bench/io/names.h),
    // checked before any of the law's code runs.
    if (!IsSafeName(e.law.name)) {
      throw InputError(
          file, "--plugin",
          "law name " + QuotedName(e.law.name) + ": expected " + std::string(SafeNameRule()));
    }
    try {
      if (e.law.defaults) e.law.defaults();
    } catch (const std::exception& x) {
      throw InputError(file, "--plugin", "law '" + e.law.name + "': defaults() threw: " + x.what());
    }
    names.push_back(e.law.name);
  }
  for (LawEntry& e : collector.laws) {
    if (e.law.make) e.law = Adapted(std::move(e.law));
  }
  Translate<std::invalid_argument>({file, "--plugin", ""},
                                   [&] { AppendToCatalog(std::move(collector.laws)); });
  Loaded().push_back({absolute, name, names, sha256, record->abi_version});
  return names;
}

void LoadPlugins(const std::vector<std::filesystem::path>& libraries) {
  for (const auto& library : libraries) LoadPlugin(library);
}

std::vector<std::filesystem::path> PluginPathLibraries() {
  std::vector<std::filesystem::path> libraries;
  if (const char* path = std::getenv("EODBENCH_PLUGIN_PATH")) {
    std::string list = path;
    size_t start = 0;
    while (start <= list.size()) {
      const size_t colon = list.find(':', start);
      const std::string item =
          list.substr(start, colon == std::string::npos ? colon : colon - start);
      if (!item.empty()) libraries.emplace_back(item);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  return libraries;
}

std::vector<std::filesystem::path> PluginsToLoad(int argc, const char* const* argv) {
  std::vector<std::filesystem::path> libraries;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--plugin" && k + 1 < argc) {
      libraries.emplace_back(argv[++k]);
    } else if (arg.rfind("--plugin=", 0) == 0) {
      libraries.emplace_back(arg.substr(9));
    }
  }
  return libraries;
}

const std::vector<LoadedPlugin>& LoadedPlugins() { return Loaded(); }

}  // namespace eodbench
