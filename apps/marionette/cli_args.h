#pragma once
// Minimal command-line parsing for the marionette subcommands: positional arguments and
// "--name value" / "--flag" options. Unknown options are errors (std::invalid_argument).

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace marionette::cli {

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  // "--seed" -> "3"; flags map to ""
  bool help = false;

  bool Has(const std::string& name) const { return options.count(name) > 0; }
  std::string Get(const std::string& name, const std::string& fallback = "") const;
  long GetInt(const std::string& name, long fallback) const;
  // --seed S (or `name`): an integer >= 0.
  std::uint64_t GetSeed(const std::string& name = "--seed", std::uint64_t fallback = 1) const;
  double GetDouble(const std::string& name, double fallback) const;
};

// `with_value`: options that take a value; `flags`: options without. Throws on anything else.
Args Parse(const std::vector<std::string>& argv, const std::set<std::string>& with_value,
           const std::set<std::string>& flags);

// Parses "1,2.5,-3" into numbers; throws naming the option and the bad item.
std::vector<double> ParseNumberList(const std::string& option, const std::string& text);

}  // namespace marionette::cli
