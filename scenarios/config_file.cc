#include "scenarios/config_file.h"

#include <filesystem>
#include <map>

#include <yaml-cpp/yaml.h>

namespace robosim::scenarios {

namespace {

// KEY: VALUE pairs of a mapping, each a scalar or a list of scalars (comma-joined).
std::vector<std::pair<std::string, std::string>> readPairs(const YAML::Node& map, const std::string& where,
                                                           const char* skip) {
  std::vector<std::pair<std::string, std::string>> pairs;
  std::map<std::string, bool> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) throw ParamError("config '" + where + "': keys must be parameter names");
    const std::string key = kv.first.as<std::string>();
    if (seen[key]) throw ParamError("config '" + where + "': key '" + key + "' appears twice");
    seen[key] = true;
    if (skip && key == skip) continue;
    const YAML::Node& v = kv.second;
    std::string text;
    if (v.IsSequence()) {
      for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].IsScalar()) throw ParamError("config '" + where + "': '" + key + "' must be a list of numbers");
        text += (i ? "," : "") + v[i].as<std::string>();
      }
    } else if (v.IsScalar()) {
      text = v.as<std::string>();
    } else {
      throw ParamError("config '" + where + "': '" + key + "' must be a scalar or a list");
    }
    pairs.emplace_back(key, text);
  }
  return pairs;
}

}  // namespace

ConfigFile readConfigFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParamError("cannot read config file '" + path + "': it is a folder");
  // A FIFO or a device would block or never end: only a regular file (or a link to one) is read.
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw ParamError("cannot read config file '" + path + "': not a regular file");
  }
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAllFromFile(path);
  } catch (const YAML::BadFile&) {
    throw ParamError("cannot read config file '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw ParamError("config file '" + path + "' is not valid YAML: " + e.what());
  }
  if (docs.size() > 1) {
    throw ParamError("config file '" + path + "' holds " + std::to_string(docs.size()) + " YAML documents; give one");
  }
  ConfigFile c;
  c.path = path;
  if (docs.empty() || docs[0].IsNull()) return c;
  const YAML::Node& root = docs[0];
  if (!root.IsMap()) throw ParamError("config file '" + path + "' must be a mapping of KEY: VALUE");
  c.params = readPairs(root, path, "controller");
  if (const YAML::Node section = root["controller"]) {
    if (section.IsScalar()) {
      c.controller = section.as<std::string>();
    } else if (section.IsMap()) {
      for (auto& [key, value] : readPairs(section, path + ": controller", nullptr)) {
        if (key == "name") c.controller = value;
        else c.controller_params.emplace_back(key, value);
      }
    } else if (!section.IsNull()) {
      throw ParamError("config '" + path + "': 'controller' must be a controller's name or a mapping (name: and its parameters)");
    }
    if (section.IsScalar() && c.controller.empty()) {
      throw ParamError("config '" + path + "': 'controller' names no controller");
    }
  }
  return c;
}

void ConfigFile::applyTo(ParamSet& p) const {
  for (const auto& [key, value] : params) p.set(key, value, path);
}

void ConfigFile::applyControllerParamsTo(ParamSet& p) const {
  for (const auto& [key, value] : controller_params) p.set(key, value, path + ", controller section");
}

}  // namespace robosim::scenarios
