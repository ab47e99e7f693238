; A chain s - l1 - l2, and a faulty l3 hanging off l2 by a closed switch.
(define (problem power-flow-p01)
  (:domain power-flow)
  (:objects s l1 l2 l3 - line w1 w2 w3 - switch)
  (:init (source s) (faulty l3) (joins w1 s l1) (joins w2 l1 l2) (joins w3 l2 l3) (closed w3))
  (:goal (and (safely-fed l1) (safely-fed l2))))
