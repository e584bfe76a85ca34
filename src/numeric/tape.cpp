#include "numeric/tape.h"

#include <stdexcept>

#include "numeric/jets.h"
#include "numeric/scalar_traits.h"

namespace pbound {

int TapeSaturation::piece_holding_zero() const {
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if ((pieces[i].lo_infinite || pieces[i].lo <= 0) && (pieces[i].hi_infinite || pieces[i].hi >= 0)) return static_cast<int>(i);
  return 0;
}

int Tape::add(Node n) {
  auto key = std::make_tuple(static_cast<int>(n.op), n.a, n.b, n.index, n.power,
                             n.op == Op::Constant || n.op == Op::PowNeg ? exact_string(n.value) : std::string());
  auto it = known_.find(key);
  if (it != known_.end()) return it->second;
  nodes_.push_back(std::move(n));
  int id = static_cast<int>(nodes_.size()) - 1;
  known_.emplace(std::move(key), id);
  return id;
}

int Tape::constant(const Rational& q) {
  Node n;
  n.value = q;
  n.value.canonicalize();
  return add(n);
}

int Tape::input(int i) {
  Node n;
  n.op = Op::Input;
  n.index = i;
  return add(n);
}

int Tape::negate(int a) {
  if (is_constant(a)) return constant(-constant_value(a));
  if (nodes_[a].op == Op::Neg) return nodes_[a].a;
  Node n;
  n.op = Op::Neg;
  n.a = a;
  return add(n);
}

int Tape::binary(Op op, int a, int b) {
  const bool ca = is_constant(a), cb = is_constant(b);
  if (ca && cb) {
    const Rational &x = constant_value(a), &y = constant_value(b);
    switch (op) {
      case Op::Add: return constant(x + y);
      case Op::Sub: return constant(x - y);
      case Op::Mul: return constant(x * y);
      case Op::Div:
        if (y == 0) throw std::domain_error("tape: division by the constant 0");
        return constant(x / y);
      default: break;
    }
  }
  auto is = [&](int id, long v) { return is_constant(id) && constant_value(id) == v; };
  switch (op) {
    case Op::Add:
      if (is(a, 0)) return b;
      if (is(b, 0)) return a;
      break;
    case Op::Sub:
      if (is(b, 0)) return a;
      if (is(a, 0)) return negate(b);
      if (a == b) return constant(0);
      break;
    case Op::Mul:
      if (is(a, 0) || is(b, 0)) return constant(0);
      if (is(a, 1)) return b;
      if (is(b, 1)) return a;
      if (is(a, -1)) return negate(b);
      if (is(b, -1)) return negate(a);
      if (b < a && !ca && !cb) std::swap(a, b);  // commutative: one node for a b and b a
      if (cb) std::swap(a, b);                   // constants first: c x
      break;
    case Op::Div:
      if (is(b, 1)) return a;
      if (is(a, 0)) return constant(0);
      if (cb) return binary(Op::Mul, constant(Rational(1) / constant_value(b)), a);
      break;
    default: throw std::logic_error("tape: not a binary operation");
  }
  if (op == Op::Add && b < a) std::swap(a, b);
  Node n;
  n.op = op;
  n.a = a;
  n.b = b;
  return add(n);
}

int Tape::pow_neg(int a, const Rational& alpha) {
  Node n;
  n.op = Op::PowNeg;
  n.a = a;
  n.value = alpha;
  return add(n);
}

int Tape::saturation(const TapeSaturation& s) {
  for (std::size_t i = 0; i < saturations_.size(); ++i) {
    const TapeSaturation& t = saturations_[i];
    bool same = t.pieces.size() == s.pieces.size();
    for (std::size_t k = 0; same && k < s.pieces.size(); ++k) {
      const TapePiece &p = t.pieces[k], &q = s.pieces[k];
      same = p.lo_infinite == q.lo_infinite && p.hi_infinite == q.hi_infinite && p.lo == q.lo && p.hi == q.hi &&
             p.coefficients == q.coefficients;
    }
    if (same) return static_cast<int>(i);
  }
  saturations_.push_back(s);
  return static_cast<int>(saturations_.size()) - 1;
}

int Tape::piece(int saturation_id, int argument) {
  Node n;
  n.op = Op::Piece;
  n.a = argument;
  n.index = saturation_id;
  return add(n);
}

int Tape::coefficient(int piece_node, int power) {
  const TapeSaturation& s = saturations_.at(nodes_.at(piece_node).index);
  bool all_zero = true, all_same = true;  // a coefficient equal on every piece is a constant
  const Rational* first = nullptr;
  Rational zero(0);
  for (const auto& pc : s.pieces) {
    const Rational& c = power < static_cast<int>(pc.coefficients.size()) ? pc.coefficients[power] : zero;
    all_zero = all_zero && c == 0;
    if (!first) first = &c;
    all_same = all_same && c == *first;
  }
  if (all_zero) return constant(0);
  if (all_same) return constant(*first);
  Node n;
  n.op = Op::Coefficient;
  n.a = piece_node;
  n.index = nodes_[piece_node].index;
  n.power = power;
  return add(n);
}

std::vector<int> Tape::live_nodes() const {
  std::vector<char> live(nodes_.size(), 0);
  std::vector<int> stack(outputs.begin(), outputs.end());
  while (!stack.empty()) {
    int id = stack.back();
    stack.pop_back();
    if (id < 0 || live[id]) continue;
    live[id] = 1;
    stack.push_back(nodes_[id].a);
    stack.push_back(nodes_[id].b);
  }
  std::vector<int> out;  // ids are created after their operands, so id order is topological
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (live[i]) out.push_back(static_cast<int>(i));
  return out;
}

namespace {
thread_local Tape* active_tape = nullptr;
}

TapeScope::TapeScope(Tape& tape) : previous_(active_tape) { active_tape = &tape; }
TapeScope::~TapeScope() { active_tape = previous_; }
Tape& TapeScope::active() {
  if (!active_tape) throw std::logic_error("Traced arithmetic outside a TapeScope");
  return *active_tape;
}

Traced::Traced(int k) : id_(TapeScope::active().constant(Rational(k))) {}
Traced& Traced::operator+=(const Traced& o) {
  id_ = TapeScope::active().binary(Tape::Op::Add, id_, o.id_);
  return *this;
}
Traced& Traced::operator-=(const Traced& o) {
  id_ = TapeScope::active().binary(Tape::Op::Sub, id_, o.id_);
  return *this;
}
Traced& Traced::operator*=(const Traced& o) {
  id_ = TapeScope::active().binary(Tape::Op::Mul, id_, o.id_);
  return *this;
}
Traced& Traced::operator/=(const Traced& o) {
  id_ = TapeScope::active().binary(Tape::Op::Div, id_, o.id_);
  return *this;
}
Traced operator+(Traced a, const Traced& b) { return a += b; }
Traced operator-(Traced a, const Traced& b) { return a -= b; }
Traced operator*(Traced a, const Traced& b) { return a *= b; }
Traced operator/(Traced a, const Traced& b) { return a /= b; }
Traced operator-(const Traced& a) { return Traced::node(TapeScope::active().negate(a.id())); }

Tape record_derivatives(const ClosedLoop& loop, int order) {
  Tape tape;
  TapeScope scope(tape);
  JetEvaluator<Traced> jet(loop, order);
  std::vector<Traced> x;
  for (int i = 0; i < loop.n; ++i) x.push_back(Traced::state(i));
  for (const Traced& d : jet.derivatives(x)) tape.outputs.push_back(d.id());
  return tape;
}

namespace {
template <class T>
int piece_index(const TapeSaturation& s, const T& r) {
  for (std::size_t i = 0; i < s.pieces.size(); ++i) {
    const TapePiece& p = s.pieces[i];
    if (p.hi_infinite || ScalarTraits<T>::key(r) <= ScalarTraits<T>::key_of(p.hi)) return static_cast<int>(i);
  }
  return static_cast<int>(s.pieces.size()) - 1;
}
}  // namespace

template <class T>
std::vector<T> evaluate(const Tape& tape, const std::vector<T>& x) {
  const auto& nodes = tape.nodes();
  std::vector<T> v(nodes.size(), T(0));
  std::vector<int> piece(nodes.size(), 0);
  for (int id : tape.live_nodes()) {
    const Tape::Node& n = nodes[id];
    switch (n.op) {
      case Tape::Op::Constant: v[id] = ScalarTraits<T>::from(n.value); break;
      case Tape::Op::Input: v[id] = x.at(n.index); break;
      case Tape::Op::Add: v[id] = v[n.a] + v[n.b]; break;
      case Tape::Op::Sub: v[id] = v[n.a] - v[n.b]; break;
      case Tape::Op::Mul: v[id] = v[n.a] * v[n.b]; break;
      case Tape::Op::Div: v[id] = v[n.a] / v[n.b]; break;
      case Tape::Op::Neg: v[id] = -v[n.a]; break;
      case Tape::Op::PowNeg: v[id] = ScalarTraits<T>::pow_neg(v[n.a], n.value); break;
      case Tape::Op::Piece: piece[id] = piece_index(tape.saturations()[n.index], v[n.a]); break;
      case Tape::Op::Coefficient: {
        const auto& c = tape.saturations()[n.index].pieces[piece[n.a]].coefficients;
        v[id] = ScalarTraits<T>::from(n.power < static_cast<int>(c.size()) ? c[n.power] : Rational(0));
        break;
      }
    }
  }
  std::vector<T> out;
  for (int id : tape.outputs) out.push_back(v[id]);
  return out;
}

template std::vector<double> evaluate(const Tape&, const std::vector<double>&);
template std::vector<Rational> evaluate(const Tape&, const std::vector<Rational>&);

}  // namespace pbound
