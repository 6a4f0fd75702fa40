// A scenario run by a program that embeds robosim (the Python module, python/): the command line's
// own code path (app/cli.cc) — the same parsing, configuration, simulation, checks and outputs —,
// with what an embedding adds: its own controller in place of --controller's, no output folder at all
// when it gives no --out, its own stop request in place of the SIGINT/SIGTERM handlers, and the run
// handed back in memory (the Runner with its log, the Report, summary.json's object) instead of only
// the exit code. Messages the binary prints on stderr are collected instead.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "app/run_status.h"
#include "scenarios/catalog.h"
#include "scenarios/runner.h"

namespace robosim::app {

struct EmbeddedRun {
  // In: the controller (ControllerSelection::factory, ::implements); empty: --controller's or the
  // exercise's own law.
  std::shared_ptr<const controllers::ControllerFactory> controller;
  std::string implements;
  bool write_outputs = true;   // false: nothing is written, and no output folder is opened
  std::function<bool()> stop;  // polled between steps; true stops the run as SIGINT does (exit 130)
  std::string stop_reason = "interrupted";
  nlohmann::json summary_extra = nlohmann::json::object();  // merged into summary.json's object

  // Out, once the run was configured (exit code 0, 1, 3, 4 or 130):
  std::unique_ptr<scenarios::Runner> runner;
  std::unique_ptr<scenarios::Report> report;
  nlohmann::json summary;  // what summary.json holds (or would hold)
  // Out, always: what the binary would have printed on stderr, and for bad input (exit 2) the
  // kind of error: "model" (core::ModelError: a model that does not fit), "output" (the output folder
  // cannot be made or locked), "param" otherwise.
  std::string messages;
  std::string error_kind;
  std::string error;  // bad input: the exception's text, as the binary prints it after "error: "
  // Out, always: the run's status as every door reports it (app/run_status.h: pythonReport).
  RunStatus status;
};

// runScenarioCli (app/cli.h) with an embedding's additions; `embedded` null is the binary itself.
int runScenarioCli(const scenarios::ScenarioEntry& entry, int argc, char** argv, EmbeddedRun* embedded);

}  // namespace robosim::app
