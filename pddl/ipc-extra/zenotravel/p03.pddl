; zenotravel p03, written by pddl/ipc-extra/generate.py
(define (problem zenotravel-p03)
  (:domain zeno-travel)
  (:objects
    plane1 plane2 plane3 - aircraft
    person1 person2 person3 person4 person5 person6 person7 person8 - person
    city0 city1 city2 city3 city4 city5 - city
    fl0 fl1 fl2 fl3 fl4 fl5 fl6 - flevel
  )
  (:init
    (at plane1 city1)
    (fuel-level plane1 fl3)
    (at plane2 city4)
    (fuel-level plane2 fl1)
    (at plane3 city2)
    (fuel-level plane3 fl3)
    (at person1 city3)
    (at person2 city0)
    (at person3 city0)
    (at person4 city2)
    (at person5 city1)
    (at person6 city5)
    (at person7 city4)
    (at person8 city3)
    (next fl0 fl1)
    (next fl1 fl2)
    (next fl2 fl3)
    (next fl3 fl4)
    (next fl4 fl5)
    (next fl5 fl6)
  )
  (:goal (and
    (at person1 city4)
    (at person2 city4)
    (at person3 city3)
    (at person4 city4)
    (at person5 city5)
    (at person6 city3)
    (at person7 city5)
    (at person8 city5)
    (at plane1 city0)
  ))
)
