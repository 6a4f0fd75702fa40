// JSON as the data of a kainjow::mustache template: objects, lists, strings and booleans map
// one to one (an empty string as false, so that a section on it shows nothing); numbers become
// their text.
#pragma once

#include <kainjow/mustache.hpp>
#include <nlohmann/json.hpp>

namespace robosim::report {

kainjow::mustache::data toMustache(const nlohmann::json& v);

}  // namespace robosim::report
