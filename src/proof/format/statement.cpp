#include "proof/format/statement.h"

#include <cctype>
#include <stdexcept>

#include "exact/rational.h"
#include "proof/format/exact_number.h"

namespace pbound {

namespace {
using nlohmann::json;

const json& field(const json& data, const std::string& name) {
  if (!data.is_object() || !data.contains(name)) throw std::invalid_argument("the statement needs the field \"" + name + "\"");
  return data[name];
}

Rational rational(const json& v, const std::string& name) {
  if (!v.is_string()) throw std::invalid_argument("the statement needs \"" + name + "\" as a rational string");
  return read_exact_number(v.get<std::string>());
}

std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + value_text(v[i]);
    return s + "]";
  }
  return v.dump();
}

std::string poly_text(const json& v, const std::string& name, const std::string& var) {
  if (!v.is_array()) throw std::invalid_argument("the statement needs \"" + name + "\" as a coefficient list");
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) {
    Rational c = rational(v[k], name);
    if (c == 0) continue;
    Rational a = abs_q(c);
    std::string mono = k == 0 ? "" : k == 1 ? var : var + "^" + std::to_string(k);
    std::string term = k == 0 || a != 1 ? exact_string(a) + (mono.empty() ? "" : " " + mono) : mono;
    s += s.empty() ? (c < 0 ? "-" : "") + term : (c < 0 ? " - " : " + ") + term;
  }
  return s.empty() ? "0" : s;
}

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
}  // namespace

std::string render_statement(const RuleInfo& rule, const json& data) {
  const std::string& t = rule.statement;
  std::string out;
  for (std::size_t i = 0; i < t.size();) {
    if (t[i] != '$') {
      out += t[i++];
      continue;
    }
    std::size_t j = i + 1;
    while (j < t.size() && name_char(t[j])) ++j;
    std::string word = t.substr(i + 1, j - i - 1);
    if (j < t.size() && t[j] == '(' && (word == "dec" || word == "dec_down" || word == "dec_up" || word == "poly" || word == "dim")) {  // $fn(args)
      std::size_t close = t.find(')', j);
      if (close == std::string::npos) throw std::logic_error("statement template of " + rule.id + ": unclosed (");
      std::string args = t.substr(j + 1, close - j - 1);
      std::size_t comma = args.find(',');
      std::string name = args.substr(0, comma);
      if (word == "dec") out += decimal_string(rational(field(data, name), name), 10);
      else if (word == "dec_down") out += decimal_string(rational(field(data, name), name), 10, Rounding::Down);
      else if (word == "dec_up") out += decimal_string(rational(field(data, name), name), 10, Rounding::Up);
      else if (word == "poly") out += poly_text(field(data, name), name, args.substr(comma + 1));
      else if (word == "dim" && field(data, name).is_array()) out += std::to_string(field(data, name).size());
      else throw std::logic_error("statement template of " + rule.id + ": unknown $" + word);
      i = close + 1;
      continue;
    }
    if (word.empty()) throw std::logic_error("statement template of " + rule.id + ": a lone $");
    out += value_text(field(data, word));
    i = j;
  }
  return out;
}

}  // namespace pbound
