; Two passengers, four floors.
(define (problem miconic-p01)
  (:domain miconic)
  (:objects p0 p1 - passenger f0 f1 f2 f3 - floor)
  (:init (above f0 f1) (above f0 f2) (above f0 f3) (above f1 f2) (above f1 f3) (above f2 f3)
         (origin p0 f3) (destin p0 f0)
         (origin p1 f1) (destin p1 f2)
         (lift-at f0))
  (:goal (forall (?p - passenger) (served ?p))))
