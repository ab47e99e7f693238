; A chain spring -v1-> f1 -v2-> f2, both valves shut.
(define (problem irrigation-p01)
  (:domain irrigation)
  (:objects spring f1 f2 - field v1 v2 - valve)
  (:init (source spring) (pipe v1 spring f1) (pipe v2 f1 f2))
  (:goal (grown f2)))
