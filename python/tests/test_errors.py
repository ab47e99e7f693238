"""Bad input raises the module's exceptions, with the located message."""

import os
import tempfile
import unittest

import lookahead
from paths import BOXES_DOMAIN, BOXES_SIMPLE

DOMAIN = """(define (domain d)
  (:requirements :strips)
  (:predicates (p) (q))
  (:action a :parameters () :precondition (p) :effect (q)))
"""
PROBLEM = "(define (problem x) (:domain d) (:init (p)) (:goal (q)))\n"


class Errors(unittest.TestCase):
    def test_a_syntax_error_is_a_located_parse_error(self):
        broken = DOMAIN.replace(":effect (q)", ":effect q")
        with self.assertRaises(lookahead.ParseError) as caught:
            lookahead.parse_problem(broken, PROBLEM)
        error = caught.exception
        self.assertIsInstance(error, lookahead.InputError)
        self.assertIsInstance(error, lookahead.Error)
        self.assertIsInstance(error, ValueError)
        first = error.diagnostics[0]
        self.assertEqual(first.file, "<domain>")
        self.assertEqual(first.severity, "error")
        self.assertEqual((first.line, first.column), (4, 55))
        self.assertEqual(first.message, "expected effect, found 'q'")
        message = str(error)
        self.assertTrue(message.startswith(f"<domain>:{first.line}:{first.column}: error: "),
                        message)
        # The source line and a caret under the column follow.
        lines = message.split("\n")
        self.assertEqual(lines[1], broken.split("\n")[3])
        self.assertEqual(lines[2], " " * 54 + "^")

    def test_a_semantic_error_in_a_file_names_the_file_and_line(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "domain.pddl")
            with open(path, "w") as out:
                out.write(DOMAIN.replace(":effect (q)", ":effect (r)"))
            with self.assertRaises(lookahead.ParseError) as caught:
                lookahead.load_domain(path)
        message = str(caught.exception)
        self.assertTrue(message.startswith(path + ":4:"), message)
        self.assertIn("r", caught.exception.diagnostics[0].message)

    def test_a_missing_file_is_a_file_error(self):
        with self.assertRaises(lookahead.FileError) as caught:
            lookahead.solve_files("/nonexistent/domain.pddl", BOXES_SIMPLE)
        self.assertIsInstance(caught.exception, OSError)
        self.assertIsInstance(caught.exception, lookahead.Error)
        self.assertEqual(caught.exception.filename, "/nonexistent/domain.pddl")
        self.assertIn("/nonexistent/domain.pddl", str(caught.exception))

    def test_a_directory_is_not_read(self):
        with self.assertRaises(lookahead.FileError) as caught:
            lookahead.load_domain(os.path.dirname(str(BOXES_DOMAIN)))
        self.assertIn("not a regular file", str(caught.exception))

    def test_an_unsupported_construct_is_reported_when_solving(self):
        # The effect's condition reads the state before the action: (a) twice reaches (q).
        adl = DOMAIN.replace("(:requirements :strips)",
                             "(:requirements :strips :conditional-effects)").replace(
            "(:predicates (p) (q))", "(:predicates (p) (q) (r))").replace(
            ":effect (q)", ":effect (and (r) (when (r) (q)))")
        problem = lookahead.parse_problem(adl, PROBLEM)
        with self.assertRaises(lookahead.UnsupportedError) as caught:
            lookahead.solve(problem, search="astar", heuristic="lmcut")
        self.assertIsInstance(caught.exception, lookahead.InputError)
        self.assertRegex(str(caught.exception),
                         r"^<domain>:\d+:\d+: error: not supported: lmcut with conditional effects")
        # Not asked for by name, the admissible heuristic is one that handles the task.
        optimal = lookahead.solve(problem, search="astar")
        self.assertEqual(optimal.status, "solved")
        self.assertEqual(optimal.plan, ["(a)", "(a)"])

if __name__ == "__main__":
    unittest.main()
