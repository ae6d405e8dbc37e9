#include "app/command_line.hpp"

#include "core/error.hpp"

namespace tfsph {

namespace {
bool looks_like_deck(const std::string& word) {
  auto ends_with = [&](const char* suffix) {
    const std::string sfx = suffix;
    return word.size() >= sfx.size() && word.compare(word.size() - sfx.size(), sfx.size(), sfx) == 0;
  };
  return ends_with(".yaml") || ends_with(".yml");
}
}  // namespace

std::string usage_text() {
  return "usage: mpirun -n N tfsph DECK.yaml [-set section.key=value]... [-restart FILE|latest]\n"
         "                                [-allow-physics-change] [PETSc options, e.g. -log_view]\n"
         "       tfsph --check DECK.yaml [-set section.key=value]...   validate the deck and exit\n"
         "       tfsph --help-deck[=markdown]                          every deck key: type, unit, default, range\n"
         "       tfsph --version | --help\n"
         "Exit codes: 0 success, 1 error, 2 bad command line, 3 stopped by SIGTERM/SIGUSR1 after a checkpoint.\n";
}

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine cl;
  cl.petsc_arguments.push_back(argc > 0 ? argv[0] : "tfsph");
  auto usage_error = [](const std::string& message) { throw Error(message + "\n" + usage_text(), kExitUsage); };
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&](const char* option) -> std::string {
      if (a + 1 >= argc) usage_error(std::string("option ") + option + " needs a value");
      return argv[++a];
    };
    if (arg == "-set" || arg == "--set") {
      std::string v = value("-set");
      if (v.find('=') == std::string::npos) usage_error("-set expects section.key=value, got '" + v + "'");
      cl.overrides.push_back(v);
    } else if (arg.rfind("--set=", 0) == 0) {
      cl.overrides.push_back(arg.substr(6));
    } else if (arg == "-restart" || arg == "--restart") {
      cl.restart = value("-restart");
    } else if (arg == "-allow-physics-change" || arg == "--allow-physics-change") {
      cl.allow_physics_change = true;
    } else if (arg == "--check" || arg == "-check") {
      cl.check_only = true;
    } else if (arg == "--help-deck" || arg == "-help-deck") {
      cl.help_deck = "text";
    } else if (arg.rfind("--help-deck=", 0) == 0) {
      cl.help_deck = arg.substr(12);
      if (*cl.help_deck != "text" && *cl.help_deck != "markdown")
        usage_error("--help-deck takes 'text' or 'markdown', got '" + *cl.help_deck + "'");
    } else if (arg == "--help" || arg == "-h") {
      cl.help = true;
    } else if (arg == "--version") {
      cl.version = true;
    } else if (arg.rfind("--", 0) == 0) {
      usage_error("unknown option '" + arg + "'");
    } else if (!arg.empty() && arg[0] == '-') {
      // A PETSc option, with its value when the next word is not an option itself.
      cl.petsc_arguments.push_back(arg);
      if (a + 1 < argc && argv[a + 1][0] != '-' && !looks_like_deck(argv[a + 1])) cl.petsc_arguments.push_back(argv[++a]);
    } else if (cl.deck_path.empty()) {
      cl.deck_path = arg;
    } else {
      usage_error("more than one deck given: '" + cl.deck_path + "' and '" + arg + "'");
    }
  }
  if (!cl.help && !cl.version && !cl.help_deck && cl.deck_path.empty()) usage_error("no deck given");
  return cl;
}

}  // namespace tfsph
