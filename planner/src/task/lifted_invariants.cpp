// See lifted_invariants.hpp.

#include "lifted_invariants.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <utility>

namespace lookahead::planner {
namespace {

// A schema term as one number: variables keep their index, objects get the top bit.
using Term = std::uint32_t;
constexpr Term kObjectBit = 0x80000000u;

Term code(const LiftedTerm& term) {
  return term.kind == LiftedTerm::Kind::Variable ? term.index : (kObjectBit | term.index);
}

struct Atom {
  PredicateId predicate = 0;
  std::vector<Term> arguments;
  bool operator==(const Atom&) const = default;
};

Atom encode(const LiftedAtom& atom) {
  Atom result{atom.predicate, {}};
  for (const auto& term : atom.arguments) result.arguments.push_back(code(term));
  return result;
}

struct Schema {
  std::vector<Atom> preconditions;  // positive ones
  std::vector<Atom> add_effects;
  std::vector<Atom> delete_effects;
  std::vector<std::pair<Term, Term>> not_equal;
};

bool contains(const std::vector<Atom>& atoms, const Atom& atom) {
  return std::find(atoms.begin(), atoms.end(), atom) != atoms.end();
}

const InvariantPart* part_of(const LiftedInvariant& invariant, PredicateId predicate) {
  for (const auto& part : invariant.parts) {
    if (part.predicate == predicate) return &part;
  }
  return nullptr;
}

// The terms an atom gives to the invariant's parameters.
std::vector<Term> parameter_terms(const InvariantPart& part, const Atom& atom) {
  std::vector<Term> terms;
  terms.reserve(part.parameter_positions.size());
  for (auto position : part.parameter_positions) terms.push_back(atom.arguments[position]);
  return terms;
}

// Union-find over terms; two distinct objects never merge.
class Unifier {
 public:
  Term find(Term term) {
    auto it = parent_.find(term);
    if (it == parent_.end() || it->second == term) return term;
    const Term root = find(it->second);
    parent_[term] = root;
    return root;
  }
  bool unite(Term a, Term b) {
    a = find(a);
    b = find(b);
    if (a == b) return true;
    if ((a & kObjectBit) && (b & kObjectBit)) return false;
    if (a & kObjectBit) std::swap(a, b);  // an object stays the root of its class
    parent_[a] = b;
    return true;
  }
  Atom apply(const Atom& atom) {
    Atom result = atom;
    for (auto& term : result.arguments) term = find(term);
    return result;
  }

