; zenotravel p02, written by pddl/ipc-extra/generate.py
(define (problem zenotravel-p02)
  (:domain zeno-travel)
  (:objects
    plane1 plane2 - aircraft
    person1 person2 person3 person4 person5 - person
    city0 city1 city2 city3 - city
    fl0 fl1 fl2 fl3 fl4 fl5 fl6 - flevel
  )
  (:init
    (at plane1 city0)
    (fuel-level plane1 fl1)
    (at plane2 city0)
    (fuel-level plane2 fl2)
    (at person1 city1)
    (at person2 city2)
    (at person3 city1)
    (at person4 city0)
    (at person5 city1)
    (next fl0 fl1)
    (next fl1 fl2)
    (next fl2 fl3)
    (next fl3 fl4)
    (next fl4 fl5)
    (next fl5 fl6)
  )
  (:goal (and
    (at person1 city2)
    (at person2 city1)
    (at person3 city2)
    (at person4 city2)
    (at person5 city3)
    (at plane1 city0)
  ))
)
