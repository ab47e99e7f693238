"""lookahead.validate: plans from results, lists and IPC text; invalid and malformed plans."""

import unittest

import lookahead
from paths import FRUITS_DOMAIN, FRUITS_PROBLEM


class Validate(unittest.TestCase):
    def setUp(self):
        self.problem = lookahead.load_problem(str(FRUITS_DOMAIN), str(FRUITS_PROBLEM))

    def test_forms_of_a_valid_plan(self):
        result = lookahead.solve(self.problem)
        for plan in (result, result.plan, result.ipc_plan(), [("insert", "apple", "fruitbowl")]):
            with self.subTest(plan=plan):
                check = lookahead.validate(self.problem, plan)
                self.assertTrue(check.valid)
                self.assertTrue(check)
                self.assertEqual(check.cost, 1)
        self.assertTrue(lookahead.validate(FRUITS_DOMAIN, FRUITS_PROBLEM, result.plan))

    def test_an_inapplicable_step_is_named(self):
        check = lookahead.validate(self.problem, ["(remove apple fruitbowl)"])
        self.assertFalse(check)
        self.assertEqual(check.failed_step, 0)
        self.assertIn("remove apple fruitbowl", check.message)

    def test_an_unmet_goal_is_listed(self):
        check = lookahead.validate(self.problem, [])
        self.assertFalse(check.valid)
        self.assertIsNone(check.failed_step)
        self.assertEqual(check.unmet_goals, ["(inbowl apple fruitbowl)"])

    def test_a_malformed_plan_raises_parse_error(self):
        with self.assertRaises(lookahead.ParseError) as caught:
            lookahead.validate(self.problem, "(insert apple fruitbowl\n")
        self.assertTrue(str(caught.exception).startswith("<plan>:1:"), str(caught.exception))

    def test_wrong_arguments_raise_type_error(self):
        with self.assertRaises(TypeError):
            lookahead.validate(self.problem)


if __name__ == "__main__":
    unittest.main()
