#include "report/mustache_data.h"

namespace robosim::report {

kainjow::mustache::data toMustache(const nlohmann::json& v) {
  using kainjow::mustache::data;
  switch (v.type()) {
    case nlohmann::json::value_t::object: {
      data d{data::type::object};
      for (auto it = v.begin(); it != v.end(); ++it) d.set(it.key(), toMustache(*it));
      return d;
    }
    case nlohmann::json::value_t::array: {
      data d{data::type::list};
      for (const auto& e : v) d.push_back(toMustache(e));
      return d;
    }
    case nlohmann::json::value_t::boolean:
      return data{v.get<bool>()};
    case nlohmann::json::value_t::string:
      // Mustache's usual truthiness: {{#text}}...{{/text}} shows nothing for an empty text.
      return v.get<std::string>().empty() ? data{false} : data{v.get<std::string>()};
    case nlohmann::json::value_t::null:
      return data{false};
    default:
      return data{v.dump()};
  }
}

}  // namespace robosim::report
