#pragma once
// A straight-line program recorded by running the templated jet code (numeric/jets.h) on the
// scalar Traced: every arithmetic operation becomes a node of the active Tape instead of a
// number. `pbound export` turns the tape into C, so the exported derivatives are the engine's
// own jets, operation for operation.
//
// * Constants are exact rationals and fold exactly (1/(k+1), j!, products of gains): the
//   program keeps only operations on the state, and every literal it prints is the double
//   nearest to an exact coefficient.
// * Identical operations on identical operands are one node (hash-consing), so the jets'
//   recomputation of lower coefficients at every order costs nothing in the program.
// * A saturation is one op that selects the polynomial piece holding its argument (the jets'
//   rule: the leftmost piece whose upper end is >= the argument) and ops that read that piece's
//   coefficients from a table, so the program branches only there.
// * pow_neg(g, alpha) = g^(-alpha), for the rational-decay law's (1 + |x|^2)^(-alpha).
//
// evaluate() runs a tape in any scalar of the jets (Rational: exactly the jets' values).
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "exact/rational.h"

namespace pbound {

// One saturation's pieces on the whole real line, ascending (as the jets compose them).
struct TapePiece {
  bool lo_infinite = false, hi_infinite = false;
  Rational lo, hi;
  std::vector<Rational> coefficients;  // of r^0, r^1, ...
};
struct TapeSaturation {
  std::vector<TapePiece> pieces;
  int degree = 0;  // the largest degree of a piece (tables are padded with zeros)
  int piece_holding_zero() const;
};

class Tape {
 public:
  enum class Op { Constant, Input, Add, Sub, Mul, Div, Neg, PowNeg, Piece, Coefficient };
  struct Node {
    Op op = Op::Constant;
    int a = -1, b = -1;  // operands (node ids); Coefficient: a is the Piece node
    Rational value;      // Constant: the value; PowNeg: alpha (the node is a^(-alpha))
    int index = 0;       // Input: the state index; Piece, Coefficient: the saturation id
    int power = 0;       // Coefficient: which coefficient
  };

  int constant(const Rational& q);
  int input(int i);
  int binary(Op op, int a, int b);
  int negate(int a);
  int pow_neg(int a, const Rational& alpha);
  int saturation(const TapeSaturation& s);  // registers (deduplicated) and returns its id
  int piece(int saturation_id, int argument);
  int coefficient(int piece_node, int power);

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<TapeSaturation>& saturations() const { return saturations_; }
  bool is_constant(int id) const { return nodes_[id].op == Op::Constant; }
  const Rational& constant_value(int id) const { return nodes_[id].value; }

  std::vector<int> outputs;  // the program's results, set by the recorder

  // The nodes the outputs depend on, operands before their users.
  std::vector<int> live_nodes() const;

 private:
  int add(Node n);
  std::vector<Node> nodes_;
  std::vector<TapeSaturation> saturations_;
  std::map<std::tuple<int, int, int, int, int, std::string>, int> known_;
};

// The tape operations of the current thread go to the tape of the innermost TapeScope.
class TapeScope {
 public:
  explicit TapeScope(Tape& tape);
  ~TapeScope();
  TapeScope(const TapeScope&) = delete;
  TapeScope& operator=(const TapeScope&) = delete;
  static Tape& active();  // throws std::logic_error outside a scope

 private:
  Tape* previous_;
};

// A scalar that records: its value is a node of the active tape.
class Traced {
 public:
  Traced() : Traced(0) {}
  Traced(int k);  // NOLINT: the jets write T(0), T(k)
  static Traced node(int id) {
    Traced t(Raw{});
    t.id_ = id;
    return t;
  }
  static Traced state(int i) { return node(TapeScope::active().input(i)); }
  static Traced constant(const Rational& q) { return node(TapeScope::active().constant(q)); }
  int id() const { return id_; }

  Traced& operator+=(const Traced& o);
  Traced& operator-=(const Traced& o);
  Traced& operator*=(const Traced& o);
  Traced& operator/=(const Traced& o);

 private:
  struct Raw {};
  explicit Traced(Raw) {}
  int id_ = -1;
};
Traced operator+(Traced a, const Traced& b);
Traced operator-(Traced a, const Traced& b);
Traced operator*(Traced a, const Traced& b);
Traced operator/(Traced a, const Traced& b);
Traced operator-(const Traced& a);

// The jets of the closed loop recorded: outputs U^(0..order)(x) as functions of the state x.
struct ClosedLoop;
Tape record_derivatives(const ClosedLoop& loop, int order);

// Runs the tape at x (T = double, Rational or Interval). Throws std::domain_error when an
// exact power has no rational value (Rational only).
template <class T>
std::vector<T> evaluate(const Tape& tape, const std::vector<T>& x);

}  // namespace pbound
