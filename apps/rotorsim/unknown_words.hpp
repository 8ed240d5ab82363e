// Messages for a word the command line does not know where a command is expected, written once for rotorsim and
// rotorsim-inject: CLI11 only says "A subcommand is required" for `rotorsim --bogus`, `rotorsim bogus`,
// `rotorsim config bogus` or a bare `rotorsim`; this names the word and lists the commands (issue 18, messages).
#pragma once

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <string>

namespace rotorsim::cli {

inline std::string subcommand_names(CLI::App& app) {
  std::string names;
  for (const CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + s->get_name();
  return names;
}

// Walks argv from `app` through the subcommands it names, as long as each level requires a subcommand (from the
// first level that does not, CLI11's own messages name unknown words). Returns the error line for the first word
// that is not an option of that level (nor an option's value) nor one of its subcommands, or (with
// `report_missing`, for CLI11's "A subcommand is required", so that a bad option value is named first) for a
// missing command; "" when the words are fine.
inline std::string unknown_command_message(CLI::App& app, int argc, char** argv, const std::string& program,
                                           bool report_missing = false) {
  CLI::App* cur = &app;
  std::string path = program;
  const auto unknown = [&](const char* kind, const std::string& word) {
    return fmt::format("{}: error: unknown {} '{}'; expected one of the {}: {} ({} --help)", program, kind, word,
                       cur == &app ? "commands" : "commands of '" + path + "'", subcommand_names(*cur), path);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string w = argv[i];
    if (w == "-h" || w == "--help" || w == "--version") return "";
    if (cur->get_require_subcommand_min() == 0) return "";
    if (w.rfind('-', 0) == 0) {
      const CLI::Option* o = cur->get_option_no_throw(w.substr(0, w.find('=')));
      if (!o) return unknown("option", w);
      if (o->get_expected_min() > 0 && w.find('=') == std::string::npos) ++i;  // its value (flags have none)
      continue;
    }
    CLI::App* next = nullptr;
    for (CLI::App* s : cur->get_subcommands([](CLI::App*) { return true; }))
      if (s->check_name(w)) next = s;
    if (!next) return unknown("command", w);
    cur = next;
    path += " " + w;
  }
  if (report_missing && cur->get_require_subcommand_min() > 0)
    return fmt::format("{}: error: expected one of the {}: {} ({} --help)", program,
                       cur == &app ? "commands" : "commands of '" + path + "'", subcommand_names(*cur), path);
  return "";
}

}  // namespace rotorsim::cli
