; scanalyzer p01, written by pddl/ipc-extra/generate.py
(define (problem scanalyzer-p01)
  (:domain scanalyzer3d)
  (:objects
    seg-in-1 seg-in-2 seg-out-1 seg-out-2 - segment
    car-in-1 car-in-2 car-out-1 car-out-2 - car
  )
  (:init
    (CYCLE-2 seg-in-1 seg-out-1)
    (on car-in-1 seg-in-1)
    (on car-out-1 seg-out-1)
    (CYCLE-4 seg-in-1 seg-in-2 seg-out-2 seg-out-1)
    (CYCLE-2 seg-in-2 seg-out-2)
    (on car-in-2 seg-in-2)
    (on car-out-2 seg-out-2)
    (CYCLE-4 seg-in-2 seg-in-1 seg-out-1 seg-out-2)
    (CYCLE-2-WITH-ANALYSIS seg-in-1 seg-out-1)
    (CYCLE-4-WITH-ANALYSIS seg-in-1 seg-in-2 seg-out-2 seg-out-1)
    (= (total-cost) 0)
  )
  (:goal (and
    (analyzed car-in-1)
    (analyzed car-in-2)
    (analyzed car-out-1)
    (analyzed car-out-2)
    (on car-in-1 seg-in-1)
    (on car-in-2 seg-in-2)
    (on car-out-1 seg-out-1)
    (on car-out-2 seg-out-2)
  ))
  (:metric minimize (total-cost))
)
