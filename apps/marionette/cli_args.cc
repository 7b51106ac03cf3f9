#include "cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace marionette::cli {

std::string Args::Get(const std::string& name, const std::string& fallback) const {
  const auto it = options.find(name);
  return it == options.end() ? fallback : it->second;
}

long Args::GetInt(const std::string& name, long fallback) const {
  if (!Has(name)) return fallback;
  const std::string& text = options.at(name);
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    throw std::invalid_argument(name + " '" + text + "': expected an integer");
  return value;
}

std::uint64_t Args::GetSeed(const std::string& name, std::uint64_t fallback) const {
  const long seed = GetInt(name, static_cast<long>(fallback));
  if (seed < 0) throw std::invalid_argument(name + " must be >= 0");
  return static_cast<std::uint64_t>(seed);
}

double Args::GetDouble(const std::string& name, double fallback) const {
  if (!Has(name)) return fallback;
  const std::vector<double> v = ParseNumberList(name, options.at(name));
  if (v.size() != 1) throw std::invalid_argument(name + " '" + options.at(name) + "': expected one number");
  return v[0];
}

Args Parse(const std::vector<std::string>& argv, const std::set<std::string>& with_value,
           const std::set<std::string>& flags) {
  Args args;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      args.help = true;
    } else if (a.rfind("--", 0) == 0) {
      std::string name = a, value;
      const auto eq = a.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
      }
      if (with_value.count(name)) {
        if (!inline_value) {
          if (i + 1 >= argv.size()) throw std::invalid_argument(name + " needs a value");
          value = argv[++i];
        }
        args.options[name] = value;
      } else if (flags.count(name) && !inline_value) {
        args.options[name] = "";
      } else {
        throw std::invalid_argument("unknown option '" + name + "' (see --help)");
      }
    } else {
      args.positional.push_back(a);
    }
  }
  return args;
}

std::vector<double> ParseNumberList(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      throw std::invalid_argument(option + ": item " + std::to_string(values.size() + 1) + " '" + item +
                                  "' is not a finite number");
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

}  // namespace marionette::cli
