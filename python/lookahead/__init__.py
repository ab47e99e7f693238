"""Lookahead's PDDL planner from Python: the C++ planner library, in-process.

    import lookahead

    result = lookahead.solve_files("domain.pddl", "problem.pddl", search="astar")
    if result.status == "solved":
        print("\\n".join(result.plan), "; cost", result.cost)

A problem built in code over a parsed domain (the way a robot program replans):

    domain = lookahead.load_domain("domain.pddl")
    problem = lookahead.make_problem(
        domain, objects={"a": "block", "b": "block"},
        init=["(clear a)", ("on-table", "a")], goal=["(on a b)"])
    result = lookahead.solve(problem, time_limit="30s")
    check = lookahead.validate(problem, result.plan)

Statuses: "solved", "unsolvable" (proved), "exhausted" (an incomplete search gave up),
"out of time", "out of memory". Bad input raises lookahead.ParseError (syntax, semantics),
lookahead.UnsupportedError (a construct the planner does not support) or lookahead.FileError
(an unreadable file), all subclasses of lookahead.Error; their message is located
("domain.pddl:12:5: error: ..."), and InputError.diagnostics lists every error found. The
search releases the GIL, so other Python threads run meanwhile.
"""

import re as _re

from ._lookahead import (  # noqa: F401  (the public names of the module)
    Diagnostic,
    Domain,
    Error,
    FileError,
    InputError,
    ParseError,
    Problem,
    Result,
    UnsupportedError,
    Validation,
    __version__,
    git_revision,
    load_domain,
    load_problem,
    parse_domain,
    parse_problem,
)
from . import _lookahead

SEARCHES = ("bfs", "astar", "gbf", "lazy-gbf", "wastar", "ehc", "lama-first", "lama-wastar")
HEURISTICS = ("blind", "goalcount", "hmax", "hadd", "ff", "lmcut")
ALIASES = ("lama-first", "lama")
LANDMARKS = ("rhw", "hm1")


def solve(problem, *, search=None, heuristic=None, time_limit=None, memory_limit=None,
          weight=2.0, preferred=True, exploration=True, seed=1, alias=None, landmarks=None):
    """Solves a Problem and returns a Result.

    search: one of SEARCHES; by default lama-first with type-based exploration (lazy greedy
    best-first with FF on tasks with conditional effects or derived predicates, and when only
    a heuristic is given), as `planner solve`. heuristic: one of HEURISTICS, default LM-cut for
    "astar" (admissible; hmax on tasks with conditional effects) and FF otherwise. time_limit: seconds, or text with a unit ("30s", "5m", "1h"), covering
    grounding and search. memory_limit: MiB, or text
    ("512M", "2G"), on the search's own data. weight: w of wastar and lama-wastar.
    preferred: preferred operators in greedy searches and EHC. exploration, seed: type-based exploration in
    lazy greedy search and lama-first, and its random seed. alias: one of ALIASES, Fast
    Downward's configurations, in place of search, heuristic, weight, preferred, exploration
    and seed (with search, heuristic or landmarks, ValueError); "lama" improves its plan until
    time_limit, and Result.plans lists every plan it found. landmarks: one of LANDMARKS, where
    lama-first's landmarks come from, as `--landmarks`: "rhw" (the default: Richter, Helmert
    and Westphal's, with disjunctive ones) or "hm1" (h^m with m = 1).
    """
    return _lookahead.solve(problem, search=search, heuristic=heuristic, time_limit=time_limit,
                            memory_limit=memory_limit, weight=weight, preferred=preferred,
                            exploration=exploration, seed=seed, alias=alias,
                            landmarks=landmarks)


def solve_files(domain, problem, **options):
    """Loads a domain and a problem file and solves them; options as for solve()."""
    return solve(load_problem(str(domain), str(problem)), **options)


def make_problem(domain, objects, init, goal, name="problem"):
    """Builds a checked Problem over a parsed Domain.

    objects: {name: type}, or a list of names (type "object") or of (name, type) pairs.
    init: true atoms, each "(on a b)" or ("on", "a", "b"). goal: atoms that must hold, in the
    same forms, or negated: "(not (on a b))" or ("not", ("on", "a", "b")).
    Raises ParseError when a name, an arity or a type does not fit the domain.
    """
    init_atoms = [_atom(item, allow_negation=False) for item in init]
    goal_atoms = [_atom(item, allow_negation=True) for item in goal]
    return _lookahead._make_problem(domain, name, _objects(objects), init_atoms, goal_atoms)


def validate(*arguments):
    """validate(problem, plan) or validate(domain_path, problem_path, plan) -> Validation.

    plan: a Result, a list of actions ("(move a b)" or ("move", "a", "b")), or the text of
    an IPC plan file. The Validation is truthy when the plan is valid; otherwise its message
    names the first inapplicable step or the unmet goals.
    """
    if len(arguments) == 2 and isinstance(arguments[0], Problem):
        problem, plan = arguments
    elif len(arguments) == 3:
        problem, plan = load_problem(str(arguments[0]), str(arguments[1])), arguments[2]
    else:
        raise TypeError("validate(problem, plan) or validate(domain_path, problem_path, plan)")
    return _lookahead._validate(problem, _plan_text(plan))


def _objects(objects):
    if isinstance(objects, dict):
        return [(str(name), str(kind)) for name, kind in objects.items()]
    pairs = []
    for item in objects:
        if isinstance(item, str):
            pairs.append((item, "object"))
        else:
            name, kind = item
            pairs.append((str(name), str(kind)))
    return pairs


_TOKEN = _re.compile(r"\(|\)|[^\s()]+")


def _parse_atom_text(text):
    """"(on a b)" -> ("on", ["a", "b"], False); "(not (on a b))" -> (..., True)."""
    tokens = _TOKEN.findall(text)
    negated = len(tokens) >= 2 and tokens[0] == "(" and tokens[1].lower() == "not"
    if negated:
        tokens = tokens[2:-1]
    if len(tokens) < 3 or tokens[0] != "(" or tokens[-1] != ")" or "(" in tokens[1:] \
            or ")" in tokens[1:-1]:
        raise ValueError(f"not an atom: {text!r} (expected e.g. '(on a b)')")
    return tokens[1], tokens[2:-1], negated


def _atom(item, allow_negation):
    if isinstance(item, str):
        predicate, arguments, negated = _parse_atom_text(item)
    elif len(item) == 2 and str(item[0]).lower() == "not":
        predicate, arguments, _ = _atom(item[1], allow_negation=False)
        negated = True
    elif len(item) >= 1:
        predicate, arguments, negated = str(item[0]), [str(a) for a in item[1:]], False
    else:
        raise ValueError(f"not an atom: {item!r}")
    if negated and not allow_negation:
        raise ValueError(f"a negated atom cannot be in the init: {item!r}")
    return predicate, [str(a) for a in arguments], negated


def _action_line(step):
    if isinstance(step, str):
        return step
    return "(" + " ".join(str(part) for part in step) + ")"


def _plan_text(plan):
    if isinstance(plan, Result):
        plan = plan.plan
    if isinstance(plan, str):
        return plan
    return "".join(_action_line(step) + "\n" for step in plan)