 private:
  std::map<Term, Term> parent_;
};

// True when some binding of the schema's variables lets it add two distinct facts of one
// instance that were both false before (the precondition and inequalities permitting).
bool too_heavy(const LiftedInvariant& invariant, const Schema& schema) {
  std::size_t matching = 0;
  for (const auto& atom : schema.add_effects)
    matching += part_of(invariant, atom.predicate) != nullptr;
  if (matching < 2) return false;  // the common case, without allocating
  std::vector<std::pair<const Atom*, std::vector<Term>>> adds;
  for (const auto& atom : schema.add_effects) {
    if (const auto* part = part_of(invariant, atom.predicate)) {
      adds.emplace_back(&atom, parameter_terms(*part, atom));
    }
  }
  for (std::size_t i = 0; i < adds.size(); ++i) {
    for (std::size_t j = i + 1; j < adds.size(); ++j) {
      if (*adds[i].first == *adds[j].first) continue;
      Unifier unifier;
      bool unifiable = true;
      for (std::size_t k = 0; k < adds[i].second.size() && unifiable; ++k) {
        unifiable = unifier.unite(adds[i].second[k], adds[j].second[k]);
      }
      if (!unifiable) continue;
      const Atom first = unifier.apply(*adds[i].first);
      const Atom second = unifier.apply(*adds[j].first);
      if (first == second) continue;
      bool consistent = true;
      for (const auto& atom : schema.preconditions) {
        const Atom required = unifier.apply(atom);
        if (required == first || required == second) consistent = false;  // already true
      }
      for (const auto& [a, b] : schema.not_equal) {
        if (unifier.find(a) == unifier.find(b)) consistent = false;
      }
      if (consistent) return true;
    }
  }
  return false;
}

// The parameter terms of the first add effect of the schema that no required delete effect
// of the same instance balances; nullopt when every add is balanced.
std::optional<std::vector<Term>> unbalanced_add(const LiftedInvariant& invariant,
                                                const Schema& schema) {
  for (const auto& atom : schema.add_effects) {
    const auto* part = part_of(invariant, atom.predicate);
    if (!part || contains(schema.preconditions, atom)) continue;  // absent or already true
    const auto terms = parameter_terms(*part, atom);
    bool balanced = false;
    for (const auto& deleted : schema.delete_effects) {
      const auto* deleted_part = part_of(invariant, deleted.predicate);
      if (deleted_part && parameter_terms(*deleted_part, deleted) == terms &&
          contains(schema.preconditions, deleted) && !contains(schema.add_effects, deleted)) {
        balanced = true;
        break;
      }
    }
    if (!balanced) return terms;
  }
  return std::nullopt;
}

// Candidates that add one part made from a required delete effect of the schema whose
// atom carries every term of `terms` (the unbalanced add's instance).
std::vector<LiftedInvariant> refinements(const LiftedTask& task, const LiftedInvariant& invariant,
                                         const Schema& schema, const std::vector<Term>& terms) {
  std::vector<LiftedInvariant> result;
  for (const auto& deleted : schema.delete_effects) {
    if (!task.predicates[deleted.predicate].fluent || part_of(invariant, deleted.predicate) ||
        !contains(schema.preconditions, deleted)) {
      continue;
    }
    const std::size_t arity = deleted.arguments.size();
    if (arity < terms.size() || arity > terms.size() + 1) continue;
    InvariantPart part;
    part.predicate = deleted.predicate;
    std::vector<char> used(arity, 0);
    bool covered = true;
    for (Term term : terms) {
      std::size_t position = 0;
      while (position < arity && (used[position] || deleted.arguments[position] != term)) {
        ++position;
      }
      if (position == arity) {
        covered = false;
        break;
      }
      used[position] = 1;
      part.parameter_positions.push_back(static_cast<std::uint32_t>(position));
    }
    if (!covered) continue;
    for (std::size_t position = 0; position < arity; ++position) {
      if (!used[position]) part.counted_position = static_cast<std::int32_t>(position);
    }
    LiftedInvariant refined = invariant;
    refined.parts.push_back(std::move(part));
    result.push_back(canonical(std::move(refined)));
  }
  return result;
}

std::size_t arity_of(const InvariantPart& part) {
  return part.parameter_positions.size() + (part.counted_position >= 0 ? 1 : 0);
}

}  // namespace

LiftedInvariant canonical(LiftedInvariant invariant) {
  std::sort(invariant.parts.begin(), invariant.parts.end(),
            [](const auto& a, const auto& b) { return a.predicate < b.predicate; });
  constexpr std::uint32_t kUnmapped = UINT32_MAX;
  std::vector<std::uint32_t> renamed(invariant.num_parameters, kUnmapped);
  std::uint32_t next = 0;
  for (const auto& part : invariant.parts) {
    for (std::size_t position = 0; position < arity_of(part); ++position) {
      for (std::uint32_t j = 0; j < invariant.num_parameters; ++j) {
        if (part.parameter_positions[j] == position && renamed[j] == kUnmapped) renamed[j] = next++;
      }
    }
  }
  for (auto& part : invariant.parts) {
    std::vector<std::uint32_t> positions(invariant.num_parameters);
    for (std::uint32_t j = 0; j < invariant.num_parameters; ++j) {
      positions[renamed[j]] = part.parameter_positions[j];
    }
    part.parameter_positions = std::move(positions);
  }
  return invariant;
}

std::vector<LiftedInvariant> single_predicate_candidates(const LiftedTask& task) {
  std::vector<LiftedInvariant> result;
  for (PredicateId p = 0; p < task.predicates.size(); ++p) {
    const auto& predicate = task.predicates[p];
    if (!predicate.fluent) continue;
    for (std::size_t counted = 0; counted < predicate.arity; ++counted) {
      InvariantPart part;
      part.predicate = p;
      part.counted_position = static_cast<std::int32_t>(counted);
      for (std::uint32_t position = 0; position < predicate.arity; ++position) {
        if (position != counted) part.parameter_positions.push_back(position);
      }
      result.push_back(LiftedInvariant{static_cast<std::uint32_t>(predicate.arity - 1), {part}});
    }
  }
  return result;
}

std::vector<LiftedInvariant> synthesize_lifted_invariants(const LiftedTask& task,
                                                          const InvariantSynthesisLimits& limits) {
  std::vector<Schema> schemas;
  for (const auto& lifted : task.schemas) {
    Schema schema;
    for (const auto& atom : lifted.precondition.positive) {
      schema.preconditions.push_back(encode(atom));
    }
    for (const auto& atom : lifted.add_effects) schema.add_effects.push_back(encode(atom));
    for (const auto& atom : lifted.delete_effects) schema.delete_effects.push_back(encode(atom));
    for (const auto& [a, b] : lifted.precondition.not_equal) {
      schema.not_equal.emplace_back(code(a), code(b));
    }
    schemas.push_back(std::move(schema));
  }

  // Seeds: each fluent predicate with no counted position (a refinement seed such as
  // (handempty) or (clear ?y)) or with one.
  std::deque<LiftedInvariant> queue;
  std::set<LiftedInvariant> seen;
  auto enqueue = [&](LiftedInvariant invariant) {
    if (invariant.parts.size() <= limits.max_parts && seen.insert(invariant).second) {
      queue.push_back(std::move(invariant));
    }
  };
  for (PredicateId p = 0; p < task.predicates.size(); ++p) {
    const auto& predicate = task.predicates[p];
    if (!predicate.fluent) continue;
    InvariantPart part;
    part.predicate = p;
    for (std::uint32_t position = 0; position < predicate.arity; ++position) {
      part.parameter_positions.push_back(position);
    }
    enqueue(canonical(LiftedInvariant{static_cast<std::uint32_t>(predicate.arity), {part}}));
  }
  for (auto& candidate : single_predicate_candidates(task)) enqueue(canonical(candidate));

  // Only schemas that add an atom of one of its predicates can threaten a candidate.
  std::vector<std::vector<std::uint32_t>> adders(task.predicates.size());
  for (std::uint32_t s = 0; s < schemas.size(); ++s) {
    for (const auto& atom : schemas[s].add_effects) {
      if (adders[atom.predicate].empty() || adders[atom.predicate].back() != s) {
        adders[atom.predicate].push_back(s);
      }
    }
  }

  std::vector<LiftedInvariant> accepted;
  std::vector<std::uint32_t> relevant;
  std::size_t examined = 0;
  std::size_t schema_checks = 0;
  while (!queue.empty() && examined < limits.max_candidates &&
         schema_checks < limits.max_schema_checks) {
    LiftedInvariant candidate = std::move(queue.front());
    queue.pop_front();
    ++examined;
    relevant.clear();
    for (const auto& part : candidate.parts) {
      relevant.insert(relevant.end(), adders[part.predicate].begin(), adders[part.predicate].end());
    }
    std::sort(relevant.begin(), relevant.end());
    relevant.erase(std::unique(relevant.begin(), relevant.end()), relevant.end());
    schema_checks += relevant.size();
    const bool heavy = std::any_of(relevant.begin(), relevant.end(), [&](std::uint32_t s) {
      return too_heavy(candidate, schemas[s]);
    });
    if (heavy) continue;
    bool balanced = true;
    for (std::uint32_t s : relevant) {
      if (auto terms = unbalanced_add(candidate, schemas[s])) {
        balanced = false;
        for (auto& refined : refinements(task, candidate, schemas[s], *terms)) {
          enqueue(std::move(refined));
        }
        break;
      }
    }
    if (balanced) accepted.push_back(std::move(candidate));
  }
  std::sort(accepted.begin(), accepted.end());
  return accepted;
}

}  // namespace lookahead::planner
