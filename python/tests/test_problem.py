"""Problems built in code over a parsed domain (lookahead.make_problem)."""

import unittest

import lookahead
from paths import FRUITS_DOMAIN


class MakeProblem(unittest.TestCase):
    def setUp(self):
        self.domain = lookahead.load_domain(str(FRUITS_DOMAIN))

    def test_the_domain_is_described(self):
        self.assertEqual(self.domain.name, "fruits")
        self.assertEqual(self.domain.actions, ["insert", "remove"])
        self.assertEqual(self.domain.types, ["fruit", "bowl"])
        self.assertIn("inbowl", self.domain.predicates)

    def test_a_problem_in_code_is_solved(self):
        problem = lookahead.make_problem(
            self.domain, objects={"apple": "fruit", "pear": "fruit", "bowl1": "bowl"},
            init=["(empty bowl1)", ("ontable", "apple"), "(ontable pear)"],
            goal=["(inbowl pear bowl1)"], name="in-code")
        self.assertEqual(problem.name, "in-code")
        self.assertEqual(problem.domain_name, "fruits")
        self.assertEqual(sorted(problem.objects), ["apple", "bowl1", "pear"])
        result = lookahead.solve(problem, search="astar")
        self.assertEqual(result.status, "solved")
        self.assertEqual(result.plan, ["(insert pear bowl1)"])

    def test_a_negated_goal_is_kept(self):
        problem = lookahead.make_problem(
            self.domain, objects=[("apple", "fruit"), ("bowl1", "bowl")],
            init=["(inbowl apple bowl1)"],
            goal=["(not (inbowl apple bowl1))", ("not", ("empty", "bowl1"))])
        # The bowl must end up not empty while the apple is out of it: no fruit can fill it.
        self.assertEqual(lookahead.solve(problem, search="bfs").status, "unsolvable")
        problem = lookahead.make_problem(
            self.domain, objects=[("apple", "fruit"), ("bowl1", "bowl")],
            init=["(inbowl apple bowl1)"], goal=[("not", "(inbowl apple bowl1)")])
        self.assertEqual(lookahead.solve(problem).plan, ["(remove apple bowl1)"])

    def test_names_that_do_not_fit_the_domain_raise_parse_error(self):
        cases = {
            "unknown predicate": (["(ontable apple)"], ["(inside apple bowl1)"]),
            "wrong arity": (["(ontable apple bowl1)"], ["(inbowl apple bowl1)"]),
            "unknown object": (["(ontable banana)"], ["(inbowl apple bowl1)"]),
            "wrong type": (["(ontable bowl1)"], ["(inbowl apple bowl1)"]),
        }
        for case, (init, goal) in cases.items():
            with self.subTest(case=case):
                with self.assertRaises(lookahead.ParseError) as caught:
                    lookahead.make_problem(self.domain, {"apple": "fruit", "bowl1": "bowl"},
                                           init, goal)
                self.assertTrue(caught.exception.diagnostics)

    def test_malformed_atoms_raise_value_error(self):
        for atom in ("ontable apple", "(ontable (apple))", "()", ()):
            with self.subTest(atom=atom):
                with self.assertRaises(ValueError):
                    lookahead.make_problem(self.domain, {"apple": "fruit"}, [atom], [])
        with self.assertRaises(ValueError):
            lookahead.make_problem(self.domain, {"apple": "fruit"}, ["(not (ontable apple))"], [])


if __name__ == "__main__":
    unittest.main()
