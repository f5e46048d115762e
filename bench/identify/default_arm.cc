#include "bench/identify/default_arm.h"

#include <cmath>
#include <stdexcept>

#include "bench/io/json_reader.h"

namespace eodbench {
namespace {

double Outwards(double value, int decimals, bool up) {
  const double scale = std::pow(10.0, decimals);
  // A hair of tolerance, so that a value already on the grid stays where it is.
  return (up ? std::ceil(value * scale - 1e-6) : std::floor(value * scale + 1e-6)) / scale;
}

}  // namespace

std::string DefaultArmScenarioText(std::string_view text, const std::string& file,
                                   const nlohmann::json& default_arm) {
  ParseJsonText(text, file);  // the same errors as every other reader
  nlohmann::ordered_json d = nlohmann::ordered_json::parse(text);
  for (const char* key : {"plant", "sensors", "controllers"}) {
    d[key] = default_arm.contains(key) ? nlohmann::ordered_json::parse(default_arm[key].dump())
                                       : nlohmann::ordered_json::object();
  }
  return d.dump(2) + "\n";
}

std::string EvidenceCampaignText(std::string_view text, const std::string& file,
                                 const FitResult& fit) {
  ParseJsonText(text, file);
  nlohmann::ordered_json d = nlohmann::ordered_json::parse(text);
  int replaced = 0;
  for (auto& item : d["vary"].items()) {
    const std::string& pointer = item.key();
    for (size_t k = 0; k < fit.profiles.size(); ++k) {
      const bool latency = k == kFitDimensions;
      const EffectEntry& e = EffectInfo(latency ? kFitLatency : kFitEffects[k]);
      const std::string at = e.Pointer();
      if (pointer != at && pointer.rfind(at + "/", 0) != 0) continue;
      const Profile& p = fit.profiles[k];
      nlohmann::ordered_json draw = nlohmann::ordered_json::object();
      if (latency) {
        nlohmann::ordered_json choice = nlohmann::ordered_json::array();
        for (size_t g = 0; g < p.values.size(); ++g) {
          if (p.objective[g] <= fit.threshold) choice.push_back(static_cast<int>(p.values[g]));
        }
        draw["choice"] = choice;
      } else {
        draw["uniform"] = {Outwards(p.identified_min, kFitDecimals[k], false),
                           Outwards(p.identified_max, kFitDecimals[k], true)};
      }
      item.value() = draw;
      ++replaced;
    }
  }
  if (replaced == 0) {
    throw std::invalid_argument(file + ": draws none of the fitted effects");
  }
  return d.dump(2) + "\n";
}

}  // namespace eodbench
