"""Where the project's PDDL files are: $LOOKAHEAD_SOURCE_DIR (set by ctest), else the checkout
this file is in."""

import os
import pathlib

SOURCE_DIR = pathlib.Path(os.environ.get("LOOKAHEAD_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
PDDL = SOURCE_DIR / "pddl"
BOXES_DOMAIN = PDDL / "boxes-doors" / "domain.pddl"
BOXES_SIMPLE = PDDL / "boxes-doors" / "simple.pddl"
ISLANDS_DOMAIN = PDDL / "unsolvable" / "islands-domain.pddl"
PIGEONS_DOMAIN = PDDL / "unsolvable" / "pigeons-domain.pddl"
FRUITS_DOMAIN = PDDL / "fruits" / "domain.pddl"
FRUITS_PROBLEM = PDDL / "fruits" / "problem.pddl"
