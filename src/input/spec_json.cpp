#include "input/spec_json.h"

#include <set>
#include <vector>

#include "exact/input_error.h"
#include "exact/rational.h"

namespace pbound {

using nlohmann::json;

namespace {
// The binary subtype that marks a number literal ('d' for decimal).
constexpr std::uint8_t kLiteralSubtype = 0x64;
constexpr std::size_t kMaxDepth = 64;

// nlohmann's SAX interface: every value arrives with its literal text, before any double is
// formed, so the DOM is built here. Paths name values as the spec errors do ("saturation[1].L").
class ExactDomBuilder {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  bool null() { return add(json(nullptr)); }
  bool boolean(bool b) { return add(json(b)); }
  bool number_integer(number_integer_t x) { return add(json(x)); }
  bool number_unsigned(number_unsigned_t x) { return add(json(x)); }
  bool number_float(number_float_t, const string_t& text) {
    return add(json::binary(std::vector<std::uint8_t>(text.begin(), text.end()), kLiteralSubtype));
  }
  bool string(string_t& s) { return add(json(std::move(s))); }
  bool binary(binary_t& b) { return add(json::binary(b)); }
  bool start_object(std::size_t) { return open(json::object(), true); }
  bool start_array(std::size_t) { return open(json::array(), false); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(string_t& k) {
    Frame& top = frames_.back();
    if (!top.keys.insert(k).second)
      throw InputError(top.path.empty() ? "spec" : top.path,
                       "duplicate key \"" + echo_input(k) + "\" (a key may appear only once in an object)");
    key_ = k;
    return true;
  }
  bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& e) {
    if (e.id == 406)  // a number literal beyond the doubles' range: |x| > 1.7e308 > 2^1000
      throw InputError(child_path().empty() ? "spec" : child_path(),
                       "is too large: " + echo_input(token, 40) + " is beyond the limit of 2^1000 for exact numbers");
    error_ = e.what();
    return false;
  }

  json take() { return std::move(root_); }
  // nlohmann's message for malformed JSON ("syntax error while parsing ..."), empty if none.
  const std::string& error() const { return error_; }

 private:
  struct Frame {
    json* value;
    bool is_object;
    std::string path;
    std::set<std::string> keys;
    std::size_t count = 0;
  };

  std::string child_path() const {
    if (frames_.empty()) return "";
    const Frame& top = frames_.back();
    if (!top.is_object) return top.path + "[" + std::to_string(top.count) + "]";
    return top.path.empty() ? key_ : top.path + "." + key_;
  }
  // Places v in the open container (or as the root) and returns where it now lives.
  json* place(json v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& top = frames_.back();
    ++top.count;
    if (top.is_object) return &((*top.value)[key_] = std::move(v));
    top.value->push_back(std::move(v));
    return &top.value->back();
  }
  bool add(json v) {
    place(std::move(v));
    return true;
  }
  bool open(json empty, bool is_object) {
    // A spec is a few levels deep; each open level holds its path, so unbounded depth would cost
    // memory quadratic in it before any field is read.
    if (frames_.size() >= kMaxDepth)
      throw InputError("spec", "is nested more than " + std::to_string(kMaxDepth) + " arrays or objects deep");
    std::string path = child_path();
    json* where = place(std::move(empty));
    frames_.push_back({where, is_object, path, {}, 0});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  json root_;
  std::vector<Frame> frames_;
  std::string key_;
  std::string error_;
};
}  // namespace

json parse_spec_json(const std::string& text, const std::string& shown) {
  ExactDomBuilder builder;
  if (!json::sax_parse(text, &builder)) {
    const std::string& what = builder.error();
    const std::size_t bracket = what.find(']');
    throw InputError("spec", "malformed JSON in '" + shown + "': " +
                                 echo_input(bracket == std::string::npos ? what : what.substr(bracket + 2), 200));
  }
  return builder.take();
}

bool is_number_literal(const json& v) {
  return v.is_binary() && v.get_binary().has_subtype() && v.get_binary().subtype() == kLiteralSubtype;
}

std::string number_literal(const json& v) {
  const auto& bytes = v.get_binary();
  return std::string(bytes.begin(), bytes.end());
}

std::string json_text(const json& v) { return is_number_literal(v) ? number_literal(v) : v.dump(); }

json with_literals_as_strings(const json& v) {
  if (is_number_literal(v)) return number_literal(v);
  if (v.is_object()) {
    json out = json::object();
    for (auto it = v.begin(); it != v.end(); ++it) out[it.key()] = with_literals_as_strings(it.value());
    return out;
  }
  if (v.is_array()) {
    json out = json::array();
    for (const auto& x : v) out.push_back(with_literals_as_strings(x));
    return out;
  }
  return v;
}

}  // namespace pbound
