#pragma once
// The plain comma-separated lines of the small text formats users write by hand (questionnaire
// answers, button scripts): blanks trimmed, no quoting.

#include <string>
#include <string_view>
#include <vector>

namespace marionette {

// `text` without leading and trailing spaces, tabs and carriage returns.
std::string_view TrimBlanks(std::string_view text);

// The comma-separated fields of `line`, each trimmed; "a,b," has three fields (the last empty),
// "" has none.
std::vector<std::string> SplitCsvFields(std::string_view line);

}  // namespace marionette
