#pragma once
// The statement of a fact, the one line a person reads, is rendered from the fact's data by
// its rule's template (rules.h), so that what it says is what the data (which the checker
// verifies) say. Producers get it from ProofLog::add; the checker renders it again and
// compares.
//
// Template syntax: text with placeholders
//   $name            the field's value: strings and numbers as written, lists as [a, b, ...]
//   $dec(name)       a rational field as a decimal with 10 significant digits (nearest)
//   $poly(name,var)  a coefficient list (constant first) as "c0 + c1 var + c2 var^2 ..."
//   $dim(name)       the length of a list field
// where name is a run of letters, digits and '_' ("$order(" is the field order, then "(").
#include <nlohmann/json.hpp>
#include <string>

#include "proof/format/rules.h"

namespace pbound {

// Throws std::invalid_argument naming the field when a placeholder's field is missing or is
// not of the form the placeholder needs.
std::string render_statement(const RuleInfo& rule, const nlohmann::json& data);

}  // namespace pbound
