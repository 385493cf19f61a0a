#pragma once
// A value stored into its key's member, after the checks that need only that key: the TOML type
// (an integer for a float key is fine, a float for an integer key is not) and the numeric range.
#include <string>

#include "key_table.hpp"
#include "value.hpp"

namespace granhydro::config {

// `raw` is the value as written, for the message ("grid.nx = -3 is out of range: ..."); `where`
// places the message.
void assign(const KeyDef& d, SimConfig& c, const Value& v, const std::string& raw, const std::string& where);

// The message for a value of the wrong kind: "grid.nx = 64.0: must be an integer in [1, 100000]
// (got a float)", with a hint for a string written without quotes.
std::string wrong_type_message(const KeyDef& d, const Value& v, const std::string& raw);

}  // namespace granhydro::config
