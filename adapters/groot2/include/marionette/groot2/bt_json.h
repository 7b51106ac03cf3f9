#pragma once
// Blackboard values as JSON (numbers as numbers, bool entries as booleans, text as strings,
// vectors as arrays, empty entries as null), for `bt run` output and the Groot2 blackboard view.

#include <nlohmann/json.hpp>

#include "marionette/core/bt/blackboard.h"
#include "marionette/core/bt/value.h"

namespace marionette::groot2 {

nlohmann::json ValueToJson(const bt::Value& value);
// Every local entry of the blackboard, by key.
nlohmann::json BlackboardToJson(const bt::Blackboard& blackboard);

}  // namespace marionette::groot2
