// Syntax check of LCM 1.3 URLs before LCM sees them (LCM itself only says "failed").
#include "rotorsim/config/lcm_url.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace rotorsim::config {

std::string lcm_url_problem(const std::string& url) {
  const auto sep = url.find("://");
  if (sep == std::string::npos) return "a URL of the form provider://network?options (e.g. udpm://239.255.76.67:7667?ttl=0 or memq://)";
  const std::string provider = url.substr(0, sep);
  if (provider == "memq" || provider == "file" || provider == "tcpq") return "";
  if (provider != "udpm") return fmt::format("an LCM provider udpm, memq, file or tcpq, got '{}'", provider);
  std::string rest = url.substr(sep + 3);
  std::string options;
  if (const auto q = rest.find('?'); q != std::string::npos) {
    options = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  if (rest.empty()) return "";  // LCM's default group and port
  const auto colon = rest.find(':');
  const std::string host = rest.substr(0, colon);
  unsigned a = 0, b = 0, c = 0, d = 0;
  char extra = 0;
  if (std::sscanf(host.c_str(), "%u.%u.%u.%u%c", &a, &b, &c, &d, &extra) != 4 || a > 255 || b > 255 || c > 255 || d > 255)
    return fmt::format("a dotted IPv4 multicast group in udpm://GROUP:PORT, got '{}'", host);
  if (a < 224 || a > 239) return fmt::format("a multicast group (224.0.0.0 to 239.255.255.255), got '{}'", host);
  if (colon != std::string::npos) {
    const std::string port = rest.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || p < 1 || p > 65535) return fmt::format("a port 1..65535, got '{}'", port);
  }
  std::size_t pos = 0;
  while (!options.empty() && pos <= options.size()) {
    const auto amp = options.find('&', pos);
    const std::string opt = options.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
    const auto eq = opt.find('=');
    const std::string key = opt.substr(0, eq);
    if (key != "ttl" && key != "recv_buf_size" && key != "transmit_only")
      return fmt::format("udpm options ttl, recv_buf_size or transmit_only, got '{}'", opt);
    if (eq == std::string::npos || eq + 1 == opt.size()) return fmt::format("an option value in '{}'", opt);
    // LCM reads these values with atoi (ttl=abc becomes 0 with a warning): check them here, strictly.
    const std::string value = opt.substr(eq + 1);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(value.c_str(), &end, 10);
    const bool whole = end != value.c_str() && *end == '\0' && errno == 0 && value[0] != '+' && value[0] != ' ';
    if (key == "ttl" && (!whole || v < 0 || v > 255))
      return fmt::format("ttl a whole number of hops in [0, 255] (0: this host only), got '{}'", value);
    if (key == "recv_buf_size" && (!whole || v < 1 || v > (1LL << 30)))
      return fmt::format("recv_buf_size a whole number of bytes in [1, 1073741824], got '{}'", value);
    if (key == "transmit_only" && value != "true" && value != "false")
      return fmt::format("transmit_only true or false, got '{}'", value);
    if (amp == std::string::npos) break;
    pos = amp + 1;
  }
  return "";
}

}  // namespace rotorsim::config
