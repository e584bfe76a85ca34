// INTERIM (branch h2-tight): the lead's check_log.cpp defines Earlier; delete this file when
// merging. Definitions of checker.h's Earlier as its comments specify.
#include <algorithm>

#include "check/checker.h"

namespace pbound::check {

const Fact& Earlier::get(const std::string& id) const {
  auto it = by_id_.find(id);
  if (it == by_id_.end()) throw Mismatch("no earlier fact '" + id + "'");
  return *it->second;
}

const Fact& Earlier::cited(const Fact& f, const std::string& id) const {
  if (std::find(f.cites.begin(), f.cites.end(), id) == f.cites.end())
    throw Mismatch("fact '" + f.id + "' does not cite '" + id + "'");
  return get(id);
}

}  // namespace pbound::check
