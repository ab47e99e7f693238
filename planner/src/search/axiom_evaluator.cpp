#include "lookahead/planner/search/axiom_evaluator.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "lookahead/planner/search/state.hpp"

namespace lookahead::planner {

namespace {

// Offsets of a by-fact (or by-stratum) index from the number of entries per key.
std::vector<std::uint32_t> offsets(const std::vector<std::uint32_t>& counts) {
  std::vector<std::uint32_t> begin(counts.size() + 1, 0);
  for (std::size_t k = 0; k < counts.size(); ++k) begin[k + 1] = begin[k] + counts[k];
  return begin;
}

}  // namespace

AxiomEvaluator::AxiomEvaluator(const GroundTask& task) : derived_(task.derived_facts) {
  const std::size_t n = task.num_facts();
  std::vector<char> is_derived(n, 0);
  std::vector<std::uint32_t> stratum_of(n, 0);
  derived_mask_.assign((n + 63) / 64, 0);
  for (FactId f : derived_) {
    if (f >= n) throw std::invalid_argument("derived fact out of range");
    is_derived[f] = 1;
    set_fact(derived_mask_.data(), f);
  }
  std::vector<std::uint32_t> pos_count(n, 0), nbf_count(n, 0);
  std::uint32_t strata = 0;
  for (const auto& axiom : task.axioms) {
    if (axiom.head >= n || !is_derived[axiom.head]) {
      throw std::invalid_argument("axiom head is not a derived fact");
    }
    stratum_of[axiom.head] = axiom.stratum;
    strata = std::max(strata, axiom.stratum + 1);
    std::int32_t count = 0;
    basic_neg_begin_.push_back(static_cast<std::uint32_t>(basic_neg_.size()));
    for (FactId f : axiom.body) {
      if (f >= n) throw std::invalid_argument("axiom body fact out of range");
      ++pos_count[f];
      ++count;
    }
    for (FactId f : axiom.negative_body) {
      if (f >= n) throw std::invalid_argument("axiom body fact out of range");
      if (is_derived[f]) {
        ++nbf_count[f];
        ++count;
      } else {
        basic_neg_.push_back(f);
      }
    }
    const auto a = static_cast<std::uint32_t>(head_.size());
    if (basic_neg_.size() > basic_neg_begin_.back()) with_basic_neg_.push_back(a);
    if (count == 0) unconditional_.push_back(a);
    head_.push_back(axiom.head);
    initial_count_.push_back(count);
  }
  basic_neg_begin_.push_back(static_cast<std::uint32_t>(basic_neg_.size()));
  pos_begin_ = offsets(pos_count);
  nbf_begin_ = offsets(nbf_count);
  pos_axioms_.resize(pos_begin_.back());
  nbf_axioms_.resize(nbf_begin_.back());
  for (std::uint32_t a = 0; a < task.axioms.size(); ++a) {
    for (FactId f : task.axioms[a].body) pos_axioms_[pos_begin_[f + 1] - pos_count[f]--] = a;
    for (FactId f : task.axioms[a].negative_body) {
      if (is_derived[f]) nbf_axioms_[nbf_begin_[f + 1] - nbf_count[f]--] = a;
    }
  }
  std::vector<std::uint32_t> per_stratum(strata, 0);
  for (FactId f : derived_) {
    if (stratum_of[f] < strata) ++per_stratum[stratum_of[f]];
  }
  stratum_begin_ = offsets(per_stratum);
  stratum_facts_.resize(stratum_begin_.back());
  for (FactId f : derived_) {
    const std::uint32_t s = stratum_of[f];
    if (s < strata) stratum_facts_[stratum_begin_[s + 1] - per_stratum[s]--] = f;
  }
  count_.resize(head_.size());
}

void AxiomEvaluator::fire(std::uint32_t axiom, std::uint64_t* fact_bits) const {
  const FactId head = head_[axiom];
  if (test_fact(fact_bits, head)) return;
  set_fact(fact_bits, head);
  queue_.push_back(head);
}

void AxiomEvaluator::drain(std::uint64_t* fact_bits) const {
  while (!queue_.empty()) {
    const FactId f = queue_.back();
    queue_.pop_back();
    for (std::uint32_t i = pos_begin_[f]; i < pos_begin_[f + 1]; ++i) {
      const std::uint32_t axiom = pos_axioms_[i];
      if (--count_[axiom] == 0) fire(axiom, fact_bits);
    }
  }
}

void AxiomEvaluator::evaluate(std::uint64_t* fact_bits) const {
  queue_.clear();
  for (std::size_t w = 0; w < derived_mask_.size(); ++w) {
    fact_bits[w] &= ~derived_mask_[w];
    for (std::uint64_t word = fact_bits[w]; word; word &= word - 1) {
      queue_.push_back(static_cast<FactId>(w * 64 + std::countr_zero(word)));
    }
  }
  std::copy(initial_count_.begin(), initial_count_.end(), count_.begin());  // a memcpy
  for (std::uint32_t a : with_basic_neg_) {
    for (std::uint32_t i = basic_neg_begin_[a]; i < basic_neg_begin_[a + 1]; ++i) {
      // A true negated basic fact: one literal more than can ever be satisfied.
      if (test_fact(fact_bits, basic_neg_[i])) count_[a] = initial_count_[a] + 1;
    }
  }
  for (std::uint32_t a : unconditional_) {
    if (count_[a] == 0) fire(a, fact_bits);
  }
  drain(fact_bits);
  for (std::size_t s = 0; s + 1 < stratum_begin_.size(); ++s) {
    for (std::uint32_t k = stratum_begin_[s]; k < stratum_begin_[s + 1]; ++k) {
      const FactId f = stratum_facts_[k];
      if (test_fact(fact_bits, f)) continue;  // derived: (not f) stays unsatisfied
      for (std::uint32_t i = nbf_begin_[f]; i < nbf_begin_[f + 1]; ++i) {
        const std::uint32_t axiom = nbf_axioms_[i];
        if (--count_[axiom] == 0) fire(axiom, fact_bits);
      }
    }
    drain(fact_bits);
  }
}

}  // namespace lookahead::planner
