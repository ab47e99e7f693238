"""lookahead.solve_files and lookahead.solve: statuses, plans, statistics, options."""

import threading
import time
import unittest

import lookahead
from paths import (BOXES_DOMAIN, BOXES_SIMPLE, ISLANDS_DOMAIN, PDDL, PIGEONS_DOMAIN,
                   SOURCE_DIR)


def pigeons(domain, count):
    """count pigeons and count - 1 holes: unsolvable, and only exhaustive search proves it."""
    objects = {f"p{i}": "pigeon" for i in range(count)}
    objects.update({f"h{i}": "hole" for i in range(count - 1)})
    init = [("free", f"p{i}") for i in range(count)]
    goal = [("settled", f"p{i}") for i in range(count)]
    return lookahead.make_problem(domain, objects, init, goal, name=f"pigeons-{count}")


class SolveFiles(unittest.TestCase):
    def test_astar_finds_the_optimal_plan_of_the_simple_boxes_doors_task(self):
        result = lookahead.solve_files(BOXES_DOMAIN, BOXES_SIMPLE, search="astar")
        self.assertEqual(result.status, "solved")
        self.assertTrue(result.solved)
        # Fig. 5.3 of the thesis: 11 steps, unit cost.
        self.assertEqual(result.cost, 11)
        self.assertEqual(len(result.plan), 11)
        self.assertTrue(result.unit_cost)
        # The problem's only optimal plan: B1 down at L1, the door opened, B2 fetched and carried.
        self.assertEqual(result.plan[:2], ["(put-down b1 l1)", "(open d1 l1 l4)"])
        self.assertEqual(result.plan[5], "(pick-up b2 l5)")
        self.assertEqual(result.plan[-2:], ["(move-through l1 l4 d1)", "(put-down b2 l4)"])
        self.assertGreater(result.expanded, 0)
        self.assertGreaterEqual(result.generated, result.expanded)
        self.assertGreater(result.time, 0.0)
        self.assertGreater(result.operators, 0)
        self.assertTrue(result.ipc_plan().endswith("; cost = 11 (unit cost)\n"))
        self.assertTrue(lookahead.validate(BOXES_DOMAIN, BOXES_SIMPLE, result))

    def test_every_search_finds_a_valid_plan(self):
        problem = lookahead.load_problem(str(BOXES_DOMAIN), str(BOXES_SIMPLE))
        for search in lookahead.SEARCHES:
            with self.subTest(search=search):
                result = lookahead.solve(problem, search=search)
                self.assertEqual(result.status, "solved")
                self.assertTrue(lookahead.validate(problem, result.plan))

    def test_the_default_search_is_lama_first_except_where_it_cannot_run(self):
        problem = lookahead.load_problem(str(BOXES_DOMAIN), str(BOXES_SIMPLE))
        default = lookahead.solve(problem)
        lama = lookahead.solve(problem, search="lama-first")
        self.assertEqual((default.expanded, default.plan), (lama.expanded, lama.plan))
        # Conditional effects: lama-first named runs, the default gives way to lazy GBF.
        briefcase = PDDL / "adl" / "briefcase"
        adl = lookahead.load_problem(str(briefcase / "domain.pddl"), str(briefcase / "p01.pddl"))
        named = lookahead.solve(adl, search="lama-first")
        result = lookahead.solve(adl)
        lazy = lookahead.solve(adl, search="lazy-gbf")
        for solved in (named, result):
            self.assertEqual(solved.status, "solved")
            self.assertTrue(lookahead.validate(adl, solved.plan))
        self.assertEqual((result.expanded, result.plan), (lazy.expanded, lazy.plan))

    def test_the_lama_alias_improves_its_plan_and_lists_every_plan(self):
        problem = lookahead.load_problem(str(BOXES_DOMAIN), str(BOXES_SIMPLE))
        result = lookahead.solve(problem, alias="lama", time_limit=20)
        self.assertEqual(result.status, "solved")
        self.assertGreaterEqual(len(result.plans), 1)
        costs = [cost for cost, _ in result.plans]
        self.assertEqual(costs, sorted(set(costs), reverse=True))  # strictly falling
        for cost, actions in result.plans:
            self.assertTrue(lookahead.validate(problem, actions))
            self.assertEqual(lookahead.validate(problem, actions).cost, cost)
        self.assertEqual(result.plans[-1], (result.cost, result.plan))
        first = lookahead.solve(problem, alias="lama-first")
        self.assertEqual(first.plans, [])
        self.assertEqual(first.plan, lookahead.solve(problem, search="lama-first",
                                                     exploration=False).plan)
        with self.assertRaises(ValueError):
            lookahead.solve(problem, alias="lama", search="astar")
        with self.assertRaisesRegex(ValueError, "lama-first, lama"):
            lookahead.solve(problem, alias="lama-2011")

    def test_the_landmarks_option_chooses_lama_firsts_landmarks(self):
        depot = SOURCE_DIR / "benchmarks" / "ipc" / "depot"
        problem = lookahead.load_problem(str(depot / "domain.pddl"), str(depot / "p03.pddl"))
        rhw = lookahead.solve(problem, landmarks="rhw")
        hm1 = lookahead.solve(problem, landmarks="hm1")
        for result in (rhw, hm1):
            self.assertEqual(result.status, "solved")
            self.assertTrue(lookahead.validate(problem, result.plan))
        self.assertEqual(rhw.expanded, lookahead.solve(problem).expanded)  # the default
        self.assertNotEqual(rhw.expanded, hm1.expanded)  # h^1 has no disjunctive landmarks
        with self.assertRaisesRegex(ValueError, "rhw, hm1"):
            lookahead.solve(problem, landmarks="hm2")
        with self.assertRaises(ValueError):
            lookahead.solve(problem, alias="lama-first", landmarks="hm1")

    def test_the_heuristic_changes_the_search(self):
        problem = lookahead.load_problem(str(BOXES_DOMAIN), str(BOXES_SIMPLE))
        blind = lookahead.solve(problem, search="astar", heuristic="blind")
        lmcut = lookahead.solve(problem, search="astar", heuristic="lmcut")
        default = lookahead.solve(problem, search="astar")
        self.assertEqual(blind.cost, lmcut.cost)
        self.assertGreater(blind.expanded, lmcut.expanded)
        # Without a heuristic named, A* is admissible: LM-cut.
        self.assertEqual(default.expanded, lmcut.expanded)

    def test_an_unreachable_goal_is_unsolvable(self):
        result = lookahead.solve_files(ISLANDS_DOMAIN, PDDL / "unsolvable" / "islands.pddl")
        self.assertEqual(result.status, "unsolvable")
        self.assertEqual(result.plan, [])

    def test_complete_search_proves_unsolvable_and_ehc_gives_up(self):
        problem = lookahead.load_problem(str(PIGEONS_DOMAIN),
                                         str(PDDL / "unsolvable" / "pigeons-3-2.pddl"))
        self.assertEqual(lookahead.solve(problem, search="bfs").status, "unsolvable")
        self.assertEqual(lookahead.solve(problem, search="ehc").status, "exhausted")

    def test_limits_stop_the_search(self):
        domain = lookahead.load_domain(str(PIGEONS_DOMAIN))
        problem = pigeons(domain, 12)
        start = time.monotonic()
        result = lookahead.solve(problem, search="bfs", time_limit=0.5)
        self.assertEqual(result.status, "out of time")
        self.assertLess(time.monotonic() - start, 10.0)
        self.assertEqual(lookahead.solve(problem, search="bfs", memory_limit=1).status,
                         "out of memory")

    def test_limits_take_units(self):
        problem = lookahead.load_problem(str(BOXES_DOMAIN), str(BOXES_SIMPLE))
        result = lookahead.solve(problem, time_limit="5m", memory_limit="2G")
        self.assertEqual(result.status, "solved")

    def test_bad_options_raise_value_error(self):
        problem = lookahead.load_problem(str(BOXES_DOMAIN), str(BOXES_SIMPLE))
        for options in ({"search": "dfs"}, {"heuristic": "hcea"}, {"time_limit": -1},
                        {"time_limit": "5 minutes"}, {"memory_limit": "2X"}, {"weight": 0.5}):
            with self.subTest(options=options):
                with self.assertRaises(ValueError) as caught:
                    lookahead.solve(problem, **options)
                self.assertNotIsInstance(caught.exception, lookahead.InputError)


class Threads(unittest.TestCase):
    def test_the_search_releases_the_gil(self):
        domain = lookahead.load_domain(str(PIGEONS_DOMAIN))
        problem = pigeons(domain, 12)
        span = {}

        def search():
            span["start"] = time.monotonic()
            span["result"] = lookahead.solve(problem, search="bfs", time_limit=1.0)
            span["end"] = time.monotonic()

        thread = threading.Thread(target=search)
        ticks = []
        thread.start()
        while thread.is_alive():
            ticks.append(time.monotonic())
            time.sleep(0.01)
        thread.join()
        self.assertEqual(span["result"].status, "out of time")
        # With the GIL held for the whole search this thread would not run until it ends.
        inside = [t for t in ticks if span["start"] + 0.2 < t < span["end"] - 0.2]
        self.assertGreater(len(inside), 3, f"{len(ticks)} ticks, search {span}")


if __name__ == "__main__":
    unittest.main()
