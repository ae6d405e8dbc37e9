#pragma once
// The tfsph command line. Our own options are taken out; every other option starting with a
// single '-' is left for PETSc's options database (e.g. -log_view).
#include <optional>
#include <string>
#include <vector>

namespace tfsph {

struct CommandLine {
  std::string deck_path;                 // positional
  std::vector<std::string> overrides;    // -set key=value, in order
  std::optional<std::string> restart;    // -restart <file|latest>
  bool allow_physics_change = false;     // -allow-physics-change
  bool check_only = false;               // --check
  std::optional<std::string> help_deck;  // --help-deck[=text|markdown]
  bool help = false, version = false;
  std::vector<std::string> petsc_arguments;  // argv[0] and everything we do not own
};

// Throws tfsph::Error (exit code kExitUsage) for a malformed command line.
CommandLine parse_command_line(int argc, char** argv);
std::string usage_text();

}  // namespace tfsph
