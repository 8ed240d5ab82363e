// Syntax check of LCM URLs (udpm://GROUP:PORT?options, memq://, file://, tcpq://).
#pragma once

#include <string>

namespace rotorsim::config {

// Empty when `url` is a URL LCM 1.3 accepts, else what was expected (for an InputError message).
std::string lcm_url_problem(const std::string& url);

}  // namespace rotorsim::config
