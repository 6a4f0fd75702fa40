// The parameters of a scenario are core's ParamSpec / ParamSet (core/params.h), shared with the
// controllers; this header names them in the scenarios' namespace and writes a set as JSON
// (summary.json "params", "controller_params").
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "core/params.h"

namespace robosim::scenarios {

using core::numberProblem;
using core::ParamError;
using core::ParamSet;
using core::ParamSpec;
using core::parseNumber;

// Every parameter with its value: numbers as numbers, vectors as lists, choices and texts as strings.
nlohmann::json paramsJson(const ParamSet& params);

}  // namespace robosim::scenarios
