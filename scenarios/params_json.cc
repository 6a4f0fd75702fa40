#include <nlohmann/json.hpp>

#include "scenarios/params.h"

namespace robosim::scenarios {

nlohmann::json paramsJson(const ParamSet& params) {
  nlohmann::json j = nlohmann::json::object();
  for (const ParamSpec& s : params.specs()) {
    switch (s.kind) {
      case ParamSpec::Kind::kNumber: j[s.key] = params.number(s.key); break;
      case ParamSpec::Kind::kVector: j[s.key] = params.numbers(s.key); break;
      default: j[s.key] = params.text(s.key); break;
    }
  }
  return j;
}

}  // namespace robosim::scenarios
