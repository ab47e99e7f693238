; tpp p01, written by pddl/ipc-extra/generate.py
(define (problem tpp-p01)
  (:domain TPP-Propositional)
  (:objects
    market1 market2 - market
    depot1 - depot
    truck1 - truck
    goods1 goods2 - goods
    level0 level1 level2 - level
  )
  (:init
    (next level1 level0)
    (next level2 level1)
    (connected depot1 market1)
    (connected depot1 market2)
    (connected market1 depot1)
    (connected market1 market2)
    (connected market2 depot1)
    (at truck1 depot1)
    (on-sale goods1 market1 level0)
    (ready-to-load goods1 market1 level0)
    (on-sale goods1 market2 level1)
    (ready-to-load goods1 market2 level0)
    (loaded goods1 truck1 level0)
    (stored goods1 level0)
    (on-sale goods2 market1 level0)
    (ready-to-load goods2 market1 level0)
    (on-sale goods2 market2 level1)
    (ready-to-load goods2 market2 level0)
    (loaded goods2 truck1 level0)
    (stored goods2 level0)
  )
  (:goal (and
    (stored goods1 level1)
    (stored goods2 level1)
  ))
)
