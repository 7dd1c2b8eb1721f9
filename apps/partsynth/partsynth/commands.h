#pragma once
/// Registration of the CLI's subcommands. Each subcommand lives in its own cmd_*.cpp: it parses
/// into a settings struct and, when chosen, sets the action that runs it.
#include <functional>

#include <CLI/CLI.hpp>

namespace partsynth::cli {

/// Options shared by every subcommand.
struct GlobalOptions {
  bool quiet = false;  ///< no progress bars, no notices
};

/// What the chosen subcommand does once parsing succeeded; returns the exit code.
using Action = std::function<int()>;

void add_sample_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_import_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_info_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_export_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_analyze_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_relations_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_explore_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_synth_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_coanalyze_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_eval_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_serve_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_features_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_segment_command(CLI::App& root, const GlobalOptions& global, Action& action);
void add_remix_command(CLI::App& root, const GlobalOptions& global, Action& action);

}  // namespace partsynth::cli
