// One run's output folder (summary.json and the files beside it) and an out/ folder of runs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace robosim::report {

struct RunFolder {
  std::filesystem::path dir;  // absolute
  std::string name;           // the folder's own name: the card's anchor, the index's link prefix
  nlohmann::json summary;     // checked: the fields the page shows have their types
  bool has_final_png = false, has_video = false, has_log = false;
  std::vector<std::string> plots;  // relative to dir, existing: "plots/position.png"
  // plots/plot_data.json (the interactive charts' data), when the run wrote it and it reads as one;
  // else null, with the reason in plot_data_problem when there was a file that could not be used.
  nlohmann::json plot_data;
  std::string plot_data_problem;
  std::optional<std::filesystem::path> model_file;  // the plant file, found (absolute)
};

// Throws std::runtime_error naming DIR/summary.json and the reason (missing, not JSON, a field of
// the wrong type). Files the run did not write (no video with --render png) are simply absent.
RunFolder readRunFolder(const std::filesystem::path& dir);

// A folder's name as the page shows it: UTF-8, U+FFFD in place of what is not.
std::string displayName(const std::string& folder_name);

// A run folder of OUT whose summary.json could not be read, and why (readRunFolder's message).
struct SkippedFolder {
  std::string name;
  std::string reason;
};

// Every OUT/*/summary.json (hidden folders such as a run's staging folder skipped), in the
// catalog's order of scenarios, then by folder name. Throws if OUT has none. With `skipped`, a
// folder whose summary.json cannot be read is left out and said there (it throws only when no folder
// can be read); without, the first such folder throws.
std::vector<RunFolder> readOutFolder(const std::filesystem::path& out_root, std::vector<SkippedFolder>* skipped = nullptr);

// summary.json's `model` is relative to the directory the run was started in (usually the
// repository root) or absolute: tried against the run folder's ancestors, the current
// directory, then the source tree the binary was built from.
std::optional<std::filesystem::path> resolveModelFile(const std::string& model, const std::filesystem::path& run_dir);

}  // namespace robosim::report
