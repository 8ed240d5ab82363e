// Runs the optional Python plotting scripts of tools/ from the CLI (numpy + matplotlib needed; never by ctest).
#pragma once

#include <string>
#include <vector>

namespace rotorsim::cli {

// Interpreter: $ROTORSIM_PYTHON, else /usr/bin/python3 when present (Debian's, with numpy and
// matplotlib from tools/setup), else python3 on PATH.
std::string python_interpreter();

// Runs tools/<script> with `args` (no shell). Returns the script's exit code; when it cannot run or
// fails, prints one line saying so, with the command to retry by hand.
int run_python_tool(const std::string& script, const std::vector<std::string>& args);

}  // namespace rotorsim::cli
