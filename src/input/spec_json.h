#pragma once
// The JSON text of a spec -> a json value, read so that numbers stay exact: a JSON integer is
// kept as an integer; every other number literal (0.1, 1e-3, 2.0, an integer beyond 64 bits)
// is kept as its literal text, never as a double, and parse_exact reads that text exactly
// (0.1 is 1/10). A key given twice in one object is an InputError naming the object; so is a
// literal beyond the doubles' range (above 2^1000 anyway, the limit for exact numbers).
#include <nlohmann/json.hpp>
#include <string>

namespace pbound {

// `shown` names the input in messages (the file name, already echo_input-safe).
nlohmann::json parse_spec_json(const std::string& text, const std::string& shown);

// A number literal kept by parse_spec_json (stored as a json binary value with its own
// subtype: not a string, not a number, so that no other reader takes it by mistake).
bool is_number_literal(const nlohmann::json& v);
// Its text, as written in the file ("0.1"). Precondition: is_number_literal(v).
std::string number_literal(const nlohmann::json& v);
// A value as the user wrote it, for messages: a literal's text, else the JSON dump.
std::string json_text(const nlohmann::json& v);
// The same value with every number literal replaced by a string of its text ("0.1"): plain
// JSON with the same exact meaning, e.g. for writing a spec back out.
nlohmann::json with_literals_as_strings(const nlohmann::json& v);

}  // namespace pbound
