#include "scenarios/config_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/bounded_file.h"

namespace robosim::scenarios {

namespace {

// A parameter file is a few lines; far more is not one (and the YAML parser must not meet it).
constexpr std::size_t kMaxConfigBytes = 1 << 20;

// Deeper than this, yaml-cpp recurses into "bad file" (at ~500 levels of indentation) or the stack.
constexpr int kMaxNesting = 32;

// How deeply the text nests, as a YAML parser would recurse: flow brackets [ { (outside quoted
// strings and comments: a "[" in a value is text) and block levels (deeper indentation, or "- ").
int nestingDepth(const std::string& text) {
  int deepest = 0;
  std::vector<size_t> indents;  // the block levels open above the current line
  std::istringstream lines(text);
  int flow = 0;
  for (std::string line; std::getline(lines, line);) {
    size_t at = line.find_first_not_of(' ');
    if (at == std::string::npos || line[at] == '#') continue;
    while (!indents.empty() && indents.back() >= at) indents.pop_back();
    indents.push_back(at);
    int block = static_cast<int>(indents.size());
    for (size_t d = at; d + 1 < line.size() && line[d] == '-' && line[d + 1] == ' '; d = line.find_first_not_of(' ', d + 1)) ++block;
    char quote = 0;
    for (size_t i = at; i < line.size(); ++i) {
      const char ch = line[i];
      if (quote) {
        if (ch == '\\' && quote == '"') ++i;  // an escape in a double-quoted string
        else if (ch == quote) quote = 0;
      } else if (ch == '"' || ch == '\'') {
        quote = ch;
      } else if (ch == '#' && (i == 0 || line[i - 1] == ' ')) {
        break;  // a comment
      } else if (ch == '[' || ch == '{') {
        ++flow;
        deepest = std::max(deepest, block + flow);
      } else if ((ch == ']' || ch == '}') && flow > 0) {
        --flow;
      }
    }
    deepest = std::max(deepest, block + flow);
  }
  return deepest;
}

// YAML's own spellings of infinity and NaN (.inf, -.Inf, .NaN) as the parameters read them, so
// that they are refused as "must be finite" rather than "not a number".
std::string yamlNumber(const std::string& v) {
  static const std::pair<const char*, const char*> special[] = {
      {".inf", "inf"}, {".Inf", "inf"}, {".INF", "inf"}, {"+.inf", "inf"}, {"+.Inf", "inf"}, {"+.INF", "inf"},
      {"-.inf", "-inf"}, {"-.Inf", "-inf"}, {"-.INF", "-inf"}, {".nan", "nan"}, {".NaN", "nan"}, {".NAN", "nan"}};
  for (const auto& [yaml, ours] : special) {
    if (v == yaml) return ours;
  }
  return v;
}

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
        text += (i ? "," : "") + yamlNumber(v[i].as<std::string>());
      }
    } else if (v.IsScalar()) {
      text = yamlNumber(v.as<std::string>());
    } else {
      throw ParamError("config '" + where + "': '" + key + "' must be a scalar or a list");
    }
    // A "\0" escape decodes to a NUL, which would cut every message that shows the value short.
    if (text.find('\0') != std::string::npos || key.find('\0') != std::string::npos) {
      throw ParamError("config '" + where + "': '" + key.substr(0, key.find('\0')) + "' holds a NUL character (a \\0 escape)");
    }
    pairs.emplace_back(key, text);
  }
  return pairs;
}

}  // namespace

ConfigFile readConfigFile(const std::string& path) {
  std::string text;
  try {
    text = core::readBoundedFile(path, kMaxConfigBytes);
  } catch (const core::FileReadError& e) {
    throw ParamError("cannot read config file '" + path + "': " + e.what());
  }
  // What the YAML parser would misreport ("unknown escape character", "bad file") or recurse on.
  if (text.find('\0') != std::string::npos) {
    throw ParamError("config file '" + path + "' is not a text file (it holds a NUL byte)");
  }
  if (const int deepest = nestingDepth(text); deepest > kMaxNesting) {
    throw ParamError("config file '" + path + "' is too deeply nested (" + std::to_string(deepest) +
                     " levels of mappings, lists, [ ] or { }; a parameter file needs 3)");
  }
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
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

std::vector<std::pair<std::string, std::string>> readControllerConfigFile(const std::string& path) {
  ConfigFile file = readConfigFile(path);
  if (!file.controller.empty() || !file.controller_params.empty()) {
    throw ParamError("controller config '" + path + "' holds a 'controller' section: give the controller's KEY: VALUE "
                     "pairs at the top level (the controller itself is picked with --controller)");
  }
  return file.params;
}

void ConfigFile::applyTo(ParamSet& p) const {
  for (const auto& [key, value] : params) p.set(key, value, path);
}

void ConfigFile::applyControllerParamsTo(ParamSet& p) const {
  for (const auto& [key, value] : controller_params) p.set(key, value, path + ", controller section");
}

}  // namespace robosim::scenarios
