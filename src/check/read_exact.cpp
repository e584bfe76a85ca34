#include "check/read_exact.h"

#include "proof/format/exact_number.h"

namespace pbound::check {

using nlohmann::json;

Rational rational_of(const json& v, const std::string& what) {
  if (!v.is_string()) throw Mismatch(what + ": not an exact number (a string \"p\" or \"p/q\")");
  try {
    return read_exact_number(v.get_ref<const std::string&>());
  } catch (const std::invalid_argument& e) {
    throw Mismatch(what + ": " + e.what());
  }
}

int integer_of(const json& v, const std::string& what) {
  if (!v.is_number_integer()) throw Mismatch(what + " is not an integer");
  const bool in_range = v.is_number_unsigned() ? v.get<unsigned long long>() <= 1000000ull
                                                : v.get<long long>() >= -1000000 && v.get<long long>() <= 1000000;
  if (!in_range) throw Mismatch(what + " is out of range");
  return static_cast<int>(v.get<long long>());
}

std::vector<Rational> rationals_of(const json& v, std::size_t size, const std::string& what) {
  if (!v.is_array() || v.size() != size) throw Mismatch(what + ": expected a list of " + std::to_string(size));
  std::vector<Rational> out;
  for (const auto& x : v) out.push_back(rational_of(x, what));
  return out;
}

std::vector<std::vector<Rational>> matrix(const json& obj, const std::string& key, std::size_t rows, std::size_t cols) {
  const json& v = field(obj, key);
  expect(v.is_array() && v.size() == rows, "\"" + key + "\" must have " + std::to_string(rows) + " rows");
  std::vector<std::vector<Rational>> M;
  for (const auto& row : v) M.push_back(rationals_of(row, cols, "a row of \"" + key + "\""));
  return M;
}

const json& field(const json& obj, const std::string& key) {
  if (!obj.is_object() || !obj.contains(key)) throw Mismatch("missing field \"" + key + "\"");
  return obj[key];
}

Rational rational(const json& obj, const std::string& key) { return rational_of(field(obj, key), "\"" + key + "\""); }

std::vector<Rational> rationals(const json& obj, const std::string& key) {
  const json& v = field(obj, key);
  if (!v.is_array()) throw Mismatch("\"" + key + "\" is not a list");
  std::vector<Rational> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(rational_of(v[i], "\"" + key + "\"[" + std::to_string(i) + "]"));
  return out;
}

QPoly poly(const json& obj, const std::string& key) { return QPoly(rationals(obj, key)); }

int integer(const json& obj, const std::string& key) {
  return integer_of(field(obj, key), "\"" + key + "\"");
}

int integer_in(const json& obj, const std::string& key, int lo, int hi) {
  const int i = integer(obj, key);
  expect(i >= lo && i <= hi, key + " " + std::to_string(i) + " is out of range");
  return i;
}

bool boolean(const json& obj, const std::string& key) {
  const json& v = field(obj, key);
  if (!v.is_boolean()) throw Mismatch("\"" + key + "\" is not true or false");
  return v.get<bool>();
}

void interval(const json& obj, const std::string& key, Rational& lo, Rational& hi) {
  const json& v = field(obj, key);
  if (!v.is_array() || v.size() != 2) throw Mismatch("\"" + key + "\" is not an interval [lo, hi]");
  lo = rational_of(v[0], "\"" + key + "\"[0]");
  hi = rational_of(v[1], "\"" + key + "\"[1]");
  if (lo > hi) throw Mismatch("\"" + key + "\" has lo > hi");
}

void expect_keys(const json& obj, std::initializer_list<const char*> keys, const std::string& what) {
  if (!obj.is_object()) throw Mismatch(what + " is not an object");
  for (const auto& [k, v] : obj.items()) {
    bool known = false;
    for (const char* name : keys) known = known || k == name;
    if (!known) throw Mismatch(what + " carries the key \"" + k + "\", which its rule does not define");
  }
}

MPoly mpoly(const json& obj, const std::string& key, int nvars) {
  const json& v = field(obj, key);
  if (!v.is_array()) throw Mismatch("\"" + key + "\" is not a list of terms");
  MPoly P(nvars);
  for (const auto& t : v) {
    expect_keys(t, {"exponents", "beta_coefficients"}, "a term of \"" + key + "\"");
    const json& e = field(t, "exponents");
    if (!e.is_array() || static_cast<int>(e.size()) != nvars) throw Mismatch("a term of \"" + key + "\" has the wrong number of exponents");
    Exponents ex;
    for (const auto& k : e) {
      if (!k.is_number_integer() || k.get<long long>() < 0 || k.get<long long>() > 100000)
        throw Mismatch("a term of \"" + key + "\" has a bad exponent");
      ex.push_back(static_cast<int>(k.get<long long>()));
    }
    QPoly c = poly(t, "beta_coefficients");
    if (c.is_zero()) throw Mismatch("a term of \"" + key + "\" has a zero coefficient");
    MPoly term = MPoly::term(nvars, ex, c);
    if (P.terms().count(ex)) throw Mismatch("\"" + key + "\" repeats a monomial");
    P += term;
  }
  return P;
}

void expect_equal(const Rational& claimed, const Rational& derived, const std::string& what) {
  if (claimed != derived) throw Mismatch(what + " is " + exact_string(claimed) + ", the rule gives " + exact_string(derived));
}

void expect_equal(const QPoly& claimed, const QPoly& derived, const std::string& what) {
  if (claimed == derived) return;
  const int d = std::max(claimed.degree(), derived.degree());
  for (int k = 0; k <= d; ++k)
    if (claimed.coefficient(k) != derived.coefficient(k))
      throw Mismatch(what + ": coefficient " + std::to_string(k) + " is " + exact_string(claimed.coefficient(k)) + ", the rule gives " +
                     exact_string(derived.coefficient(k)));
}

void expect(bool ok, const std::string& what) {
  if (!ok) throw Mismatch(what);
}

}  // namespace pbound::check
